"""render_stereo (headless: GLFW under the display wrapper, else EGL) and track equal
`mmmsim render` and `mmmsim track`."""
import matplotlib.image
import numpy as np

import mmmsim
from conftest import SOURCE_DIR

SCENARIO = SOURCE_DIR / "scenarios" / "stereo" / "wave_2m.json"


def test_render_stereo_arrays_equal_the_cli_pngs(cli, tmp_path):
    cli("render", SCENARIO, "--out", tmp_path / "cli", "--frames", "2", "--seed", "3", "--quiet", check_rc=0)
    left, right, truth = mmmsim.render_stereo(SCENARIO, frames=2, seed=3)
    assert left.dtype == np.uint8 and left.ndim == 4 and left.shape[0] == 2 and left.shape[3] == 3
    assert right.shape == left.shape
    assert truth.layout == "mmm" and len(truth) == 2
    png = sorted((tmp_path / "cli" / "left").glob("*.png"))[1]
    cli_rgb = np.rint(matplotlib.image.imread(png)[:, :, :3] * 255).astype(np.uint8)
    np.testing.assert_array_equal(left[1], cli_rgb)
    assert left.std() > 5  # a picture, not a blank frame


def test_track_equals_cli_track(cli, tmp_path):
    seq = tmp_path / "seq"
    mmmsim.render_stereo(SCENARIO, frames=2, out_dir=seq)
    out = tmp_path / "cli_hmc.txt"
    cli("track", seq, "--particles", "40", "--layers", "1", "--frames", "2", "--quiet", "--out", out, check_rc=0)
    hmc = mmmsim.track(seq, particles=40, layers=1, frames=2)
    assert hmc.layout == "hmc" and len(hmc) == 2
    mine = tmp_path / "py_hmc.txt"
    mmmsim.write_motion(mine, hmc)
    assert mine.read_bytes() == out.read_bytes()
