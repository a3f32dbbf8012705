# SPDX-License-Identifier: MIT
"""Runs inside real YADE (`env -u DISPLAY yade -n -x capnmm_proxies.py OUTDIR`),
PYTHONPATH at the built capnmm package; writes files under OUTDIR and prints one line
`CAPNMM_YADE_RESULT {json}` for tests/python/test_yade_proxies.py.

1. Falls: three YADE spheres drop onto prisms of one capnmm floor: a proxy (sphere mask 1),
   the same proxy (sphere mask -1, every bit: only bounded=False keeps them apart) and a plain
   fixed Polyhedra copy of the floor with YADE's default mask (the control, which stops it).
2. Record: a deformable capnmm grain squeezed between a floor and a descending platen,
   stepped by a YADE PyRunner; Proxies.runner writes the proxies with yade.export every PERIOD
   steps, and a second PyRunner snapshots capnmm's vertices at the same steps; at the end
   export.textPolyhedra(mask=PROXY_MASK), a VTKRecorder asked for 'polyhedra', and the floor
   reshaped to a triangle (another vertex count) and refreshed.
3. Cost: 10 refresh() of 300 proxies of rigid octagons, timed, with the process's peak memory
   growth, against 10 replacements of every shape by a new Polyhedra.
"""

import gc
import json
import os
import sys
import time
import tracemalloc

import capnmm
from capnmm.yade_proxies import PROXY_MASK, Proxies, place_prism
from yade import export, polyhedra_utils

OUT = sys.argv[1]
A = 1e-3          # capnmm grain side [m]
T = 1e-3          # slice thickness [m]
G = 9.81
PERIOD = 200      # output interval [steps]
STEPS = 601       # YADE steps in the record part (outputs at 0, 200, 400, 600)


def falls():
    S = capnmm.O
    S.reset()
    soft = capnmm.GrainMat(young=1e6, density=2650)
    S.bodies.append(capnmm.rectangle((-0.1, -0.05), (0.1, 0.0), wall=True, material=soft))
    O.reset()
    proxy = Proxies(S.bodies, thickness=0.02)
    shifted = [Vector3(x + 0.3, y, z) for x, y, z in
               (O.bodies[proxy.ids[0]].state.pos + v for v in O.bodies[proxy.ids[0]].shape.v)]
    control = polyhedra_utils.polyhedra(PolyhedraMat(young=1e6, density=2650), v=shifted,
                                        fixed=True)
    O.bodies.append(control)
    r = 0.005
    mat = FrictMat(young=1e6, density=2650)
    spheres = []
    for x, mask in ((-0.05, 1), (0.05, -1), (0.3, 1)):
        b = utils.sphere((x, 0.02, 0), r, fixed=False, material=mat)
        b.state.blockedDOFs = "zXY"
        b.mask = mask
        spheres.append(O.bodies.append(b))
    touched = {s: 0 for s in spheres}      # steps with a contact, per sphere
    globals()["count"] = lambda: [touched.__setitem__(s, touched[s] + bool(O.bodies[s].intrs()))
                                  for s in spheres]
    O.engines = [ForceResetter(),
                 InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Polyhedra_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Polyhedra_ScGeom()],
                                 [Ip2_FrictMat_PolyhedraMat_FrictPhys()],
                                 [Law2_ScGeom_FrictPhys_CundallStrack()]),
                 PyRunner(command="count()", iterPeriod=1),
                 NewtonIntegrator(gravity=(0, -G, 0), damping=0.0)]
    O.dt = 0.2 * utils.PWaveTimeStep()
    O.run(int(0.2 / O.dt), True)
    return dict(floorTop=0.0, floorBottom=-0.05, radius=r, controlTop=control.state.pos[1] + 0.025,
                steps=O.iter, dt=O.dt, g=G, y0=0.02,
                spheres=[dict(mask=O.bodies[s].mask, y=O.bodies[s].state.pos[1],
                              stepsTouching=touched[s]) for s in spheres],
                proxyBounded=O.bodies[proxy.ids[0]].bounded,
                proxyDynamic=O.bodies[proxy.ids[0]].dynamic,
                proxyMask=O.bodies[proxy.ids[0]].mask)


def record():
    S = capnmm.O
    S.reset()
    soft = capnmm.GrainMat(young=1e6, poisson=0.3, density=2650, frictionAngle=0.3)
    S.bodies.append(capnmm.rectangle((-A, -A), (2 * A, 0), wall=True, material=soft))
    platen = capnmm.rectangle((-A, A), (2 * A, 2 * A), wall=True, material=soft)
    S.bodies.append(platen)
    grain = capnmm.Grain([(0, 0), (A, 0), (A, A), (0.5 * A, 1.2 * A), (0, A)],
                         material=soft, spacing=A / 3)
    S.bodies.append(grain)
    S.gravity = (0, -G)
    S.engines = [capnmm.ForceResetter(), capnmm.AabbCollider(),
                 capnmm.InteractionLoop([capnmm.Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.02 * A)],
                                        [capnmm.Ip2_GrainMat_GrainMat_ContactPhys()],
                                        [capnmm.Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()]),
                 capnmm.NmmIntegrator(damping=0.1)]
    dt = 0.5 * S.criticalTimeStep()
    S.dt = dt
    platen.velocity = (0, -0.05 * A / (STEPS * dt))      # 5 % of A over the run
    O.reset()
    proxies = Proxies(S.bodies, thickness=T)
    snaps = {}
    globals()["snap"] = lambda: snaps.__setitem__(
        O.iter, [b._core.vertices.tolist() for b in proxies.bodies])
    base = os.path.join(OUT, "grains")
    O.engines = [ForceResetter(),
                 PyRunner(command="capnmm.O.step()", iterPeriod=1, initRun=True),
                 proxies.runner(PERIOD, vtk=base),
                 PyRunner(command="snap()", iterPeriod=PERIOD, initRun=True),
                 VTKRecorder(fileName=os.path.join(OUT, "rec-"), recorders=["polyhedra"],
                             iterPeriod=PERIOD, ascii=True),
                 NewtonIntegrator(gravity=(0, -G, 0))]
    O.dt = dt
    ids0 = list(proxies.ids)
    O.run(STEPS, True)
    export.textPolyhedra(os.path.join(OUT, "grains.txt"), mask=PROXY_MASK)
    refreshes = proxies.refreshes
    floor = proxies.bodies[0]
    floor.vertices = [(-A, -A), (2 * A, -A), (0.5 * A, 0)]        # a triangle now: rebuilt
    proxies.refresh()
    b = O.bodies[proxies.ids[0]]
    reshaped = dict(polygon=floor._core.vertices.tolist(), id=b.id,
                    written=[list(b.state.pos + b.state.ori * v) for v in b.shape.v])
    count = len(O.bodies)
    grainsOnly = Proxies(S.bodies, thickness=T, walls=False)
    errors = []
    for bad in (dict(bodies=S.bodies, thickness=0.0), dict(bodies=[object()], thickness=T)):
        try:
            Proxies(**bad)
        except ValueError as e:
            errors.append(str(e))
    return dict(ids=ids0, idsAfter=proxies.ids, yadeBodies=count, yadeIter=O.iter,
                capnmmIter=S.iter, refreshes=refreshes, thickness=T, base=base,
                snaps={str(k): v for k, v in snaps.items()},
                reference=[b._core.referenceVertices.tolist() if b._core.isDeformable
                           else None for b in proxies.bodies],
                recorderFiles=sorted(f for f in os.listdir(OUT) if f.startswith("rec-")),
                grainIndex=2, proxyMasks=[O.bodies[i].mask for i in proxies.ids],
                grainsOnly=[b is grain for b in grainsOnly.bodies], errors=errors,
                reshaped=reshaped)


def cost(n=300, reps=10):
    """Microseconds a body, and growth of the live Python heap [KiB] (tracemalloc's current
    size after a collection, not the process's peak RSS, which earlier phases can hide), of
    `reps` refresh() of n proxies (in place), then of as many replacements by new Polyhedra
    (place_prism, what refresh() avoids). Timed without tracing, then traced."""
    S = capnmm.O
    S.reset()
    for k in range(n):
        S.bodies.append(capnmm.regularPolygon((k * 3e-3, 0), 1e-3, 8, rotation=0.1 * k))
    O.reset()
    proxies = Proxies(S.bodies, thickness=T)
    proxies.refresh()
    replace = lambda: [place_prism(O.bodies[i], b._core.vertices, T)  # noqa: E731
                       for b, i in zip(proxies.bodies, proxies.ids)]
    phases = (("inPlace", proxies.refresh), ("replace", replace))
    out = {}
    for name, f in phases:
        t0 = time.perf_counter()
        for _ in range(reps):
            f()
        out[name] = dict(usPerBody=(time.perf_counter() - t0) / (reps * n) * 1e6)
    tracemalloc.start()
    for name, f in phases:
        gc.collect()
        live0 = tracemalloc.get_traced_memory()[0]
        for _ in range(reps):
            f()
        gc.collect()
        out[name]["liveGrowthKiB"] = (tracemalloc.get_traced_memory()[0] - live0) / 1024
    tracemalloc.stop()
    return dict(bodies=n, reps=reps, **out)


result = dict(falls=falls(), record=record(), cost=cost())
print("CAPNMM_YADE_RESULT " + json.dumps(result), flush=True)
