"""The README's example runs (non-interactive matplotlib backend) and writes its PNG."""
import os
import pathlib
import subprocess
import sys

from conftest import KIT, SOURCE_DIR


def test_example_writes_the_plot(tmp_path):
    png = tmp_path / "failing_joint.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, SOURCE_DIR / "python" / "examples" / "kit_to_armar3.py", KIT, png],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert "fail" in r.stdout.lower() or "pass" in r.stdout.lower()
