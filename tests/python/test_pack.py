# SPDX-License-Identifier: MIT
"""capnmm.pack: skeletons of specimens A and B (0.55 x 0.6 mm, porosity 21 %, d50 = 0.053 mm,
d60/d10 = 2.7 and 1.3) meet the targets of issue 5 (porosity within 1 percentage point, d50
within 5 %, d60/d10 within 10 %), have convex grains inside the box with no overlaps, are
reproducible from the seed, and bad input raises ValueError naming the field. With the default
cut="contact" neighbours touch along collinear segments with no gap (coordination number >= 2.6
for A, >= 3 for B); cut="shrink" leaves every pair a gap and no contacts. With size="feret_max"
or "feret_min" the grading targets are met in that caliper measure (recomputed here with numpy),
and feret_max gives more grains than the area-equivalent size."""

import numpy as np
import pytest

import capnmm
from capnmm import pack

W, H, POROSITY, D50 = 0.55e-3, 0.6e-3, 0.21, 0.053e-3
# Least mean contacts per grain (seeds 1-20 give 2.72-2.96 for A, 3.06-3.27 for B).
COORDINATION = {"A": 2.6, "B": 3.0}


def assert_valid(s):
    polys = [capnmm.ConvexPolygon(v, f"grain {i}") for i, v in enumerate(s.polygons)]  # convex
    for p, v in zip(polys, s.polygons):
        assert len(p) == len(v)                         # no collinear or repeated vertex
        assert v[:, 0].min() >= 0 and v[:, 1].min() >= 0
        assert v[:, 0].max() <= s.width and v[:, 1].max() <= s.height
    # Touching grains share a segment up to round-off: a sliver of intersection at most (up to
    # 2e-13 of the smaller grains of a caliper grading).
    for i in range(len(polys)):
        for j in range(i + 1, len(polys)):
            assert capnmm.intersectionArea(polys[i], polys[j]) <= 1e-12 * polys[i].area, (i, j)
    areas = sum(p.area for p in polys)
    assert s.porosity == pytest.approx(1 - areas / (s.width * s.height), abs=1e-12)


@pytest.mark.parametrize("name, cu", [("A", 2.7), ("B", 1.3)])
def test_specimen_meets_porosity_and_grading_targets(name, cu):
    s = pack.generate(W, H, POROSITY, d50=D50, cu=cu, seed=3)
    assert abs(s.porosity - POROSITY) <= 1e-9      # exact: every grain has its target area
    assert abs(s.d50 / D50 - 1) <= 0.05
    assert abs(s.cu / cu - 1) <= 0.10
    assert s.count == len(s.sizes) == len(s.polygons)
    assert_valid(s)
    # The reported sizes are those of the polygons, and the reported d50 follows from them.
    assert np.allclose(pack.grain_sizes(s.polygons), s.sizes, rtol=1e-9)
    assert pack.size_at_passing(s.polygons, 0.5) == pytest.approx(s.d50, rel=1e-12)


def touching_length(a, b, tol):
    """Longest segment on which an edge of a and an edge of b lie on one line (within tol) and
    face each other (opposite directions); 0 if none."""
    best = 0.0
    for k in range(len(a)):
        p, q = a[k], a[(k + 1) % len(a)]
        u = (q - p) / np.linalg.norm(q - p)
        for m in range(len(b)):
            r0, r1 = b[m], b[(m + 1) % len(b)]
            off = [abs(u[0] * (r - p)[1] - u[1] * (r - p)[0]) for r in (r0, r1)]
            if max(off) > tol or np.dot(r1 - r0, u) >= 0:
                continue
            t0, t1 = np.dot(r1 - p, u), np.dot(r0 - p, u)
            best = max(best, min(np.linalg.norm(q - p), t1) - max(0.0, t0))
    return best


def near_pairs(s, margin):
    """Pairs (i, j), i < j, whose bounding boxes come within margin [m]."""
    lo = np.array([v.min(axis=0) for v in s.polygons]) - margin
    hi = np.array([v.max(axis=0) for v in s.polygons]) + margin
    for i in range(s.count):
        for j in range(i + 1, s.count):
            if np.all(lo[i] <= hi[j]) and np.all(lo[j] <= hi[i]):
                yield i, j


@pytest.mark.parametrize("name, cu", [("A", 2.7), ("B", 1.3)])
def test_contact_cut_grains_touch_along_collinear_segments(name, cu):
    s = pack.generate(W, H, POROSITY, d50=D50, cu=cu, seed=3)
    assert s.cut == "contact"
    assert s.coordination >= COORDINATION[name]
    assert s.coordination == 2 * len(s.contacts) / s.count
    listed = {(i, j): length for i, j, length in s.contacts}
    assert len(listed) == len(s.contacts) and all(i < j for i, j in listed)
    # Every listed contact is a segment of that length on which both grains' edges lie (to
    # 1e-12 d) facing each other, i.e. with no gap; every such segment longer than 1e-9 d is
    # listed.
    for i, j in near_pairs(s, 1e-9 * D50):
        d = min(s.sizes[i], s.sizes[j])
        touching = touching_length(s.polygons[i], s.polygons[j], 1e-12 * d)
        if (i, j) in listed:
            assert touching == pytest.approx(listed[i, j], abs=1e-9 * d), (i, j)
            assert listed[i, j] >= 0.1 * d, (i, j)        # min_edge: no tiny contacts
        else:
            assert touching < 1e-9 * d, (i, j)


def test_shrink_cut_leaves_gaps_and_no_contacts():
    s = pack.generate(W, H, POROSITY, d50=D50, cu=2.7, seed=3, cut="shrink")
    assert s.contacts == [] and s.coordination == 0
    assert abs(s.porosity - POROSITY) <= 1e-9
    assert_valid(s)
    polys = [capnmm.ConvexPolygon(v, "grain") for v in s.polygons]
    gaps = [min(min(polys[j].signedDistance(v) for v in s.polygons[i]),
                min(polys[i].signedDistance(v) for v in s.polygons[j]))
            / min(s.sizes[i], s.sizes[j]) for i, j in near_pairs(s, 0.05 * D50)]
    assert len(gaps) > s.count and min(gaps) > 0.01


def test_tabulated_passing_curve_is_met():
    sizes, fractions = [0.02e-3, 0.04e-3, 0.06e-3, 0.09e-3], [0, 0.3, 0.8, 1]
    s = pack.generate(W, H, 0.3, passing=(sizes, fractions), seed=5)
    assert abs(s.porosity - 0.3) <= 0.01
    for p in (0.1, 0.5, 0.6):
        want = float(s.target.sizeAtPassing(p))
        assert abs(pack.size_at_passing(s.sizes, p) / want - 1) <= 0.05, p
    assert_valid(s)


def test_grading_is_a_mass_passing_curve():
    d, passing = pack.grading([2.0, 1.0, 1.0])
    assert list(d) == [1.0, 1.0, 2.0]
    assert np.allclose(passing, [1 / 6, 2 / 6, 1.0])


def test_grading_helpers_reject_bad_input():
    with pytest.raises(ValueError, match="^sizes_or_polygons:"):
        pack.grading([])
    with pytest.raises(ValueError, match="^sizes_or_polygons:"):
        pack.grading([1e-5, -1e-5])
    with pytest.raises(ValueError, match="^p:"):
        pack.size_at_passing([1e-5, 2e-5], 1.5)


def test_same_seed_same_skeleton_other_seed_another():
    a = pack.generate(W, H, POROSITY, d50=D50, cu=2.7, seed=11)
    b = pack.generate(W, H, POROSITY, d50=D50, cu=2.7, seed=11)
    c = pack.generate(W, H, POROSITY, d50=D50, cu=2.7, seed=12)
    assert a.count == b.count
    assert all(np.array_equal(p, q) for p, q in zip(a.polygons, b.polygons))
    assert a.contacts == b.contacts
    assert not np.array_equal(a.polygons[0], c.polygons[0])


def caliper_widths(v):
    """(largest, smallest) caliper width of the convex polygon v: the longest vertex distance,
    and the least over edges of the farthest vertex's distance from the edge's line."""
    largest = np.linalg.norm(v[:, None, :] - v[None, :, :], axis=2).max()
    edges = np.roll(v, -1, axis=0) - v
    rel = v[None, :, :] - v[:, None, :]                         # [edge, vertex, xy]
    heights = np.abs(edges[:, None, 0] * rel[..., 1] - edges[:, None, 1] * rel[..., 0])
    return largest, (heights.max(axis=1) / np.linalg.norm(edges, axis=1)).min()


def mass_passing_size(sizes, masses, p):
    """Size at mass fraction passing p: grain k (by size) at the middle of its mass step, ln d
    linear between those points."""
    order = np.argsort(sizes, kind="stable")
    d, m = np.asarray(sizes)[order], np.asarray(masses)[order]
    mid = (np.cumsum(m) - 0.5 * m) / m.sum()
    return float(np.exp(np.interp(p, mid, np.log(d))))


@pytest.mark.parametrize("size", ["feret_max", "feret_min"])
@pytest.mark.parametrize("name, cu", [("A", 2.7), ("B", 1.3)])
def test_caliper_size_grading_is_met_in_its_measure(name, cu, size):
    s = pack.generate(W, H, POROSITY, d50=D50, cu=cu, seed=3, size=size)
    assert s.size == size and 1 <= s.passes <= 8
    assert abs(s.porosity - POROSITY) <= 0.01
    assert_valid(s)
    widths = np.array([caliper_widths(v) for v in s.polygons])
    sizes = widths[:, 0] if size == "feret_max" else widths[:, 1]
    assert np.allclose(s.sizes, sizes, rtol=1e-9)
    areas = np.array([0.5 * abs(np.dot(v[:, 0], np.roll(v[:, 1], -1))
                                - np.dot(v[:, 1], np.roll(v[:, 0], -1))) for v in s.polygons])
    d10, d50, d60 = (mass_passing_size(sizes, areas, p) for p in (0.1, 0.5, 0.6))
    assert d50 == pytest.approx(s.d50, rel=1e-9) and d60 / d10 == pytest.approx(s.cu, rel=1e-9)
    assert abs(d50 / D50 - 1) <= 0.05
    assert abs(d60 / d10 / cu - 1) <= 0.10


@pytest.mark.parametrize("name, cu", [("A", 2.7), ("B", 1.3)])
def test_feret_max_gives_more_grains_than_area(name, cu):
    # Isodiametric inequality: a grain of largest caliper width D has area <= pi D^2 / 4, so its
    # D exceeds its area-equivalent diameter; the same d50 in D means smaller, more grains.
    by_area = pack.generate(W, H, POROSITY, d50=D50, cu=cu, seed=3)
    by_feret = pack.generate(W, H, POROSITY, d50=D50, cu=cu, seed=3, size="feret_max")
    assert by_feret.count > by_area.count


def test_caliper_size_skeleton_is_reproducible():
    a = pack.generate(W, H, POROSITY, d50=D50, cu=1.3, seed=11, size="feret_max")
    b = pack.generate(W, H, POROSITY, d50=D50, cu=1.3, seed=11, size="feret_max")
    assert a.count == b.count and a.d50 == b.d50 and a.contacts == b.contacts
    assert all(np.array_equal(p, q) for p, q in zip(a.polygons, b.polygons))


def test_bad_size_names_the_field_and_value():
    with pytest.raises(ValueError, match="^size: .*'feret'"):
        pack.generate(W, H, POROSITY, d50=D50, cu=2.7, size="feret")


@pytest.mark.parametrize("kwargs, field", [
    (dict(porosity=1.5), "porosity"),
    (dict(porosity="0.2"), "porosity"),
    (dict(width=-1.0), "width"),
    (dict(d50=0.0), "d50"),
    (dict(cu=0.8), "cu"),
    (dict(cu=None), "d50, cu"),
    (dict(passing=([1e-5, 2e-5], [0, 1])), "passing"),
    (dict(d50=None, cu=None, passing=([2e-5, 1e-5], [0, 1])), "passing"),
    (dict(d50=None, cu=None, passing=([1e-5, 2e-5], [0, 0.5])), "passing"),
    (dict(seed=-1), "seed"),
    (dict(seed=1.5), "seed"),
    (dict(min_edge=0.6), "min_edge"),
    (dict(relaxations=-2), "relaxations"),
    (dict(cut="round"), "cut"),
    (dict(max_contacts=0), "max_contacts"),
    (dict(max_contacts=2.5), "max_contacts"),
    (dict(size="sieve"), "size"),
    (dict(size=None), "size"),
    (dict(width=0.1e-3), "width, height"),
])
def test_bad_input_names_the_field(kwargs, field):
    args = dict(width=W, height=H, porosity=POROSITY, d50=D50, cu=2.7)
    args.update(kwargs)
    with pytest.raises(ValueError, match=f"^{field}:"):
        pack.generate(**args)
