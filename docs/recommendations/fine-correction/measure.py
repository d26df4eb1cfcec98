"""Is the grid's 2.5 mm - 5 mm moment difference smooth enough in the hand's joints to correct
a 5 mm refinement with it?

For the first N held-out samples of the `preshape` map's 0.4.3 dataset (the split of
models/preshape-grid), each scene is run at `standard` (5 mm, CFL 0.5) and at 2.5 mm (CFL 0.5)
as it is, and again with the base joints closed by 2 degrees each (t1 + 2, t3 - 2). The rows go
to results.jsonl beside this file; a rerun skips the rows already there. Then

    python3 measure.py 16        # runs what is missing (about 8 s a row on 2 cores)
    python3 measure.py --report  # the 5 mm moment at the moved hand, plain and corrected by the
                                 # difference measured at the unmoved one, against 2.5 mm

Needs `cargo build --release` first.
"""

import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
RESULTS = os.path.join(HERE, "results.jsonl")
BINARY = os.path.join(ROOT, "target", "release", "preshape")
DATASET = os.path.join(ROOT, "datasets", "preshape-grid-standard-4400-0.4.3")
MODEL = os.path.join(ROOT, "models", "preshape-grid", "meta.json")
STEP_DEG = 2.0


def rows():
    if not os.path.exists(RESULTS):
        return []
    with open(RESULTS) as f:
        return [json.loads(line) for line in f]


def mean_moment(scene, fine):
    """The scene's mean moment at `standard`, or at 2.5 mm and CFL 0.5 when `fine`."""
    scene = json.loads(json.dumps(scene))
    if fine:
        scene["preset"] = None
        scene["fluid"]["spacing"] = 0.0025
        scene["numerics"]["cfl"] = 0.5
    path = os.path.join(HERE, "scene.json")
    with open(path, "w") as f:
        json.dump(scene, f)
    try:
        run = subprocess.run([BINARY, "simulate", "--scene", path], capture_output=True, text=True)
    finally:
        os.remove(path)
    if run.returncode != 0:
        return None
    return json.loads(run.stdout)["mean_moment_z"]


def measure(count):
    with open(MODEL) as f:
        test = set(json.load(f)["split"]["test"])
    with open(os.path.join(DATASET, "samples.jsonl")) as f:
        samples = [json.loads(line) for line in f]
    picked = [s for s in samples if s["index"] in test and s.get("usable")][:count]
    done = {r["key"] for r in rows()}
    with open(RESULTS, "a") as out:
        for s in picked:
            for dj in (0.0, STEP_DEG):
                key = f"{s['index']}:{dj}"
                if key in done:
                    continue
                scene = json.loads(json.dumps(s["scene"]))
                joints = scene["hand"]["joints_deg"]
                joints[0] += dj
                joints[2] -= dj
                row = {
                    "key": key,
                    "index": s["index"],
                    "dj": dj,
                    "circle": s["features"]["object_circle"],
                    "coarse": mean_moment(scene, False),
                    "fine": mean_moment(scene, True),
                    "dataset": s["result"]["mean_moment_z"],
                }
                out.write(json.dumps(row) + "\n")
                out.flush()


def report():
    pairs = {}
    for r in rows():
        pairs.setdefault(r["index"], {})[r["dj"]] = r
    by_shape = {"rectangle": [], "circle": []}
    for pair in pairs.values():
        if 0.0 not in pair or STEP_DEG not in pair:
            continue
        a, b = pair[0.0], pair[STEP_DEG]
        values = (a["coarse"], a["fine"], b["coarse"], b["fine"])
        if None in values or abs(b["fine"]) < 1e-3:
            continue
        corrected = b["coarse"] + (a["fine"] - a["coarse"])
        by_shape["circle" if a["circle"] else "rectangle"].append(
            (
                abs(b["coarse"] - b["fine"]) / abs(b["fine"]),
                abs(corrected - b["fine"]) / abs(b["fine"]),
                abs(b["fine"] - a["fine"]) / abs(a["fine"]),
            )
        )
    for shape, v in by_shape.items():
        if not v:
            continue
        plain, corrected, moved = zip(*v)
        print(
            f"{shape}: {len(v)} pairs, the step moved the moment by a median "
            f"{statistics.median(moved):.1%}; 5 mm against 2.5 mm at the moved hand: plain "
            f"median {statistics.median(plain):.1%} (max {max(plain):.1%}), corrected median "
            f"{statistics.median(corrected):.1%} (max {max(corrected):.1%})"
        )


if __name__ == "__main__":
    if sys.argv[1:] == ["--report"]:
        report()
    else:
        measure(int(sys.argv[1]))
