# SPDX-License-Identifier: MIT
"""capnmm bodies shown in YADE: one non-colliding YADE Polyhedra prism per capnmm body.

    import capnmm
    from capnmm.yade_proxies import Proxies
    proxies = Proxies(capnmm.O.bodies, thickness=1e-3)    # appended to YADE's O.bodies
    O.engines = O.engines + [proxies.runner(iterPeriod=1000, vtk="out/grains")]

Runs inside YADE (`yade -n -x`, or plain python with YADE's py folder on sys.path). A proxy is
the body's current boundary (`vertices`: a deformable grain's deformed boundary, a rigid wall
where it is now) extruded from z = -thickness/2 to +thickness/2. YADE never moves it and never
lets it collide: `dynamic=False`, `bounded=False` (no Aabb, so no collider pairs it) and its
own mask bit PROXY_MASK (no default-mask body shares it; export.textPolyhedra(mask=PROXY_MASK)
selects the proxies). refresh() rewrites each proxy's vertices in place (Polyhedra.v; the
ids stay) and moves it (state.pos = the polygon's centroid): what
export.VTKExporter.exportPolyhedra, export.textPolyhedra and the GUI (Gl1_Polyhedra) draw.
Debian's YADE 2023.02a VTKRecorder has no 'polyhedra' recorder; runner(vtk=...) writes the
proxies with export.VTKExporter instead. Cost and limits: doc/yade.md, "Proxies and exchange".
"""

import numpy as np

from . import _checks

PROXY_MASK = 1 << 15  # Body.mask bit of the proxies (YADE's default mask is 1)
_LIVE = []            # every Proxies made in this process, found by index from PyRunner strings


def _yade():
    """YADE's Python module (imported on first use, so capnmm imports without YADE)."""
    try:
        import yade
        import yade.wrapper  # noqa: F401  (the classes: Body, Polyhedra, PolyhedraMat, ...)
    except ImportError:
        raise RuntimeError("capnmm.yade_proxies: needs YADE (run inside `yade -n -x`, or put "
                           "YADE's py folder on sys.path)") from None
    return yade


def prism_vertices(polygon, thickness):
    """The 2n vertices (x, y, -t/2) then (x, y, +t/2) of a polygon (n, 2) [m] extruded over
    thickness t [m], as (x, y, z) tuples (YADE's Polyhedra(v=...) takes them)."""
    p = _checks.points("polygon", polygon)
    h = 0.5 * _checks.positive("thickness", thickness)
    return [(x, y, z) for z in (-h, h) for x, y in p.tolist()]


def polyhedra_mat(material):
    """A YADE PolyhedraMat with a capnmm GrainMat's density, young, poisson, frictionAngle."""
    from .mechanics import GrainMat
    if not isinstance(material, GrainMat):
        raise ValueError(f"material: must be a capnmm GrainMat (got {type(material).__name__})")
    return _yade().wrapper.PolyhedraMat(density=material.density, young=material.young,
                                        poisson=material.poisson,
                                        frictionAngle=material.frictionAngle)


def place_prism(body, polygon, thickness):
    """Gives a YADE body a new Polyhedra prism of `polygon` and sets its position, orientation,
    mass (density x volume) and inertia as yade.polyhedra_utils.polyhedra does."""
    shape = _yade().wrapper.Polyhedra(v=prism_vertices(polygon, thickness))
    body.shape = shape
    body.state.pos = shape.GetCentroid()
    body.state.ori = shape.GetOri()
    if body.material is not None:
        body.state.mass = body.material.density * shape.GetVolume()
        body.state.inertia = shape.GetInertia() * body.material.density
    return shape


def _centroid(p):
    """Area centroid (x, y) of a polygon (n, 2)."""
    q = np.vstack((p[1:], p[:1]))
    cross = p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]
    return ((p + q) * cross[:, None]).sum(axis=0) / (3.0 * cross.sum())


class _Prism:
    """One proxy's link to its Polyhedra: YADE's vertex order (CGAL's hull order) against the
    prism's, and the orientation fixed at creation, so refresh() can rewrite `v` in place.

    YADE 2023.02a's list -> std::vector<Vector3r> conversion (Polyhedra.v, Polyhedra(v=...),
    setVertices) keeps a reference to every element it is given: fresh rows each refresh would
    leak ~2 kB a body. refresh() therefore refills the same row lists and passes those."""

    def __init__(self, body, polygon, thickness):
        shape = place_prism(body, polygon, thickness)
        q = body.state.ori.toRotationMatrix()
        self.rot = np.array([[q[i, j] for j in range(3)] for i in range(3)])
        pos = np.array(body.state.pos)
        world = np.array([list(v) for v in shape.v]) @ self.rot.T + pos
        mine = np.array(prism_vertices(polygon, thickness))
        d = np.linalg.norm(world[:, None, :] - mine[None, :, :], axis=2)
        self.perm = d.argmin(axis=1)
        size = np.ptp(mine, axis=0).max()
        if len(world) != len(mine) or len(set(self.perm)) != len(mine) \
                or d.min(axis=1).max() > 1e-9 * size:
            self.perm = None      # YADE dropped or merged vertices: refresh rebuilds the shape
        self.rows = [[0.0, 0.0, 0.0] for _ in range(len(world))]
        self.local = np.empty((len(world), 3))

    def refresh(self, body, polygon, thickness):
        p = np.asarray(polygon, dtype=float)
        n = len(p)
        if self.perm is None or 2 * n != len(self.perm):
            self.__init__(body, p, thickness)
            return
        c = _centroid(p)
        rel = self.local
        rel[:n, :2] = rel[n:, :2] = p - c
        rel[:n, 2], rel[n:, 2] = -0.5 * thickness, 0.5 * thickness
        for row, xyz in zip(self.rows, (rel[self.perm] @ self.rot).tolist()):
            row[:] = xyz
        body.shape.v = self.rows
        body.state.pos = (c[0], c[1], 0.0)


def _capnmm_bodies(bodies):
    items = list(bodies)
    for i, b in enumerate(items):
        if not hasattr(getattr(b, "_core", None), "vertices"):
            raise ValueError(f"bodies[{i}]: must be a capnmm Polygon or Grain "
                             f"(got {type(b).__name__})")
    return items


class Proxies:
    """YADE proxy prisms of capnmm bodies, kept for display and output; refresh() updates them.

    bodies: capnmm bodies (capnmm.O.bodies or a list); thickness: slice thickness t [m];
    walls: also make proxies of capnmm walls (bodies with wall=True); yadeO: the YADE Omega
    (default yade.O). ids: the YADE ids, one per proxied capnmm body (`bodies`: those bodies).
    """

    def __init__(self, bodies, thickness, walls=True, yadeO=None):
        yade = _yade()
        self.thickness = _checks.positive("thickness", thickness)
        walls = _checks.flag("walls", walls)
        self.bodies = [b for b in _capnmm_bodies(bodies) if walls or not b._core.wall]
        self._O = yade.O if yadeO is None else yadeO
        made, self._prisms = [], []
        for b in self.bodies:
            y = yade.wrapper.Body()
            y.material = polyhedra_mat(b.material)
            y.dynamic = False
            y.bounded = False
            y.mask = PROXY_MASK
            self._prisms.append(_Prism(y, b._core.vertices, self.thickness))
            made.append(y)
        self.ids = list(self._O.bodies.append(made))
        self.refreshes = 0   # refresh() calls so far
        self._exporter = None
        self._index = len(_LIVE)
        _LIVE.append(self)

    def refresh(self):
        """Every proxy takes its capnmm body's current boundary (ids unchanged): the prism's
        vertices are rewritten in place (Polyhedra.v, in the frame fixed at creation) and its
        position set to the polygon's centroid. The Polyhedra keeps its creation-time face
        lists (valid while the polygon stays convex with as many vertices), volume and
        inertia; a body whose vertex count changed gets a new Polyhedra."""
        for b, i, prism in zip(self.bodies, self.ids, self._prisms):
            prism.refresh(self._O.bodies[i], b._core.vertices, self.thickness)
        self.refreshes += 1

    def export(self, baseName):
        """refresh(), then write the proxies with yade.export.VTKExporter(baseName)
        .exportPolyhedra, numbered by YADE's O.iter (legacy ASCII VTK, 6 significant digits)."""
        from yade import export
        self.refresh()
        if self._exporter is None or self._exporter.baseName != baseName:
            self._exporter = export.VTKExporter(baseName)
        self._exporter.exportPolyhedra(ids=self.ids, numLabel=self._O.iter)

    def runner(self, iterPeriod, vtk=None, initRun=True):
        """A YADE PyRunner that refreshes the proxies every iterPeriod steps and, with vtk =
        a base name, writes <vtk>-polyhedra-<iter>.vtk then; place it after the engine that
        steps capnmm."""
        if isinstance(iterPeriod, bool) or not isinstance(iterPeriod, int) or iterPeriod < 1:
            raise ValueError(f"iterPeriod: must be an integer >= 1 (got {iterPeriod!r})")
        if vtk is not None and (not isinstance(vtk, str) or not vtk):
            raise ValueError(f"vtk: must be a non-empty base name or None (got {vtk!r})")
        call = "refresh()" if vtk is None else f"export({vtk!r})"
        command = (f"__import__('capnmm.yade_proxies').yade_proxies._LIVE[{self._index}]"
                   f".{call}")
        return _yade().wrapper.PyRunner(command=command, iterPeriod=iterPeriod,
                                        initRun=_checks.flag("initRun", initRun))

