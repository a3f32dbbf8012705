# SPDX-License-Identifier: MIT
# yade_capillary_theory.py: closed forms behind scripts/compare_yade_capillary.py, the 2D disk
# bridge (per unit thickness) and the 3D toroidal (Fisher) sphere bridge, and the normalisation
# that puts them on one plot. Derivations: doc/yade_capillary.md, section "Normalisation".
"""Two equal grains of radius R touching at the origin on the x axis, contact angle 0, surface
tension Ts, matric suction Sm > 0 (water pressure below the air's).

2D (disks, per unit thickness): the meniscus is a circular arc of radius r = Ts / Sm tangent to
both disks; with the half-filling angle a (cos a = R / (R + r)) the centre of the arc sits at
height y_c = R tan a and the neck cut gives F = 2 Ts y_c / r [N/m].

3D (spheres): the toroidal approximation replaces the meridian by a circle of radius r1 tangent
to both spheres at the filling angle psi, r1 = R (sec psi - 1), whose centre is at height
y_c = R tan psi; the neck radius is r2 = y_c - r1. The Laplace pressure is Ts (1/r1 - 1/r2)
(one curvature per principal direction, evaluated at the neck), the force at the neck is
F = pi r2^2 Sm + 2 pi r2 Ts [N], and the volume is that of the solid of revolution under the arc
minus the two spherical caps.

Characteristic forces (the leading order of each as the bridge vanishes): the wetted chord or
disk at contact has half-width sqrt(2 R r) (r the meniscus radius, both dimensions), so
Sm x (wetted neck) is
    3D: pi (2 R r) Ts / r = 2 pi R Ts        (independent of the suction)
    2D: 2 sqrt(2 R r) Ts / r = 2 sqrt(2 Ts R Sm)   [N/m]   (grows as sqrt(Sm))
Forces are shown divided by these; separations by R; suctions as Sm R / Ts.
"""

import math

import numpy as np

_GL_X, _GL_W = np.polynomial.legendre.leggauss(64)


def force_scale_3d(R, Ts):
    """2 pi R Ts: the contact force of a vanishing sphere bridge [N]."""
    return 2.0 * math.pi * R * Ts


def force_scale_2d(R, Ts, suction):
    """2 sqrt(2 Ts R Sm): the contact force of a vanishing disk bridge [N/m]."""
    return 2.0 * math.sqrt(2.0 * Ts * R * suction)


def disk_contact(R, Ts, suction):
    """Touching disks at suction Sm: dict(radius r, alpha, force 2 Ts R tan(a) / r [N/m],
    area of the whole bridge (both sides of the line of centres) [m^2])."""
    r = Ts / suction
    a = math.acos(R / (R + r))
    s = 1.0 / math.cos(a) - 1.0
    half = R * R * (math.tan(a) - a - s * s * (0.5 * math.pi - a))  # one side (doc §1)
    return dict(radius=r, alpha=a, force=2.0 * Ts * R * math.tan(a) / r, area=2.0 * half)


def toroid(R, Ts, psi):
    """Toroidal bridge between touching spheres at filling angle psi [rad]: dict(r1, r2, suction
    Ts (1/r1 - 1/r2) [Pa], force pi r2^2 Sm + 2 pi r2 Ts [N], volume [m^3])."""
    r1 = R * (1.0 / math.cos(psi) - 1.0)
    yc = R * math.tan(psi)
    r2 = yc - r1
    suction = Ts * (1.0 / r1 - 1.0 / r2)
    h = R * (1.0 - math.cos(psi))  # cap height = axial extent of one half of the bridge
    x = 0.5 * h * (_GL_X - 1.0)    # Gauss-Legendre nodes on [-h, 0]
    y = yc - np.sqrt(r1 * r1 - x * x)
    half = math.pi * 0.5 * h * float(_GL_W @ (y * y)) - math.pi * h * h * (3.0 * R - h) / 3.0
    return dict(psi=psi, r1=r1, r2=r2, suction=suction,
                force=math.pi * r2 * r2 * suction + 2.0 * math.pi * r2 * Ts, volume=2.0 * half)


def toroid_at_suction(R, Ts, suction):
    """The toroidal bridge whose Laplace pressure is `suction` [Pa] (bisection on psi; the
    pressure falls monotonically from +inf as psi grows from 0)."""
    if not suction > 0:
        raise ValueError(f"suction must be > 0 Pa, got {suction!r}")
    lo, hi = 1e-6, 1.2
    if toroid(R, Ts, hi)["suction"] > suction:
        raise ValueError(f"suction {suction!r} Pa is below the toroid's range at psi = {hi} rad")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if toroid(R, Ts, mid)["suction"] > suction else (lo, mid)
    return toroid(R, Ts, 0.5 * (lo + hi))
