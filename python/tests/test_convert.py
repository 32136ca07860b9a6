"""The converters through NumPy: f2 equals the CLI's `convert` bit for bit, arrays and motions
give the same results, f1/f3 and the inverse of f2 keep their documented properties."""
import numpy as np
import pytest

import mmmsim


def test_f2_of_kitml_equals_cli_convert_bit_for_bit(cli, kit_path, tmp_path):
    cli_out = tmp_path / "cli_armar3.txt"
    cli("convert", "--from", "kit", "--to", "armar3", kit_path, cli_out, check_rc=0)
    armar = mmmsim.f2(mmmsim.read_motion(kit_path))
    assert armar.layout == "armar3" and armar.q.shape[1] == 27
    py_out = tmp_path / "py_armar3.txt"
    mmmsim.write_motion(py_out, armar)
    assert py_out.read_bytes() == cli_out.read_bytes()
    # The values themselves, not only their printed digits.
    back = mmmsim.read_motion(cli_out, layout="armar3")
    np.testing.assert_array_equal(back.q, armar.q)


def test_f2_clamped_equals_cli_convert_clamp(cli, kit_path, tmp_path):
    cli_out = tmp_path / "cli.txt"
    cli("convert", "--from", "kit", "--to", "armar3", "--clamp", kit_path, cli_out, check_rc=0)
    armar, flags = mmmsim.f2(mmmsim.read_motion(kit_path), clamp=True, flags=True)
    mine = tmp_path / "py.txt"
    mmmsim.write_motion(mine, armar)
    assert mine.read_bytes() == cli_out.read_bytes()
    assert flags["marked"].shape == (len(armar),) and flags["out_of_limits"].dtype == np.uint32
    assert (flags["clamped"] != 0).sum() > 0  # kitml_00001 leaves ARMAR-III's ranges somewhere


def test_f2_of_an_array_equals_f2_of_the_motion(kit_path):
    kit = mmmsim.read_motion(kit_path)
    from_array = mmmsim.f2(np.array(kit.q), t_ms=np.array(kit.t_ms))
    np.testing.assert_array_equal(from_array.q, mmmsim.f2(kit).q)
    np.testing.assert_array_equal(from_array.t_ms, kit.t_ms)
    # Non-contiguous and float32 input is converted once, not refused.
    rng = np.random.default_rng(3)
    q = rng.uniform(-0.5, 0.5, size=(20, 104))[:, ::2]
    np.testing.assert_array_equal(mmmsim.f2(q).q, mmmsim.f2(np.ascontiguousarray(q)).q)


def test_f2_inverse_round_trip_reproduces_the_armar_motion(kit_path, cli, tmp_path):
    armar = mmmsim.f2(mmmsim.read_motion(kit_path))
    mmm = mmmsim.f2_inverse(armar)
    assert mmm.layout == "mmm"
    np.testing.assert_allclose(mmmsim.f2(mmm).q, armar.q, atol=1e-7)
    # The same as `mmmsim convert --from armar3 --to mmm`.
    src, cli_out, mine = tmp_path / "a.txt", tmp_path / "cli.txt", tmp_path / "py.txt"
    mmmsim.write_motion(src, armar)
    cli("convert", "--from", "armar3", "--to", "mmm", src, cli_out, check_rc=0)
    mmmsim.write_motion(mine, mmmsim.f2_inverse(mmmsim.read_motion(src, layout="armar3")))
    assert mine.read_bytes() == cli_out.read_bytes()


def test_f1_then_projection_returns_the_hmc_input():
    rng = np.random.default_rng(5)
    hmc = rng.uniform(-0.6, 0.6, size=(30, 14))
    hmc[:, :3] *= 1000.0  # base translation in mm
    mmm = mmmsim.f1(hmc)
    assert mmm.layout == "mmm" and mmm.q.shape == (30, 52)
    np.testing.assert_allclose(mmmsim.f1_projection(mmm).q, hmc, atol=1e-9)


def test_f3_reaches_reachable_targets_exactly():
    # Wrist targets in front of the right shoulder of a standing 1.75 m MMM, hand level.
    frames = 12
    task = np.zeros((frames, 6))
    task[:, 0] = np.linspace(150.0, 300.0, frames)  # x right [mm]
    task[:, 1] = 350.0                               # y forward
    task[:, 2] = 1300.0                              # z up
    mmm, reports = mmmsim.f3(task, reports=True)
    assert mmm.q.shape == (frames, 52)
    assert reports["reachable"].all()
    assert reports["position_error_mm"].max() < 1e-6


def test_converters_refuse_the_wrong_layout():
    with pytest.raises(mmmsim.UsageError, match="mmm layout"):
        mmmsim.f2(mmmsim.Motion(np.zeros((2, 27)), layout="armar3"))
    with pytest.raises(mmmsim.UsageError, match="frames × 14"):
        mmmsim.f1(np.zeros((2, 52)))


def test_f2_releases_the_gil_while_it_converts():
    import threading
    import time
    rng = np.random.default_rng(9)
    motion = mmmsim.Motion(rng.uniform(-0.5, 0.5, size=(60_000, 52)))
    call = {}

    def work():
        call["start"] = time.perf_counter()
        mmmsim.f2(motion)
        call["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    worker.start()
    ticks = []
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    # With the GIL held for the whole call no Python tick could fall inside it.
    start, end = call["start"], call["end"]
    middle = [t for t in ticks if start + 0.1 * (end - start) < t < end - 0.1 * (end - start)]
    assert len(middle) > 100, (len(ticks), end - start)
