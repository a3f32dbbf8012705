# SPDX-License-Identifier: MIT
# test_specimens_script.py: runs scripts/specimens.py --quick and checks the physics of its water
# retention curves (more water at lower suction, chi rising towards the pore-facing share of the
# perimeter, the menisci giving way to filled pores near saturation) and of its compressions
# (the floor carries the plate's load, no skeleton is stiffer than solid grain), and that a run
# killed mid-compression and resumed gives the same results as one never stopped.
import json
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import REPO, run_script

TARGETS = (0.035, 0.35, 0.65, 0.95)   # the --quick saturations


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("specimens")
    proc = run_script("specimens.py", "--quick", "--out", out, timeout=1800)
    with open(out / "results.json") as f:
        return dict(out=out, data=json.load(f), stdout=proc.stdout)


@pytest.mark.parametrize("name", ["A", "B"])
def test_swcc_is_consistent_and_physical(run, name):
    r = run["data"][name]
    assert abs(r["porosity"] - 0.21) < 0.01
    c = {k: np.array(v, dtype=float) for k, v in r["swcc"].items()}
    n = len(TARGETS)
    assert all(len(v) == n for v in c.values())
    # Each point is a consistent (Sr, Sm) pair: on its target, or, where area(r) jumps across
    # it (a pore filling), on the drier side of the jump, within the jump's size (a few % of
    # the pore space here: the last pores of B fill from Sr 0.928).
    matched = c["matched"].astype(bool)
    assert np.all(np.abs(c["saturation"] - TARGETS)[matched] < 1e-4)
    assert np.all((c["saturation"] <= np.array(TARGETS) + 1e-4)[~matched])
    assert np.all(np.abs(c["saturation"] - TARGETS) < 0.05)
    assert np.all(np.diff(c["suction"]) < 0)           # wetter = lower suction
    # chi rises towards the share of the perimeter that faces the pores: contact faces and the
    # faces on the walls stay dry.
    assert r["coordination"] > 2 and 0 < r["contact_fraction"] < 0.6
    facing = 1 - r["contact_fraction"] - r["wall_face_fraction"]
    assert np.all(np.diff(c["chi"]) > 0)
    # The solver keeps dry only what lies within the contact tolerance of a neighbour (the band
    # between the two ends of a contact); the cut's nominal contact lengths include ends open by
    # a little more, which wet (measured: 0.8 % and 3.3 % of the facing share, A and B).
    assert 0.9 * facing < c["chi"][-1] <= 1.05 * facing
    assert c["n_menisci"][-1] < 0.5 * c["n_menisci"].max()   # pores fill near saturation
    for sr in ("3.5", "35", "65", "95"):
        assert (run["out"] / f"water_{name}_{sr}.png").stat().st_size > 10_000


PRESSURE, HEIGHT = 300e3, 0.45e-3                  # the plate's load, the --quick specimen
E, NU = 10e9, 0.3                                   # Table 2 grains


@pytest.mark.parametrize("name", ["A", "B"])
@pytest.mark.parametrize("state", ["dry", "wet"])
def test_compression_loads_the_plate_and_is_softer_than_solid_grain(run, name, state):
    r = run["data"][name]
    c = r["compression"][state]
    h = c["history"]
    assert h["pressure"][-1] == PRESSURE and max(h["pressure"]) == PRESSURE
    assert c["plate_load"] == pytest.approx(PRESSURE * r["width"], rel=1e-12)
    assert all(math.isfinite(v) for v in h["settlement"])
    # The plate ends where it rested, less the settlement (and the settling under its weight).
    assert c["plate_bottom"] == pytest.approx(HEIGHT - c["settlement"], abs=1e-4 * HEIGHT)
    # No skeleton is stiffer than solid grain confined by the frictionless rigid side walls
    # (plane strain, constrained modulus M = E (1 - nu) / ((1 + nu) (1 - 2 nu))).
    constrained = E * (1 - NU) / ((1 + NU) * (1 - 2 * NU))
    assert c["settlement"] > PRESSURE * HEIGHT / constrained


@pytest.mark.parametrize("state", ["dry", "wet"])
def test_jammed_skeleton_carries_the_load_to_the_floor(run, state):
    # B's skeleton is jammed (coordination ~3.3, each grain held by faces): the load path forms
    # at once and the floor holds the plate's load and the weights, the frictionless side walls
    # no vertical force (2 %). A's (coordination ~2.9) collapses under the load for far longer
    # than --quick runs, its floor force lagging behind (doc/study.md), so it is not checked.
    c = run["data"]["B"]["compression"][state]
    assert -c["floor_reaction"] == pytest.approx(c["plate_load"] + c["weight"], rel=0.02)


@pytest.mark.parametrize("name", ["A", "B"])
def test_wet_compression_holds_its_suction_and_the_water_refits(run, name):
    r = run["data"][name]
    wet = r["compression"]["wet"]
    assert wet["suction"] == pytest.approx(r["wet_suction"], rel=1e-12)
    assert abs(r["wet_saturation"] - 0.45) < 0.02 and 0 < wet["saturation"] < 1
    after = {k: np.array(v, dtype=float) for k, v in r["swcc_after_compression"].items()}
    # Volume control lands on its target or, across a jump of area(r), on the drier side; the
    # loaded faces rock open by nanometres and their wedges take water, so the jumps after
    # compression are larger than before (doc/study.md).
    assert np.all(after["saturation"] <= np.array(TARGETS) + 1e-6)
    assert np.all(np.diff(after["saturation"]) > 0) and np.all(np.diff(after["suction"]) < 0)
    assert np.all(np.diff(after["chi"]) > 0) and after["chi"][-1] < 1
    assert np.allclose(after["suction_stress"], after["chi"] * after["suction"], rtol=1e-12)
    for sr in ("3.5", "35", "65", "95"):
        assert (run["out"] / f"water_{name}_{sr}_after.png").stat().st_size > 10_000
    for png in ("compression.png", "before_after.png"):
        assert (run["out"] / png).stat().st_size > 20_000


def without_wall_times(value):
    """The results with the wall-clock seconds (which differ between runs) left out."""
    if isinstance(value, dict):
        return {k: without_wall_times(v) for k, v in value.items() if k != "wall_seconds"}
    return value


def test_killed_run_resumes_to_the_same_results(run, tmp_path):
    # B alone, killed once its first compression has written a checkpoint, then --resume: the
    # results equal those of B in the uninterrupted run (every number, bit for bit).
    script = [sys.executable, str(REPO / "scripts" / "specimens.py"), "--quick", "--specimens",
              "B", "--checkpoint-every", "0.5", "--out", str(tmp_path)]
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    proc = subprocess.Popen(script, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    sidecar = tmp_path / "checkpoints" / "B_dry.state.json"
    deadline = time.monotonic() + 300
    while not sidecar.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.1)
    assert sidecar.exists(), f"no checkpoint written: {proc.stderr.read() if proc.poll() else ''}"
    time.sleep(1.0)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not (tmp_path / "results.json").exists()
    resumed = run_script("specimens.py", *script[2:], "--resume", timeout=1200)
    assert "B dry: resumed at step" in resumed.stdout
    with open(tmp_path / "results.json") as f:
        again = json.load(f)["B"]
    assert without_wall_times(again) == without_wall_times(run["data"]["B"])


def test_swcc_knees_finds_the_breaks_of_a_three_stage_curve():
    sys.path.insert(0, str(REPO / "scripts"))
    from specimens import saturations, swcc_knees
    sr = np.array(saturations(quick=False))
    # log10 Sm falling steeply to Sr 0.05, gently to 0.88, steeply again: a three-stage curve.
    log_sm = np.where(sr < 0.05, 3 - 20 * (sr - 0.05),
                      np.where(sr < 0.88, 3 - 0.5 * (sr - 0.05), 2.585 - 15 * (sr - 0.88)))
    assert swcc_knees(sr, 10 ** log_sm) == pytest.approx([0.05, 0.88], abs=1e-9)


@pytest.mark.parametrize("settlement, unbalanced, hold_start, still", [
    ([2e-5] * 25, [5e-4] * 25, 0, True),                        # at rest, water nudges only
    ([2e-5] * 24 + [2e-5 * (1 + 2e-4)], [5e-4] * 25, 0, False),  # still creeping
    ([2e-5] * 25, [5e-4] * 12 + [0.04] * 13, 0, False),         # mostly unbalanced
    ([2e-5] * 25, [0.04] * 3 + [5e-4] * 22, 0, True),           # a bridge's kick or two
    ([2e-5] * 25, [5e-4] * 25, 2000, False),                    # window reaches into the ramp
])
def test_a_still_plate_with_small_median_unbalance_ends_the_hold(settlement, unbalanced,
                                                                  hold_start, still):
    sys.path.insert(0, str(REPO / "scripts"))
    from types import SimpleNamespace
    from specimen_compression import STILL, Compression
    assert STILL[0] == 25
    steps = [2000 * (k + 1) for k in range(25)]
    state = dict(hold_start=hold_start,
                 history=dict(step=steps, settlement=settlement, unbalanced=unbalanced))
    assert Compression._still(SimpleNamespace(state=state)) is still
