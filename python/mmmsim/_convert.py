"""The converters: whole motions in, whole motions out (one C++ loop, GIL released)."""
from __future__ import annotations

import os
from typing import Any, Dict, Optional, Tuple, Union

from . import _mmmsim as _native

Frames = Any  # a Motion, or a frames × DoF array-like of float (then t_ms gives the timestamps)


def f2(motion: Frames, *, t_ms: Any = None, profile: str = "", clamp: bool = False,
       flags: bool = False) -> Union["_native.Motion", Tuple["_native.Motion", Dict[str, Any]]]:
    """f2: MMM (52 DoF) → ARMAR-III (27 DoF, "armar3" layout = MJCF qpos order), whole body.

    motion: an MMM Motion, or a frames × 52 array (mm, rad; t_ms: timestamps [ms], default
    0, 10, 20 …). Per frame: platform x, y [mm] and yaw from the root's ground-plane motion;
    hip, neck, shoulders by the three-axis solver (the torso, head and upper-arm orientations in
    the world frame are reproduced exactly); elbows and wrists by exact affine maps; eyes 0.
    Of two solutions the one within the joint ranges, then the one nearer the previous frame.
    f2 never clamps; clamp=True clamps every joint into its range afterwards (as
    ``mmmsim convert --clamp``). profile: a robot profile JSON overriding ARMAR-III's ranges.
    flags=True also returns per-frame arrays: out_of_limits (uint32 bit masks over the 27
    joints), clamped, ambiguous, singular, heading_undefined, marked, max_violation_rad.
    The output equals ``mmmsim convert --from kit|mmm --to armar3`` bit for bit.
    """
    return _native.f2(motion, t_ms=t_ms, profile=profile, clamp=clamp, flags=flags)


def f2_inverse(motion: Frames, *, t_ms: Any = None, profile: str = "", height_m: float = 1.75,
               mass_kg: float = 70.0) -> "_native.Motion":
    """ARMAR-III (27) → MMM (52), the inverse of f2 (``mmmsim convert --from armar3``).

    The MMM root stands over the platform at the standing root height of an MMM of
    ``height_m`` [m]; pelvis and vt6 share the hip rotation; legs and eyes 0. mm, rad, ms.
    """
    return _native.f2_inverse(motion, t_ms=t_ms, profile=profile, height_m=height_m, mass_kg=mass_kg)


def f1(motion: Frames, *, t_ms: Any = None) -> "_native.Motion":
    """f1: the markerless tracker's HMC (14 DoF: tBT θBT θLS θLE θRS θRE) → MMM (52), exact:
    reorder and zero-fill, as the seed. A Motion in the "hmc" layout or a frames × 14 array."""
    return _native.f1(motion, t_ms=t_ms)


def f1_projection(motion: Frames, *, t_ms: Any = None, height_m: float = 1.75, mass_kg: float = 70.0) -> "_native.Motion":
    """MMM (52) → HMC (14): keeps the effective torso rotation R_root·R_P·R_VT6 and shoulder
    rotations R_SC·R_S (X'Z'Y', the solution within the MMM shoulder limits of an MMM of
    ``height_m``, then by continuity), the elbow α and the root translation [mm]."""
    return _native.f1_projection(motion, t_ms=t_ms, height_m=height_m, mass_kg=mass_kg)


def f3(task: Frames, *, t_ms: Any = None, torso: Optional["_native.Motion"] = None, side: str = "right",
       euler: str = "ZYX", height_m: float = 1.75, mass_kg: float = 70.0,
       reports: bool = False) -> Union["_native.Motion", Tuple["_native.Motion", Dict[str, Any]]]:
    """f3: hand poses in task space → the 7 arm DoF of the MMM (closed-form IK, elbow by
    Soechting–Flanders).

    task: frames × 6 (x, y, z of the wrist centre in the world [mm]; α, β, γ the hand
    orientation [rad] as intrinsic Euler angles in ``euler``), or a "task6d" Motion.
    torso: an MMM motion (1 frame, or one per task frame) giving the other joints; None = standing.
    reports=True also returns per-frame arrays reachable, outside_human_limits,
    position_error_mm, orientation_error_rad.
    """
    return _native.f3(task, t_ms=t_ms, torso=torso, side=side, euler=euler, height_m=height_m, mass_kg=mass_kg,
                      reports=reports)


def fit(c3d: Union[str, "os.PathLike[str]"], *, markerset: str, height_m: float = 0.0, calibrate: bool = True,
        search_height: bool = True, solver: str = "lm", frames: Optional[Tuple[int, int]] = None,
        report: bool = False) -> Union["_native.Motion", Tuple["_native.Motion", Dict[str, Any]]]:
    """Fit the MMM to the markers of a C3D file (``mmmsim fit``) → an MMM Motion (mm, rad, ms).

    markerset: "cmu", "kit" or a mapping file. height_m: body height [m], 0 = estimated from the
    markers (then searched around the estimate unless search_height=False). frames: C3D frame
    numbers (first, last), inclusive. report=True also returns the fit report (``--report``).
    """
    first, last = frames if frames is not None else (-1, -1)
    return _native.fit(os.fspath(c3d), markerset=markerset, height_m=height_m, calibrate=calibrate,
                       search_height=search_height, solver=solver, first_frame=first, last_frame=last, report=report)
