# SPDX-License-Identifier: MIT
# test_compare_yade_capillary.py: runs scripts/compare_yade_capillary.py --quick (capnmm here,
# real YADE in a `yade -n -x` child; skipped where `yade` is absent) and checks its results.json
# against closed forms recomputed here (reference_geometry.py for the disks, the published
# formulas YADE cites for the spheres), physical laws (Newton's third law, monotonic decay with
# separation) and the agreement of the methods that should agree.
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import reference_geometry as rg
from conftest import REPO, run_script
from yade_support import needs_yade

R, TS = 1e-5, 0.07275
F3 = 2 * math.pi * R * TS  # 3D small-bridge contact force [N]


@pytest.mark.parametrize("args", [["--bogus"], ["--out", "FILE"]])
def test_bad_arguments_exit_2_naming_them(tmp_path, args):
    afile = tmp_path / "a_file"
    afile.write_text("")
    args = [str(afile) if a == "FILE" else a for a in args]
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "compare_yade_capillary.py"),
                           *args], capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, MPLBACKEND="Agg"))
    assert proc.returncode == 2
    assert args[0] in proc.stderr and "usage" in proc.stderr


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("compare_yade_capillary")
    run_script("compare_yade_capillary.py", "--quick", "--out", out, timeout=300)
    with open(out / "results.json") as f:
        return dict(out=out, data=json.load(f))


def f2(u):
    """2D small-bridge contact force 2 sqrt(2 Ts R Sm) at Sm = u Ts / R [N/m]."""
    return 2 * math.sqrt(2 * TS * R * u * TS / R)


@needs_yade
def test_writes_the_three_figures(run):
    for name in ("yade_capillary_separation.png", "yade_capillary_suction.png",
                 "yade_capillary_shear.png"):
        assert (run["out"] / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert run["data"]["yade_version"].startswith("20")


@needs_yade
def test_newtons_third_law_on_both_pairs(run):
    for e in run["data"]["separation"]:
        for m, y in e["yade"].items():
            fa, fb = np.array(y["force"]), np.array(y["force_other"])
            assert np.any(fa > 0), m
            assert np.allclose(fa, -fb, rtol=1e-12, atol=0), m
        pl, pr = np.array(e["pendular"]), np.array(e["pendular_right"])
        assert np.any(pl > 0) and np.allclose(pl, -pr, rtol=1e-9, atol=1e-15)


@needs_yade
def test_yade_contact_forces_match_the_published_closed_forms(run):
    """At s = 1e-6 R (YADE adds no capillary force to overlapping spheres): Willett's analytic
    law and Lambert's give 2 pi R Ts cos(theta) (theta = 0); Rabinovich's adds the tension term
    2 pi R Ts sin^2(a) with a^2 -> sqrt(2 V / (pi R^3)) as s -> 0 (its eqs. A3, 19)."""
    d = run["data"]["suction"]
    for i, v in enumerate(d["toroid_volume"]):
        assert d["yade"]["Willett_analytic"][i] / F3 == pytest.approx(1.0, abs=1e-3)
        assert d["yade"]["Lambert"][i] / F3 == pytest.approx(1.0, abs=1e-3)
        alpha = math.sqrt(math.sqrt(2 * v / (math.pi * R ** 3)))
        assert d["yade"]["Rabinovich"][i] / F3 == pytest.approx(1 + math.sin(alpha) ** 2,
                                                                 rel=2e-3)


@needs_yade
def test_yade_rupture_is_willetts_distance_for_every_model(run):
    """YADE breaks every ViscElCap bridge at sCrit = (1 + theta/2)(V*^(1/3) + 0.1 V*^(2/3)) R
    ([Willett2000] eq. 15, full separation), V* = V / R^3; the bridge exists exactly below it."""
    for e in run["data"]["separation"]:
        v = e["toroid"]["volume"] / R ** 3
        s_crit = v ** (1 / 3) + 0.1 * v ** (2 / 3)
        for m, y in e["yade"].items():
            assert y["created"], m
            assert y["sCrit_over_R"] == pytest.approx(s_crit, rel=1e-9), m
            s, alive, f = np.array(y["s_over_R"]), np.array(y["alive"]), np.array(y["force"])
            assert np.array_equal(alive, s < y["sCrit_over_R"]), m
            assert np.all(f[~alive] == 0) and np.all(f[alive] > 0), m
            assert abs(s[alive][-1] / s_crit - 1) < 2e-3 and abs(s[~alive][0] / s_crit - 1) < 2e-3


@needs_yade
def test_forces_fall_with_separation(run):
    for e in run["data"]["separation"]:
        for m, y in e["yade"].items():
            f = np.array(y["force"])[np.array(y["alive"])]
            assert np.all(np.diff(f) < 0), m
        ly = e["laplace"]
        assert np.all(np.diff(ly["force_over_scale"]) < 0)
        ct = np.array(e["ct"])
        assert np.all(np.diff(ct[ct > 0]) < 0)


@needs_yade
def test_ct_and_pendular_law_agree_within_the_disk_model_error(run):
    """The pendular law's disks (area-equivalent radius) against the CT solver's 360-gons: the
    facets lie within R (1 - cos 0.5 deg) = 4e-5 R of the circle, so the two forces agree to
    well under 0.5 %; both match the disk closed form; both break between the same two gaps,
    around the disk rupture gap 2 (sqrt(R^2 + 2 R r) - R)."""
    for e in run["data"]["separation"]:
        s, r = np.array(e["s_over_R"]) * R, e["radius"]
        ct, pl = np.array(e["ct"]), np.array(e["pendular"])
        wet = ct > 0
        assert np.array_equal(wet, pl > 0)
        assert np.array_equal(np.array(e["ct_menisci"])[wet], np.full(wet.sum(), 2))
        assert np.all(np.abs(pl[wet] / ct[wet] - 1) < 5e-3)
        disk = np.array([rg.disk_pair(R, g, 0.0, r, Ts=TS)["force"] for g in s[wet]])
        assert np.all(np.abs(ct[wet] / disk - 1) < 2e-3)
        rupture = 2 * (math.sqrt(R * R + 2 * R * r) - R)
        assert s[wet][-1] < rupture < s[~wet][0]


@needs_yade
def test_ct_at_fixed_water_area_is_the_disk_bridge_of_that_area(run):
    """At each gap the disk bridge holding the contact bridge's water (r by bisection on the
    closed-form area) pulls like the CT solver's constant-area bridge."""
    for e in run["data"]["separation"]:
        area = e["water_area"]
        for g, f, r_ct in zip(np.array(e["s_over_R"]) * R, e["ct_area"], e["ct_area_radius"]):
            lo = max(rg.disk_pair_min_radius(R, g, 0.0), 1e-9 * R) * (1 + 1e-9)
            hi = 10 * R
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                small = rg.disk_pair(R, g, 0.0, mid)["area_bridge"] < area
                lo, hi = (mid, hi) if small else (lo, mid)
            bridge = rg.disk_pair(R, g, 0.0, lo, Ts=TS)
            assert r_ct == pytest.approx(lo, rel=5e-3)
            assert f == pytest.approx(bridge["force"], rel=5e-3)


@needs_yade
def test_contact_force_vs_suction(run):
    """2D: F / (2 sqrt(2 Ts R Sm)) = sqrt(1 + 1 / (2 u)) for touching disks (F = 2 Ts sqrt(2 R r
    + r^2) / r), above 1 and falling to 1; CT and pendular law follow it. 3D: the exact
    Laplace-Young force stays below 2 pi R Ts and rises to it as the bridge shrinks; the
    toroidal force and volume are within 3 % and 10 % of it (the gorge approximation of a
    nodoid); Willett's numeric fit to Laplace-Young solutions within 3 %."""
    d = run["data"]["suction"]
    u = np.array(d["u"])
    assert np.all(np.diff(u) > 0)
    exact2 = np.sqrt(1 + 1 / (2 * u))
    for key in ("ct", "pendular"):
        assert np.allclose(np.array(d[key]) / [f2(x) for x in u], exact2, rtol=2e-3), key
    ly = np.array(d["laplace_force"]) / F3
    assert np.all(ly < 1) and np.all(np.diff(ly) > 0)
    assert np.all(exact2 > 1) and np.all(np.diff(exact2) < 0)
    assert np.allclose(d["toroid_force"], d["laplace_force"], rtol=0.03)
    assert np.allclose(d["toroid_volume"], d["laplace_volume"], rtol=0.10)
    assert np.allclose(d["yade"]["Willett_numeric"], d["laplace_force"], rtol=0.03)
    for m, f in d["yade"].items():
        assert np.allclose(f, -np.array(d["yade_other"][m]), rtol=1e-12), m


@needs_yade
def test_capillarity_law_with_the_generated_table_follows_laplace_young(run):
    """Law2_ScGeom_CapillaryPhys_Capillarity reading the M(r=1) table built from Debian's
    Laplace-Young solver: at the table's own suction its force is the exact bridge's (linear
    interpolation between distance blocks: within 2 %), it acts and reacts equally on both
    spheres, and the bridge breaks at the exact bridge's largest separation."""
    for e in run["data"]["separation"]:
        c, ly = e["capillarity"], e["laplace"]
        assert c["created"]
        s, f = np.array(c["s_over_R"]), np.array(c["force"])
        assert np.allclose(f, -np.array(c["force_other"]), rtol=1e-12, atol=0)
        alive = np.array(c["alive"])
        d_max = max(ly["s_over_R"])
        assert s[alive][-1] <= d_max < s[~alive][0]
        assert np.all(f[~alive] == 0)
        exact = np.interp(s[alive], ly["s_over_R"], ly["force_over_scale"])
        assert np.allclose(f[alive] / F3, exact, rtol=0.02)


@needs_yade
def test_direct_shear_strength_follows_the_crossing_bridges(run):
    """T = F_shear / (4 tan(phi) F*) is the crossing bridges' contact force over F* when the 4
    contacts across the shear plane slide under the bridges' pull alone. YADE's Capillarity law
    (bridge force on touching spheres too), no rotation: the Laplace-Young contact force within
    3 %; free rotation: the same strength (the crossing contacts still slide; 3 %), reached
    later (one more degree of freedom, a softer box). ViscElCap puts no capillary force on touching
    spheres: the packing's pull is the integration's brief separations, a small fraction that
    falls with dt (tc / dt 50 -> 200)."""
    rows = run["data"]["shear"]
    assert rows
    for r in rows:
        by = {(y["law"], y["blocked"], y["tc_over_dt"]): y for y in r["yade"]}
        assert all(y["grainInteractions"] == 24 for y in r["yade"])  # the square's contacts
        fixed, free = by[("Capillarity", "zXYZ", None)], by[("Capillarity", "zXY", None)]
        assert fixed["T"] == pytest.approx(r["T_laplace_contact"], rel=0.03)
        assert free["T"] == pytest.approx(fixed["T"], rel=0.03)
        assert free["peak_displacement_m"] > fixed["peak_displacement_m"]
        coarse = by[("Willett_numeric", "zXYZ", 50)]["T"]
        fine = by[("Willett_numeric", "zXYZ", 200)]["T"]
        assert 0 < fine < 0.6 * coarse < 0.1 * r["T_laplace_contact"]
        if r["T_capnmm"] is not None:  # full run only (Case 2's own test covers --quick)
            assert r["T_capnmm"] == pytest.approx(r["T_capnmm_reference"], rel=0.10)
