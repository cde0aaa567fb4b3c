"""The examples/ scripts run, each writing its figure."""
import os
import subprocess
import sys

import pytest

from conftest import SOURCE

pytest.importorskip("matplotlib", reason="the examples draw with matplotlib (python3-matplotlib)")


def run_example(name, *args):
    r = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", name), *args],
                       capture_output=True, text=True, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_fig4_scan(tmp_path):
    out = tmp_path / "fig4.png"
    said = run_example("fig4_scan.py", str(out), "--steps", "3")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "runs" in said


def test_trajectory_angles(tmp_path):
    out = tmp_path / "angles.png"
    said = run_example("trajectory_angles.py", str(out), "--duration", "20")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "2001 samples" in said
