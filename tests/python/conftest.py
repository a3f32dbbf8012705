# SPDX-License-Identifier: MIT
"""Shared fixtures for the Python tests: the CLI path, running a script, small geometries."""

import os
import pathlib
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def run_script(name, *args, timeout=600):
    """Runs scripts/<name> with the test interpreter and its PYTHONPATH, matplotlib headless;
    fails the test, showing the script's output, unless it exits 0. Returns the finished
    process (text stdout and stderr)."""
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / name), *map(str, args)],
                          env=dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1"),
                          capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"{name} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    return proc

# Two unit squares (side 1 mm) touching along half an edge: two 90-degree concave corners,
# at (1, 1) mm and (1, 0.5) mm.
SIDE = 1e-3
SQUARE_A = ((0.0, 0.0), (SIDE, 0.0), (SIDE, SIDE), (0.0, SIDE))
SQUARE_B = ((SIDE, 0.5 * SIDE), (2 * SIDE, 0.5 * SIDE), (2 * SIDE, 1.5 * SIDE), (SIDE, 1.5 * SIDE))


@pytest.fixture
def cli():
    """Path of the capnmm executable (CAPNMM_CLI, as ctest sets it, or build/bin/capnmm)."""
    path = pathlib.Path(os.environ.get("CAPNMM_CLI", REPO / "build" / "bin" / "capnmm"))
    assert path.is_file(), f"capnmm CLI not found at {path}: build first (or set CAPNMM_CLI)"
    return str(path)
