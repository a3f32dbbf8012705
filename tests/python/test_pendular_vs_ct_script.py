# SPDX-License-Identifier: MIT
# test_pendular_vs_ct_script.py: runs scripts/pendular_vs_ct.py --quick as a subprocess and checks
# its results.json: each method against its own independent closed form
# (tests/python/reference_geometry.py), their agreement on an isolated pair and in the 2x2 square
# below the fusion of the pore's menisci, and their divergence above it.
import json
import math

import numpy as np
import pytest

from conftest import run_script
from reference_geometry import disk_pair, polygon_pair_wedge, regular_polygon_area
R = 1e-5
TS = 0.07275
R_EQ = math.sqrt(regular_polygon_area(R, 36) / math.pi)
PORE = math.sqrt(2.0) - math.cos(math.radians(5.0))  # inscribed radius of the 2x2 pore / R


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("pendular_vs_ct")
    run_script("pendular_vs_ct.py", "--quick", "--out", out, timeout=300)
    with open(out / "results.json") as f:
        data = json.load(f)
    q = np.array(data["r_over_R"])
    arrays = {k: np.array(v) for k, v in data.items() if isinstance(v, list)}
    return dict(out=out, data=data, q=q, a=arrays)


def test_writes_the_figure(run):
    png = run["out"] / "pendular_vs_ct.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    n = len(run["q"])
    assert n >= 8
    for k, v in run["a"].items():
        assert len(v) == n and np.all(np.isfinite(v)), k


def test_each_method_matches_its_own_closed_form(run):
    q, a = run["q"], run["a"]
    for qi, ct, pl in zip(q, a["pair_ct"], a["pair_pendular"]):
        r = qi * R
        # CT on the exact 36-gon wedge (doc/derivations.md section 4)
        assert ct == pytest.approx(polygon_pair_wedge(R, 36, 0.0, r, Ts=TS)["force"], rel=1e-9)
        # the pendular law: disks of the area-equivalent radius (section 1)
        assert pl == pytest.approx(disk_pair(R_EQ, 0.0, 0.0, r, Ts=TS)["force"], rel=1e-9)


def test_isolated_pair_agrees_within_a_few_percent_in_the_pendular_range(run):
    q, rel = run["q"], run["a"]["pair_rel_diff"]
    print("pair pendular/CT - 1:", dict(zip(q.round(3), rel.round(4))))
    assert np.all(np.abs(rel[q >= 0.05]) < 0.035)
    assert np.abs(rel[q >= 0.2]).max() < 0.01


def test_fusion_radius_lies_just_below_the_pore_inscribed_radius(run):
    d = run["data"]
    assert d["pore_inscribed_radius_over_R"] == pytest.approx(PORE, rel=1e-12)
    print(f"fusion {d['fusion_radius_over_R']:.5f} R, inscribed {PORE:.5f} R")
    assert 0.41 < d["fusion_radius_over_R"] <= PORE
    q, menisci = run["q"], run["a"]["square_ct_menisci"]
    assert np.all(menisci[q < d["fusion_radius_over_R"]] == 8)
    assert np.all(menisci[q > d["fusion_radius_over_R"]] == 4)
    assert np.all(run["a"]["square_pendular_bridges"] == 4)


def test_square_agrees_below_fusion_and_differs_above(run):
    q, a, qf = run["q"], run["a"], run["data"]["fusion_radius_over_R"]
    below, above = q < qf, q > qf
    assert below.sum() >= 3 and above.sum() >= 3
    # Below fusion both methods superpose the two pair bridges exactly, so the square differs
    # between them exactly as the isolated pair does.
    assert np.abs(a["ct_superposition"][below]).max() < 1e-9
    assert np.abs(a["pendular_superposition"]).max() < 1e-12
    assert np.allclose(a["square_rel_diff"][below], a["pair_rel_diff"][below], rtol=0, atol=1e-9)
    # Above it the CT solver's filled pore pulls less than two separate bridges, more so as r
    # grows; the pendular law keeps the bridges.
    sup = a["ct_superposition"][above]
    print("CT 2x2 / (sqrt 2 pair) - 1 above fusion:", dict(zip(q[above].round(3), sup.round(4))))
    assert np.all(sup < -0.004)
    assert np.all(np.diff(sup) < 0)
    assert sup[-1] < -0.15
    rel = a["square_rel_diff"]
    assert np.all(rel[q >= 0.5] > 0.05) and rel[-1] > 0.2
