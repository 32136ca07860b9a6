"""The pre-flight check and adapt, with results that equal the CLI's JSON reports."""
from __future__ import annotations

import dataclasses
import os
from typing import Any, Dict, List, Optional, Union

from . import _mmmsim as _native


@dataclasses.dataclass(frozen=True)
class Violation:
    """One finding of the check (one entry of the report's "violations", docs/report_schema.md).

    code: JOINT_LIMIT, VELOCITY_LIMIT, ACCELERATION_LIMIT, TORQUE_LIMIT, JUMP, SELF_COLLISION,
    START_STATE, TIMESTAMP, NONFINITE, GROUND_PENETRATION, FLOATING, FOOT_SKATING, BALANCE (legged
    robots given by a robot definition; TORQUE_LIMIT and BALANCE with dynamics=True), CHECK_ERROR; frames frame_first…frame_last (times in ms); joint or the two
    geoms/bodies (GROUND_PENETRATION: geom and floor), or the foot's site (FOOT_SKATING); value and limit in ``unit`` (rad, mm, rad/s, mm/s, rad/s^2, mm/s^2, ms, …) at
    frame_worst.
    """
    code: str
    frame_first: int
    frame_last: int
    value: Optional[float] = None
    limit: Optional[float] = None
    unit: str = ""
    frame_worst: int = -1
    time_first_ms: Optional[float] = None
    time_last_ms: Optional[float] = None
    joint: Optional[str] = None
    geoms: Optional[List[str]] = None
    bodies: Optional[List[str]] = None
    site: Optional[str] = None
    worst_fraction: Optional[float] = None
    between_frames: Optional[bool] = None
    detail: Optional[str] = None
    message: Optional[str] = None

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Violation":
        known = {f.name for f in dataclasses.fields(cls)}
        return cls(**{k: v for k, v in d.items() if k in known})


class CheckResult:
    """What :func:`check` found: ``verdict`` ("pass"/"fail"), ``violations``, ``to_dict()``
    (equal to ``mmmsim check --report``'s JSON), ``summary()`` (the CLI's stdout), ``html()``,
    and ``motion``: the trajectory as checked (robot layout; f2's output for an MMM motion)."""

    def __init__(self, native: "_native.CheckResult"):
        self._native = native
        self._dict = native.to_dict()

    @property
    def verdict(self) -> str:
        return self._dict["verdict"]

    @property
    def passed(self) -> bool:
        return self.verdict == "pass"

    @property
    def violations(self) -> List[Violation]:
        return [Violation.from_dict(v) for v in self._dict["violations"]]

    @property
    def motion(self) -> "_native.Motion":
        return self._native.motion

    def to_dict(self) -> Dict[str, Any]:
        return _copy(self._dict)

    def report_json(self) -> str:
        """The JSON text, byte for byte as ``check --report`` writes it."""
        return self._native.report_json()

    def summary(self, worst: int = 5) -> str:
        return self._native.summary(worst)

    def html(self) -> str:
        return self._native.html()

    def __bool__(self) -> bool:
        return self.passed

    def __repr__(self) -> str:
        counts = {k: v for k, v in self._dict["summary"].items() if v}
        return f"<mmmsim.CheckResult {self.verdict} on {self._dict['robot']}: {self._dict['frames']} frames, {counts}>"


class AdaptResult:
    """What :func:`adapt` made: ``passed``, ``output`` (the robot trajectory, None unless it
    passed the final check), ``f2_raw``, ``to_dict()`` (``mmmsim adapt --report``), ``summary()``."""

    def __init__(self, native: "_native.AdaptResult"):
        self._native = native

    passed = property(lambda self: self._native.passed)
    output = property(lambda self: self._native.output)
    f2_raw = property(lambda self: self._native.f2_raw)

    def to_dict(self) -> Dict[str, Any]:
        return self._native.to_dict()

    def summary(self) -> str:
        return self._native.summary()


def _copy(d: Any) -> Any:
    if isinstance(d, dict):
        return {k: _copy(v) for k, v in d.items()}
    if isinstance(d, list):
        return [_copy(v) for v in d]
    return d


def _path(p: Any) -> Any:
    return os.fspath(p) if isinstance(p, os.PathLike) else p


def check(motion: Any, robot: str = "armar3", *, model: str = "", robot_mjcf: str = "", profile: str = "", start: Any = None,
          layout: str = "", t_ms: Any = None, name: Optional[str] = None, margin_rad: Optional[float] = None,
          margin_m: Optional[float] = None, jump_rad: float = 0.5, jump_m: float = 0.5, clearance_mm: float = 0.0,
          collision_step_rad: float = 0.02, start_tolerance_rad: float = 0.01, timestamp_tolerance: float = 0.01,
          between_frames: bool = True, dynamics: bool = False) -> CheckResult:
    """Pre-flight check of a trajectory on a robot in MuJoCo (``mmmsim check``, SPEC §6).

    The trajectory is replayed on the robot's compiled model and every check runs:
    JOINT_LIMIT (each joint inside its range shrunk by the margin: ``margin_rad`` for hinges,
    ``margin_m`` for slides; default the profile's, else 0.005), VELOCITY_LIMIT and
    ACCELERATION_LIMIT (finite differences against the profile's limits), JUMP (|Δq| between frames above
    ``jump_rad`` / ``jump_m``), SELF_COLLISION (any two geoms not on the allowed-collision list
    closer than ``clearance_mm``, at the frames and — unless between_frames=False — in states
    between them no more than ``collision_step_rad`` apart), START_STATE (first frame within
    ``start_tolerance_rad`` of ``start``, only when given: a Motion, array or robot-layout text
    file), TIMESTAMP (increasing, steps within ``timestamp_tolerance`` of the median), NONFINITE
    (NaN or infinite values); for a legged robot with feet and a floor (robot="g1" with
    ``robot_mjcf`` its scene.xml) also GROUND_PENETRATION (a geom below the floor),
    FLOATING (no foot near the floor for too long) and FOOT_SKATING (a stance foot sliding),
    thresholds in its robot definition; with ``dynamics=True`` (``check --dynamics``) also
    TORQUE_LIMIT (inverse dynamics against the torque limits: G1's actuator force ranges, the
    profile's torque_limit) and, for a legged robot, BALANCE (the centre of pressure inside the
    support polygon with a margin, no pulling on the floor, friction), and the report's
    "dynamics" object; any check that throws reports CHECK_ERROR (fail-closed).

    motion: a Motion in the robot's layout ("armar3", mm / rad / ms), an MMM Motion (brought
    onto ARMAR-III with f2 first, as ``check --from mmm``), or a frames × DoF array in the
    robot's layout (or ``layout="mmm"``) with ``t_ms``. robot: "armar3", "g1" (a shipped robot
    definition) or a definition .json, which needs ``robot_mjcf`` (the robot's MJCF); model: check
    on any MJCF file instead. profile: a robot profile JSON (limits, margins). name: the report's "motion"
    field (default the file the Motion was read from).

    Returns a :class:`CheckResult` whose ``to_dict()`` equals the CLI's ``--report`` JSON for the
    same input and options. Raises InputError for a motion the robot cannot take (the CLI's
    exit 2); a failed check is a result, not an exception.
    """
    return CheckResult(_native.check(
        motion, robot, model=_path(model), robot_mjcf=_path(robot_mjcf), profile=_path(profile), start=_path(start), layout=layout, t_ms=t_ms,
        name=name, margin_rad=margin_rad, margin_m=margin_m, jump_rad=jump_rad, jump_m=jump_m,
        clearance_mm=clearance_mm, collision_step_rad=collision_step_rad, start_tolerance_rad=start_tolerance_rad,
        timestamp_tolerance=timestamp_tolerance, between_frames=between_frames, dynamics=dynamics))


def adapt(motion: Any, robot: str = "armar3", *, robot_mjcf: str = "", height_m: float = 1.75, t_ms: Any = None, timing: str = "stretch", filter_hz: float = 6.0,
          filter_order: int = 4, buffer_mm: float = 2.0, max_rounds: int = 10, retarget: bool = True,
          profile: str = "", start: Any = None, name: Optional[str] = None, margin_rad: Optional[float] = None,
          margin_m: Optional[float] = None, jump_rad: float = 0.5, jump_m: float = 0.5, clearance_mm: float = 0.0,
          collision_step_rad: float = 0.02, start_tolerance_rad: float = 0.01, timestamp_tolerance: float = 0.01,
          between_frames: bool = True, dynamics: bool = False) -> AdaptResult:
    """Human MMM motion → a robot trajectory that passes :func:`check` (``mmmsim adapt``).

    Four stages: a zero-phase Butterworth low-pass (``filter_hz`` [Hz], 0 = off, ``filter_order``),
    constrained retargeting (f2's targets, kept ``buffer_mm`` beyond the clearance), timing
    ("stretch": re-timed under the velocity and acceleration limits; "keep": the timestamps kept,
    smoothed) and the re-check with the same thresholds as :func:`check` (up to ``max_rounds``).
    motion: an MMM Motion or frames × 52 array (mm, rad; t_ms [ms]).
    robot: "armar3" (f2 and the constrained retargeting), "g1" or a robot definition .json with
    ``robot_mjcf`` (the user's MJCF, G1: its scene.xml): the generic retargeting of a subject
    ``height_m`` tall, as ``mmmsim adapt --robot g1 --robot-mjcf``. ``dynamics=True``: planned and
    checked with TORQUE_LIMIT and BALANCE too (``adapt --dynamics``).
    """
    return AdaptResult(_native.adapt(
        motion, robot, robot_mjcf=_path(robot_mjcf), height_m=height_m, t_ms=t_ms, timing=timing, filter_hz=filter_hz, filter_order=filter_order, buffer_mm=buffer_mm,
        max_rounds=max_rounds, retarget=retarget, profile=_path(profile), start=_path(start), name=name,
        margin_rad=margin_rad, margin_m=margin_m, jump_rad=jump_rad, jump_m=jump_m, clearance_mm=clearance_mm,
        collision_step_rad=collision_step_rad, start_tolerance_rad=start_tolerance_rad,
        timestamp_tolerance=timestamp_tolerance, between_frames=between_frames, dynamics=dynamics))
