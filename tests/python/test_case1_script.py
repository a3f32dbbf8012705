# SPDX-License-Identifier: MIT
# test_case1_script.py: runs scripts/case1_contact_disk.py --quick as a subprocess (the same
# interpreter as pytest, PYTHONPATH as given to pytest) and checks its results.json against the
# exact Case 1 geometry (scripts/case1_reference.py over tests/python/reference_geometry.py).
import json
import math
import os
import pathlib
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "case1_contact_disk.py"
sys.path.insert(0, str(REPO / "scripts"))
import case1_reference as ref  # noqa: E402
from conftest import run_script  # noqa: E402

REQUIRED = ("radius", "suction", "water_area", "water_area_exact", "saturation", "n_menisci",
            "chi")
FIGURES = ("area_vs_radius.png", "swcc.png", "water_distribution.png")

# doc/validation.md: for alpha in [2, 45] deg the exact 36-gon cluster holds between 0.27x
# (alpha = 2 deg) and 1.61x (alpha ~ 10 deg, contact on the 10-degree vertex) the disk water.
DISK_RATIO_BOUNDS = (0.26, 1.62)


def _env():
    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return env


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("case1")
    proc = run_script("case1_contact_disk.py", "--quick", "--out", out, timeout=300)
    with open(out / "results.json") as f:
        data = json.load(f)
    return dict(out=out, data=data, stdout=proc.stdout)


def _pendular(r):
    return r < ref.polygon_critical_radius() * (1 - 1e-4)


def test_prints_progress_of_both_controls(run):
    assert "suction control" in run["stdout"] and "volume control" in run["stdout"]


def test_arrays_have_equal_length_and_finite_values(run):
    d = run["data"]
    n = len(d["radius"])
    assert n >= 10
    for k in REQUIRED:
        assert isinstance(d[k], list) and len(d[k]) == n, k
        assert all(isinstance(v, (int, float)) and math.isfinite(v) for v in d[k]), k
    for k, v in d.items():  # every per-point array (extra keys too) has one entry per point
        if isinstance(v, list) and k not in ("centres", "domain_saturation",
                                             "domain_bounding_square"):
            assert len(v) == n, k


def test_water_area_matches_exact_36gon_geometry(run):
    d = run["data"]
    for r, a in zip(d["radius"], d["water_area"]):
        exact = ref.polygon_cluster_water(r)
        assert abs(a / exact - 1) < 0.005, f"r/R = {r / ref.R:.5f}: {a} vs exact 36-gon {exact}"


def test_water_area_within_documented_difference_from_disks(run):
    d = run["data"]
    lo, hi = DISK_RATIO_BOUNDS
    checked = 0
    for r, a, disk in zip(d["radius"], d["water_area"], d["water_area_exact"]):
        if r > ref.disk_critical_radius():
            continue
        assert abs(disk / (8 * ref.disk_wedge(r)) - 1) < 1e-12  # the script's 8 A_m
        ratio, exact_ratio = a / disk, ref.polygon_cluster_water(r) / disk
        assert lo <= ratio <= hi, f"r/R = {r / ref.R:.5f}: A/A_disk = {ratio}"
        assert abs(ratio - exact_ratio) <= 0.005 * exact_ratio, f"r/R = {r / ref.R:.5f}"
        checked += 1
    assert checked >= 8


def test_eight_menisci_while_pendular_four_after_filling(run):
    d = run["data"]
    for r, n in zip(d["radius"], d["n_menisci"]):
        if _pendular(r):
            assert n == 8, f"r/R = {r / ref.R:.5f}: N = {n}"
        elif r > ref.polygon_critical_radius() * (1 + 1e-3):
            assert n == 4, f"r/R = {r / ref.R:.5f}: N = {n}"
    assert any(not _pendular(r) for r in d["radius"])  # the sweep goes past the filling


def test_saturation_of_central_pore(run):
    d = run["data"]
    assert abs(d["pore_area_central"] / ref.polygon_pore_area() - 1) < 1e-9
    pairs = sorted(zip(d["radius"], d["saturation"]))
    for (r1, s1), (r2, s2) in zip(pairs, pairs[1:]):
        assert s2 >= s1 - 1e-12, (r1, r2)
        if _pendular(r2):
            assert s2 > s1, (r1, r2)
    for r, s, sb in zip(d["radius"], d["saturation"], d["saturation_bounding_square"]):
        exact = ref.polygon_saturation(r)
        assert abs(s / exact - 1) < 0.005, f"r/R = {r / ref.R:.5f}: Sr {s} vs {exact}"
        if _pendular(r):
            assert s < 0.38
            # the 4R x 4R square (the published reference area) gives half the central value
            assert abs(sb / (0.5 * s) - 1) < 0.005
        else:
            assert abs(s - 1) < 1e-6


def test_volume_control_reproduces_exact_radius(run):
    d = run["data"]
    for a_deg, r_exact, r_vol, target in zip(d["alpha_deg"], d["radius_exact"],
                                            d["radius_volume_controlled"], d["volume_target"]):
        assert abs(r_exact / ref.disk_radius(math.radians(a_deg)) - 1) < 1e-12
        assert abs(target / ref.polygon_cluster_water(r_exact) - 1) < 1e-12
        assert abs(r_vol / r_exact - 1) < 0.01, f"alpha = {a_deg}: r {r_vol} vs {r_exact}"
    jump = d["volume_control_in_jump"]  # a target inside the jump at the pore filling
    assert jump["area_matched"] is False
    assert abs(jump["radius"] / ref.polygon_critical_radius() - 1) < 0.01


def test_figures_exist_and_are_png(run):
    for name in FIGURES:
        path = run["out"] / name
        assert path.is_file(), name
        data = path.read_bytes()
        assert len(data) > 1000 and data[:8] == b"\x89PNG\r\n\x1a\n", name


@pytest.mark.parametrize("argv", [["--bogus"], ["--out"], ["--quick", "extra"]])
def test_bad_arguments_exit_2(argv, tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), *argv], env=_env(), capture_output=True,
                          text=True, timeout=60, cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert "usage:" in proc.stderr
