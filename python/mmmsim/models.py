"""The MMM, ARMAR-III and HMC models: MJCF files and text, forward kinematics."""
from __future__ import annotations

import os
from typing import Any, List, Tuple

from . import _mmmsim as _native

_models = _native.models


def write(out_dir: "str | os.PathLike[str]", *, height_m: float = 1.75, mass_kg: float = 70.0, fovy_deg: float = 48.5,
          samples: int = -1) -> List[str]:
    """Write mmm.xml, armar3.xml, hmc.xml (MJCF with their generated allowed-collision lists),
    <model>_collisions.txt/.json and armar3_profile.json into ``out_dir``, byte for byte as
    ``mmmsim models --out DIR`` (height_m: body height H of mmm and hmc [m]; mass_kg [kg];
    fovy_deg: ARMAR-III eye cameras [deg]; samples: random configurations for the
    allowed-collision lists, -1 = the default). Returns the paths of the model files."""
    kwargs = dict(height_m=height_m, mass_kg=mass_kg, fovy_deg=fovy_deg)
    if samples >= 0:
        kwargs["samples"] = samples
    return [os.fspath(p) for p in _models.write(os.fspath(out_dir), **kwargs)]


def mjcf(name: str, *, height_m: float = 1.75, mass_kg: float = 70.0, allowed_collisions: bool = True) -> str:
    """The MJCF text of "mmm", "armar3" or "hmc" (metres, radians; world z up), e.g. for
    ``mujoco.MjModel.from_xml_string``. allowed_collisions adds the generated <contact><exclude>
    list (a few seconds of sampling)."""
    return _models.mjcf(name, height_m=height_m, mass_kg=mass_kg, allowed_collisions=allowed_collisions)


def forward_kinematics(motion: Any, *, height_m: float = 1.75) -> Tuple[Any, List[str]]:
    """World poses of every body of the motion's model ("mmm" of ``height_m``, "armar3", "hmc")
    for every frame, through MuJoCo's kinematics: (T, body_names) with T a frames × bodies × 4 × 4
    float64 array of homogeneous transforms T_world_body (rotation R_world_body, translation in
    metres; world x right, y forward, z up). Arrays without a Motion are read as MMM (52 columns)."""
    return _models.forward_kinematics(motion, height_m=height_m)
