# SPDX-License-Identifier: MIT
"""capnmm next to real YADE (Debian's yade, no mocks): capnmm imported and stepped inside
`yade -n -x`, its clock in lock step with YADE's, both checked against physics; and capnmm
imported beside `import yade` in plain /usr/bin/python3. Skipped where YADE is not installed
(scripts/install_deps.sh installs it). YADE opens TCP ports 9000 and 21000 even in batch
mode, so these tests start one YADE at a time."""

import json
import pathlib
import subprocess

import pytest

from yade_support import capnmm_dir, child_env, needs_yade, yade_result

HERE = pathlib.Path(__file__).resolve().parent
SCRIPT = HERE / "yade_scripts" / "capnmm_in_yade.py"
YADE_PY = pathlib.Path("/usr/lib/x86_64-linux-gnu/yade-double/py")


@needs_yade
def test_capnmm_steps_inside_yade_in_lock_step_and_obeys_physics(tmp_path):
    r = yade_result(SCRIPT, "settle", cwd=tmp_path, timeout=600)
    # The capnmm package YADE imported is the one under test.
    assert pathlib.Path(r["capnmmFile"]).resolve().parents[1] == pathlib.Path(capnmm_dir())
    # One shared dt, the smaller critical step (halved); one capnmm step per YADE step, from
    # step 0 (initRun=True), so the two clocks agree after every chunk.
    assert r["dt"] == 0.5 * min(r["dtCapnmmCritical"], r["dtYadeCritical"])
    assert r["capnmmIter"] == r["yadeIter"] == r["steps"] > 5000
    for yi, ci, yt, ct in r["clocks"]:
        assert ci == yi
        assert ct == pytest.approx(yt, rel=1e-12, abs=0)
    # capnmm: the grain is at rest and the floor carries its weight.
    assert r["unbalanced"] < 1e-5
    assert r["floorReaction"] == pytest.approx(r["weight"], rel=1e-3)
    # YADE: the sphere fell freely. Leapfrog from rest (v at half steps): after n steps
    # v = -g n dt and y = y0 - g dt^2 n (n + 1) / 2, i.e. y0 - g t^2/2 - g t dt/2.
    n, dt, g = r["steps"], r["dt"], r["g"]
    t = r["yadeTime"]
    assert t == pytest.approx(n * dt, rel=1e-12)
    assert r["sphereVy"] == pytest.approx(-g * n * dt, rel=1e-9)
    drop = r["y0"] - r["sphereY"]
    assert drop == pytest.approx(0.5 * g * dt * dt * n * (n + 1), rel=1e-6)
    assert drop - 0.5 * g * t * t == pytest.approx(0.5 * g * t * dt, rel=1e-3)  # O(dt) off exact
    assert r["sphereX"] == 0 and r["sphereZ"] == 0                        # 'zXY' and no x force


@pytest.mark.skipif(not YADE_PY.is_dir(), reason=f"{YADE_PY} absent (Debian's yade-double)")
def test_capnmm_imports_next_to_yade_in_plain_python(tmp_path):
    code = (
        "import sys, json\n"
        f"sys.path.insert(1, {str(YADE_PY)!r})\n"
        "import yade\n"
        "import capnmm\n"
        "from yade import utils\n"
        "s = capnmm.O\n"
        "s.reset()\n"
        "s.bodies.append(capnmm.rectangle((0, 0), (1e-3, 1e-3), wall=True))\n"
        "print(json.dumps(dict(yadeO=type(yade.O).__name__, capnmmO=type(s).__name__,\n"
        "                      bodies=len(s.bodies), yadeBodies=len(yade.O.bodies),\n"
        "                      sphere=utils.sphere((0, 0, 0), 1.0).shape.radius)))\n")
    proc = subprocess.run(["/usr/bin/python3", "-c", code], cwd=tmp_path, env=child_env(),
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"plain python failed:\n{proc.stdout}\n{proc.stderr}"
    r = json.loads(proc.stdout.strip().splitlines()[-1])
    assert r["yadeO"] == "Omega" and r["capnmmO"] == "Scene"
    assert r["bodies"] == 1 and r["yadeBodies"] == 0 and r["sphere"] == 1.0
