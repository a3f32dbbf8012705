# SPDX-License-Identifier: MIT
"""capnmm: 2D NMM grains and capillary water on convex polygon bodies, in YADE's idiom.

    from capnmm import O, Polygon, CapillaryEngine
    O.bodies.append(Polygon([(0, 0), (1e-3, 0), (1e-3, 1e-3), (0, 1e-3)]))
    O.bodies.append(Polygon([(1e-3, 5e-4), (2e-3, 5e-4), (2e-3, 1.5e-3), (1e-3, 1.5e-3)]))
    O.engines = [CapillaryEngine(suction=1000.0)]
    O.run(1)
    print(O.engines[0].waterArea, O.engines[0].force)

Mechanics (deformable grains, contact, engines): see capnmm.mechanics. SI units, 2D per unit
thickness; angles in radians (contactAngle), as in YADE. The C++ core is in capnmm._capnmm.
"""

from ._capnmm import (
    __version__,
    Aabb,
    BodyCapillaryResult,
    CapillaryBody,
    CapillaryOptions,
    CapillaryResult,
    CapillarySolver,
    ConvexPolygon,
    MeniscusResult,
    WaterPolygon,
    intersectionArea,
    setThreads,
    signedArea,
    threads,
)
from .bodies import Polygon, rectangle, regularPolygon
from .capillary import CapillaryEngine, solve_capillary
from .mechanics import (
    AabbCollider,
    ForceResetter,
    Grain,
    GrainMat,
    Ig2_Polygon_Polygon_VertexEdgeGeom,
    InteractionLoop,
    Ip2_GrainMat_GrainMat_ContactPhys,
    Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty,
    Law2_VertexEdgeGeom_ContactPhys_PendularCapillary,
    NmmIntegrator,
    PyRunner,
    VtkRecorder,
)
from .scene import BodyContainer, Scene
from . import pack, plot

O = Scene()
"""The default scene (YADE's Omega)."""

__all__ = [
    "O", "Scene", "BodyContainer", "Polygon", "regularPolygon", "rectangle", "CapillaryEngine",
    "solve_capillary", "ConvexPolygon", "CapillaryBody", "CapillaryOptions", "CapillarySolver",
    "CapillaryResult", "BodyCapillaryResult", "MeniscusResult", "WaterPolygon", "Aabb",
    "intersectionArea", "signedArea", "__version__", "GrainMat", "Grain", "ForceResetter",
    "AabbCollider", "InteractionLoop", "Ig2_Polygon_Polygon_VertexEdgeGeom",
    "Ip2_GrainMat_GrainMat_ContactPhys", "Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty",
    "Law2_VertexEdgeGeom_ContactPhys_PendularCapillary", "NmmIntegrator", "PyRunner",
    "VtkRecorder", "pack", "plot", "threads", "setThreads",
]
