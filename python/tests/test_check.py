"""check(...).to_dict() equals `mmmsim check --report`'s JSON: for the demo motion, for
kitml_00001, for arrays with thresholds; findings are results, bad input raises."""
import json

import numpy as np
import pytest

import mmmsim
from conftest import SHARED_DIR
from test_motion_io import cli_message


def cli_report(cli, tmp_path, *args):
    report = tmp_path / "report.json"
    r = cli("check", "--robot", "armar3", *args, "--report", report)
    assert r.returncode in (0, 1), r.stderr
    return r, report


def test_demo_motion_equals_cli_report(cli, demo_motion, tmp_path):
    r, report = cli_report(cli, tmp_path, "--from", "mmm", demo_motion)
    result = mmmsim.check(mmmsim.read_motion(demo_motion))
    # Nothing ignored: the report names the same file (the Motion's source) and version.
    assert result.to_dict() == json.loads(report.read_text())
    assert result.report_json() == report.read_text()
    assert result.verdict == "fail" and r.returncode == 1  # touch_head runs the hand into the head
    assert any(v.code == "SELF_COLLISION" for v in result.violations)
    assert result.summary() == r.stdout


def test_kitml_equals_cli_report(cli, kit_path, tmp_path):
    _, report = cli_report(cli, tmp_path, kit_path)
    result = mmmsim.check(mmmsim.read_motion(kit_path))
    expected = json.loads(report.read_text())
    assert result.to_dict() == expected
    assert expected["converted_from"] == "mmm"
    assert [v.code for v in result.violations] == [v["code"] for v in expected["violations"]]


def test_array_with_thresholds_equals_cli(cli, kit_path, tmp_path):
    armar = mmmsim.f2(mmmsim.read_motion(kit_path))
    head = mmmsim.Motion(armar.q[:200], armar.t_ms[:200], layout="armar3")
    path = tmp_path / "armar3.txt"
    mmmsim.write_motion(path, head)
    _, report = cli_report(cli, tmp_path, path, "--clearance", "8", "--margin", "0.02", "--jump", "0.1")
    result = mmmsim.check(np.array(head.q), t_ms=np.array(head.t_ms), name=str(path), clearance_mm=8,
                          margin_rad=0.02, jump_rad=0.1)
    assert result.to_dict() == json.loads(report.read_text())
    assert result.motion.layout == "armar3"


def test_violations_are_dataclasses_with_units(demo_motion):
    result = mmmsim.check(mmmsim.read_motion(demo_motion))
    v = result.violations[0]
    assert v.code and v.unit in ("rad", "mm", "rad/s", "mm/s", "rad/s^2", "mm/s^2", "ms", "N·m", "N", "")
    assert v.frame_first <= v.frame_worst <= v.frame_last or v.frame_worst == -1
    assert not result and not result.passed


def test_motion_the_robot_cannot_take_raises_the_cli_message(cli, tmp_path):
    hmc = tmp_path / "hmc.txt"
    mmmsim.write_motion(hmc, mmmsim.Motion(np.zeros((5, 14)), layout="hmc"))
    with pytest.raises(mmmsim.InputError) as e:
        mmmsim.check(mmmsim.read_motion(hmc, layout="hmc"))
    assert str(e.value) == cli_message(cli("check", "--robot", "armar3", "--from", "hmc", hmc), "input")
    with pytest.raises(mmmsim.UsageError) as e:
        mmmsim.check(mmmsim.read_motion(hmc, layout="hmc"), robot="nao")
    assert str(e.value) == cli_message(cli("check", "--robot", "nao", hmc), "usage")


def test_help_says_what_check_checks(demo_motion):
    doc = mmmsim.check.__doc__
    codes = mmmsim.check(mmmsim.read_motion(demo_motion)).to_dict()["summary"]  # every reason code
    assert len(codes) >= 9
    for code in codes:
        assert code in doc, code
    assert "mm" in doc and "rad" in doc


G1_SCENE = SHARED_DIR / "data" / "robots" / "unitree_g1" / "scene.xml"
# scene.xml's keyframe "home" in the G1 layout: base x, y, z (mm), yaw, pitch, roll, the 29 hinges.
G1_HOME = [0, 0, 783.675, 0, 0, 0, -0.1, 0, 0, 0.3, -0.2, 0, -0.1, 0, 0, 0.3, -0.2, 0, 0, 0, 0,
           0.2, 0.2, 0, 1.28, 0, 0, 0, 0.2, -0.2, 0, 1.28, 0, 0, 0]


def test_dynamics_keyword_equals_cli_dynamics(cli, tmp_path):
    """dynamics=True is `check --dynamics`: standing at home passes with the report's dynamics
    object; hovering 0.5 m up for 0.2 s (too short for FLOATING) is BALANCE "no_support"."""
    t_ms = np.arange(20) * 10.0
    standing = np.tile(G1_HOME, (20, 1))
    hovering = standing.copy()
    hovering[:, 2] += 500.0
    for q, verdict in ((standing, "pass"), (hovering, "fail")):
        path = tmp_path / f"g1_{verdict}.txt"
        result = mmmsim.check(q, "g1", robot_mjcf=G1_SCENE, t_ms=t_ms, name=str(path), dynamics=True)
        mmmsim.write_motion(path, result.motion)
        report = tmp_path / "report.json"
        r = cli("check", "--robot", "g1", "--robot-mjcf", G1_SCENE, "--dynamics", path, "--report", report)
        assert r.returncode == (0 if verdict == "pass" else 1), r.stdout + r.stderr
        assert result.to_dict() == json.loads(report.read_text())
        assert result.summary() == r.stdout
        assert result.verdict == verdict
        assert result.to_dict()["dynamics"]["frames_computed"] == 20
    assert [(v.code, v.detail, v.unit) for v in result.violations] == [("BALANCE", "no_support", "N")]
    assert result.violations[0].value == pytest.approx(33.34 * 9.81, abs=0.5)
    plain = mmmsim.check(standing, "g1", robot_mjcf=G1_SCENE, t_ms=t_ms)
    assert "dynamics" not in plain.to_dict() and plain.passed
    assert mmmsim.check(hovering, "g1", robot_mjcf=G1_SCENE, t_ms=t_ms).passed  # without dynamics=True
