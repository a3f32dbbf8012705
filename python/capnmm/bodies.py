# SPDX-License-Identifier: MIT
"""Bodies in YADE's idiom: ``O.bodies.append(Polygon(vertices, contactAngle=0.0, wall=False))``.

A Polygon is a rigid body: fixed unless blockedDOFs frees some of x, y, Z (rotation). Deformable
NMM grains are mechanics.Grain. Units are SI (metres). Angles are in radians, as everywhere in
YADE: ``contactAngle`` is the contact angle theta in [0, pi]; use ``math.radians(deg)``.
"""

import math

import numpy as np

from . import _capnmm
from . import _checks


class Polygon:
    """A rigid convex polygon body (grain, or wall if ``wall=True``; walls are excluded from chi).

    vertices: (N, 2) array-like [m], either orientation, N >= 3, convex.
    contactAngle: contact angle [rad] in [0, pi]; pi means never wetted.
    material: mechanics.GrainMat for contacts and mass (default GrainMat()).
    blockedDOFs: the rigid DOFs held, letters of "xyZ" (default all: a fixed body; set
    ``velocity`` to drive it, ``appliedForce`` to load a free DOF).
    The C++ body's motion attributes (position, velocity, force, appliedForce, ...) are
    reachable through the same names.
    """

    _MOTION = ("position", "angle", "velocity", "angularVelocity", "appliedForce",
               "appliedTorque", "force", "torque", "mass", "massScale", "fixed")

    def __init__(self, vertices, contactAngle=0.0, wall=False, material=None, blockedDOFs="xyZ"):
        from .mechanics import GrainMat
        material = GrainMat() if material is None else material
        if not isinstance(material, GrainMat):
            raise ValueError(f"material: must be a GrainMat (got {type(material).__name__})")
        if not isinstance(blockedDOFs, str):
            raise ValueError(f"blockedDOFs: must be a string of x, y, Z (got {blockedDOFs!r})")
        self._core = None
        self.vertices = vertices
        self._core = _capnmm.Body.rigid(self._vertices, material.young, material.density,
                                        material.frictionAngle, material.cohesion, blockedDOFs)
        self.material = material
        self.contactAngle = contactAngle
        self.wall = wall

    @property
    def id(self):
        """Index in O.bodies (None before it is appended)."""
        return None if self._core.id < 0 else self._core.id

    @property
    def blockedDOFs(self):
        return self._core.blockedDOFs

    @blockedDOFs.setter
    def blockedDOFs(self, value):
        self._core.blockedDOFs = value

    def __getattr__(self, name):
        if name in Polygon._MOTION:
            return getattr(self.__dict__["_core"], name)
        raise AttributeError(f"Polygon has no attribute {name!r}")

    def __setattr__(self, name, value):
        if name in Polygon._MOTION:
            setattr(self._core, name, value)
        else:
            object.__setattr__(self, name, value)

    @property
    def vertices(self):
        """(N, 2) read-only array of the vertices as given [m]."""
        return self._vertices

    @vertices.setter
    def vertices(self, value):
        v = _checks.points("vertices", value)
        self._shape = _capnmm.ConvexPolygon(v, "vertices")  # raises ValueError if not convex
        self._vertices = v
        if self._core is not None:
            self._core.reshape(v)

    @property
    def contactAngle(self):
        """Contact angle theta [rad]."""
        return self._contactAngle

    @contactAngle.setter
    def contactAngle(self, value):
        self._contactAngle = _checks.angle("contactAngle", value)
        self._core.contactAngle = self._contactAngle

    @property
    def wall(self):
        return self._wall

    @wall.setter
    def wall(self, value):
        self._wall = _checks.flag("wall", value)
        self._core.wall = self._wall

    @property
    def shape(self):
        """The validated _capnmm.ConvexPolygon (anticlockwise vertices)."""
        return self._shape

    @property
    def area(self):
        return self._shape.area

    @property
    def perimeter(self):
        return self._shape.perimeter

    @property
    def centroid(self):
        return self._shape.centroid

    def capillaryBody(self, label="body"):
        """This body, where it is now, as the C++ solver sees it; `label` names it in errors."""
        shape = _capnmm.ConvexPolygon(self._core.vertices, label)
        return _capnmm.CapillaryBody(shape, self._contactAngle, self._wall)

    def __repr__(self):
        kind = "wall" if self._wall else "grain"
        return (f"<Polygon id={self.id} {kind} {len(self._vertices)} vertices "
                f"contactAngle={self._contactAngle:g}>")


def regularPolygon(centre, radius, n, rotation=0.0, contactAngle=0.0, wall=False, **kw):
    """Regular n-gon inscribed in the circle (centre [m], radius [m]); vertex 0 at `rotation` [rad]."""
    c = _checks.points("centre", [centre], min_points=1)[0]
    r = _checks.positive("radius", radius)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 3:
        raise ValueError(f"n: must be an integer >= 3 (got {n!r})")
    phi = _checks.number("rotation", rotation) + 2 * math.pi * np.arange(n) / n
    vertices = c + r * np.column_stack((np.cos(phi), np.sin(phi)))
    return Polygon(vertices, contactAngle=contactAngle, wall=wall, **kw)


def rectangle(lo, hi, contactAngle=0.0, wall=False, **kw):
    """Axis-aligned rectangle with corners lo = (x0, y0) and hi = (x1, y1) [m]."""
    (x0, y0), = _checks.points("lo", [lo], min_points=1)
    (x1, y1), = _checks.points("hi", [hi], min_points=1)
    if not (x1 > x0 and y1 > y0):
        raise ValueError(f"hi: must be above and right of lo (got lo={tuple(lo)}, hi={tuple(hi)})")
    return Polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], contactAngle=contactAngle, wall=wall,
                   **kw)
