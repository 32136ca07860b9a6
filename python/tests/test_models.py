"""models.write equals `mmmsim models`, MJCF text, forward kinematics of whole motions."""
import numpy as np

import mmmsim


def test_write_equals_cli_models(cli, tmp_path):
    cli("models", "--out", tmp_path / "cli", "--height", "1.6", "--samples", "200", check_rc=0)
    files = mmmsim.models.write(tmp_path / "py", height_m=1.6, samples=200)
    assert [p.rsplit("/", 1)[1] for p in files] == ["mmm.xml", "armar3.xml", "hmc.xml", "armar3_profile.json"]
    names = sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert names == sorted(p.name for p in (tmp_path / "py").iterdir())
    for name in names:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_mjcf_text():
    xml = mmmsim.models.mjcf("armar3", allowed_collisions=False)
    assert xml.startswith("<") and "<mujoco" in xml and "Shoulder_1_L" in xml
    assert '<mujoco model="mmm">' in mmmsim.models.mjcf("mmm", height_m=1.8, allowed_collisions=False)


def test_forward_kinematics_arrays():
    rng = np.random.default_rng(7)
    q = rng.uniform(-0.3, 0.3, size=(6, 52))
    q[:, :3] = rng.uniform(-500, 500, size=(6, 3))
    T, names = mmmsim.models.forward_kinematics(q)
    assert T.shape == (6, len(names), 4, 4) and "LW" in names
    R = T[:, :, :3, :3]
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)
    np.testing.assert_array_equal(T[:, :, 3, :], np.broadcast_to([0, 0, 0, 1.0], T[:, :, 3, :].shape))
    # Moving the root by 100 mm along x moves every body by 0.1 m along world x.
    q2 = q.copy()
    q2[:, 0] += 100.0  # tRT x: the root translation comes first in the MMM layout
    T2, _ = mmmsim.models.forward_kinematics(q2)
    np.testing.assert_allclose(T2[:, :, 0, 3] - T[:, :, 0, 3], 0.1, atol=1e-12)
    np.testing.assert_allclose(T2[:, :, 1:3, 3], T[:, :, 1:3, 3], atol=1e-12)


def test_forward_kinematics_of_armar3():
    armar = mmmsim.Motion(np.zeros((2, 27)), layout="armar3")
    armar.q[1, mmmsim.joint_names("armar3").index("X_Platform")] = 250.0
    T, names = mmmsim.models.forward_kinematics(armar)
    hand = names.index("Hand_R")
    np.testing.assert_allclose(T[1, hand, :3, 3] - T[0, hand, :3, 3], [0.25, 0, 0], atol=1e-12)
