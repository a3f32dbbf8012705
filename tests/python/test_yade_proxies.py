# SPDX-License-Identifier: MIT
"""capnmm bodies as YADE proxy prisms (capnmm.yade_proxies), in real YADE (no mocks): proxies
never collide, keep their ids when refreshed, and what yade.export writes (VTK and text) is
each body's current, deformed boundary extruded over the slice thickness. Skipped where YADE
is not installed. One YADE run (tests/python/yade_scripts/capnmm_proxies.py)."""

import itertools
import pathlib

import numpy as np
import pytest

from yade_support import needs_yade, yade_result

HERE = pathlib.Path(__file__).resolve().parent
SCRIPT = HERE / "yade_scripts" / "capnmm_proxies.py"
A = 1e-3          # the script's grain side [m]
PROXY_MASK = 1 << 15



@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("proxies")
    return yade_result(SCRIPT, out, cwd=out), out


def prism(polygon, t):
    p = np.asarray(polygon, dtype=float)
    return np.vstack([np.column_stack((p, np.full(len(p), z))) for z in (-t / 2, t / 2)])


def shoelace(polygon):
    x, y = np.asarray(polygon, dtype=float).T
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def convex_volume(points, faces):
    """Volume of a convex polyhedron from its faces (vertex index lists, any orientation):
    fan triangles, each with the vertex mean as apex."""
    p = np.asarray(points, dtype=float)
    c = p.mean(axis=0)
    tris = [(f[0], f[k], f[k + 1]) for f in faces for k in range(1, len(f) - 1)]
    a, b, d = (p[[t[k] for t in tris]] - c for k in range(3))
    return float(np.abs(np.einsum("ij,ij->i", a, np.cross(b, d))).sum() / 6.0)


def assert_same_points(written, expected, tol, what):
    """Every expected point has a written one within tol, one to one."""
    assert len(written) == len(expected), what
    d = np.linalg.norm(written[:, None, :] - expected[None, :, :], axis=2)
    assert np.all(d.min(axis=0) < tol) and np.all(d.min(axis=1) < tol), \
        f"{what}: worst {max(d.min(axis=0).max(), d.min(axis=1).max()):.3g} m"


def read_legacy_vtk(path):
    """(points (N, 3), triangles (M, 3)) of yade.export's ASCII POLYDATA file."""
    words = pathlib.Path(path).read_text().split()
    i = words.index("POINTS")
    n = int(words[i + 1])
    points = np.array(words[i + 3:i + 3 + 3 * n], dtype=float).reshape(n, 3)
    j = words.index("POLYGONS")
    m = int(words[j + 1])
    cells = np.array(words[j + 3:j + 3 + 4 * m], dtype=int).reshape(m, 4)
    assert np.all(cells[:, 0] == 3)
    return points, cells[:, 1:]


def read_text_polyhedra(path):
    """{id: (points (N, 3), faces)} of yade.export.textPolyhedra's file."""
    rows = [l.split() for l in pathlib.Path(path).read_text().splitlines()
            if l.strip() and not l.startswith("#")]
    out, k = {}, 0
    while k < len(rows):
        bid, nv, nf = map(int, rows[k][:3])
        pts = np.array(rows[k + 1:k + 1 + nv], dtype=float)
        faces = [list(map(int, r)) for r in rows[k + 1 + nv:k + 1 + nv + nf]]
        out[bid] = (pts, faces)
        k += 1 + nv + nf
    return out


@needs_yade
def test_proxies_never_collide_and_the_control_does(run):
    r = run[0]["falls"]
    assert r["proxyBounded"] is False and r["proxyDynamic"] is False
    assert r["proxyMask"] == PROXY_MASK
    free, everyBit, control = r["spheres"]
    assert free["mask"] == 1 and everyBit["mask"] == -1 and control["mask"] == 1
    # Through the proxy: no contact ever, and YADE's leapfrog free fall from rest exactly,
    # y = y0 - g dt^2 n (n + 1) / 2, past the floor's bottom.
    n, dt, g = r["steps"], r["dt"], r["g"]
    for s in (free, everyBit):
        assert s["stepsTouching"] == 0
        assert s["y"] == pytest.approx(r["y0"] - 0.5 * g * dt * dt * n * (n + 1), rel=1e-9)
        assert s["y"] < r["floorBottom"] - r["radius"]
    # The same prism as a plain fixed Polyhedra with YADE's default mask stops the sphere.
    assert control["stepsTouching"] > 0
    assert control["y"] > r["controlTop"]


@needs_yade
def test_yade_export_writes_the_current_deformed_grains(run):
    r, out = run[0]["record"], run[1]
    t = r["thickness"]
    # One capnmm step per YADE step; refreshing replaced shapes, never bodies.
    assert r["capnmmIter"] == r["yadeIter"] == 601
    assert r["ids"] == r["idsAfter"] and r["yadeBodies"] == len(r["ids"])
    assert set(r["proxyMasks"]) == {PROXY_MASK}
    snaps = r["snaps"]
    assert sorted(map(int, snaps)) == [0, 200, 400, 600] and r["refreshes"] == 4
    # The grain really deformed: its edge lengths moved far more than the files' precision.
    g = r["grainIndex"]
    ref, now = (np.asarray(v) for v in (r["reference"][g], snaps["600"][g]))
    dist = lambda p: np.array([np.linalg.norm(p[i] - p[j])  # noqa: E731
                               for i, j in itertools.combinations(range(len(p)), 2)])
    assert np.abs(dist(now) - dist(ref)).max() > 1e-2 * A
    for it, polygons in snaps.items():
        points, tris = read_legacy_vtk(out / f"grains-polyhedra-{int(it):08d}.vtk")
        start = 0
        for k, poly in enumerate(polygons):
            expected = prism(poly, t)
            block = slice(start, start + len(expected))
            # %g keeps 6 significant digits: <= 1e-8 m a coordinate below 2e-3 m.
            assert_same_points(points[block], expected, 2e-8, f"iter {it} body {k}")
            mine = [tri - start for tri in tris if block.start <= tri.min() < block.stop]
            assert np.all(np.asarray(mine) < len(expected))
            assert convex_volume(points[block], mine) == pytest.approx(shoelace(poly) * t,
                                                                       rel=1e-5)
            start += len(expected)
        assert start == len(points)
    # export.textPolyhedra(mask=PROXY_MASK): the proxies as of the last refresh (step 600).
    bodies = read_text_polyhedra(out / "grains.txt")
    assert sorted(bodies) == r["ids"]
    for bid, poly in zip(r["ids"], snaps["600"]):
        pts, faces = bodies[bid]
        assert_same_points(pts, prism(poly, t), 1e-10, f"text body {bid}")  # %.8e
        assert convex_volume(pts, faces) == pytest.approx(shoelace(poly) * t, rel=1e-8)
    # A rigid wall reshaped to another vertex count gets a new Polyhedra under the same id.
    q = r["reshaped"]
    assert q["id"] == r["ids"][0]
    assert_same_points(np.asarray(q["written"]), prism(q["polygon"], t), 1e-12, "reshaped")
    # walls=False proxies the grain alone; bad input is refused by name.
    assert r["grainsOnly"] == [True]
    assert r["errors"][0].startswith("thickness: must be > 0")
    assert r["errors"][1].startswith("bodies[0]: must be a capnmm Polygon or Grain")
    # Debian's YADE 2023.02a VTKRecorder has no 'polyhedra' recorder (it logs an error and
    # writes nothing): if this fails, YADE gained one; test it and update doc/yade.md.
    assert r["recorderFiles"] == []


@needs_yade
def test_refresh_in_place_does_not_leak(run):
    r = run[0]["cost"]
    # 3000 body refreshes, the live Python heap traced. In place (the same row lists handed to
    # Polyhedra.v) it stays put; replacing shapes leaks the rows YADE's list ->
    # vector<Vector3r> converter keeps (16 rows of 3 floats a body, > 1 kB), which also shows
    # this probe can see a leak of that size.
    assert r["bodies"] * r["reps"] == 3000
    assert r["inPlace"]["liveGrowthKiB"] < 64
    assert r["replace"]["liveGrowthKiB"] > 3000, "YADE's converter no longer leaks: update the doc"
