# SPDX-License-Identifier: MIT
# case2_reference.py: closed-form references for Case 2 (the ideal direct shear model), shared by
# scripts/case2_direct_shear.py and its tests. Derivations: doc/derivations.md §1 and §5a.
"""Suction-induced shear strength of the ideal direct shear model, from first principles.

Four columns of touching grains cross the shear plane; each crossing contact holds one bridge
that presses the two grains together with its force F. Without external load the shear plane
carries the normal force n F (n = 4) on its length A, and sliding on it needs
    tau_cap = (n F / A) tan(phi).
Three forces F (per unit thickness, theta = 0):
  - touching disks of radius R (derived): F = 2 Ts (R + r) sin(alpha) / r, cos(alpha) = R/(R+r);
  - the seed's Eq. (14): F = 2 Ts (sin(alpha) / (sec(alpha) - 1) + 1), which takes the whole
    surface tension along the line of centres (too large by 2 Ts (1 - sin alpha));
  - regular 36-gons pressed flat to flat, the model actually simulated (derived, exact
    geometry): F = 2 Ts y0 / r - Sm L, the meniscus centre height y0 from the polygon and the
    pressed flat L = 2 R sin(5 deg) being solid, not water.
All functions take SI values and return SI values (tau in Pa).
"""

import math

import numpy as np

from case1_reference import ref

R = 1e-5  # grain radius [m] (0.01 mm; the 36-gons' circumradius)
N_SIDES = 36
TS = 0.07275  # surface tension [N/m]
N_CROSSING = 4  # bridges across the shear plane
FRICTION = math.radians(25.0)  # grain-grain friction angle phi


def inradius(R=R, n=N_SIDES):
    """Centre-to-flat distance of the regular n-gon, R cos(pi/n): half the grain pitch [m]."""
    return R * math.cos(math.pi / n)


def plane_length(R=R, n=N_SIDES):
    """Shear plane length A = 4 grain pitches (the inner width of the box) [m]."""
    return 8.0 * inradius(R, n)


def disk_force(r, R=R):
    """Bridge force between touching disks, 2 Ts (R + r) sin(alpha) / r [N/m]."""
    return ref.touching_disks_force(R, ref.touching_disks_alpha(R, r), Ts=TS)


def published_force(r, R=R):
    """The seed's Eq. (14) force, 2 Ts (sin a / (sec a - 1) + 1) [N/m]."""
    return ref.published_touching_disks_force(ref.touching_disks_alpha(R, r), Ts=TS)


def polygon_force(r, R=R, n=N_SIDES):
    """Bridge force between regular n-gons pressed flat to flat, 2 Ts y0 / r - Sm L [N/m]."""
    return ref.polygon_flat_pair_bridge(R, n, r, Ts=TS)["force_contact"]


def tau(force, R=R, n=N_SIDES, friction=FRICTION):
    """tau_cap = N_CROSSING force tan(phi) / A [Pa] for a bridge force [N/m]."""
    return N_CROSSING * force * math.tan(friction) / plane_length(R, n)


def tau_disk(r, R=R):
    """Derived tau_cap of touching disks (shear plane 8 R) [Pa]."""
    return N_CROSSING * disk_force(r, R) * math.tan(FRICTION) / (8.0 * R)


def tau_published(r, R=R):
    """The seed's Eq. (14) (shear plane 8 R) [Pa]."""
    return N_CROSSING * published_force(r, R) * math.tan(FRICTION) / (8.0 * R)


def tau_polygon(r, R=R, n=N_SIDES):
    """Derived tau_cap of the simulated 36-gons (shear plane 8 R cos 5 deg) [Pa]."""
    return tau(polygon_force(r, R, n), R, n)


def fusion_radius(R=R, n=N_SIDES):
    """Largest pendular radius: the four menisci of a square pore of flat-pressed n-gons meet
    when the air disk no longer fits, r = distance from the pore centre to a grain [m]."""
    a = inradius(R, n)
    d, _ = ref.distance_to_polygon(np.array([a, a]),
                                   ref.regular_polygon((0.0, 0.0), R, n, phase=math.pi / n))
    return d


def wall_radius(R=R, n=N_SIDES):
    """Largest radius at which the outer menisci of the grains along a box wall stay clear of
    it: the meniscus centre sits y0 from the contact, the wall a = R cos(pi/n) from it, so the
    arc reaches the wall when y0(r) + r = a (bisection) [m]."""
    a = inradius(R, n)
    lo, hi = 0.01 * R, fusion_radius(R, n)
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if ref.polygon_flat_pair_bridge(R, n, mid, Ts=TS)["y0"] + mid < a:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
