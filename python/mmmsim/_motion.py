"""Reading and writing motion files (every format the CLI reads and writes)."""
from __future__ import annotations

import os
from typing import Optional, Union

from . import _mmmsim as _native

PathLike = Union[str, "os.PathLike[str]"]


def read_motion(path: PathLike, *, format: str = "auto", layout: str = "mmm", bvh_mapping: str = "",
                bvh_unit: str = "", height_m: Optional[float] = None, kit_motion: str = "",
                markerset: Optional[str] = None) -> "_native.Motion":
    """Read a motion file into a :class:`Motion`.

    format: "auto" (by extension: ``.xml`` KIT MMM XML, ``.bvh`` BVH, ``.c3d`` markers, anything
    else the seed's text format), "text", "kit" or "bvh".
    layout: the text format's joint layout ("mmm", "hmc", "armar3"); KIT XML and BVH are MMM.
    bvh_mapping / bvh_unit: BVH → MMM skeleton mapping ("mmm", "cmu", "threejs", "mixamo", "hips"
    or a JSON file; empty: detect from the joint names) and length unit ("auto", "mm", "cm", "m",
    "inch", "cmu").
    height_m: BVH → MMM body height [m]. kit_motion: which <Motion> of a KIT file (default the first).
    markerset: a C3D file (marker trajectories) is fitted with :func:`fit` using this marker set.

    Returns a Motion in file units (mm, rad, ms) whose ``source`` is ``path`` as given.
    Raises InputError (the message names file, line, column) or UsageError; warnings the CLI
    prints (dropped joints, units) become ``UserWarning``.
    """
    path_text = os.fspath(path)
    if format == "c3d" or (format == "auto" and path_text.lower().endswith(".c3d")):
        if not markerset:
            raise _native.UsageError(
                f"{path_text} holds marker trajectories: give markerset= to fit the MMM to them (mmmsim.fit)")
        from ._convert import fit
        return fit(path_text, markerset=markerset, height_m=height_m or 0.0)
    return _native.read_motion(path_text, format=format, layout=layout, bvh_mapping=bvh_mapping, bvh_unit=bvh_unit,
                               height_m=height_m, kit_motion=kit_motion)


def write_motion(path: PathLike, motion: "_native.Motion", *, format: str = "auto", bvh_unit: str = "",
                 height_m: Optional[float] = None, mass_kg: Optional[float] = None, kit_name: str = "mmmsim") -> None:
    """Write ``motion`` atomically (all or nothing) as the CLI writes it.

    format: "auto" (by extension: ``.xml`` KIT MMM XML, ``.bvh`` BVH, else the seed's text format
    in the motion's layout), "text", "kit" or "bvh" (KIT and BVH: MMM motions only).
    bvh_unit: BVH length unit (default "cm"); height_m / mass_kg: the model written into KIT and
    BVH files (default 1.75 m / 70 kg); kit_name: the KIT <Motion name>.
    """
    _native.write_motion(os.fspath(path), motion, format=format, bvh_unit=bvh_unit, height_m=height_m, mass_kg=mass_kg,
                         kit_name=kit_name)
