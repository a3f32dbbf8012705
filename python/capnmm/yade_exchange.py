# SPDX-License-Identifier: MIT
"""Packings between YADE and capnmm: 2D sphere packings -> capnmm grains, capnmm specimens ->
YADE Polyhedra scenes.

    from yade import pack
    sp = pack.SpherePack()
    sp.makeCloud((0, 0, 0), (5e-3, 5e-3, 0), rMean=2e-4, rRelFuzz=0.3, seed=1)   # z = 0: 2D
    grains = grains_from_spheres(sp, n=12)              # capnmm Grains, not yet in capnmm.O
    capnmm.O.bodies.append(grains)

    ids = to_yade(capnmm.pack.generate(...), thickness=1e-3, material=capnmm.GrainMat(...))
    # ids["grains"]: dynamic Polyhedra prisms (blockedDOFs 'zXY'); ids["walls"]: fixed walls

Size rule (polygon of a disk of radius r): "inscribed" (default) puts the n vertices on the
circle, so each polygon lies inside its disk and no pair can overlap that did not; its area is
A_n = n r^2 sin(2 pi / n) / 2, i.e. A_n / (pi r^2) = n sin(2 pi / n) / (2 pi) (0.955 for
n = 12), so the solid fraction drops by that factor. "area" keeps the disk's area: circumradius
R = r sqrt(2 pi / (n sin(2 pi / n))) (1.023 r for n = 12); polygons of touching or nearly
touching disks may then overlap, which is an error here. Slices: capnmm is 2D per unit
thickness; a YADE prism of thickness t has volume A t and mass rho A t. doc/yade.md,
"Proxies and exchange", lists the limits.
"""

import math
import numbers

import numpy as np

from . import _capnmm
from . import _checks
from .mechanics import Grain, GrainMat
from .yade_proxies import _yade, polyhedra_mat, prism_vertices

SIZES = ("inscribed", "area")   # size rules of disk_polygons(size=...)


def area_ratio(n):
    """A_n / (pi r^2) of the regular n-gon inscribed in a circle of radius r."""
    n = _count("n", n)
    return n * math.sin(2 * math.pi / n) / (2 * math.pi)


def _count(name, n, least=3):
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < least:
        raise ValueError(f"{name}: must be an integer >= {least} (got {n!r})")
    return int(n)


def _sphere_rows(spheres):
    """(centre (x, y, z), radius) of each sphere in a SpherePack, YADE bodies (Sphere shapes
    only) or (centre, radius) pairs, with the index each came from."""
    rows = []
    for k, item in enumerate(spheres):
        shape, state = getattr(item, "shape", None), getattr(item, "state", None)
        if state is not None:                                   # a YADE Body
            if type(shape).__name__ == "Sphere":
                rows.append((k, tuple(state.pos), shape.radius))
            continue
        try:
            centre, radius = item
            centre = tuple(float(c) for c in centre)
        except (TypeError, ValueError):
            raise ValueError(f"spheres[{k}]: must be a (centre, radius) pair or a YADE body "
                             f"(got {_checks._show(item)})") from None
        if len(centre) not in (2, 3):
            raise ValueError(f"spheres[{k}]: centre must have 2 or 3 coordinates "
                             f"(got {len(centre)})")
        rows.append((k, centre + (0.0,) * (3 - len(centre)), radius))
    return rows


def read_spheres(spheres):
    """(centres (N, 2) [m], radii (N,) [m]) of a 2D packing in the z = 0 plane.

    spheres: a yade.pack.SpherePack, YADE's O.bodies or a list of YADE bodies (non-spheres such
    as walls are skipped), or (centre, radius) pairs with 2D or 3D centres. Errors: no sphere,
    a radius not > 0, a centre off the z = 0 plane (more than 1e-9 of the largest radius), or
    two spheres that overlap (centre distance below r_i + r_j by more than 1e-9 of it)."""
    rows = _sphere_rows(spheres)
    if not rows:
        raise ValueError("spheres: no sphere found (a SpherePack, O.bodies with Sphere bodies, "
                         "or (centre, radius) pairs)")
    for k, c, r in rows:
        _checks.positive(f"spheres[{k}].radius", r)
        for axis, x in zip("xyz", c):
            _checks.number(f"spheres[{k}].{axis}", x)
    radii = np.array([r for _, _, r in rows], dtype=float)
    xyz = np.array([c for _, c, _ in rows], dtype=float)
    off = np.abs(xyz[:, 2]) > 1e-9 * radii.max()
    if off.any():
        k = int(np.argmax(off))
        raise ValueError(f"spheres[{rows[k][0]}].z: must be 0, a 2D packing in the z = 0 plane "
                         f"(got {xyz[k, 2]!r}; make the cloud in a box of zero z extent)")
    centres = xyz[:, :2]
    for i, j, d in near_pairs(centres, radii):
        if d < (radii[i] + radii[j]) * (1 - 1e-9):
            raise ValueError(
                f"spheres[{rows[i][0]}], spheres[{rows[j][0]}]: overlap by "
                f"{radii[i] + radii[j] - d:.3g} m (centre distance {d:.6g} m, radii "
                f"{radii[i]:.6g} and {radii[j]:.6g} m); capnmm grains must not overlap")
    return centres, radii


def near_pairs(centres, reach):
    """(i, j, distance) for i < j with |c_i - c_j| < reach_i + reach_j (sort and sweep on x)."""
    order = np.argsort(centres[:, 0], kind="stable")
    xs = centres[order, 0]
    limit = reach.max()
    out = []
    for a, i in enumerate(order):
        stop = np.searchsorted(xs, xs[a] + reach[i] + limit, side="right")
        js = order[a + 1:stop]
        d = np.linalg.norm(centres[js] - centres[i], axis=1)
        for j, dj in zip(js[d < reach[i] + reach[js]], d[d < reach[i] + reach[js]]):
            out.append((min(i, j), max(i, j), float(dj)))
    return out


def disk_polygons(spheres, n=12, size="inscribed", rotation=0.0):
    """Regular n-gons (list of (n, 2) arrays, anticlockwise [m]) for the disks of a 2D sphere
    packing (read_spheres), by the size rule `size` ("inscribed" or "area", see the module
    doc). rotation [rad]: of vertex 0 from +x, one number or one per sphere."""
    return _polygons(*read_spheres(spheres), n, size, rotation)


def _polygons(centres, radii, n, size, rotation):
    n = _count("n", n)
    if size not in SIZES:
        raise ValueError(f"size: must be one of {SIZES} (got {size!r})")
    if np.ndim(rotation) == 0:
        rotation = [rotation] * len(radii)
    if np.shape(rotation) != radii.shape:
        raise ValueError(f"rotation: must be one number or one per sphere ({len(radii)}) "
                         f"(got shape {np.shape(rotation)})")
    rot = np.array([_checks.number(f"rotation[{k}]", x) for k, x in enumerate(rotation)])
    scale = 1.0 if size == "inscribed" else 1.0 / math.sqrt(area_ratio(n))
    phi = rot[:, None] + 2 * math.pi * np.arange(n)[None, :] / n
    polygons = [c + scale * r * np.column_stack((np.cos(p), np.sin(p)))
                for c, r, p in zip(centres, radii, phi)]
    if size == "area":
        for i, j, _ in near_pairs(centres, scale * radii):
            shared = _capnmm.intersectionArea(_capnmm.ConvexPolygon(polygons[i], "polygon"),
                                              _capnmm.ConvexPolygon(polygons[j], "polygon"))
            if shared > 1e-12 * min(radii[i], radii[j]) ** 2:
                raise ValueError(f"size: 'area' makes the polygons of spheres {i} and {j} "
                                 f"overlap ({shared:.3g} m^2); use size='inscribed'")
    return polygons


def grains_from_spheres(spheres, n=12, size="inscribed", material=None, spacing=None,
                        rotation=0.0):
    """capnmm Grains (deformable, not appended) for the disks of a 2D sphere packing: the
    polygons of disk_polygons(spheres, n, size, rotation), material: a GrainMat (default
    GrainMat()), spacing: cover side [m], one number, or None for 2/3 of each disk's radius
    (three cover triangles across a grain: 20 patches, 24 elements for n = 12)."""
    material = GrainMat() if material is None else material
    if not isinstance(material, GrainMat):
        raise ValueError(f"material: must be a GrainMat (got {type(material).__name__})")
    if spacing is not None:
        spacing = _checks.positive("spacing", spacing)
    centres, radii = read_spheres(spheres)
    polygons = _polygons(centres, radii, n, size, rotation)
    return [Grain(p, material=material, spacing=2.0 * r / 3.0 if spacing is None else spacing)
            for p, r in zip(polygons, radii)]


def _specimen(specimen, box):
    """(polygons, box or None) of a capnmm.pack Skeleton or a list of polygons."""
    polygons = getattr(specimen, "polygons", None)
    if polygons is not None and box is None:
        box = ((0.0, 0.0), (specimen.width, specimen.height))
    polygons = list(specimen if polygons is None else polygons)
    if not polygons:
        raise ValueError("specimen: has no grain polygon")
    polygons = [_checks.points(f"specimen[{k}]", p) for k, p in enumerate(polygons)]
    if box is not None:
        (x0, y0), (x1, y1) = _checks.points("box", box, min_points=2)
        if not (x1 > x0 and y1 > y0):
            raise ValueError(f"box: must be ((x0, y0), (x1, y1)) with x1 > x0, y1 > y0 "
                             f"(got {_checks._show(box)})")
        box = ((x0, y0), (x1, y1))
    return polygons, box


def _wall_boxes(box, w):
    """(lo, hi) of the four walls around box, of thickness w, outside it, corners covered."""
    (x0, y0), (x1, y1) = box
    return [((x0 - w, y0 - w), (x1 + w, y0)), ((x0 - w, y1), (x1 + w, y1 + w)),
            ((x0 - w, y0), (x0, y1)), ((x1, y0), (x1 + w, y1))]


def to_yade(specimen, thickness, material=None, box=None, walls="polyhedra",
            wallThickness=None, yadeO=None):
    """Appends a capnmm specimen to a YADE scene; returns {"grains": ids, "walls": ids}.

    specimen: a capnmm.pack.generate result (box [0, width] x [0, height]) or a list of convex
    polygons (n, 2) [m] with box=((x0, y0), (x1, y1)) or None (no walls). thickness: slice
    thickness t [m]; each grain is a dynamic Polyhedra prism from z = -t/2 to t/2 with
    blockedDOFs 'zXY', mass rho A t, material a PolyhedraMat from the GrainMat `material`
    (density, young, poisson, frictionAngle). walls (bottom, top, left, right, outside the box,
    wallThickness thick, default a tenth of the box's smaller side): "polyhedra", fixed
    Polyhedra prisms that collide with the grains (Ig2_Polyhedra_Polyhedra_PolyhedraGeom);
    "box", fixed YADE Box bodies (YADE 2023.02a has no Box-Polyhedra functor: they do not touch
    Polyhedra grains; for engines that drive capnmm walls from YADE Boxes); None: no walls.
    yadeO: the YADE Omega (default yade.O). The arguments are checked before YADE is used."""
    material = GrainMat() if material is None else material
    if not isinstance(material, GrainMat):
        raise ValueError(f"material: must be a capnmm GrainMat (got {type(material).__name__})")
    t = _checks.positive("thickness", thickness)
    if walls not in ("polyhedra", "box", None):
        raise ValueError(f"walls: must be 'polyhedra', 'box' or None (got {walls!r})")
    polygons, box = _specimen(specimen, box)
    if wallThickness is not None:
        wallThickness = _checks.positive("wallThickness", wallThickness)
    yade = _yade()
    O = yade.O if yadeO is None else yadeO
    mat = polyhedra_mat(material)
    from yade import polyhedra_utils, utils
    grains = []
    for p in polygons:
        b = polyhedra_utils.polyhedra(mat, v=prism_vertices(p, t))
        b.state.blockedDOFs = "zXY"
        grains.append(b)
    ids = {"grains": list(O.bodies.append(grains)), "walls": []}
    if walls is None or box is None:
        return ids
    (x0, y0), (x1, y1) = box
    w = 0.1 * min(x1 - x0, y1 - y0) if wallThickness is None else wallThickness
    for lo, hi in _wall_boxes(box, w):
        if walls == "polyhedra":
            rect = [lo, (hi[0], lo[1]), hi, (lo[0], hi[1])]
            b = polyhedra_utils.polyhedra(mat, v=prism_vertices(rect, t), fixed=True)
        else:
            b = utils.box(((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0),
                          ((hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, t / 2), fixed=True,
                          material=mat)
        ids["walls"].append(O.bodies.append(b))
    return ids
