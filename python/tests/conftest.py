"""Shared fixtures: the built CLI, the shared captures and the source tree, all from CTest's
environment (python/CMakeLists.txt sets MMMSIM_CLI, MMMSIM_SHARED_DIR, MMMSIM_SOURCE_DIR)."""
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("MMMSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SHARED_DIR = pathlib.Path(os.environ.get("MMMSIM_SHARED_DIR", SOURCE_DIR.parent / "shared"))
CLI = os.environ.get("MMMSIM_CLI", str(SOURCE_DIR / "build" / "cli" / "mmmsim"))
KIT = SHARED_DIR / "data" / "external" / "mmm" / "kitml_00001_mmm.xml"
CMU_BVH = SHARED_DIR / "data" / "external" / "bvh" / "cmu_131_01.bvh"
CMU_C3D = SHARED_DIR / "data" / "external" / "c3d" / "cmu_01_01.c3d"


class Cli:
    def __call__(self, *args, check_rc=None):
        r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
        if check_rc is not None:
            assert r.returncode == check_rc, (args, r.stdout, r.stderr)
        return r


@pytest.fixture(scope="session")
def cli():
    if not os.path.exists(CLI):
        pytest.fail(f"the mmmsim CLI is not built at {CLI}")
    return Cli()


@pytest.fixture(scope="session")
def kit_path():
    if not KIT.exists():
        pytest.fail(f"{KIT} is missing (MMMSIM_SHARED_DIR={SHARED_DIR})")
    return KIT


@pytest.fixture(scope="session")
def demo_motion(tmp_path_factory, cli):
    """The demo's MMM motion (scripts/demo.sh step 1: touch_head's minimum-jerk keyframes)."""
    path = tmp_path_factory.mktemp("demo") / "motion_mmm.txt"
    cli("scenario", "motion", SOURCE_DIR / "scenarios" / "data" / "touch_head.json", "--out", path, check_rc=0)
    return path
