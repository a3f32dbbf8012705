# SPDX-License-Identifier: MIT
"""Runs inside real YADE (`env -u DISPLAY yade -n -x capnmm_in_yade.py [settle|bench VARIANT N]`),
with PYTHONPATH pointing at the built capnmm package. Prints one line
`CAPNMM_YADE_RESULT {json}` for tests/python/test_yade_host.py (settle) or the hook timing (bench).

Both loops advance together: a YADE PyRunner(iterPeriod=1, initRun=True), placed before
NewtonIntegrator, calls capnmm.O.step() once per YADE step; both scenes share one dt.

YADE defines a global `O` (its Omega); capnmm's scene is always spelled `capnmm.O` here.

settle            one deformable capnmm Grain settles on a rigid capnmm floor under gravity while
                  a YADE sphere (blockedDOFs 'zXY', no contacts) falls freely under YADE's gravity.
bench VARIANT N   per-step wall time of YADE (one free sphere) over N steps, after N warm-up
                  steps. VARIANT: yade (no hook), pass (PyRunner 'pass'), empty (hook steps an
                  empty capnmm scene), grain (hook steps the settle scene's grain and floor).
"""

import json
import math
import sys
import time

import capnmm

A = 1e-3      # capnmm grain side [m]
G = 9.81      # [m/s^2]
Y0 = 1.0      # YADE sphere's start height [m]


def capnmm_grain_scene():
    """One deformable square grain 1 um above a rigid floor; returns (floor, grain)."""
    mat = capnmm.GrainMat(young=1e8, poisson=0.25, density=2650,
                          frictionAngle=math.radians(30))
    wall = capnmm.GrainMat(young=1e8, poisson=0.25, density=2650, frictionAngle=0.0)
    S = capnmm.O
    S.reset()
    floor = capnmm.rectangle((-A, -A), (2 * A, 0), wall=True, material=wall)
    S.bodies.append(floor)
    grain = capnmm.Grain([(0, 1e-6), (A, 1e-6), (A, A + 1e-6), (0, A + 1e-6)],
                         material=mat, spacing=A / 3)
    S.bodies.append(grain)
    S.gravity = (0, -G)
    S.engines = [capnmm.ForceResetter(), capnmm.AabbCollider(),
                 capnmm.InteractionLoop([capnmm.Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.02 * A)],
                                        [capnmm.Ip2_GrainMat_GrainMat_ContactPhys()],
                                        [capnmm.Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()]),
                 capnmm.NmmIntegrator(damping=0.3)]
    return floor, grain


def yade_scene(hook):
    """A YADE sphere free in the x-y plane, falling under NewtonIntegrator's gravity (no
    damping); `hook` is a PyRunner command string run before NewtonIntegrator, or None.
    Returns the sphere's id."""
    O.reset()
    sid = O.bodies.append(utils.sphere((0, Y0, 0), 0.01, fixed=False))
    O.bodies[sid].state.blockedDOFs = "zXY"
    engines = [ForceResetter(),
               InsertionSortCollider([Bo1_Sphere_Aabb()]),
               InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                               [Law2_ScGeom_FrictPhys_CundallStrack()])]
    if hook is not None:
        engines.append(PyRunner(command=hook, iterPeriod=1, initRun=True))
    engines.append(NewtonIntegrator(gravity=(0, -G, 0), damping=0.0))
    O.engines = engines
    return sid


def settle():
    floor, grain = capnmm_grain_scene()
    sid = yade_scene("capnmm.O.step()")
    dtCapnmm = capnmm.O.criticalTimeStep()
    dtYade = utils.PWaveTimeStep()
    dt = 0.5 * min(dtCapnmm, dtYade)
    capnmm.O.dt = dt
    O.dt = dt
    clocks = []          # (YADE iter, capnmm iter, YADE time, capnmm time) after each chunk
    while O.iter < 300000:
        O.run(1000, True)
        clocks.append((O.iter, capnmm.O.iter, O.time, capnmm.O.time))
        if O.iter > 5000 and capnmm.O.unbalancedForce < 1e-5:
            break
    b = O.bodies[sid]
    n = O.iter
    result = dict(
        steps=n, dt=dt, dtCapnmmCritical=dtCapnmm, dtYadeCritical=dtYade,
        yadeIter=O.iter, capnmmIter=capnmm.O.iter, yadeTime=O.time, capnmmTime=capnmm.O.time,
        clocks=clocks,
        unbalanced=capnmm.O.unbalancedForce,
        weight=grain.mass * G, floorReaction=-floor.force[1],
        sphereY=b.state.pos[1], sphereVy=b.state.vel[1],
        sphereX=b.state.pos[0], sphereZ=b.state.pos[2], y0=Y0, g=G,
        capnmmVersion=getattr(capnmm, "__version__", None), capnmmFile=capnmm.__file__,
        yadeVersion=yade.config.version)
    print("CAPNMM_YADE_RESULT " + json.dumps(result), flush=True)


def bench(variant, n):
    hooks = {"yade": None, "pass": "pass", "empty": "capnmm.O.step()", "grain": "capnmm.O.step()"}
    if variant == "grain":
        capnmm_grain_scene()
    else:
        capnmm.O.reset()
    stamps = []
    globals()["stamps"] = stamps        # PyRunner commands run in this script's globals
    # A sparse stamp (every n steps) times the window from inside the loop: O.run(.., True)
    # polls every 40 ms, too coarse for a short run.
    yade_scene(hooks[variant])
    O.engines = O.engines + [PyRunner(command="stamps.append(time.perf_counter())",
                                      iterPeriod=n, initRun=True)]
    dt = 0.5 * utils.PWaveTimeStep()
    if variant == "grain":
        dt = min(dt, 0.5 * capnmm.O.criticalTimeStep())
        capnmm.O.dt = dt
    O.dt = dt
    O.run(2 * n + 1, True)
    assert len(stamps) == 3, stamps
    perStep = (stamps[2] - stamps[1]) / n
    result = dict(variant=variant, steps=n, perStepUs=perStep * 1e6, yadeIter=O.iter,
                  capnmmIter=capnmm.O.iter)
    print("CAPNMM_YADE_RESULT " + json.dumps(result), flush=True)


args = sys.argv[1:]
if not args or args[0] == "settle":
    settle()
elif args[0] == "bench":
    bench(args[1], int(args[2]))
else:
    raise SystemExit(f"capnmm_in_yade.py: unknown mode {args!r}")
