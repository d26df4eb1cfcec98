#!/usr/bin/env python3
"""Runs the answers of a committed 3D evaluation again at a finer cell: a new truth for
answers already proven, without searching again.

    docs/accuracy/controller3d/retruth.py EVALUATION_DIR DATASET_DIR SPACING OUT.json [INDEX,..]

Each row's scene is its sample's (the cube, the hand's geometry, the duration and the contact
gap), with the row's answer put in: the palm (the approach question's answer) when the row has
one, every finger's joints, and `fluid.spacing` set to SPACING; `preshape simulate --scene`
(the release build, or the binary $PRESHAPE names) runs it. The output keeps, per row, the desired vector, the evaluation's
proven and truth moments, the new run's mean moment, its cells, wall time and peak memory, and
both misses (relative norm and angle). Rows already in OUT.json are kept (the script resumes).
With GRID_SHIFT=sx,sy,sz in the environment (shares of a cell, since 0.4.17) every run is made
on the grid shifted so under the scene (`numerics.grid_shift`), and OUT.json records it.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import time

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def miss(m, d):
    diff = math.sqrt(sum((a - b) ** 2 for a, b in zip(m, d)))
    norm = math.sqrt(sum(b * b for b in d))
    cos = sum(a * b for a, b in zip(m, d)) / (norm * math.sqrt(sum(a * a for a in m)))
    return {"relative_norm": diff / norm, "angle_deg": math.degrees(math.acos(max(-1.0, min(1.0, cos))))}


def main():
    evaluation, dataset, spacing, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
    only = [int(i) for i in sys.argv[5].split(",")] if len(sys.argv) > 5 else None
    rows = json.load(open(os.path.join(evaluation, "evaluation.json")))["rows"]
    samples = {}
    for line in open(os.path.join(dataset, "samples.jsonl")):
        s = json.loads(line)
        samples[s["index"]] = s
    done = json.load(open(out)) if os.path.exists(out) else {
        "what": f"the answers of {evaluation} run again at {spacing} m (CFL 0.5): "
        f"docs/accuracy/controller3d/retruth.py {' '.join(sys.argv[1:])}",
        "spacing": spacing,
        "rows": [],
    }
    shift = os.environ.get("GRID_SHIFT")
    shift = [float(v) for v in shift.split(",")] if shift else None
    if shift:
        done["grid_shift"] = shift
    have = {r["index"] for r in done["rows"]}
    binary = os.environ.get("PRESHAPE", os.path.join(REPO, "target", "release", "preshape"))
    for r in rows:
        if r["index"] in have or r.get("joints_deg") is None or (only and r["index"] not in only):
            continue
        scene = json.loads(json.dumps(samples[r["index"]]["scene_3d"]))
        if r.get("palm"):
            scene["hand"]["palm"] = r["palm"]
        for f, joints in zip(scene["hand"]["fingers"], r["joints_deg"]):
            f["joints_deg"] = joints
        scene["fluid"]["spacing"] = spacing
        if shift:
            scene.setdefault("numerics", {})["grid_shift"] = shift
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
            json.dump(scene, f)
            path = f.name
        t0 = time.time()
        run = subprocess.run(
            ["/usr/bin/time", "-f", "%M", binary, "simulate", "--scene", path],
            capture_output=True, text=True)
        wall = time.time() - t0
        os.unlink(path)
        row = {"index": r["index"], "desired": r["desired"], "proven": r["proven"],
               "truth": r["truth"], "wall_s": round(wall, 1)}
        if run.returncode != 0:
            row["error"] = run.stderr.strip().splitlines()[-2:]
        else:
            result = json.loads(run.stdout)
            row["mean_moment"] = result["mean_moment"]
            row["cells"] = result["cells"]
            row["end_reason"] = result["end_reason"]
            row["contact_s"] = result["sim_time_s"]
            row["peak_rss_kb"] = int(run.stderr.strip().splitlines()[-1])
            row["miss"] = miss(result["mean_moment"], r["desired"])
            if r.get("proven"):
                row["proof_from_this"] = miss(r["proven"], result["mean_moment"])["relative_norm"]
        done["rows"].append(row)
        json.dump(done, open(out, "w"), indent=2)
        print(r["index"], row.get("miss"), row["wall_s"], flush=True)


if __name__ == "__main__":
    main()
