#!/usr/bin/env python3
"""Ask a running `preshape serve` for a proven grasp and print it the way robot code uses one.

The answer is printed as a `moveit_msgs/Grasp`-shaped record (plain JSON, no ROS needed):
`pre_grasp_posture` is a `trajectory_msgs/JointTrajectory` holding the preshape (joint names and
positions in radians), `grasp_pose` a `geometry_msgs/PoseStamped` of the palm (metres, a
quaternion), `pre_grasp_approach` the direction the hand moves in. Units and frames are the
contract's section 9 ("Robot conventions"). The proof the service ran comes alongside under
`preshape`.

    python3 examples/robot/grasp_from_service.py                      # /v1/preshape
    python3 examples/robot/grasp_from_service.py --map approach       # /v1/approach
    python3 examples/robot/grasp_from_service.py --url http://127.0.0.1:8080 --moment -0.1

Only the Python standard library is used.
"""

import argparse
import json
import math
import sys
import urllib.error
import urllib.request

# The contract's joint order, `joints_deg = [t1, t2, t3, t4]`.
JOINT_NAMES = ["left_proximal", "left_distal", "right_proximal", "right_distal"]
FRAME = "tank"


def post(url, path, body, timeout):
    request = urllib.request.Request(
        url.rstrip("/") + path,
        data=json.dumps(body).encode(),
        headers={"content-type": "application/json"},
    )
    try:
        with urllib.request.urlopen(request, timeout=timeout) as answer:
            return json.load(answer)
    except urllib.error.HTTPError as e:
        # The service answers problems as application/problem+json naming the field.
        problem = json.loads(e.read() or b"{}")
        sys.exit(f"{path}: {e.code} {problem.get('title', '')}: {problem.get('detail', '')}")


def joint_trajectory(joints_deg):
    """The preshape as a one-point trajectory_msgs/JointTrajectory (radians)."""
    return {
        "header": {"frame_id": ""},
        "joint_names": JOINT_NAMES,
        "points": [
            {
                "positions": [math.radians(a) for a in joints_deg],
                "time_from_start": {"sec": 0, "nanosec": 0},
            }
        ],
    }


def palm_pose(position, approach_deg):
    """The palm as a geometry_msgs/PoseStamped in the tank frame: its x axis along the approach,
    z out of the plane (a turn about z by approach_deg)."""
    half = math.radians(approach_deg) / 2.0
    return {
        "header": {"frame_id": FRAME},
        "pose": {
            "position": {"x": position[0], "y": position[1], "z": 0.0},
            "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(half), "w": math.cos(half)},
        },
    }


def approach_direction(approach_deg):
    """moveit_msgs/GripperTranslation along the approach (unit vector in the tank frame)."""
    a = math.radians(approach_deg)
    return {
        "direction": {
            "header": {"frame_id": FRAME},
            "vector": {"x": math.cos(a), "y": math.sin(a), "z": 0.0},
        }
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--url", default="http://127.0.0.1:8080")
    p.add_argument("--map", choices=["preshape", "approach"], default="preshape")
    p.add_argument("--moment", type=float, default=-0.1, help="desired moment_z (N m per metre)")
    p.add_argument("--preset", choices=["fast", "standard", "accurate"], default=None)
    p.add_argument("--timeout", type=float, default=120.0, help="seconds to wait for the proof")
    a = p.parse_args()

    square = {"shape": "rectangle", "width": 0.2, "height": 0.2, "center": [0.5, 0.4]}
    query = {"desired": {"moment_z": a.moment}, "object": square}
    if a.preset:
        query["preset"] = a.preset
    if a.map == "preshape":
        palm = {"position": [0.5, 0.7], "approach_deg": -90.0}
        query["palm"] = palm
        answer = post(a.url, "/v1/preshape", query, a.timeout)
    else:
        query["preshape"] = {"joints_deg": [50.0, -55.0, -50.0, 55.0]}
        answer = post(a.url, "/v1/approach", query, a.timeout)
        palm = answer["palm"]

    v = answer["validation"]
    grasp = {
        "id": f"preshape-{a.map}",
        "pre_grasp_posture": joint_trajectory(answer["joints_deg"]),
        "grasp_pose": palm_pose(palm["position"], palm["approach_deg"]),
        "pre_grasp_approach": approach_direction(palm["approach_deg"]),
        "preshape": {
            "joints_deg": answer["joints_deg"],
            "desired_moment_z": a.moment,
            "simulated_moment_z": v["moment_z"],
            "rel_error": v["rel_error"],
            "direction_agrees": v["direction_agrees"],
            "method": v["method"],
            "preset": v["preset"],
            "preset_error": v["preset_error"],
            "aperture_m": answer.get("aperture"),
            "model": answer["model"],
        },
    }
    json.dump(grasp, sys.stdout, indent=2)
    print()


if __name__ == "__main__":
    main()
