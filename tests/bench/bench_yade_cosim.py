# SPDX-License-Identifier: MIT
"""Per-step cost of the capnmm <-> YADE coupling (capnmm.yade.CoSimulation) for a box of four
YADE walls (three fixed Boxes and a loading plate on a ForceEngine) around four small capnmm
grains. Runs inside YADE; results go to doc/benchmarks.md.

    env -u DISPLAY PYTHONPATH=build/python yade -n -x tests/bench/bench_yade_cosim.py [N] [R]

N steps per timing (default 2000) after N warm-up steps, R rounds (default 3), the variants
interleaved in each round; prints per-step microseconds of each round and their medians:

yade      YADE alone: the four Boxes, ForceResetter, ForceEngine, NewtonIntegrator
hook      the same with a PyRunner(command="pass") before NewtonIntegrator (the hook's floor)
ostep     the same as yade, stepped by O.step() from a Python loop (no PyRunner)
capnmm    capnmm alone: the grains and four capnmm walls, capnmm.O.run(N)
coupled   YADE + CoSimulation: the Boxes are the capnmm walls; capnmm steps in the PyRunner
damped    coupled, the plate damped by CoSimulation(damping=0.2) (NewtonIntegrator's off)
run       the same coupled steps by CoSimulation.run(N) (O.step loop, permanent forces)
overhead  coupled - yade - capnmm: what the coupling itself costs per step (PyRunner hook)
overheadDamped, overheadRun  damped - yade - capnmm, run - yade - capnmm
"""

import json
import math
import statistics
import sys
import time

import capnmm
import capnmm.yade
from yade import O, utils
from yade.wrapper import FrictMat, ForceEngine, ForceResetter, NewtonIntegrator, PyRunner

A = 0.45e-3           # grain side [m]
W = 1.0e-3            # box inside width [m]
T = 1e-3              # slice thickness [m]
WALL = 0.1e-3         # wall thickness [m]
stamps = []


def walls():
    """(lo, hi) corners of bottom, left, right and plate around [0, W] x [0, W]."""
    return [((-WALL, -WALL), (W + WALL, 0)), ((-WALL, 0), (0, W)), ((W, 0), (W + WALL, W)),
            ((0, 2 * A + 0.02e-3), (W, 2 * A + 0.02e-3 + WALL))]


def capnmm_grains():
    mat = capnmm.GrainMat(young=1e8, poisson=0.25, density=2650, frictionAngle=math.radians(30))
    S = capnmm.O
    S.reset()
    for i in range(2):
        for j in range(2):
            x, y = 0.03e-3 + i * (A + 0.01e-3), 0.005e-3 + j * (A + 0.005e-3)
            S.bodies.append(capnmm.Grain([(x, y), (x + A, y), (x + A, y + A), (x, y + A)],
                                         material=mat, spacing=A / 3))
    S.gravity = (0, -9.81)
    S.engines = [capnmm.ForceResetter(), capnmm.AabbCollider(),
                 capnmm.InteractionLoop(
                     [capnmm.Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.02 * A)],
                     [capnmm.Ip2_GrainMat_GrainMat_ContactPhys()],
                     [capnmm.Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()]),
                 capnmm.NmmIntegrator(damping=0.2)]


def yade_box(corners, free):
    (x0, y0), (x1, y1) = corners
    b = utils.box((0.5 * (x0 + x1), 0.5 * (y0 + y1), 0), (0.5 * (x1 - x0), 0.5 * (y1 - y0),
                  0.5 * T), fixed=not free, material=FrictMat(density=7800))
    if free:
        b.state.blockedDOFs = "xzXYZ"
    return O.bodies.append(b)


def yade_scene(hook):
    O.reset()
    ids = [yade_box(c, k == 3) for k, c in enumerate(walls())]
    O.engines = [ForceResetter(), ForceEngine(ids=[ids[3]], force=(0, -1e-3, 0))] + (
        [PyRunner(command="pass", iterPeriod=1, initRun=True)] if hook else []) + [
        NewtonIntegrator(gravity=(0, -9.81, 0), damping=0.2)]
    return ids


def timed_yade(n):
    """Per-step seconds of O.run over n steps after n warm-up steps (stamps from a sparse
    PyRunner: O.run(..., True) polls every 40 ms, too coarse for a short window)."""
    stamps.clear()
    O.engines = O.engines + [PyRunner(command="stamps.append(time.perf_counter())",
                                      iterPeriod=n, initRun=True)]
    O.run(2 * n + 1, True)
    return (stamps[2] - stamps[1]) / n


def dt_small():
    capnmm_grains()
    return 0.5 * capnmm.O.criticalTimeStep()


def variant(name, n):
    dt = dt_small()
    if name in ("yade", "hook"):
        yade_scene(name == "hook")
        O.dt = dt
        return timed_yade(n)
    if name == "ostep":
        yade_scene(False)
        O.dt = dt
        for _ in range(n):
            O.step()
        start = time.perf_counter()
        for _ in range(n):
            O.step()
        return (time.perf_counter() - start) / n
    if name == "capnmm":
        capnmm.O.bodies.append([capnmm.rectangle(lo, hi, wall=True) for lo, hi in walls()])
        capnmm.O.dt = dt
        capnmm.O.run(n)
        start = time.perf_counter()
        capnmm.O.run(n)
        return (time.perf_counter() - start) / n
    ids = yade_scene(False)
    capnmm.O.dt = dt
    cosim = capnmm.yade.CoSimulation([(i, capnmm.yade.wall_from_yade(i)) for i in ids],
                                     thickness=T, damping=0.2 if name == "damped" else 0.0)
    if name in ("coupled", "damped"):
        return timed_yade(n)
    cosim.run(n)
    start = time.perf_counter()
    cosim.run(n)
    return (time.perf_counter() - start) / n


def main(n=2000, rounds=3):
    names = ("yade", "hook", "ostep", "capnmm", "coupled", "damped", "run")
    us = {k: [] for k in names}
    for r in range(rounds):
        for k in names:
            us[k].append(1e6 * variant(k, n))
        print(f"round {r + 1}: " + ", ".join(f"{k} {us[k][-1]:.1f}" for k in names),
              flush=True)
    for key, total in (("overhead", "coupled"), ("overheadDamped", "damped"),
                       ("overheadRun", "run")):
        us[key] = [c - y - p for c, y, p in zip(us[total], us["yade"], us["capnmm"])]
    median = {k: statistics.median(v) for k, v in us.items()}
    print("medians [us/step]: " + ", ".join(f"{k} {v:.1f}" for k, v in median.items()))
    print("CAPNMM_YADE_BENCH " + json.dumps(dict(steps=n, rounds=rounds, us=us, median=median)))


main(*(int(a) for a in sys.argv[1:3]))
