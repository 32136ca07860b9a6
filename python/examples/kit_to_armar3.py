#!/usr/bin/env python3
"""Load a KIT motion, convert it to ARMAR-III with f2, check it in MuJoCo, and plot the joint
that fails against its limits (matplotlib, non-interactive Agg backend) into a PNG.

Usage: kit_to_armar3.py [MOTION.xml] [OUT.png]
(defaults: shared/data/external/mmm/kitml_00001_mmm.xml beside the checkout, failing_joint.png)
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import mmmsim  # noqa: E402

here = pathlib.Path(__file__).resolve().parents[2]
kit = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else here.parent / "shared/data/external/mmm/kitml_00001_mmm.xml"
png = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else pathlib.Path("failing_joint.png")

human = mmmsim.read_motion(kit)                 # MMM, 52 DoF: mm, rad, ms
robot = mmmsim.f2(human)                        # ARMAR-III, 27 DoF (MJCF qpos order)
result = mmmsim.check(robot, name=str(kit))     # replayed on the robot in MuJoCo
print(result.summary(worst=3), end="")

# The joint to show: the first joint-limit violation, else the first finding that names a joint.
with_joint = [v for v in result.violations if v.joint]
limit_hits = [v for v in with_joint if v.code == "JOINT_LIMIT"]
if not with_joint:
    print("no violation names a joint: nothing to plot")
    sys.exit(0)
worst = (limit_hits or with_joint)[0]
joints = {j["name"]: j for j in result.to_dict()["joints"]}
limits = joints[worst.joint]
column = robot.joint_names.index(worst.joint)
t_s = robot.t_ms / 1000.0

fig, ax = plt.subplots(figsize=(9, 4), dpi=100)
ax.plot(t_s, robot.q[:, column], color="tab:blue", label=f"{worst.joint} (f2)")
ax.axhline(limits["lo"], color="tab:red", linestyle="--", label="joint range")
ax.axhline(limits["hi"], color="tab:red", linestyle="--")
for v in result.violations:
    if v.joint == worst.joint and v.code == worst.code:
        ax.axvspan(t_s[v.frame_first], t_s[v.frame_last] + 1e-3, color="tab:red", alpha=0.15)
ax.set_xlabel("time [s]")
ax.set_ylabel(f"{worst.joint} [{limits['unit']}]")
ax.set_title(f"{kit.name} on ARMAR-III: {result.verdict}, {worst.code} on {worst.joint}")
ax.legend(loc="best")
fig.tight_layout()
fig.savefig(png)
print(f"{png}: {worst.joint} against its range [{limits['lo']:.3f}, {limits['hi']:.3f}] {limits['unit']}")
