"""capnmm.pack: skeletons of specimens A and B (0.55 x 0.6 mm, porosity 21 %, d50 = 0.053 mm,
d60/d10 = 2.7 and 1.3) meet the targets of issue 5 (porosity within 1 percentage point, d50
within 5 %, d60/d10 within 10 %), have convex grains inside the box with no overlaps, are
reproducible from the seed, and bad input raises ValueError naming the field."""

import numpy as np
import pytest

import capnmm
from capnmm import pack

W, H, POROSITY, D50 = 0.55e-3, 0.6e-3, 0.21, 0.053e-3


def assert_valid(s):
    polys = [capnmm.ConvexPolygon(v, f"grain {i}") for i, v in enumerate(s.polygons)]  # convex
    for p, v in zip(polys, s.polygons):
        assert len(p) == len(v)                         # no collinear or repeated vertex
        assert v[:, 0].min() >= 0 and v[:, 1].min() >= 0
        assert v[:, 0].max() <= s.width and v[:, 1].max() <= s.height
    for i in range(len(polys)):
        for j in range(i + 1, len(polys)):
            assert capnmm.intersectionArea(polys[i], polys[j]) == 0, (i, j)
    areas = sum(p.area for p in polys)
    assert s.porosity == pytest.approx(1 - areas / (s.width * s.height), abs=1e-12)


@pytest.mark.parametrize("name, cu", [("A", 2.7), ("B", 1.3)])
def test_specimen_meets_porosity_and_grading_targets(name, cu):
    s = pack.generate(W, H, POROSITY, d50=D50, cu=cu, seed=3)
    assert abs(s.porosity - POROSITY) <= 0.01
    assert abs(s.d50 / D50 - 1) <= 0.05
    assert abs(s.cu / cu - 1) <= 0.10
    assert s.count == len(s.sizes) == len(s.polygons)
    assert_valid(s)
    # The reported sizes are those of the polygons, and the reported d50 follows from them.
    assert np.allclose(pack.grain_sizes(s.polygons), s.sizes, rtol=1e-9)
    assert pack.size_at_passing(s.polygons, 0.5) == pytest.approx(s.d50, rel=1e-12)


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
    assert not np.array_equal(a.polygons[0], c.polygons[0])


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
    (dict(width=0.1e-3), "width, height"),
])
def test_bad_input_names_the_field(kwargs, field):
    args = dict(width=W, height=H, porosity=POROSITY, d50=D50, cu=2.7)
    args.update(kwargs)
    with pytest.raises(ValueError, match=f"^{field}:"):
        pack.generate(**args)
