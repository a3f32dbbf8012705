# SPDX-License-Identifier: MIT
# test_reference_geometry.py: checks the closed-form references of reference_geometry.py against
# brute-force numerical integration (column-by-column water length) and against each other.
# Needs numpy only (no capnmm build).
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference_geometry as ref  # noqa: E402

DEG = math.pi / 180.0


# --- brute force: water length per vertical column ---------------------------------------------


def convex_polygon_column(poly, xs):
    """[lo, hi] of a convex polygon on each vertical line x = xs (lo > hi where empty)."""
    poly = np.asarray(poly, dtype=float)
    a = poly
    b = np.roll(poly, -1, axis=0)
    lo = np.full(xs.shape, np.inf)
    hi = np.full(xs.shape, -np.inf)
    for (x1, y1), (x2, y2) in zip(a, b):
        if x1 == x2:
            continue
        xa, xb = min(x1, x2), max(x1, x2)
        m = (xs >= xa) & (xs <= xb)
        y = y1 + (xs[m] - x1) * (y2 - y1) / (x2 - x1)
        lo[m] = np.minimum(lo[m], y)
        hi[m] = np.maximum(hi[m], y)
    return lo, hi


def disk_column(c, R, xs):
    s = R * R - (xs - c[0]) ** 2
    w = np.sqrt(np.clip(s, 0.0, None))
    lo = np.where(s > 0, c[1] - w, np.inf)
    hi = np.where(s > 0, c[1] + w, -np.inf)
    return lo, hi


def overlap(a, b):
    lo = np.maximum(a[0], b[0])
    hi = np.minimum(a[1], b[1])
    return lo, hi


def length(iv):
    return np.clip(iv[1] - iv[0], 0.0, None)


def column_water(xs, dx, k_pieces, removed):
    """Integral over x of |K \\ (J1 u J2 u J3)|, K a union of disjoint convex pieces."""
    total = 0.0
    for K in k_pieces:
        J = [overlap(K, j) for j in removed]
        acc = length(K) - sum(length(j) for j in J)
        for i in range(len(J)):
            for k in range(i + 1, len(J)):
                acc += length(overlap(J[i], J[k]))
        acc -= length(overlap(overlap(J[0], J[1]), J[2]))
        total += float(np.sum(acc)) * dx
    return total


def columns(x0, x1, m=400000):
    dx = (x1 - x0) / m
    return x0 + dx * (np.arange(m) + 0.5), dx


# --- Case 1: two disks ----------------------------------------------------------------------


@pytest.mark.parametrize("d", [0.0, 0.1, 0.4])
@pytest.mark.parametrize("theta_deg", [0.0, 20.0, 50.0])
@pytest.mark.parametrize("r", [0.05, 0.2, 1.0, 3.0])
def test_disk_pair_area_matches_brute_force(d, theta_deg, r):
    R = 1.0
    theta = theta_deg * DEG
    if r <= ref.disk_pair_min_radius(R, d, theta) * 1.05:
        pytest.skip("no bridge at this radius")
    b = ref.disk_pair(R, d, theta, r)
    assert b["valid"]
    L = R + d / 2
    P1 = np.array(b["contact_upper_left"])
    P2 = np.array([-P1[0], P1[1]])
    O = np.array(b["centre_upper"])
    C1, C2 = np.array([-L, 0.0]), np.array([L, 0.0])
    # the contact points lie on both circles and the meniscus meets the disk at theta
    assert np.hypot(*(P1 - C1)) == pytest.approx(R, rel=1e-12)
    assert np.hypot(*(P1 - O)) == pytest.approx(r, rel=1e-12)
    ns = (P1 - C1) / R
    ng = (O - P1) / r
    assert float(ns @ ng) == pytest.approx(math.cos(theta), abs=1e-12)
    # water of the upper meniscus: (trapezoid C1 C2 P2 P1 + triangle P1 P2 O) minus the disks and
    # the meniscus disk
    xs, dx = columns(-L, L)
    trap = convex_polygon_column([C1, C2, P2, P1], xs)
    tri = convex_polygon_column([P1, P2, O], xs)
    removed = [disk_column(C1, R, xs), disk_column(C2, R, xs), disk_column(O, r, xs)]
    brute = column_water(xs, dx, [trap, tri], removed)
    assert b["area_meniscus"] == pytest.approx(brute, rel=2e-6)


@pytest.mark.parametrize("alpha_deg", [5.0, 15.0, 30.0, 45.0, 60.0, 80.0])
def test_touching_disks_match_published_area_and_radius(alpha_deg):
    R = 1.0
    alpha = alpha_deg * DEG
    r = ref.touching_disks_radius(R, alpha)
    b = ref.disk_pair(R, 0.0, 0.0, r)
    assert b["alpha"] == pytest.approx(alpha, rel=1e-12)
    assert b["area_meniscus"] == pytest.approx(ref.touching_disks_meniscus_area(R, alpha), rel=1e-10)
    assert b["force"] == pytest.approx(ref.touching_disks_force(R, alpha), rel=1e-12)
    # the published force differs by 2 Ts (1 - sin alpha)
    diff = ref.published_touching_disks_force(alpha) - b["force"]
    assert diff == pytest.approx(2 * 0.07275 * (1 - math.sin(alpha)), rel=1e-10)


@pytest.mark.parametrize("d,theta_deg,r", [(0.0, 0.0, 0.1), (0.0, 20.0, 0.5), (0.2, 20.0, 0.4),
                                           (0.3, 40.0, 2.0)])
def test_disk_pair_force_by_integration_and_neck_cut(d, theta_deg, r):
    R, Ts = 1.0, 0.07275
    theta = theta_deg * DEG
    b = ref.disk_pair(R, d, theta, r, Ts)
    L = R + d / 2
    Sm = Ts / r
    # 1. integrate suction over the wetted arc of the left disk, polar angles [-alpha, alpha]
    m = 200001
    psi = np.linspace(-b["alpha"], b["alpha"], m)
    w = np.full(m, 1.0)
    w[0] = w[-1] = 0.5
    ds = R * (psi[1] - psi[0])
    fs = Sm * np.array([np.sum(w * np.cos(psi)), np.sum(w * np.sin(psi))]) * ds
    # tension: tangent of the meniscus circle at the contact, pointing along the arc (away from the
    # disk): perpendicular to (P - O), oriented to have a positive x component
    P1 = np.array(b["contact_upper_left"])
    O = np.array(b["centre_upper"])
    rad = (P1 - O) / r
    t = np.array([-rad[1], rad[0]])
    if t[0] < 0:
        t = -t
    t_low = np.array([t[0], -t[1]])  # mirror contact line
    f = fs + Ts * (t + t_low)
    assert f[0] == pytest.approx(b["force"], rel=1e-9)
    assert abs(f[1]) < 1e-12
    assert fs[0] == pytest.approx(b["force_suction"], rel=1e-9)
    # 2. free body cut through the neck: Sm * neck width + 2 Ts
    assert Sm * 2 * b["neck"] + 2 * Ts == pytest.approx(b["force"], rel=1e-12)
    assert b["force_neck"] == pytest.approx(b["force"], rel=1e-12)
    del L


def test_disk_pair_bridge_range():
    R = 1.0
    for d, theta in [(0.1, 0.0), (0.2, 30 * DEG)]:
        rmin = ref.disk_pair_min_radius(R, d, theta)
        assert ref.disk_pair(R, d, theta, rmin * 1.001)["valid"]
        below = ref.disk_pair(R, d, theta, rmin * 0.999)
        assert not below["valid"]
    assert ref.disk_pair_min_radius(R, 0.0, 0.0) == 0.0
    # large r: alpha -> pi/2 - theta, force -> 2 Ts
    b = ref.disk_pair(R, 0.0, 20 * DEG, 1e6)
    assert b["alpha"] == pytest.approx(70 * DEG, rel=1e-5)
    assert b["force"] == pytest.approx(2 * 0.07275, rel=1e-5)


# --- Case 2: plates -------------------------------------------------------------------------


@pytest.mark.parametrize("t1,t2", [(0.0, 0.0), (20.0, 40.0), (60.0, 10.0)])
def test_plates_bridge_area_matches_brute_force(t1, t2):
    h = 1.0
    th1, th2 = t1 * DEG, t2 * DEG
    r = ref.plates_radius(h, th1, th2)
    # the centre height satisfies both contact conditions
    assert r * math.cos(th1) == pytest.approx(h - r * math.cos(th2), rel=1e-12)
    X = 3.0  # distance between the meniscus centres (right one at x = X, left at x = 0)
    # air regions: right meniscus disk about (X, r cos th1), left about (0, r cos th1)
    yc = r * math.cos(th1)
    # water = gap between the two centre verticals minus the two air disks (clipped by the gap:
    # for theta < pi/2 the part of each disk inside the gap and on the water side of its centre is
    # exactly the air bounded by the arc, the plates and the vertical through the centre)
    xs, dx = columns(0.0, X)
    K = convex_polygon_column([[0, 0], [X, 0], [X, h], [0, h]], xs)
    empty = (np.full(xs.shape, np.inf), np.full(xs.shape, -np.inf))
    removed = [disk_column((X, yc), r, xs), disk_column((0.0, yc), r, xs), empty]
    brute = column_water(xs, dx, [K], removed)
    assert ref.plates_bridge_area(h, th1, th2, X) == pytest.approx(brute, rel=1e-5)


def test_plates_pinned_area_limits():
    h, Lp = 1.0, 10.0
    # r -> h/2: half disks at both ends; r -> inf: full gap
    assert ref.plates_pinned_area(h, Lp, 0.5) == pytest.approx(h * Lp - math.pi * h * h / 4, rel=1e-12)
    assert ref.plates_pinned_area(h, Lp, 1e6) == pytest.approx(h * Lp - h**3 / (6e6), rel=1e-12)
    assert ref.segment_area(1.0, 1e-4) == pytest.approx((1e-4 - math.sin(1e-4)) / 2, rel=1e-6)


# --- Case 3: four disks ------------------------------------------------------------------------


def test_four_disks_critical_state():
    R = 1.0
    rc = ref.four_disks_critical_radius(R)
    assert ref.touching_disks_radius(R, 45 * DEG) == pytest.approx(rc, rel=1e-12)
    # at 45 deg the meniscus centre (height R tan(alpha) above the contact) is the pore centre
    assert R * math.tan(45 * DEG) == pytest.approx(R, rel=1e-12)
    # inscribed radius of the central pore: sqrt(2) R - R
    assert math.sqrt(2) * R - R == pytest.approx(rc, rel=1e-12)
    for a in [10 * DEG, 30 * DEG, 44 * DEG]:
        assert ref.four_disks_saturation_published(a) == pytest.approx(
            0.5 * ref.four_disks_saturation_central_pore(a), rel=1e-12)
        # published = 8 A_m over the 4R x 4R square minus the disks
        assert ref.four_disks_saturation_published(a) == pytest.approx(
            8 * ref.touching_disks_meniscus_area(R, a) / (16 * R * R - 4 * math.pi * R * R), rel=1e-12)
    # central pore fully wet just at alpha = 45 deg? No: 4 A_m < pore area (the air disk remains)
    assert 4 * ref.touching_disks_meniscus_area(R, 45 * DEG) < ref.four_disks_pore_area(R)


def test_three_disks_critical_radius():
    R = 1.0
    rc = ref.three_disks_critical_radius(R)
    # the three menisci meet at alpha = 30 deg, where the meniscus centre is the pore centre
    assert ref.touching_disks_radius(R, 30 * DEG) == pytest.approx(rc, rel=1e-12)
    assert R * math.tan(30 * DEG) == pytest.approx(R / math.sqrt(3), rel=1e-12)


# --- Case 4: polygon wedge -----------------------------------------------------------------


@pytest.mark.parametrize("n,gap,r", [(36, 0.0, 0.03), (36, 0.0, 0.15), (36, 0.0, 0.4),
                                     (36, 0.05, 0.2), (12, 0.0, 0.3), (720, 0.0, 0.05)])
def test_polygon_wedge_matches_brute_force(n, gap, r):
    R = 1.0
    w = ref.polygon_pair_wedge(R, n, gap, r)
    P1 = ref.regular_polygon((0, 0), R, n)
    xm = R + gap / 2
    P2 = ref.regular_polygon((2 * xm, 0), R, n)
    O = np.array([xm, w["y0"]])
    Q1 = w["contact"]
    Q2 = np.array([2 * xm - Q1[0], Q1[1]])
    d1, _ = ref.distance_to_polygon(O, P1)
    d2, _ = ref.distance_to_polygon(O, P2)
    assert d1 == pytest.approx(r, rel=1e-10)
    assert d2 == pytest.approx(r, rel=1e-10)
    xs, dx = columns(0.0, 2 * xm)
    trap = convex_polygon_column([[0, 0], [2 * xm, 0], Q2, Q1], xs)
    tri = convex_polygon_column([Q1, Q2, O], xs)
    removed = [convex_polygon_column(P1, xs), convex_polygon_column(P2, xs), disk_column(O, r, xs)]
    brute = column_water(xs, dx, [trap, tri], removed)
    assert w["area"] == pytest.approx(brute, rel=5e-6)
    # suction: sum of (edge length x outward normal) over the wetted chain equals the rotated chord
    assert w["force_direct"] == pytest.approx(w["force"], rel=1e-12)


def test_polygon_wedge_tends_to_disk():
    R = 1.0
    for r in [0.05, 0.2, 0.4]:
        disk = ref.disk_pair(R, 0.0, 0.0, r)["area_meniscus"]
        w = ref.polygon_pair_wedge(R, 2000, 0.0, r)["area"]
        assert w == pytest.approx(disk, rel=2e-4)


def test_36gon_pore_inscribed_radius():
    R = 1.0
    assert ref.polygon_pore_inscribed_radius_2x2(R, 36) == pytest.approx(
        math.sqrt(2) * R - R * math.cos(5 * DEG), rel=1e-12)


def test_four_disks_pore_at_critical_radius_is_pore_minus_inscribed_disk():
    R = 1.0
    rc = ref.four_disks_critical_radius(R)
    four = 4 * ref.touching_disks_meniscus_area(R, 45 * DEG)
    assert four == pytest.approx(ref.four_disks_pore_area(R) - math.pi * rc * rc, rel=1e-12)


@pytest.mark.parametrize("t1,t2", [(0.0, 0.0), (20.0, 40.0), (60.0, 10.0)])
def test_plates_forces_balance(t1, t2):
    h, Ts = 1.0, 0.07275
    th1, th2 = t1 * DEG, t2 * DEG
    r = ref.plates_radius(h, th1, th2)
    w1 = 2.0
    w2 = w1 + 2 * r * (math.sin(th1) - math.sin(th2))
    f_lower = ref.plates_force(h, th1, th2, w1, Ts)
    f_upper = Ts / r * w2 + 2 * Ts * math.sin(th2)
    assert f_lower == pytest.approx(f_upper, rel=1e-12)


def test_plates_pinned_force_matches_contact_line_vectors():
    # theta = 0, plates [0, Lp] below y = 0 and above y = h, menisci pinned at the four corners
    h, Lp, Ts = 1.0, 10.0, 0.07275
    for r in [0.5, 0.8, 3.0]:
        c = math.sqrt(r * r - h * h / 4)
        total = np.array([0.0, Ts / r * Lp])  # suction on the whole top face of the lower plate
        for corner, centre, mid in [((0.0, 0.0), (-c, h / 2), (r - c, h / 2)),
                                    ((Lp, 0.0), (Lp + c, h / 2), (Lp + c - r, h / 2))]:
            p = np.array(corner)
            o = np.array(centre)
            t = np.array([-(o - p)[1], (o - p)[0]]) / r
            if t @ (np.array(mid) - p) < 0:  # orient along the arc, towards its midpoint
                t = -t
            total += Ts * t
        assert abs(total[0]) < 1e-12
        assert total[1] == pytest.approx(ref.plates_pinned_force(h, Lp, r, Ts), rel=1e-12)
