"""Rendering stereo scenarios and the markerless tracker."""
from __future__ import annotations

import os
from typing import Any, Optional, Tuple

from . import _mmmsim as _native


def render_stereo(scenario: "str | os.PathLike[str]", *, frames: int = 0, seed: int = 0, gl: str = "auto",
                  out_dir: Optional[str] = None) -> Tuple[Any, Any, "_native.Motion"]:
    """Render a stereo scenario (scenarios/stereo/*.json) headless, as ``mmmsim render``.

    Returns (left, right, ground_truth): left and right are frames × height × width × 3 uint8
    arrays (RGB, the scenario's image noise seeded by ``seed``), ground_truth the rendered MMM
    motion in the world frame (mm, rad, ms). frames: 0 = the scenario's. gl: "auto" (GLFW when a
    DISPLAY answers, else EGL), "glfw" or "egl". out_dir: keep the sequence folder there (as
    ``mmmsim render --out``, usable by :func:`track`); default a temporary folder, removed."""
    return _native.render_stereo(os.fspath(scenario), frames=frames, seed=seed, gl=gl,
                                 out_dir=None if out_dir is None else os.fspath(out_dir))


def track(sequence_dir: "str | os.PathLike[str]", *, particles: int = 0, layers: int = 0, ik: bool = True, seed: int = 1,
          threads: int = 2, height_m: Optional[float] = None, frames: int = 0) -> "_native.Motion":
    """Track the 14-DoF HMC model in a calibrated stereo sequence (``mmmsim track``; a folder
    written by :func:`render_stereo` with out_dir or ``mmmsim render``). Returns the HMC motion
    (mm, rad, the sequence's timestamps); :func:`f1` turns it into an MMM motion.
    particles / layers: 0 = the tracker's defaults; height_m: None = estimated on the first frame;
    frames: 0 = all."""
    return _native.track(os.fspath(sequence_dir), particles=particles, layers=layers, ik=ik, seed=seed, threads=threads,
                         height_m=height_m, frames=frames)
