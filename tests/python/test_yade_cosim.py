# SPDX-License-Identifier: MIT
"""capnmm.yade.CoSimulation in real YADE (Debian's yade, no mocks): YADE bodies as capnmm walls,
moved by YADE's engines, capnmm's contact forces returned through O.forces. Each test runs
tests/python/yade_scripts/cosim_checks.py MODE in `yade -n -x` and checks physics. Skipped
where YADE is not installed (scripts/install_deps.sh installs it)."""

import json
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

from yade_support import capnmm_dir, child_env, needs_yade, run_yade, yade_result

HERE = pathlib.Path(__file__).resolve().parent
SCRIPT = HERE / "yade_scripts" / "cosim_checks.py"
COMPRESSION = HERE.parents[1] / "scripts" / "yade_compression.py"


def run_mode(tmp_path, mode):
    return yade_result(SCRIPT, mode, cwd=tmp_path)


def test_capnmm_imports_without_yade_and_the_coupling_says_what_it_needs(tmp_path):
    # In a plain interpreter without YADE's py folder: `import capnmm` and `import capnmm.yade`
    # load no YADE module; using the coupling raises an ImportError naming `yade -n -x`.
    code = ("import sys, capnmm, capnmm.yade\n"
            "assert not any(m == 'yade' or m.startswith('yade.') for m in sys.modules)\n"
            "try:\n"
            "    capnmm.yade.CoSimulation([], thickness=1e-3)\n"
            "except ImportError as e:\n"
            "    print('ImportError:', e)\n")
    env = dict(os.environ, PYTHONPATH=capnmm_dir(), PYTHONDONTWRITEBYTECODE="1")
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    if "ImportError:" not in proc.stdout:
        pytest.skip("yade is importable in plain python here")
    assert "yade -n -x" in proc.stdout


@needs_yade
def test_yade_box_floor_carries_the_capnmm_grain_weight_times_thickness(tmp_path):
    r = run_mode(tmp_path, "floor")
    t = 1e-3
    # One dt for both, within the coupled critical step; one capnmm step per YADE step.
    assert r["yadeDt"] == r["capnmmDt"] <= r["critical"]
    assert r["capnmmIter"] == r["steps"]
    # The capnmm wall is the Box's x-y slice.
    assert sorted(map(tuple, r["wallVertices"])) == pytest.approx(
        sorted([(-1e-3, -1e-3), (2e-3, -1e-3), (2e-3, 0), (-1e-3, 0)]), abs=1e-15)
    # At rest (unbalanced < 1e-5): YADE's O.forces on the floor is the grain's weight per
    # metre times t, pointing down, no x force and (a symmetric grain) ~no torque about the
    # Box centre, which sits under the grain's centre.
    assert r["unbalanced"] < 1e-5
    fx, fy, fz = r["floorForce"]
    assert fy == pytest.approx(-r["weight"] * t, rel=1e-3)
    assert fx == 0 and fz == 0
    assert abs(r["torque"][2]) < 1e-6 * r["weight"] * t * 1e-3
    assert fy == pytest.approx(t * r["floorContactForce"][1], rel=1e-12)


@needs_yade
def test_yade_engines_move_capnmm_walls_exactly_each_step(tmp_path):
    r = run_mode(tmp_path, "kinematics")
    yade = np.array(r["seen"]["yade"])        # (steps, walls, 4 vertices, xy)
    capnmm = np.array(r["seen"]["capnmm"])
    assert yade.shape == capnmm.shape == (r["steps"], 2, 4, 2)
    # Each YADE vertex has a capnmm vertex within round-off (1e-15 m on mm sizes), at every
    # step, for the translated Box and for the Facet turned about a point off its slab.
    gap = np.linalg.norm(yade[:, :, :, None, :] - capnmm[:, :, None, :, :], axis=-1).min(-1)
    assert gap.max() < 1e-15
    # And they did move: the Box by 300 dt v along (1, -2)/sqrt(5), the Facet by 300 dt w.
    n, dt = r["steps"], r["dt"]
    v = 0.05 * np.array([1, -2]) / np.sqrt(5)
    assert r["boxMoved"] == pytest.approx(list(n * dt * v), rel=1e-9)
    assert r["facetAngle"] == pytest.approx(n * dt * 20.0, rel=1e-9)
    moved = np.abs(capnmm[-1] - capnmm[0]).max(axis=(1, 2))
    assert (moved > 5e-6).all()


@needs_yade
def test_yade_kinem_cnd_engine_shears_the_capnmm_box_exactly_each_step(tmp_path):
    r = run_mode(tmp_path, "shearbox")
    yade = np.array(r["seen"]["yade"])        # (steps, bottom/top/left/right, 4 vertices, xy)
    capnmm = np.array(r["seen"]["capnmm"])
    assert yade.shape == capnmm.shape == (r["steps"], 4, 4, 2)
    gap = np.linalg.norm(yade[:, :, :, None, :] - capnmm[:, :, None, :, :], axis=-1).min(-1)
    assert gap.max() < 1e-15
    # KinemCNDEngine moved the top by n dt v along x, the sides by half of it, and turned both
    # sides clockwise by the same angle to follow the top; the bottom stayed.
    shear = r["steps"] * r["dt"] * r["speed"]
    assert r["topMoved"] == pytest.approx(shear, rel=1e-9)
    assert r["sideMoved"] == pytest.approx(0.5 * shear, rel=1e-9)
    assert r["sideAngle"] == r["rightAngle"] < -0.005
    assert np.abs(capnmm[:, 0] - capnmm[0, 0]).max() == 0
    # capnmm's last step saw the top after n - 1 steps of YADE's
    seen = (r["steps"] - 1) * r["dt"] * r["speed"]
    assert np.abs(capnmm[-1, 1] - capnmm[0, 1]).max() == pytest.approx(seen, rel=1e-6)


@needs_yade
def test_yade_plate_under_force_engine_and_gravity_rests_on_capnmm_grain(tmp_path):
    r = run_mode(tmp_path, "plate")
    t, g = r["t"], r["g"]
    assert r["unbalanced"] < 1e-5 and abs(r["plateVel"][1]) < 1e-7
    # O.forces on the plate = ForceEngine's load + capnmm's contact force (YADE adds gravity
    # in NewtonIntegrator): at rest it balances the plate's weight m g.
    assert r["plateForce"][1] == pytest.approx(r["plateMass"] * g, rel=1e-4)
    # The floor carries the grain (per metre, times t), the plate's weight and the load.
    total = r["grainWeight"] * t + r["plateMass"] * g - r["load"]
    assert -r["floorForce"][1] == pytest.approx(total, rel=1e-4)


@needs_yade
def test_coupled_leapfrog_is_capnmm_alone_step_by_step(tmp_path):
    r = run_mode(tmp_path, "leapfrog")
    alone = np.array(r["alone"])
    assert alone.shape == (3000,)
    # The plate bounces on the grain (over 1 nm here, stiff contacts), so the forces matter.
    swing = alone.max() - alone.min()
    assert swing > 5e-10
    # Step n's contact force acts on the plate at x(n) in both codes: the YADE plate's path is
    # the free capnmm plate's to round-off (a one-step force lag is off by 0.6 of the swing),
    # stepped by O.run (the PyRunner) or by CoSimulation.run (O.step, permanent forces).
    for key in ("coupled", "coupledRun"):
        path = np.array(r[key])
        assert path.shape == alone.shape
        assert np.abs(alone - path).max() < 1e-6 * swing, key


@needs_yade
def test_cosimulation_damping_is_capnmm_damping_step_by_step(tmp_path):
    r = run_mode(tmp_path, "damped")
    alone = np.array(r["alone"])
    swing = alone.max() - alone.min()
    assert swing > 5e-10
    # CoSimulation(damping=0.3) gives the YADE plate capnmm's two damped half kicks: the path
    # of the free capnmm plate under NmmIntegrator(damping=0.3), to round-off.
    assert np.abs(np.array(r["coupled"]) - alone).max() < 1e-6 * swing
    # YADE's own Cundall damping (sign of the predicted mid-step velocity, one full kick) is
    # another integrator: same physics, not the same path.
    assert np.abs(np.array(r["yadeDamped"]) - alone).max() > 1e-5 * swing


@needs_yade
def test_time_step_and_wall_errors_are_clear(tmp_path):
    r = run_mode(tmp_path, "dt")
    kind, text = r["timestepper"]
    assert kind == "RuntimeError" and "GlobalStiffnessTimeStepper" in text
    kind, text = r["raised"]                  # YADE rethrows the PyRunner's error from O.run
    assert kind == "RuntimeError" and "above the coupled critical step" in text
    assert "O.dt" in text and r["raisedIter"] == 10
    kind, text = r["light"]
    assert kind == "ValueError" and "inertia per metre" in text
    kind, text = r["sphere"]
    assert kind == "ValueError" and "Sphere" in text
    below, right = (sorted(map(tuple, v)) for v in r["wallSlabs"])
    a = 1e-3
    assert below == pytest.approx(sorted([(-1.5 * a, -0.5 * a), (-1.5 * a, 0), (2.5 * a, -0.5 * a),
                                          (2.5 * a, 0)]), abs=1e-15)
    assert right == pytest.approx(sorted([(2 * a, -2 * a), (2 * a, 2 * a), (2.5 * a, -2 * a),
                                          (2.5 * a, 2 * a)]), abs=1e-15)
    for key, words in (("wallAxis2", "axis 2"), ("wallBothSides", "sense 0"),
                       ("boxOffSlice", "does not cross the slice")):
        kind, text = r[key]
        assert kind == "ValueError" and words in text, key
    kind, text = r["badDamping"]
    assert kind == "ValueError" and text.startswith("damping:")
    kind, text = r["runDamped"]
    assert kind == "ValueError" and "O.run(n, True)" in text


@needs_yade
@pytest.mark.parametrize("args, words", [(["--hold-max", "0"], "--hold-max"),
                                         (["--thickness", "-1"], "--thickness")])
def test_compression_script_names_a_bad_option(tmp_path, args, words):
    proc = subprocess.run([shutil.which("yade"), "-n", "-x", str(COMPRESSION), "--quick", *args],
                          cwd=tmp_path, env=child_env(), capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2 and words in proc.stderr, proc.stderr


@needs_yade
def test_slow_quick_dry_compression_through_yade_walls_settles_as_standalone(tmp_path):
    """Slow (~40 s on 2 cores): the quick specimen B's dry 300 kPa compression twice in one
    YADE process, standalone capnmm and with YADE Boxes as the box and plate (ForceEngine
    load, YADE gravity, the plate damped by CoSimulation as capnmm damps it), through O.run
    (the coupling PyRunner). Both runs end at equilibrium."""
    script = COMPRESSION
    run_yade(script, "--quick", "--standalone", "--specimens", "B", "--out", tmp_path,
             cwd=tmp_path, timeout=900)
    r = json.loads((tmp_path / "yade_compression.json").read_text())["B"]
    alone, yade = r["standalone"], r["yade"]
    assert yade["steps"] == yade["yade_iter"] and yade["dt"] == alone["dt"]
    assert alone["equilibrium"] and yade["equilibrium"]
    assert alone["settlement"] > 0
    # CoSimulation(damping=DAMPING) integrates the plate as capnmm does, to round-off, but the
    # skeleton slides into a new fabric under the load and which one depends on round-off
    # (doc/yade.md): the two equilibria need not be the same. The acceptance bound is 2 %.
    assert yade["settlement"] == pytest.approx(alone["settlement"], rel=0.02)
    # Both plates at rest on the skeleton: the floor carries the plate load and the weight.
    for run in (alone, yade):
        assert -run["floor_reaction"] == pytest.approx(run["plate_load"] + run["weight"],
                                                       rel=1e-3)
    # YADE's bottom Box gets capnmm's last floor contact force times t.
    assert yade["floor_force"][1] == pytest.approx(yade["thickness"] * yade["floor_reaction"],
                                                   rel=1e-12)


@needs_yade
def test_slow_case2_shear_through_yade_translation_engine_peaks_as_standalone(tmp_path):
    """Slow (~25 s on 2 cores): Case 2's quick wet shear at Sm = Ts / 0.15 R, standalone and
    with the six box pieces as YADE Boxes, the upper half on a TranslationEngine, through
    CoSimulation.run."""
    script = HERE.parents[1] / "scripts" / "yade_case2.py"
    run_yade(script, "--quick", "--loop", "--out", tmp_path, cwd=tmp_path, timeout=900)
    r = json.loads((tmp_path / "yade_case2.json").read_text())
    # The walls are kinematic on both sides and YADE moves them with the same arithmetic
    # (x += v dt), so the YADE-driven test is capnmm's to round-off: the peak within 1e-9
    # (the acceptance bound is 2 %), and near the closed form as the standalone test is (10 %).
    assert r["yade"]["peak"] == pytest.approx(r["standalone"]["peak"], rel=1e-9)
    assert r["yade"]["peak"] == pytest.approx(r["yade"]["reference"], rel=0.10)
    # YADE's lower Boxes get capnmm's horizontal reaction times t.
    assert r["yade"]["lower_force"] == pytest.approx(r["yade"]["capnmm_lower_force"], rel=1e-12)
    assert r["yade"]["lower_force"] > 0
