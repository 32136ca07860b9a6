"""Motions through NumPy: every readable/writable format round-trips, .q is a view, errors
carry the CLI's message."""
import numpy as np
import pytest

import mmmsim
from conftest import CMU_BVH


def random_motion(layout, frames=7, seed=1):
    rng = np.random.default_rng(seed)
    names = mmmsim.joint_names(layout)
    q = rng.uniform(-1.0, 1.0, size=(frames, len(names)))
    return mmmsim.Motion(q, t_ms=np.arange(frames) * 10.0, layout=layout)


@pytest.mark.parametrize("layout", ["mmm", "hmc", "armar3"])
def test_text_round_trip_any_layout(tmp_path, layout):
    m = random_motion(layout)
    path = tmp_path / f"{layout}.txt"
    mmmsim.write_motion(path, m)
    back = mmmsim.read_motion(path, layout=layout)
    assert back.layout == layout and back.source == str(path)
    assert back.q.dtype == np.float64 and back.q.shape == m.q.shape
    np.testing.assert_array_equal(back.q, m.q)  # the text format writes round-trip digits
    np.testing.assert_array_equal(back.t_ms, m.t_ms)
    assert back.joint_names == mmmsim.joint_names(layout)


def test_kit_round_trip(tmp_path, kit_path):
    kit = mmmsim.read_motion(kit_path)
    assert kit.layout == "mmm" and kit.q.shape[1] == 52 and len(kit) > 100
    out = tmp_path / "again.xml"
    mmmsim.write_motion(out, kit)
    back = mmmsim.read_motion(out)
    np.testing.assert_allclose(back.q, kit.q, atol=1e-9)
    np.testing.assert_allclose(back.t_ms, kit.t_ms, atol=1e-6)


def test_bvh_round_trip(tmp_path, kit_path):
    kit = mmmsim.read_motion(kit_path)
    short = mmmsim.Motion(kit.q[:40], kit.t_ms[:40], layout="mmm")
    out = tmp_path / "kit.bvh"
    mmmsim.write_motion(out, short)
    back = mmmsim.read_motion(out, bvh_mapping="mmm")
    assert back.q.shape == short.q.shape
    np.testing.assert_allclose(back.q, short.q, atol=1e-4)  # BVH writes fixed decimals


def test_bvh_of_others_reads_through_a_mapping(cli, tmp_path):
    m = mmmsim.read_motion(CMU_BVH)
    assert m.layout == "mmm" and np.isfinite(m.q).all()
    # The same as `mmmsim convert --from bvh --to mmm`.
    out = tmp_path / "cli.txt"
    cli("convert", "--from", "bvh", "--to", "mmm", CMU_BVH, out, check_rc=0)
    mine = tmp_path / "py.txt"
    mmmsim.write_motion(mine, m)
    assert mine.read_bytes() == out.read_bytes()


def test_q_is_a_view_not_a_copy():
    m = random_motion("mmm")
    a, b = m.q, m.q
    assert np.shares_memory(a, b)
    a[0, 0] = 123.0
    assert m.q[0, 0] == 123.0
    m.t_ms[0] = -5.0
    assert m.t_ms[0] == -5.0
    del m  # the views keep the motion alive
    assert a[0, 0] == 123.0


def test_arrays_of_the_wrong_shape_are_usage_errors():
    with pytest.raises(mmmsim.UsageError, match="frames × 52"):
        mmmsim.Motion(np.zeros((3, 51)))
    with pytest.raises(mmmsim.UsageError, match="t_ms"):
        mmmsim.Motion(np.zeros((3, 52)), t_ms=[0.0, 1.0])
    assert issubclass(mmmsim.InputError, ValueError) and issubclass(mmmsim.UsageError, ValueError)
    assert not issubclass(mmmsim.InputError, mmmsim.UsageError)


def cli_message(result, kind):
    prefix = f"mmmsim: {kind} error: "
    lines = [l for l in result.stderr.splitlines() if l.startswith(prefix)]
    assert result.returncode == 2 and lines, result.stderr
    return lines[0][len(prefix):]


def test_input_errors_carry_the_cli_message(cli, tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("0 " * 52 + "0\n" + "0 " * 30 + "x 10\n")
    with pytest.raises(mmmsim.InputError) as e:
        mmmsim.read_motion(bad)
    assert str(e.value) == cli_message(cli("info", bad, "--layout", "mmm"), "input")
    assert str(bad) + ":2:" in str(e.value)  # file:line:col
    broken = tmp_path / "broken.xml"
    broken.write_text("<MMM><Motion name='x'><JointOrder>")
    with pytest.raises(mmmsim.InputError) as e:
        mmmsim.read_motion(broken)
    assert str(e.value) == cli_message(cli("info", broken), "input")


def test_usage_errors_carry_the_cli_message(cli, tmp_path):
    good = tmp_path / "m.txt"
    mmmsim.write_motion(good, random_motion("mmm"))
    with pytest.raises(mmmsim.UsageError) as e:
        mmmsim.read_motion(good, layout="nosuch")
    assert str(e.value) == cli_message(cli("info", good, "--layout", "nosuch"), "usage")


def test_the_cli_warnings_become_user_warnings(kit_path):
    with pytest.warns(UserWarning, match="set to 0: LSCx_joint"):
        mmmsim.read_motion(kit_path)
