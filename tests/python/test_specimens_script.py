# SPDX-License-Identifier: MIT
# test_specimens_script.py: runs scripts/specimens.py --quick and checks the physics of its water
# retention curves: more water at lower suction, chi rising towards the pore-facing share of the
# perimeter, the menisci giving way to filled pores near saturation.
import json

import numpy as np
import pytest

from conftest import run_script

TARGETS = (0.035, 0.35, 0.65, 0.95)   # the --quick saturations


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("specimens")
    proc = run_script("specimens.py", "--quick", "--out", out, timeout=300)
    with open(out / "results.json") as f:
        return dict(out=out, data=json.load(f), stdout=proc.stdout)


@pytest.mark.parametrize("name", ["A", "B"])
def test_swcc_is_consistent_and_physical(run, name):
    r = run["data"][name]
    assert abs(r["porosity"] - 0.21) < 0.01
    c = {k: np.array(v, dtype=float) for k, v in r["swcc"].items()}
    n = len(TARGETS)
    assert all(len(v) == n for v in c.values())
    # Each point is a consistent (Sr, Sm) pair within a jump of area(r) (a pore filling) of its
    # target.
    assert np.all(np.abs(c["saturation"] - TARGETS) < 0.02)
    assert np.all(np.diff(c["suction"]) < 0)           # wetter = lower suction
    # chi rises towards the share of the perimeter that faces the pores: contact faces and the
    # faces on the walls stay dry.
    assert r["coordination"] > 2 and 0 < r["contact_fraction"] < 0.6
    facing = 1 - r["contact_fraction"] - r["wall_face_fraction"]
    assert np.all(np.diff(c["chi"]) > 0)
    assert 0.9 * facing < c["chi"][-1] <= facing * (1 + 1e-9)
    assert c["n_menisci"][-1] < 0.5 * c["n_menisci"].max()   # pores fill near saturation
    for sr in ("3.5", "35", "65", "95"):
        assert (run["out"] / f"water_{name}_{sr}.png").stat().st_size > 10_000
