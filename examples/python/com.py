#!/usr/bin/python3
"""The thesis' Fig. 6.5 from a record, in Python: CoM x, y, z over time.

    PYTHONPATH=build/python examples/python/com.py run.strd com.png

Draws the planned CoM (com-plan's MotionPlan, evaluated at each plan's stamp: the first point
of every plan) and the measured base position (RobotState, the base frame's origin, which the
URDF places near the CoM). `frames report --series` computes the measured CoM itself through
the robot's kinematics; this script shows the record's own frames, read with the stride package
(lib/python/stride) and drawn with matplotlib. For one column, stride.series is shorter:
    t, x = stride.series(record, "RobotState", "base_pose.position.x")
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import stride  # noqa: E402


def main(record, png):
    base_t, base, plan_t, plan = [], [], [], []
    for f in stride.read(record):  # one pass over the record
        if f.payload_type == "RobotState":
            p = f.payload["base_pose"]["position"]
            base_t.append(f.stamp)
            base.append((p["x"], p["y"], p["z"]))
        elif f.payload_type == "MotionPlan":
            value = stride.evaluate(f.payload["trajectory"], f.stamp)
            if value is not None:
                plan_t.append(f.stamp)
                plan.append(value[:3])
    base, plan = np.array(base).reshape(-1, 3), np.array(plan).reshape(-1, 3)
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    fig.suptitle("Centre of mass (W)")
    for i, axis in enumerate("xyz"):
        ax = axes[i]
        ax.plot(base_t, base[:, i], lw=1.5, label=f"base {axis} (RobotState)")
        if len(plan):
            ax.plot(plan_t, plan[:, i], lw=1.0, ls="--", label=f"CoM {axis} planned (MotionPlan)")
        ax.set_ylabel(f"{axis} (m)")
        ax.grid(True)
        ax.legend(loc="best")
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(png, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: com.py RECORD PNG")
    main(sys.argv[1], sys.argv[2])
