# SPDX-License-Identifier: MIT
# reference_geometry.py: closed-form capillary references (2D, per unit thickness, SI), the numpy
# twin of tests/cpp/capillary/reference_geometry.hpp. Derivations: doc/derivations.md.
"""Closed-form and exact-geometry references for the capillary solver.

Written from first principles, independently of the solver. Conventions (doc/derivations.md):
every meniscus is a circular arc of radius r whose centre lies on the air side; theta is the
contact angle measured through the water; Sm = Ts / r; the force on a body is Sm times the wetted
boundary (along its outward normal) plus Ts at each contact line, tangent to the meniscus and
pointing from the contact point into the meniscus.
"""

import math

import numpy as np

# ---------------------------------------------------------------------------------------------
# Regular polygons
# ---------------------------------------------------------------------------------------------


def regular_polygon(centre, R, n, phase=0.0):
    """n vertices (anticlockwise) on the circle of radius R about centre, first at angle phase."""
    k = np.arange(n)
    a = phase + 2.0 * math.pi * k / n
    return np.column_stack([centre[0] + R * np.cos(a), centre[1] + R * np.sin(a)])


def polygon_area(ring):
    """Signed (shoelace) area of a closed ring, positive when anticlockwise."""
    x, y = np.asarray(ring, dtype=float).T
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def regular_polygon_area(R, n):
    """Area of the regular n-gon inscribed in the circle of radius R."""
    return 0.5 * n * R * R * math.sin(2.0 * math.pi / n)


def distance_to_polygon(p, poly):
    """Euclidean distance from p to the convex polygon (0 inside) and the closest boundary point."""
    poly = np.asarray(poly, dtype=float)
    a = poly
    b = np.roll(poly, -1, axis=0)
    e = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, e) / np.einsum("ij,ij->i", e, e), 0.0, 1.0)
    q = a + t[:, None] * e
    d = np.hypot(*(p - q).T)
    i = int(np.argmin(d))
    # inside test (anticlockwise convex polygon): all cross products >= 0
    inside = np.all(e[:, 0] * (p[1] - a[:, 1]) - e[:, 1] * (p[0] - a[:, 0]) >= 0)
    return (0.0 if inside else float(d[i])), q[i]


def segment_area(r, sweep):
    """Area between a circular arc of radius r and angle `sweep` and its chord."""
    if abs(sweep) < 1e-3:  # sweep - sin(sweep) without cancellation
        s2 = sweep * sweep
        return 0.5 * r * r * sweep * s2 / 6.0 * (1.0 - s2 / 20.0 * (1.0 - s2 / 42.0))
    return 0.5 * r * r * (sweep - math.sin(sweep))


# ---------------------------------------------------------------------------------------------
# Case 1: two equal disks, radius R, centres 2R + d apart, contact angle theta on both
# ---------------------------------------------------------------------------------------------


def disk_pair_min_radius(R, d, theta):
    """Smallest r with a bridge (positive neck): 2 R r cos(theta) > L^2 - R^2, L = R + d/2."""
    if math.cos(theta) <= 0:
        return math.inf
    L = R + 0.5 * d
    return (L * L - R * R) / (2.0 * R * math.cos(theta))


def disk_pair(R, d, theta, r, Ts=0.07275):
    """Bridge between disks centred at (-L, 0) and (L, 0), L = R + d/2 (geometry of doc §1).

    Returns a dict: D (|O - C|), h (height of the upper meniscus centre), alpha (half-filling
    angle), neck (half-width of the neck h - r), area_meniscus (water on one side of the line of
    centres), area_bridge (both sides), force components on the left disk along +x (towards the
    other disk): suction, tension, total (= 2 Ts h / r by the neck cut), valid.
    """
    L = R + 0.5 * d
    D2 = R * R + r * r + 2.0 * R * r * math.cos(theta)
    D = math.sqrt(D2)
    if D2 <= L * L:
        return {"valid": False}
    h = math.sqrt(D2 - L * L)
    beta = math.atan2(h, L)  # polar angle of O seen from C1
    gamma = math.atan2(r * math.sin(theta), R + r * math.cos(theta))  # angle O C1 P
    alpha = beta - gamma
    neck = h - r
    valid = alpha > 0 and neck > 0
    # area of one meniscus: trapezoid (axis, P1, P2) - two disk segments - meniscus segment
    top = 2.0 * (L - R * math.cos(alpha))
    trap = 0.5 * (d + top) * R * math.sin(alpha)
    sweep = math.pi - 2.0 * (alpha + theta)
    area_m = trap - 2.0 * segment_area(R, alpha) - segment_area(r, sweep)
    Sm = Ts / r
    f_suction = Sm * 2.0 * R * math.sin(alpha)
    f_tension = 2.0 * Ts * math.sin(alpha + theta)
    return {
        "valid": valid,
        "D": D,
        "h": h,
        "alpha": alpha,
        "neck": neck,
        "sweep": sweep,
        "area_meniscus": area_m,
        "area_bridge": 2.0 * area_m,
        "force_suction": f_suction,
        "force_tension": f_tension,
        "force": f_suction + f_tension,
        "force_neck": 2.0 * Ts * h / r,
        "contact_upper_left": (-L + R * math.cos(alpha), R * math.sin(alpha)),
        "centre_upper": (0.0, h),
    }


def touching_disks_radius(R, alpha):
    """theta = 0, d = 0: r = R (sec(alpha) - 1)."""
    return R * (1.0 / math.cos(alpha) - 1.0)


def touching_disks_alpha(R, r):
    """Inverse of touching_disks_radius: alpha = arccos(R / (R + r))."""
    return math.acos(R / (R + r))


def touching_disks_meniscus_area(R, alpha):
    """theta = 0, d = 0: A_m = R^2 [tan a - a - (sec a - 1)^2 (pi/2 - a)] (verified in doc §1)."""
    s = 1.0 / math.cos(alpha) - 1.0
    return R * R * (math.tan(alpha) - alpha - s * s * (0.5 * math.pi - alpha))


def touching_disks_force(R, alpha, Ts=0.07275):
    """theta = 0, d = 0: F = 2 Ts [sin a / (sec a - 1) + sin a] = 2 Ts tan a / (sec a - 1)."""
    return 2.0 * Ts * (math.sin(alpha) / (1.0 / math.cos(alpha) - 1.0) + math.sin(alpha))


def published_touching_disks_force(alpha, Ts=0.07275):
    """The published 2 Ts (sin a / (sec a - 1) + 1): tension taken along the line of centres."""
    return 2.0 * Ts * (math.sin(alpha) / (1.0 / math.cos(alpha) - 1.0) + 1.0)


# ---------------------------------------------------------------------------------------------
# Case 2: parallel plates, gap h, contact angles theta1 (lower), theta2 (upper)
# ---------------------------------------------------------------------------------------------


def plates_radius(h, theta1, theta2):
    """r = h / (cos theta1 + cos theta2)."""
    return h / (math.cos(theta1) + math.cos(theta2))


def plates_air_per_meniscus(h, theta1, theta2):
    """Air between one meniscus and the vertical line through its centre, inside the gap."""
    r = plates_radius(h, theta1, theta2)
    return 0.5 * r * r * (math.pi - theta1 - theta2 + math.sin(theta1) * math.cos(theta1)
                          + math.sin(theta2) * math.cos(theta2))


def plates_bridge_area(h, theta1, theta2, centre_distance):
    """Water of a free bridge whose two meniscus centres are `centre_distance` apart."""
    return h * centre_distance - 2.0 * plates_air_per_meniscus(h, theta1, theta2)


def plates_bridge_area_from_wetted(h, theta1, theta2, wetted1):
    """Same, from the wetted length on the lower plate (centres are r sin(theta1) beyond it)."""
    r = plates_radius(h, theta1, theta2)
    return plates_bridge_area(h, theta1, theta2, wetted1 + 2.0 * r * math.sin(theta1))


def plates_force(h, theta1, theta2, wetted1, Ts=0.07275):
    """Force on the lower plate along +y (towards the other plate), per unit thickness.

    Suction on the wetted length plus the vertical part Ts sin(theta1) of both contact lines.
    """
    r = plates_radius(h, theta1, theta2)
    return Ts / r * wetted1 + 2.0 * Ts * math.sin(theta1)


def plates_pinned_area(h, plate_length, r):
    """theta = 0 on both plates, r > h/2: bridge filling the gap, menisci pinned at both ends."""
    sweep = 2.0 * math.asin(h / (2.0 * r))
    return h * plate_length - 2.0 * segment_area(r, sweep)


def plates_pinned_force(h, plate_length, r, Ts=0.07275):
    """Same bridge: force on the lower plate towards the upper one (suction + 2 pinned corners)."""
    s = h / (2.0 * r)
    return Ts / r * plate_length + 2.0 * Ts * math.sqrt(1.0 - s * s)


# ---------------------------------------------------------------------------------------------
# Cases 3 and 5: 2x2 square of touching disks, three touching disks
# ---------------------------------------------------------------------------------------------


def four_disks_pore_area(R):
    return (4.0 - math.pi) * R * R


def four_disks_critical_radius(R):
    """Menisci meet at alpha = 45 deg: r = R (sqrt 2 - 1), the pore's inscribed radius."""
    return R * (math.sqrt(2.0) - 1.0)


def four_disks_saturation_central_pore(alpha):
    """4 A_m / ((4 - pi) R^2), valid for alpha < 45 deg."""
    return 4.0 * touching_disks_meniscus_area(1.0, alpha) / (4.0 - math.pi)


def four_disks_saturation_published(alpha):
    """2/(4 - pi) [...] = 8 A_m / (16 R^2 - 4 pi R^2): the 4R x 4R bounding square's pore space."""
    return 2.0 * touching_disks_meniscus_area(1.0, alpha) / (4.0 - math.pi)


def three_disks_pore_area(R):
    return (math.sqrt(3.0) - 0.5 * math.pi) * R * R


def three_disks_critical_radius(R):
    return R * (2.0 / math.sqrt(3.0) - 1.0)


# ---------------------------------------------------------------------------------------------
# Case 4: exact wedge of two mirror-image regular n-gons (theta = 0)
# ---------------------------------------------------------------------------------------------


def polygon_pair_wedge(R, n, gap, r, Ts=0.07275, iterations=200):
    """Exact water wedge of one meniscus between two regular n-gons, theta = 0.

    Polygon 1: vertices R unit(2 pi k / n) about (0, 0); polygon 2: the same about (2R + gap, 0)
    (n even, so the two touch vertex to vertex when gap = 0). The meniscus is the circle of radius
    r tangent to both polygons; by symmetry its centre O = (xm, y0), xm = R + gap/2, and y0 is
    found by bisection on dist(O, polygon 1) = r (this distance grows with y0). The wedge is the
    region above the line of centres bounded by both polygons and the arc; its area is the
    shoelace area of the ring axis -> polygon 2 chain -> Q2 -> Q1 -> polygon 1 chain, minus the
    circular segment between the chord Q2 Q1 and the arc.
    Returns dict(area, y0, contact (Q1), force) where force (on polygon 1, +x) is
    2 Ts y0 / r (neck cut), also obtained as Sm |Q1 - Q1'| + 2 Ts t_x (force_direct).
    """
    assert n % 2 == 0
    P1 = regular_polygon((0.0, 0.0), R, n)
    xm = R + 0.5 * gap
    if r <= 0.5 * gap:
        return {"valid": False}
    lo, hi = 0.0, 4.0 * (R + r)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        dist, _ = distance_to_polygon(np.array([xm, mid]), P1)
        if dist < r:
            lo = mid
        else:
            hi = mid
    y0 = 0.5 * (lo + hi)
    O = np.array([xm, y0])
    _, Q1 = distance_to_polygon(O, P1)
    Q2 = np.array([2.0 * xm - Q1[0], Q1[1]])
    psi = math.atan2(Q1[1], Q1[0])  # polar angle of the contact on polygon 1
    ang = 2.0 * math.pi * np.arange(n) / n
    between = [a for a in ang if 1e-14 < a < psi - 1e-14]  # P1 vertices strictly below Q1
    ring = [np.array([R, 0.0]), np.array([2.0 * xm - R, 0.0])]
    for a in between:  # polygon 2, upward from the axis (mirror of polygon 1)
        ring.append(np.array([2.0 * xm - R * math.cos(a), R * math.sin(a)]))
    ring.append(Q2)
    ring.append(Q1)
    for a in reversed(between):  # polygon 1, downward to the axis
        ring.append(np.array([R * math.cos(a), R * math.sin(a)]))
    a1 = math.atan2(Q1[1] - y0, Q1[0] - xm)
    a2 = math.atan2(Q2[1] - y0, Q2[0] - xm)
    sweep = (a2 - a1) % (2.0 * math.pi)  # anticlockwise from Q1 to Q2 through the bottom
    area = polygon_area(ring) - segment_area(r, sweep)
    # direct force: suction on the wetted chain (both menisci) + tension at the two contacts
    chord = 2.0 * Q1[1]  # |Q1 - Q1'|, Q1' the mirror of Q1 in the line of centres
    tx = (y0 - Q1[1]) / r  # x-part of the unit tangent at Q1 pointing along the arc
    return {
        "valid": y0 > r,
        "area": area,
        "y0": y0,
        "contact": Q1,
        "sweep": sweep,
        "force": 2.0 * Ts * y0 / r,
        "force_direct": Ts / r * chord + 2.0 * Ts * tx,
    }


def polygon_flat_pair_bridge(R, n, r, Ts=0.07275, iterations=200):
    """Bridge between two regular n-gons pressed flat to flat (an edge of each faces the other),
    theta = 0.

    Polygon 1: vertices R unit(pi/n + 2 pi k / n) about (0, 0), so edge 0 is the flat of length
    L = 2 R sin(pi/n) at x = a = R cos(pi/n); polygon 2: its mirror about (2a, 0). By symmetry
    the meniscus centre is (a, y0) with dist((a, y0), polygon 1) = r (bisection; the distance
    grows with y0). Cutting along the contact plane x = a: the two menisci pull with Ts each and
    the water between the flat's end and the meniscus with Sm over 2 (y0 - r - L/2), while the
    pressed flat itself is solid, not water:
        F_contact = 2 Ts + 2 Sm (y0 - r - L/2) = 2 Ts y0 / r - Sm L.
    With a film of water between the flats (a gap, however thin) the flat is wetted and
        F_film = 2 Ts y0 / r.
    Returns dict(y0, contact (closest point on polygon 1), flat (L), force_contact, force_film).
    """
    P1 = regular_polygon((0.0, 0.0), R, n, phase=math.pi / n)
    a = R * math.cos(math.pi / n)
    flat = 2.0 * R * math.sin(math.pi / n)
    lo, hi = 0.0, 4.0 * (R + r)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if distance_to_polygon(np.array([a, mid]), P1)[0] < r:
            lo = mid
        else:
            hi = mid
    y0 = 0.5 * (lo + hi)
    _, q = distance_to_polygon(np.array([a, y0]), P1)
    Sm = Ts / r
    return {"y0": y0, "contact": q, "flat": flat, "valid": y0 - r > 0.5 * flat,
            "force_contact": 2.0 * Ts * y0 / r - Sm * flat, "force_film": 2.0 * Ts * y0 / r}


def polygon_pore_inscribed_radius_2x2(R, n):
    """Central pore of four regular n-gons at (+-R, +-R): distance from the pore centre."""
    # direction 225 deg from the polygon at (R, R); the support distance of a regular n-gon
    best = math.inf
    P = regular_polygon((R, R), R, n)
    d, _ = distance_to_polygon(np.array([0.0, 0.0]), P)
    best = min(best, d)
    return best
