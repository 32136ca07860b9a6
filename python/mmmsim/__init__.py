"""mmmsim for Python: human motion (the KIT MMM model) onto humanoid robots, checked in MuJoCo.

Motions are :class:`Motion` objects whose ``.q`` is a frames × DoF NumPy array (float64, a view
of the C++ motion's memory: translations in mm, angles in rad) and ``.t_ms`` the timestamps in ms.
World frame everywhere: x = the subject's right, y = forward, z = up (SPEC §1).

Everything here calls the project's C++ libraries (the same functions as the ``mmmsim`` CLI):
converters loop over the frames in C++ with the GIL released, and errors carry the CLI's
message: :class:`InputError` for bad input data ("file:line:col: message"), :class:`UsageError`
for bad arguments (both subclass ``ValueError``; the CLI exits with 2 for either).
"""
from __future__ import annotations

from ._mmmsim import (  # noqa: F401  (re-exported)
    AdaptResult as _NativeAdapt,
    CheckResult as _NativeCheck,
    InputError,
    Motion,
    UsageError,
    __version__,
    joint_names,
    layout_names,
)
from . import _mmmsim as _native
from . import models  # noqa: F401
from ._check import CheckResult, Violation, AdaptResult, check, adapt  # noqa: F401
from ._motion import read_motion, write_motion  # noqa: F401
from ._convert import f1, f1_projection, f2, f2_inverse, f3, fit  # noqa: F401
from ._render import render_stereo, track  # noqa: F401

__all__ = [
    "Motion", "InputError", "UsageError", "read_motion", "write_motion", "layout_names", "joint_names",
    "f1", "f1_projection", "f2", "f2_inverse", "f3", "fit", "check", "CheckResult", "Violation", "adapt",
    "AdaptResult", "models", "render_stereo", "track", "__version__",
]
