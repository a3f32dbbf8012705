# SPDX-License-Identifier: MIT
"""Runs inside real YADE (`env -u DISPLAY yade -n -x capnmm_exchange.py`), PYTHONPATH at the
built capnmm package; prints one line `CAPNMM_YADE_RESULT {json}` for
tests/python/test_yade_exchange.py.

1. Spheres -> grains: a 2D yade.pack.SpherePack (makeCloud in a box of zero z extent) becomes
   capnmm grains, both from the SpherePack and from O.bodies after toSimulation() (with a Box
   wall that must be skipped); a 3D cloud is refused.
2. Specimen -> YADE: a capnmm.pack.generate skeleton becomes dynamic Polyhedra prisms with
   Polyhedra walls and settles under YADE's gravity (Ig2_Polyhedra_Polyhedra_PolyhedraGeom,
   Law2_PolyhedraGeom_PolyhedraPhys_Volumetric); the same with walls='box'.
"""

import json
import math
import time

import capnmm
from capnmm.yade_exchange import grains_from_spheres, to_yade
from yade import pack

T = 3e-4          # slice thickness [m]
G = 9.81
STEPS = 800       # settling steps
AVERAGE = 200     # the last steps, over which the walls' force is averaged
DT = 2e-5         # [s]


def spheres_to_grains():
    sp = pack.SpherePack()
    sp.makeCloud((0, 0, 0), (4e-3, 4e-3, 0), rMean=2e-4, rRelFuzz=0.3, seed=3)
    spheres = [(tuple(c), r) for c, r in sp]
    mat = capnmm.GrainMat(density=2650)
    fromPack = grains_from_spheres(sp, n=12, material=mat)
    O.reset()
    sp.toSimulation()
    for b in O.bodies:
        b.state.blockedDOFs = "zXY"
    O.bodies.append(utils.box((2e-3, -1e-4, 0), (2e-3, 1e-4, 1e-4), fixed=True))
    fromBodies = grains_from_spheres(O.bodies, n=12, material=mat)
    cloud3d = pack.SpherePack()
    cloud3d.makeCloud((0, 0, 0), (2e-3, 2e-3, 2e-3), rMean=2e-4, seed=1)
    try:
        grains_from_spheres(cloud3d)
        refused = None
    except ValueError as e:
        refused = str(e)
    return dict(spheres=spheres, yadeBodies=len(O.bodies),
                packVertices=[g.vertices.tolist() for g in fromPack],
                packMasses=[g.mass for g in fromPack],
                packPatches=[g.patchCount for g in fromPack],
                bodyVertices=[g.vertices.tolist() for g in fromBodies],
                density=mat.density, refused3d=refused)


def polyhedra_engines():
    return [ForceResetter(),
            InsertionSortCollider([Bo1_Polyhedra_Aabb()], verletDist=1e-6),
            InteractionLoop([Ig2_Polyhedra_Polyhedra_PolyhedraGeom()],
                            [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
                            [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()]),
            NewtonIntegrator(gravity=(0, -G, 0), damping=0.5)]


def specimen_to_yade():
    s = capnmm.pack.generate(2e-3, 2e-3, porosity=0.2, d50=4e-4, cu=1.5, seed=2)
    mat = capnmm.GrainMat(young=1e8, poisson=0.25, density=2650,
                          frictionAngle=math.radians(30))
    O.reset()
    ids = to_yade(s, thickness=T, material=mat)
    grains = [O.bodies[i] for i in ids["grains"]]
    made = dict(
        count=s.count, ids=ids, polygons=[p.tolist() for p in s.polygons],
        volumes=[b.shape.GetVolume() for b in grains], masses=[b.state.mass for b in grains],
        positions=[list(b.state.pos) for b in grains],
        blocked=sorted({b.state.blockedDOFs for b in grains}),
        dynamic=[b.dynamic for b in grains],
        wallShapes=[type(O.bodies[i].shape).__name__ for i in ids["walls"]],
        wallBlocked=[O.bodies[i].state.blockedDOFs for i in ids["walls"]],
        mat=dict(young=grains[0].material.young, poisson=grains[0].material.poisson,
                 density=grains[0].material.density,
                 frictionAngle=grains[0].material.frictionAngle),
        thickness=T, width=s.width, height=s.height)
    O.engines = polyhedra_engines()
    O.dt = DT
    t0 = time.perf_counter()
    O.run(STEPS - AVERAGE, True)
    sums = [0.0]
    globals()["add"] = lambda: sums.__setitem__(0, sums[0] + sum(O.forces.f(i)[1]
                                                                 for i in ids["walls"]))
    O.engines[-1].damping = 0.0          # undamped window: momentum balance holds exactly
    O.engines = O.engines + [PyRunner(command="add()", iterPeriod=1)]
    momentum = lambda: sum(b.state.mass * b.state.vel[1] for b in grains)  # noqa: E731
    p0 = momentum()
    O.run(AVERAGE, True)
    p1 = momentum()
    wall = time.perf_counter() - t0
    gset = set(ids["grains"])
    pairs = {"grainGrain": 0, "grainWall": 0}
    for i in O.interactions:
        if not i.isReal or i.geom.penetrationVolume <= 0:
            continue
        ends = {i.id1 in gset, i.id2 in gset}
        pairs["grainGrain" if ends == {True} else "grainWall"] += 1
    z = [(b.state.pos + b.state.ori * v)[2] for b in grains for v in b.shape.v]
    made.update(steps=O.iter, dt=O.dt, contacts=pairs,
                lowest=min(min(b.state.pos[1] + (b.state.ori * v)[1] for v in b.shape.v)
                           for b in grains),
                zExtent=[min(z), max(z)], zCentres=max(abs(b.state.pos[2]) for b in grains),
                floorForceY=O.forces.f(ids["walls"][0])[1],
                wallsForceY=sums[0] / AVERAGE, momentumGain=p1 - p0, window=AVERAGE * DT,
                secondsPerStep=wall / STEPS,
                kinetic=sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in grains),
                weight=sum(m for m in made["masses"]) * G, g=G)
    O.reset()
    boxes = to_yade(s, thickness=T, material=mat, walls="box")
    made["boxWallShapes"] = [type(O.bodies[i].shape).__name__ for i in boxes["walls"]]
    made["boxWallExtents"] = [list(O.bodies[i].shape.extents) for i in boxes["walls"]]
    return made


result = dict(spheres=spheres_to_grains(), specimen=specimen_to_yade())
print("CAPNMM_YADE_RESULT " + json.dumps(result), flush=True)
