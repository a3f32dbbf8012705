# SPDX-License-Identifier: MIT
"""NMM mechanics in YADE's idiom: materials, deformable grains, engines.

    from capnmm import O, GrainMat, Grain, Polygon, ForceResetter, AabbCollider, \\
        InteractionLoop, Ig2_Polygon_Polygon_VertexEdgeGeom, Ip2_GrainMat_GrainMat_ContactPhys, \\
        Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty, NmmIntegrator, PyRunner
    mat = GrainMat(young=1e8, poisson=0.25, density=2650, frictionAngle=math.radians(30))
    O.bodies.append(Polygon([(-1e-3, -1e-3), (3e-3, -1e-3), (3e-3, 0), (-1e-3, 0)], material=mat))
    O.bodies.append(Grain([(0, 0), (1e-3, 0), (1e-3, 1e-3), (0, 1e-3)], material=mat, spacing=3e-4))
    O.gravity = (0, -9.81)
    O.engines = [ForceResetter(), AabbCollider(),
                 InteractionLoop([Ig2_Polygon_Polygon_VertexEdgeGeom(reach=1e-5)],
                                 [Ip2_GrainMat_GrainMat_ContactPhys()],
                                 [Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()]),
                 NmmIntegrator(damping=0.3), PyRunner(command=report, iterPeriod=1000)]
    O.run(20000)

SI units, 2D per unit thickness (forces in N/m); angles in radians. The engines are the C++
objects of capnmm._capnmm; these functions only set their attributes from keyword arguments.
"""

from . import _capnmm
from . import _checks


class GrainMat:
    """Grain material: linear elasticity (plane strain unless planeStress) and contact
    properties (the contact stiffness follows from young, see Ip2_GrainMat_GrainMat_ContactPhys).

    young [Pa] > 0, poisson in (-1, 0.5), density [kg/m^3] > 0, frictionAngle [rad] in
    [0, pi/2), cohesion [Pa] >= 0 (interface cohesion per unit contact length).
    """

    def __init__(self, young=1e8, poisson=0.25, density=2650.0, frictionAngle=0.0, cohesion=0.0,
                 planeStress=False):
        self.young = _checks.positive("young", young)
        self.poisson = _checks.number("poisson", poisson)
        if not -1 < self.poisson < 0.5:
            raise ValueError(f"poisson: must be in (-1, 0.5) (got {poisson!r})")
        self.density = _checks.positive("density", density)
        self.frictionAngle = _checks.number("frictionAngle", frictionAngle)
        if not 0 <= self.frictionAngle < 1.5707963267948966:
            raise ValueError(f"frictionAngle: must be in [0, pi/2) radians (got {frictionAngle!r})")
        self.cohesion = _checks.number("cohesion", cohesion)
        if self.cohesion < 0:
            raise ValueError(f"cohesion: must be >= 0 (got {cohesion!r})")
        self.planeStress = _checks.flag("planeStress", planeStress)

    def __repr__(self):
        return (f"<GrainMat young={self.young:g} poisson={self.poisson:g} "
                f"density={self.density:g} frictionAngle={self.frictionAngle:g}>")


class Grain:
    """A deformable NMM grain: a convex polygon meshed by a triangular cover of side `spacing`.

    vertices: (N, 2) [m], convex; material: GrainMat; spacing: mesh side h [m] > 0;
    contactAngle [rad] for the capillary solver; fixed: every DOF held.
    The C++ body (attributes displacements, velocities, centroidDisplacement, meanStress, ...)
    is reachable through the same names on this object.
    """

    def __init__(self, vertices, material=None, spacing=None, contactAngle=0.0, fixed=False):
        material = GrainMat() if material is None else material
        if not isinstance(material, GrainMat):
            raise ValueError(f"material: must be a GrainMat (got {type(material).__name__})")
        if spacing is None:
            raise ValueError("spacing: the mesh side h [m] is required (got None)")
        v = _checks.points("vertices", vertices)
        core = _capnmm.Body.deformable(
            v, material.young, material.poisson, material.density, material.planeStress,
            material.frictionAngle, material.cohesion, _checks.positive("spacing", spacing))
        object.__setattr__(self, "_core", core)
        object.__setattr__(self, "material", material)
        self.contactAngle = contactAngle
        self.fixed = fixed

    def __getattr__(self, name):
        return getattr(self._core, name)

    def __setattr__(self, name, value):
        if name == "contactAngle":
            value = _checks.angle("contactAngle", value)
        elif name in ("fixed", "wall"):
            value = _checks.flag(name, value)
        if name.startswith("_") or not hasattr(self._core, name):
            raise AttributeError(f"Grain has no attribute {name!r}")
        setattr(self._core, name, value)

    @property
    def id(self):
        """Index in O.bodies (None before it is appended)."""
        return None if self._core.id < 0 else self._core.id

    def capillaryBody(self, label="body"):
        """The current (deformed) boundary as the capillary solver sees it."""
        shape = _capnmm.ConvexPolygon(self._core.vertices, label)
        return _capnmm.CapillaryBody(shape, self._core.contactAngle, self._core.wall)

    def __repr__(self):
        return (f"<Grain id={self.id} {len(self._core.referenceVertices)} vertices, "
                f"{self._core.patchCount} patches, {self._core.elementCount} elements>")


def _configured(obj, owner, kwargs):
    """Sets keyword arguments as attributes of a C++ object; unknown names are errors."""
    for name, value in kwargs.items():
        if name.startswith("_") or not hasattr(obj, name):
            raise ValueError(f"{owner}: unknown attribute {name!r}")
        try:
            setattr(obj, name, value)
        except TypeError:
            raise ValueError(f"{owner}.{name}: wrong type (got {value!r})") from None
    return obj


def ForceResetter(**kw):
    """Clears every body's forces; first engine of a step."""
    return _configured(_capnmm.ForceResetter(), "ForceResetter", kw)


def AabbCollider(**kw):
    """Broad phase on a uniform grid of bounding boxes (margin [m]); verletDistance [m] > 0
    keeps the pairs of boxes grown that much more until a body leaves its grown box (the same
    contacts, fewer searches; `searches` counts them)."""
    return _configured(_capnmm.AabbCollider(), "AabbCollider", kw)


def Ig2_Polygon_Polygon_VertexEdgeGeom(**kw):
    """Vertex-edge narrow phase (reach [m], parallelTolerance [rad], cornerTolerance [-])."""
    return _configured(_capnmm.Ig2_Polygon_Polygon_VertexEdgeGeom(),
                       "Ig2_Polygon_Polygon_VertexEdgeGeom", kw)


def Ip2_GrainMat_GrainMat_ContactPhys(**kw):
    """Contact stiffness kn = beta * harmonic mean of young, ks = ksRatio * kn."""
    return _configured(_capnmm.Ip2_GrainMat_GrainMat_ContactPhys(),
                       "Ip2_GrainMat_GrainMat_ContactPhys", kw)


def Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty(**kw):
    """Penalty normal force, incremental shear spring, Coulomb friction with cohesion."""
    return _configured(_capnmm.Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty(),
                       "Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty", kw)


def Law2_VertexEdgeGeom_ContactPhys_PendularCapillary(suction, surfaceTension=0.07275, **kw):
    """The Coulomb penalty law plus one closed-form pendular liquid bridge per body pair (the
    classic pairwise DEM capillary law, no fusion): suction [Pa] > 0, surfaceTension [N/m] > 0.

    A bridge forms when two bodies touch and holds until their gap exceeds the rupture gap at
    this suction; bodies are disks of their area-equivalent radius at the polygons' real gap;
    walls and bodies with contactAngle >= pi/2 get none. After a step, ``bridges`` lists them
    (body1, body2, gap, force, ruptureGap, filling1, filling2, normal, point1, point2,
    forceOnBody1) and ``nBridges`` counts them. Use it in InteractionLoop's list of laws.
    """
    law = _capnmm.Law2_VertexEdgeGeom_ContactPhys_PendularCapillary()
    law.suction = _checks.positive("suction", suction)
    law.surfaceTension = _checks.positive("surfaceTension", surfaceTension)
    return _configured(law, "Law2_VertexEdgeGeom_ContactPhys_PendularCapillary", kw)


def _single(functors, kind, owner):
    functors = list(functors)
    if len(functors) != 1 or not isinstance(functors[0], kind):
        names = " or ".join(k.__name__ for k in (kind if isinstance(kind, tuple) else (kind,)))
        raise ValueError(f"{owner}: needs a list of one {names} (got {functors!r})")
    return functors[0]


def InteractionLoop(geoms=None, physs=None, laws=None, **kw):
    """Ig2 -> Ip2 -> Law2 over the collider's pairs (YADE's three lists, one functor each); the
    law is Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty (kept as ``law``) or
    Law2_VertexEdgeGeom_ContactPhys_PendularCapillary (kept as ``pendularLaw``)."""
    loop = _capnmm.InteractionLoop()
    if geoms is not None:
        loop.geom = _single(geoms, _capnmm.Ig2_Polygon_Polygon_VertexEdgeGeom, "InteractionLoop.geoms")
    if physs is not None:
        loop.phys = _single(physs, _capnmm.Ip2_GrainMat_GrainMat_ContactPhys, "InteractionLoop.physs")
    if laws is not None:
        law = _single(laws, (_capnmm.Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty,
                             _capnmm.Law2_VertexEdgeGeom_ContactPhys_PendularCapillary),
                      "InteractionLoop.laws")
        if isinstance(law, _capnmm.Law2_VertexEdgeGeom_ContactPhys_PendularCapillary):
            loop.pendularLaw = law
        else:
            loop.law = law
    return _configured(loop, "InteractionLoop", kw)


def NmmIntegrator(damping=0.0, viscousDamping=0.0, rigidModeDamping=False, fire=False, **kw):
    """Explicit integration of grains and rigid bodies; damping = Cundall local damping in
    [0, 1), viscousDamping [1/s] >= 0 (mass proportional). rigidModeDamping=True applies
    Cundall's damping to each grain's rigid-body modes as a whole and to its deformation per
    DOF, so that vibrating patches put no net damping force on a drifting grain (quasi-static
    runs); False damps every patch DOF on its own. fire=True adds FIRE relaxation
    (doc/integrator.md): the velocities are steered towards the force while its power is
    positive and all motion stops when it turns negative; fireAlphaStart (0.1),
    fireAlphaShrink (0.99) and fireDelay (5 steps) are its constants, fireStops and fireAlpha
    its state."""
    d = _checks.number("damping", damping)
    if not 0 <= d < 1:
        raise ValueError(f"damping: must be in [0, 1) (got {damping!r})")
    c = _checks.number("viscousDamping", viscousDamping)
    if c < 0:
        raise ValueError(f"viscousDamping: must be >= 0 (got {viscousDamping!r})")
    for name, flag in (("rigidModeDamping", rigidModeDamping), ("fire", fire)):
        if not isinstance(flag, bool):
            raise ValueError(f"{name}: must be True or False (got {flag!r})")
    e = _capnmm.NmmIntegrator()
    e.damping, e.viscousDamping, e.rigidModeDamping, e.fire = d, c, rigidModeDamping, fire
    return _configured(e, "NmmIntegrator", kw)


def _periodic(engine, owner, iterPeriod, virtPeriod, kw):
    if isinstance(iterPeriod, bool) or not isinstance(iterPeriod, int) or iterPeriod < 0:
        raise ValueError(f"{owner}.iterPeriod: must be an integer >= 0 (got {iterPeriod!r})")
    engine.iterPeriod = iterPeriod
    v = _checks.number(f"{owner}.virtPeriod", virtPeriod)
    if v < 0:
        raise ValueError(f"{owner}.virtPeriod: must be >= 0 (got {virtPeriod!r})")
    engine.virtPeriod = v
    return _configured(engine, owner, kw)


def PyRunner(command, iterPeriod=1, virtPeriod=0.0, **kw):
    """Runs `command` every iterPeriod steps and/or virtPeriod seconds: a callable taking no
    arguments, or (as in YADE) a string executed in the __main__ namespace."""
    if isinstance(command, str):
        import __main__
        code = compile(command, "<PyRunner>", "exec")
        func = lambda: exec(code, vars(__main__))  # noqa: E731
    elif callable(command):
        func = command
    else:
        raise ValueError(f"command: must be a callable or a string (got {command!r})")
    e = _capnmm.CallbackEngine()
    e.setCommand(func)
    return _periodic(e, "PyRunner", iterPeriod, virtPeriod, kw)


def VtkRecorder(fileName="capnmm-", iterPeriod=1000, virtPeriod=0.0, **kw):
    """Writes <fileName>{grains,contacts,walls}.<iter>.vtu and .pvd series for ParaView."""
    if not isinstance(fileName, str) or not fileName:
        raise ValueError(f"fileName: must be a non-empty path prefix (got {fileName!r})")
    import os
    folder = os.path.dirname(fileName) or "."
    if not os.path.isdir(folder):
        raise ValueError(f"fileName: folder {folder!r} does not exist")
    e = _capnmm.VtkRecorder()
    e.fileName = fileName
    return _periodic(e, "VtkRecorder", iterPeriod, virtPeriod, kw)
