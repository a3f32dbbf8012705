# SPDX-License-Identifier: MIT
"""Soil skeletons: random convex polygon grains with a target grading, packed into a box to a
target porosity.

    from capnmm import pack
    s = pack.generate(0.55e-3, 0.6e-3, porosity=0.21, d50=0.053e-3, cu=2.7, seed=1)
    print(s.count, s.porosity, s.d50, s.cu)
    O.bodies.append([Polygon(v) for v in s.polygons])

Grain size d is the area-equivalent diameter sqrt(4 A / pi) by default, or a caliper (Feret)
width with generate(..., size="feret_max" | "feret_min"); "passing" is the fraction of the solid
mass (area, in 2D) in grains no larger than d. Method and limits: doc/skeleton.md.
"""

import numbers

import numpy as np

from . import _capnmm
from . import _checks

SIZES = ("area", "feret_max", "feret_min")  # grain-size measures of generate(size=...)


class Skeleton:
    """A generated skeleton (returned by generate()).

    polygons: list of (N, 2) arrays, convex, anticlockwise [m], inside [0, width] x [0, height].
    sizes: (count,) grain sizes [m] in the measure `size` ("area": sqrt(4A/pi), "feret_max",
    "feret_min": largest, smallest caliper width). areas: (count,) grain areas [m^2].
    porosity: achieved 1 - solid area / box area. d10, d50, d60 [m] and cu = d60 / d10: achieved,
    from the grains (grading() convention; mass = area) in that measure. passes: generations run
    to meet the grading in that measure (1 for "area").
    target: the GrainSizeDistribution aimed at. cellAreaError: max relative error of the
    power-diagram cell areas (the fit behind the sizes). seed, cut, size: as given to generate().
    contacts: touching pairs, a list of (i, j, length [m]) with i < j (grains i and j share a
    segment of that length on the power-cell edge between them; none with cut="shrink"). Contacts
    with the box walls are not listed.
    coordination: mean contacts per grain, 2 len(contacts) / count.
    """

    def __init__(self, core, target, width, height, seed, cut, size):
        self.polygons = [np.asarray(g) for g in core.grains]
        for g in self.polygons:
            g.setflags(write=False)
        self.sizes = np.asarray(core.sizes)
        self.sizes.setflags(write=False)
        self.areas = np.array([_capnmm.signedArea(g) for g in self.polygons])
        self.areas.setflags(write=False)
        self.passes = core.passes
        self.porosity = core.porosity
        self.d10, self.d50, self.d60 = core.d10, core.d50, core.d60
        self.cu = core.d60 / core.d10
        self.cellAreaError = core.cellAreaError
        self.contacts = core.contacts
        self.target = target
        self.width, self.height, self.seed, self.cut, self.size = width, height, seed, cut, size

    @property
    def count(self):
        """Number of grains."""
        return len(self.polygons)

    @property
    def coordination(self):
        """Mean number of contacts per grain."""
        return 2 * len(self.contacts) / self.count

    def grading(self):
        """(sizes ascending [m], mass fraction passing after each grain): see grading(); the
        mass is the grain area, whatever the size measure."""
        order = np.argsort(self.sizes, kind="stable")
        mass = np.cumsum(self.areas[order])
        return self.sizes[order], mass / mass[-1]

    def __repr__(self):
        return (f"Skeleton({self.count} grains, porosity={self.porosity:.4f}, "
                f"d50={self.d50:.4g} m, cu={self.cu:.3f}, coordination={self.coordination:.2f})")


def grain_sizes(polygons):
    """Area-equivalent diameters sqrt(4 A / pi) [m] of (N, 2) vertex arrays."""
    return np.array([np.sqrt(4 * abs(_capnmm.signedArea(p)) / np.pi) for p in polygons])


def _sizes_of(sizes_or_polygons):
    items = list(sizes_or_polygons)
    if not items:
        raise ValueError("sizes_or_polygons: needs at least one grain (got none)")
    if np.ndim(items[0]) == 2:
        return grain_sizes(items)
    sizes = np.asarray(items, dtype=float)
    if sizes.ndim != 1 or not np.all(np.isfinite(sizes) & (sizes > 0)):
        raise ValueError(f"sizes_or_polygons: sizes must be numbers > 0 "
                         f"(got {_checks._show(items)})")
    return sizes


def grading(sizes_or_polygons):
    """Grading of a set of grains: (d, passing), d ascending [m] and passing[k] the mass
    fraction of the grains no larger than d[k] (mass ~ d^2, 2D). Accepts sizes or polygons."""
    sizes = _sizes_of(sizes_or_polygons)
    d = np.sort(sizes)
    mass = np.cumsum(d * d)
    return d, mass / mass[-1]


def size_at_passing(sizes_or_polygons, p):
    """Size [m] at mass fraction passing p: grain k (by size) stands at the middle of its mass
    step and ln d is linear between those points (as Skeleton.d10/d50/d60)."""
    sizes = _sizes_of(sizes_or_polygons)
    p = _checks.number("p", p)
    if not 0 <= p <= 1:
        raise ValueError(f"p: must be in [0, 1] (got {p!r})")
    return _capnmm.sizeAtMassPassing([float(x) for x in sizes], p)


def target_grading(d50=None, cu=None, passing=None, truncation=2.0):
    """The GrainSizeDistribution: log-normal from d50 [m] and cu = d60/d10 (truncated at
    `truncation` standard deviations), or a tabulated curve passing=(sizes [m], fractions)."""
    if passing is not None:
        if d50 is not None or cu is not None:
            raise ValueError(f"passing: give either passing or d50 and cu, not both "
                             f"(got d50={d50!r}, cu={cu!r})")
        try:
            sizes, fractions = (np.asarray(x, dtype=float).ravel() for x in passing)
        except (TypeError, ValueError):
            raise ValueError("passing: must be a pair (sizes, fractions) of number sequences "
                             f"(got {_checks._show(passing)})") from None
        return _capnmm.GrainSizeDistribution.tabulated(sizes.tolist(), fractions.tolist())
    if d50 is None or cu is None:
        raise ValueError(f"d50, cu: both are needed without passing (got d50={d50!r}, cu={cu!r})")
    return _capnmm.GrainSizeDistribution.logNormal(_checks.positive("d50", d50),
                                                   _checks.number("cu", cu),
                                                   _checks.number("truncation", truncation))


def generate(width, height, porosity, d50=None, cu=None, passing=None, seed=0, relaxations=10,
             min_edge=0.1, truncation=2.0, cut="contact", max_contacts=4, size="area"):
    """A skeleton in the box [0, width] x [0, height] [m] at `porosity` (void fraction, in (0, 1)).

    Grading: d50 [m] and cu = d60/d10 > 1 (log-normal by mass, truncated at `truncation`
    standard deviations), or passing=(sizes [m], mass fractions passing, 0 to 1). The grain count
    follows from the grading and the solid area. seed: int >= 0; the same seed gives the same
    skeleton. relaxations: Lloyd steps (rounder, more regular grains).

    cut: how each power cell becomes its grain. "contact" (default): pairs of neighbours are
    chosen to touch, longest shared cell edge (over d) first, at most max_contacts (int in
    [1, 12]) per grain and leaving each grain a free edge; a grain keeps its contact edges and
    box edges where they are and moves its other edges inward by a common distance that gives
    its area.
    Touching grains share a segment of the cell edge (collinear, no gap); the pores are the
    channels along the moved edges, widest at the junctions. "shrink": the cell is scaled about
    its centroid (every neighbour pair is left a gap of ~0.1 d at 21 %).
    min_edge: "contact" puts back a moved edge that would be shorter than min_edge * d and gives
    up a chosen contact shorter than min_edge * d; "shrink" cuts off cell edges shorter than
    min_edge * d before scaling (d the area-equivalent diameter here, whatever `size`).

    size: the grain size the grading (d50, cu, passing) and the results (sizes, d10-d60, cu)
    refer to: "area" (default, sqrt(4A/pi)), "feret_max" (largest caliper width, the longest
    chord) or "feret_min" (smallest caliper width, the narrowest slot the grain passes). A
    caliper grading is met by regenerating (same seed) with a rescaled and stretched area grading
    until d50 and d60/d10 in that measure are within 0.5 % and 1 %, or 8 passes ran (the closest
    is returned; doc/skeleton.md). Bad input raises ValueError naming the field.
    """
    width = _checks.positive("width", width)
    height = _checks.positive("height", height)
    porosity = _checks.number("porosity", porosity)
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or not 0 <= seed < 2**64:
        raise ValueError(f"seed: must be an integer in [0, 2**64) (got {_checks._show(seed)})")
    if isinstance(relaxations, bool) or not isinstance(relaxations, numbers.Integral):
        raise ValueError(f"relaxations: must be an integer (got {_checks._show(relaxations)})")
    if not 0 <= relaxations <= 1000:
        raise ValueError(f"relaxations: must be in [0, 1000] (got {relaxations})")
    min_edge = _checks.number("min_edge", min_edge)
    if not 0 <= min_edge < 0.5:
        raise ValueError(f"min_edge: must be in [0, 0.5) (got {min_edge!r})")
    if not isinstance(cut, str) or cut not in ("contact", "shrink"):
        raise ValueError(f"cut: must be 'contact' or 'shrink' (got {_checks._show(cut)})")
    if isinstance(max_contacts, bool) or not isinstance(max_contacts, numbers.Integral):
        raise ValueError(f"max_contacts: must be an integer (got {_checks._show(max_contacts)})")
    if not 1 <= max_contacts <= 12:
        raise ValueError(f"max_contacts: must be in [1, 12] (got {max_contacts})")
    if not isinstance(size, str) or size not in SIZES:
        raise ValueError(f"size: must be 'area', 'feret_max' or 'feret_min' "
                         f"(got {_checks._show(size)})")
    target = target_grading(d50, cu, passing, truncation)
    core = _capnmm.generateSkeleton(target, width, height, porosity, int(seed), int(relaxations),
                                    min_edge, cut, int(max_contacts), size)
    return Skeleton(core, target, width, height, int(seed), cut, size)
