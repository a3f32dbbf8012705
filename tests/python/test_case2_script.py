# SPDX-License-Identifier: MIT
# test_case2_script.py: runs scripts/case2_direct_shear.py --quick as a subprocess and checks its
# results.json against the closed forms computed here from tests/python/reference_geometry.py
# (not the script's own reference values), plus the touching-disk formula and the seed's.
import json
import math

import numpy as np
import pytest

import reference_geometry as rg
from conftest import run_script

R, TS, N_CROSSING, PHI = 1e-5, 0.07275, 4, math.radians(25)
ARRAYS = ("suction", "saturation", "tau_cap", "tau_reference")
FIGURES = ("tau_vs_suction.png", "shear_curves.png", "failure_dry.png")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("case2")
    proc = run_script("case2_direct_shear.py", "--quick", "--out", out)
    with open(out / "results.json") as f:
        return dict(out=out, data=json.load(f), stdout=proc.stdout)


def plane_tau(force):
    """tau = n F tan(phi) / A, A = 4 grain pitches 2 R cos(5 deg) [Pa]."""
    return N_CROSSING * force * math.tan(PHI) / (8 * R * math.cos(math.pi / 36))


def test_arrays_have_equal_length_and_physical_values(run):
    d = run["data"]
    n = len(d["suction"])
    assert n >= 3
    for key in ARRAYS:
        assert len(d[key]) == n, key
        assert all(math.isfinite(v) and v > 0 for v in d[key]), key
    assert np.all(np.diff(d["suction"]) < 0)            # the sweep goes to lower suction
    assert np.all(np.diff(d["saturation"]) > 0)         # ... and more water
    assert all(0 < s < 1 for s in d["saturation"])
    for name in FIGURES:
        assert (run["out"] / name).stat().st_size > 10_000, name


def test_reference_is_the_flat_pressed_36_gon_bridge(run):
    # The script's reference, recomputed from the geometry: F = 2 Ts y0 / r - Sm L.
    for sm, tau_ref in zip(run["data"]["suction"], run["data"]["tau_reference"]):
        bridge = rg.polygon_flat_pair_bridge(R, 36, TS / sm, Ts=TS)
        assert bridge["valid"]
        assert tau_ref == pytest.approx(plane_tau(bridge["force_contact"]), rel=1e-12)


def test_wet_peak_within_10_percent_of_the_derived_reference(run):
    d = run["data"]
    errors = [tau / ref - 1 for tau, ref in zip(d["tau_cap"], d["tau_reference"])]
    print("case2 --quick: peak / reference - 1 =", ", ".join(f"{e:+.2%}" for e in errors))
    assert max(abs(e) for e in errors) < 0.10


def test_capillary_normal_stress_in_the_loop_is_the_bridges_closed_form(run):
    # The water's pull across the shear plane at the end of the coupled run: 4 bridges of the
    # closed form. While they slide the flats rock open by ~1e-13 m over part of their length;
    # with the script's contact tolerance (1e-6 R) that is still contact, not a water film
    # (without it the film's suction added up to 1.2 % here; the whole flat would add Sm L).
    for sm, sigma in zip(run["data"]["suction"], run["data"]["sigma_cap"]):
        force = rg.polygon_flat_pair_bridge(R, 36, TS / sm, Ts=TS)["force_contact"]
        assert sigma == pytest.approx(N_CROSSING * force / (8 * R * math.cos(math.pi / 36)),
                                      rel=2e-3)


def test_dry_box_has_no_strength_and_the_rate_does_not_matter(run):
    d = run["data"]
    assert abs(d["dry_tau_peak"]) < 0.01 * min(d["tau_cap"])
    assert d["rate_checks"]
    for check in d["rate_checks"]:
        assert abs(check["tau_half"] / check["tau_full"] - 1) <= 0.05


def test_published_formula_overestimates_the_disk_tension_part(run):
    # Seed Eq. (14) minus the derived disk force: 2 Ts (1 - sin alpha) per bridge.
    d = run["data"]
    for sm, disk, published in zip(d["suction"], d["tau_disk"], d["tau_published"]):
        alpha = rg.touching_disks_alpha(R, TS / sm)
        excess = N_CROSSING * 2 * TS * (1 - math.sin(alpha)) * math.tan(PHI) / (8 * R)
        assert published - disk == pytest.approx(excess, rel=1e-9)
