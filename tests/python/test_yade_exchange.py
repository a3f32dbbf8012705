# SPDX-License-Identifier: MIT
"""Packings between YADE and capnmm (capnmm.yade_exchange): disks -> regular n-gons by the
documented size rules (closed-form areas, centres kept, no overlaps), input errors, and in real
YADE (no mocks; skipped where YADE is absent): a yade.pack 2D cloud -> capnmm grains, and a
capnmm specimen -> Polyhedra prisms that settle under YADE's gravity onto Polyhedra walls."""

import itertools
import math
import pathlib

import numpy as np
import pytest

from yade_support import needs_yade, yade_result

import capnmm
from capnmm import yade_exchange as yx

HERE = pathlib.Path(__file__).resolve().parent
SCRIPT = HERE / "yade_scripts" / "capnmm_exchange.py"


def random_disks(count, seed, touching=True):
    """Non-overlapping disks by rejection, with a few exactly touching pairs appended."""
    rng = np.random.default_rng(seed)
    disks = []
    while len(disks) < count:
        c, r = rng.uniform(0, 10e-3, 2), rng.uniform(0.2e-3, 0.6e-3)
        if all(np.linalg.norm(c - c2) > r + r2 for c2, r2 in disks):
            disks.append((c, r))
    if touching:
        for k in range(3):
            c, r = disks[k]
            r2 = 0.5 * r
            c2 = c + (r + r2) * np.array([math.cos(k), math.sin(k)])
            if all(np.linalg.norm(c2 - c3) > r2 + r3 for j, (c3, r3) in enumerate(disks)
                   if j != k):
                disks.append((c2, r2))
    return [(tuple(c), r) for c, r in disks]


def ngon_area(n, r):
    return n * r * r * math.sin(2 * math.pi / n) / 2


@pytest.mark.parametrize("n", [5, 12, 17])
def test_inscribed_ngons_have_the_closed_form_area_and_the_disks_centres(n):
    disks = random_disks(40, seed=n)
    polygons = yx.disk_polygons(disks, n=n, rotation=0.3)
    assert len(polygons) == len(disks)
    for p, (c, r) in zip(polygons, disks):
        shape = capnmm.ConvexPolygon(p, "p")
        assert len(p) == n
        assert shape.area == pytest.approx(ngon_area(n, r), rel=1e-12)
        assert shape.area == pytest.approx(yx.area_ratio(n) * math.pi * r * r, rel=1e-12)
        np.testing.assert_allclose(shape.centroid, c, rtol=0, atol=1e-12 * r)
        np.testing.assert_allclose(np.linalg.norm(p - c, axis=1), r, rtol=1e-12)
        assert math.atan2(*(p[0] - c)[::-1]) == pytest.approx(0.3, abs=1e-12)


def test_area_rule_keeps_each_disks_area():
    disks = [((0.0, 0.0), 1e-3), ((3e-3, 0.0), 0.5e-3), ((0.0, 4e-3), 2e-3)]
    for p, (c, r) in zip(yx.disk_polygons(disks, n=12, size="area"), disks):
        assert capnmm.ConvexPolygon(p, "p").area == pytest.approx(math.pi * r * r, rel=1e-12)


def test_inscribed_polygons_never_overlap_even_where_disks_touch():
    disks = random_disks(60, seed=7)
    assert len(disks) > 60                                 # the touching pairs are there
    polygons = [capnmm.ConvexPolygon(p, "p") for p in yx.disk_polygons(disks, n=7, rotation=1)]
    for a, b in itertools.combinations(polygons, 2):
        assert capnmm.intersectionArea(a, b) <= 1e-15 * a.area
    # Equal-area polygons of touching disks do overlap: refused, naming the pair.
    with pytest.raises(ValueError, match=r"size: 'area' makes the polygons of spheres"):
        yx.disk_polygons(disks, n=7, size="area", rotation=1)


def test_grains_carry_mass_per_unit_thickness_and_the_default_spacing():
    disks = [((0.0, 0.0), 1e-3), ((3e-3, 0.0), 0.5e-3)]
    mat = capnmm.GrainMat(density=2000.0)
    grains = yx.grains_from_spheres(disks, n=12, material=mat)
    for g, (c, r) in zip(grains, disks):
        assert g.mass == pytest.approx(2000.0 * ngon_area(12, r), rel=1e-9)   # kg/m
        # Default spacing 2 r / 3 is the same cover, scaled, whatever the radius.
        same = capnmm.Grain(g.vertices, material=mat, spacing=2 * r / 3)
        assert (g.patchCount, g.elementCount) == (same.patchCount, same.elementCount)
    assert grains[0].patchCount == grains[1].patchCount
    fine = yx.grains_from_spheres(disks[:1], n=12, spacing=0.25e-3)[0]
    assert fine.patchCount > grains[0].patchCount


def test_near_pairs_matches_brute_force():
    rng = np.random.default_rng(1)
    centres = rng.uniform(0, 1, (200, 2))
    reach = rng.uniform(0.01, 0.06, 200)
    fast = {(i, j) for i, j, _ in yx.near_pairs(centres, reach)}
    slow = {(i, j) for i, j in itertools.combinations(range(200), 2)
            if np.linalg.norm(centres[i] - centres[j]) < reach[i] + reach[j]}
    assert fast == slow and len(slow) > 50


@pytest.mark.parametrize("spheres, kw, message", [
    ([((0, 0), 1.0), ((1.5, 0), 1.0)], {}, r"spheres\[0\], spheres\[1\]: overlap by 0.5 m"),
    ([((0, 0, 1e-3), 1.0)], {}, r"spheres\[0\]\.z: must be 0"),
    ([((0, 0), -1.0)], {}, r"spheres\[0\]\.radius: must be > 0"),
    ([((0, float("nan")), 1.0)], {}, r"spheres\[0\]\.y: must be a finite number"),
    ([], {}, r"spheres: no sphere found"),
    (["ab"], {}, r"spheres\[0\]: must be a \(centre, radius\) pair"),
    ([((0, 0), 1.0)], {"n": 2}, r"n: must be an integer >= 3"),
    ([((0, 0), 1.0)], {"size": "feret"}, r"size: must be one of"),
    ([((0, 0), 1.0)], {"rotation": [0.0, 1.0]}, r"rotation: must be one number or one per"),
])
def test_bad_packings_are_refused_by_name(spheres, kw, message):
    with pytest.raises(ValueError, match=message):
        yx.disk_polygons(spheres, **kw)


def test_bad_grain_arguments_are_refused_by_name():
    with pytest.raises(ValueError, match=r"material: must be a GrainMat"):
        yx.grains_from_spheres([((0, 0), 1.0)], material="sand")
    with pytest.raises(ValueError, match=r"spacing: must be > 0"):
        yx.grains_from_spheres([((0, 0), 1.0)], spacing=0.0)


SQUARE = [(0, 0), (1e-3, 0), (1e-3, 1e-3), (0, 1e-3)]


@pytest.mark.parametrize("kw, message", [
    (dict(specimen=[SQUARE], thickness=0.0), r"thickness: must be > 0"),
    (dict(specimen=[SQUARE], thickness=1e-3, walls="plane"), r"walls: must be 'polyhedra'"),
    (dict(specimen=[], thickness=1e-3), r"specimen: has no grain polygon"),
    (dict(specimen=[[(0, 0), (1, 0)]], thickness=1e-3), r"specimen\[0\]: needs at least 3"),
    (dict(specimen=[SQUARE], thickness=1e-3, box=((0, 0), (0, 1))), r"box: must be"),
    (dict(specimen=[SQUARE], thickness=1e-3, box=((0, 0), (1, 1)), wallThickness=-1.0),
     r"wallThickness: must be > 0"),
    (dict(specimen=[SQUARE], thickness=1e-3, material="sand"), r"material: must be a capnmm"),
])
def test_bad_specimens_are_refused_by_name_before_yade_is_needed(kw, message):
    with pytest.raises(ValueError, match=message):
        yx.to_yade(**kw)


@pytest.fixture(scope="module")
def yade_run(tmp_path_factory):
    return yade_result(SCRIPT, cwd=tmp_path_factory.mktemp("exchange"))


@needs_yade
def test_yade_sphere_pack_becomes_capnmm_grains(yade_run):
    r = yade_run["spheres"]
    spheres = r["spheres"]
    assert len(spheres) > 20
    assert r["yadeBodies"] == len(spheres) + 1                 # the Box wall was skipped
    assert r["bodyVertices"] == r["packVertices"]               # O.bodies route == SpherePack
    for (c, rad), v, m, patches in zip(spheres, r["packVertices"], r["packMasses"],
                                       r["packPatches"]):
        assert c[2] == 0.0
        shape = capnmm.ConvexPolygon(v, "v")
        assert shape.area == pytest.approx(ngon_area(12, rad), rel=1e-12)
        np.testing.assert_allclose(shape.centroid, c[:2], rtol=0, atol=1e-12 * rad)
        assert m == pytest.approx(r["density"] * ngon_area(12, rad), rel=1e-9)
        assert patches == 20                                   # spacing 2r/3, n = 12
    polygons = [capnmm.ConvexPolygon(v, "v") for v in r["packVertices"]]
    for a, b in itertools.combinations(polygons, 2):
        assert capnmm.intersectionArea(a, b) == 0.0
    assert "spheres[0].z: must be 0" in r["refused3d"]


@needs_yade
def test_capnmm_specimen_becomes_yade_prisms_that_settle_into_contact(yade_run):
    r = yade_run["specimen"]
    t, rho = r["thickness"], r["mat"]["density"]
    assert len(r["ids"]["grains"]) == r["count"] and len(r["ids"]["walls"]) == 4
    assert r["blocked"] == ["zXY"] and all(r["dynamic"])
    assert r["mat"] == pytest.approx(dict(young=1e8, poisson=0.25, density=2650.0,
                                          frictionAngle=math.radians(30)), rel=1e-15)
    for p, vol, m, pos in zip(r["polygons"], r["volumes"], r["masses"], r["positions"]):
        shape = capnmm.ConvexPolygon(p, "p")
        assert vol == pytest.approx(shape.area * t, rel=1e-9)
        assert m == pytest.approx(rho * shape.area * t, rel=1e-9)
        np.testing.assert_allclose(pos[:2], shape.centroid, rtol=0, atol=1e-9 * r["width"])
        assert abs(pos[2]) < 1e-12 * t
    assert r["wallShapes"] == ["Polyhedra"] * 4 and r["wallBlocked"] == ["xyzXYZ"] * 4
    # After settling (damped, then 200 undamped steps): grain-grain and grain-wall contacts
    # with positive overlap volume, none through the floor, nearly at rest. Over the undamped
    # window the grains' momentum balance is exact (leapfrog: P gains dt x net force each
    # step; contact forces act and react): mean wall reaction = weight + dP / window; and the
    # walls carry the weight (YADE's gravity on masses rho A t) within 5 %.
    assert r["contacts"]["grainGrain"] > r["count"] / 2 and r["contacts"]["grainWall"] > 2
    assert r["lowest"] > -0.01 * r["width"]
    # blockedDOFs 'zXY' kept every prism in its slice: no tilt, no drift in z.
    assert r["zExtent"] == pytest.approx([-t / 2, t / 2], rel=1e-9)
    assert r["zCentres"] < 1e-12 * t
    assert r["kinetic"] < 1e-3 * r["weight"] * r["height"]
    assert -r["wallsForceY"] == pytest.approx(r["weight"] + r["momentumGain"] / r["window"],
                                              rel=1e-9)
    assert -r["wallsForceY"] == pytest.approx(r["weight"], rel=0.05)
    assert r["weight"] == pytest.approx(r["g"] * rho * t * sum(
        capnmm.ConvexPolygon(p, "p").area for p in r["polygons"]), rel=1e-9)
    # walls='box': YADE Box bodies, each a box of the wall's extent and half thickness t/2.
    assert r["boxWallShapes"] == ["Box"] * 4
    for ext in r["boxWallExtents"]:
        assert ext[2] == pytest.approx(t / 2, rel=1e-12)
