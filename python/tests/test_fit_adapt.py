"""fit and adapt through Python equal `mmmsim fit` and `mmmsim adapt`."""
import json

import mmmsim
from conftest import CMU_C3D


def test_fit_equals_cli_fit(cli, tmp_path):
    out, report = tmp_path / "cli.txt", tmp_path / "fit.json"
    cli("fit", CMU_C3D, "--markerset", "cmu", "--frames", "40:79", "--quiet", "--out", out, "--report", report, check_rc=0)
    motion, py_report = mmmsim.fit(CMU_C3D, markerset="cmu", frames=(40, 79), report=True)
    assert motion.layout == "mmm" and len(motion) == 40
    mine = tmp_path / "py.txt"
    mmmsim.write_motion(mine, motion)
    assert mine.read_bytes() == out.read_bytes()
    # Wall and CPU times (and rates from them) differ between runs; everything else is the same.
    assert without_times(py_report) == without_times(json.loads(report.read_text()))


def test_read_motion_of_a_c3d_needs_a_markerset():
    import pytest
    with pytest.raises(mmmsim.UsageError, match="markerset"):
        mmmsim.read_motion(CMU_C3D)


def without_times(d):
    """The report without its timings: every key naming seconds (fit_seconds, frames_per_cpu_second, …)."""
    if isinstance(d, dict):
        return {k: without_times(v) for k, v in d.items() if "second" not in k}
    if isinstance(d, list):
        return [without_times(v) for v in d]
    return d


def test_adapt_equals_cli_adapt(cli, demo_motion, tmp_path):
    out, report = tmp_path / "armar3.txt", tmp_path / "adapt.json"
    r = cli("adapt", "--robot", "armar3", demo_motion, "--out", out, "--report", report)
    assert r.returncode in (0, 1), r.stderr
    result = mmmsim.adapt(mmmsim.read_motion(demo_motion))
    expected = json.loads(report.read_text())
    mine = result.to_dict()
    # Legitimately different: the output file name (Python writes none) and the timings.
    expected.pop("output", None)
    mine.pop("output", None)
    assert without_times(mine) == without_times(expected)
    assert result.passed == (r.returncode == 0)
    if result.passed:
        written = tmp_path / "py.txt"
        mmmsim.write_motion(written, result.output)
        assert written.read_bytes() == out.read_bytes()
        assert mmmsim.check(result.output).passed


def test_adapt_on_g1_equals_cli_adapt(cli, tmp_path):
    """A robot given by a definition: the same generic-retargeting pipeline as `adapt --robot g1 --dynamics`."""
    from conftest import SHARED_DIR, SOURCE_DIR
    scene = SHARED_DIR / "data" / "robots" / "unitree_g1" / "scene.xml"
    wave = SOURCE_DIR / "scenarios" / "data" / "wave.json"
    motion_txt = tmp_path / "wave.txt"
    cli("scenario", "motion", wave, "--out", motion_txt, check_rc=0)
    out, report = tmp_path / "g1.txt", tmp_path / "adapt.json"
    cli("adapt", "--robot", "g1", "--robot-mjcf", scene, "--dynamics", motion_txt, "--out", out, "--report", report, check_rc=0)
    result = mmmsim.adapt(mmmsim.read_motion(motion_txt), "g1", robot_mjcf=str(scene), dynamics=True)
    assert result.passed
    expected, mine = json.loads(report.read_text()), result.to_dict()
    expected.pop("output", None)
    mine.pop("output", None)
    assert mine["converter"] == "generic retargeting"
    assert mmmsim.check(result.output, "g1", robot_mjcf=str(scene), dynamics=True).passed
    assert without_times(mine) == without_times(expected)
    written = tmp_path / "py.txt"
    mmmsim.write_motion(written, result.output)
    assert written.read_bytes() == out.read_bytes()
