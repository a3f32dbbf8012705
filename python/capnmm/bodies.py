"""Bodies in YADE's idiom: ``O.bodies.append(Polygon(vertices, contactAngle=0.0, wall=False))``.

Units are SI (metres). Angles are in radians, as everywhere in YADE: ``contactAngle`` is the
contact angle theta in [0, pi]; use ``math.radians(deg)`` for degrees.
"""

import math

import numpy as np

from . import _capnmm
from . import _checks


class Polygon:
    """A convex polygon body (grain, or wall if ``wall=True``; walls are excluded from chi).

    vertices: (N, 2) array-like [m], either orientation, N >= 3, convex.
    contactAngle: contact angle [rad] in [0, pi]; pi means never wetted.
    """

    def __init__(self, vertices, contactAngle=0.0, wall=False):
        self.id = None  # set by O.bodies.append
        self.vertices = vertices
        self.contactAngle = contactAngle
        self.wall = wall

    @property
    def vertices(self):
        """(N, 2) read-only array of the vertices as given [m]."""
        return self._vertices

    @vertices.setter
    def vertices(self, value):
        v = _checks.points("vertices", value)
        self._shape = _capnmm.ConvexPolygon(v, "vertices")  # raises ValueError if not convex
        self._vertices = v

    @property
    def contactAngle(self):
        """Contact angle theta [rad]."""
        return self._contactAngle

    @contactAngle.setter
    def contactAngle(self, value):
        self._contactAngle = _checks.angle("contactAngle", value)

    @property
    def wall(self):
        return self._wall

    @wall.setter
    def wall(self, value):
        self._wall = _checks.flag("wall", value)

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
        """This body as the C++ solver sees it; `label` names it in error messages."""
        shape = _capnmm.ConvexPolygon(self._vertices, label)
        return _capnmm.CapillaryBody(shape, self._contactAngle, self._wall)

    def __repr__(self):
        kind = "wall" if self._wall else "grain"
        return (f"<Polygon id={self.id} {kind} {len(self._vertices)} vertices "
                f"contactAngle={self._contactAngle:g}>")


def regularPolygon(centre, radius, n, rotation=0.0, contactAngle=0.0, wall=False):
    """Regular n-gon inscribed in the circle (centre [m], radius [m]); vertex 0 at `rotation` [rad]."""
    c = _checks.points("centre", [centre], min_points=1)[0]
    r = _checks.positive("radius", radius)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 3:
        raise ValueError(f"n: must be an integer >= 3 (got {n!r})")
    phi = _checks.number("rotation", rotation) + 2 * math.pi * np.arange(n) / n
    vertices = c + r * np.column_stack((np.cos(phi), np.sin(phi)))
    return Polygon(vertices, contactAngle=contactAngle, wall=wall)


def rectangle(lo, hi, contactAngle=0.0, wall=False):
    """Axis-aligned rectangle with corners lo = (x0, y0) and hi = (x1, y1) [m]."""
    (x0, y0), = _checks.points("lo", [lo], min_points=1)
    (x1, y1), = _checks.points("hi", [hi], min_points=1)
    if not (x1 > x0 and y1 > y0):
        raise ValueError(f"hi: must be above and right of lo (got lo={tuple(lo)}, hi={tuple(hi)})")
    return Polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], contactAngle=contactAngle, wall=wall)
