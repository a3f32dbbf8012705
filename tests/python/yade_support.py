# SPDX-License-Identifier: MIT
"""What the real-YADE tests share: the skip marker, the environment of a child process that
imports this session's capnmm (its package first on PYTHONPATH, no display), and a run of
`yade -n -x SCRIPT ...` whose script prints one `CAPNMM_YADE_RESULT {json}` line."""

import json
import os
import pathlib
import shutil
import subprocess

import pytest

MARK = "CAPNMM_YADE_RESULT "

needs_yade = pytest.mark.skipif(shutil.which("yade") is None,
                                reason="yade not on PATH (apt-get install yade; "
                                       "scripts/install_deps.sh installs it)")


def capnmm_dir():
    """The folder holding the capnmm package this test session imports (the build's)."""
    import capnmm
    return str(pathlib.Path(capnmm.__file__).resolve().parents[1])


def child_env():
    """os.environ without DISPLAY, capnmm_dir() first on PYTHONPATH, no .pyc, Agg plots."""
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    env["PYTHONPATH"] = os.pathsep.join(
        [capnmm_dir(), *filter(None, os.environ.get("PYTHONPATH", "").split(os.pathsep))])
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    env["MPLBACKEND"] = "Agg"
    return env


def run_yade(script, *args, cwd, timeout=300):
    """Runs `yade -n -x script args` in cwd and fails the test unless it exits 0; returns the
    finished process (text stdout and stderr)."""
    proc = subprocess.run([shutil.which("yade"), "-n", "-x", str(script), *map(str, args)],
                          cwd=cwd, env=child_env(), capture_output=True, text=True,
                          timeout=timeout)
    assert proc.returncode == 0, f"yade failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    return proc


def yade_result(script, *args, cwd, timeout=300):
    """run_yade, then the JSON of the one MARK line the script printed."""
    proc = run_yade(script, *args, cwd=cwd, timeout=timeout)
    lines = [l for l in proc.stdout.splitlines() if l.startswith(MARK)]
    assert len(lines) == 1, f"expected one {MARK!r} line:\n{proc.stdout}\n{proc.stderr}"
    return json.loads(lines[0][len(MARK):])
