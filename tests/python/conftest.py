"""The spp program and the source tree, as CTest hands them over
(SPP_EXECUTABLE, SPP_SOURCE_DIR); the module comes from PYTHONPATH."""
import csv
import io
import os
import subprocess

import numpy as np
import pytest

SOURCE = os.environ.get("SPP_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
SPP = os.environ.get("SPP_EXECUTABLE", os.path.join(SOURCE, "build", "spp"))


def scene_path(name):
    return os.path.join(SOURCE, "scenes", name)


def run_spp(*args, check=True):
    """spp's stdout, stderr and exit code; fails the test on an unexpected code."""
    r = subprocess.run([SPP, *args, "--quiet"], capture_output=True, text=True)
    if check and r.returncode != 0:
        pytest.fail(f"spp {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def sets(overrides):
    """{key: TOML text} as spp's --set arguments."""
    out = []
    for k, v in overrides.items():
        out += ["--set", f"{k}={v}"]
    return out


def csv_columns(text):
    """A CSV's columns by name, each cell parsed by float() (the CSV's numbers
    read back to the same double)."""
    rows = list(csv.reader(io.StringIO(text)))
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


@pytest.fixture
def zigzag():
    return scene_path("gravity/zigzag1.toml")
