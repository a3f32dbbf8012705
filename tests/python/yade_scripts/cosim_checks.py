# SPDX-License-Identifier: MIT
"""Runs inside real YADE (`env -u DISPLAY yade -n -x cosim_checks.py MODE`), PYTHONPATH at the
built capnmm package; prints one line `CAPNMM_YADE_RESULT {json}` for
tests/python/test_yade_cosim.py. YADE's global is `O`; capnmm's scene is `capnmm.O`.

floor       a deformable capnmm grain settles on a fixed YADE Box floor under capnmm gravity
kinematics  a YADE Box driven by TranslationEngine and a YADE Facet turned by RotationEngine
            about an axis off its slab: the capnmm walls' vertices seen by capnmm's step, and
            the YADE slices at the same step
shearbox    YADE's simple shear box moved by KinemCNDEngine (the top Box translated, the two
            side Boxes translated and turned about z to follow it): the capnmm walls of the
            bottom, top and sides seen by capnmm's step, and the YADE slices at the same step
plate       a YADE plate (ForceEngine load + YADE gravity) rests on a capnmm grain on a YADE
            floor, damped on both sides, until at rest
leapfrog    undamped: a YADE plate drops on a capnmm grain; the same plate as a free capnmm
            body in capnmm alone; both trajectories, step by step
damped      the same with Cundall damping: capnmm's, CoSimulation's and YADE's
dt          the errors: an active GlobalStiffnessTimeStepper, YADE's O.dt raised mid-run, a
            free YADE wall too light for capnmm's step
"""

import json
import math
import sys

import capnmm
import capnmm.yade
from yade import O, utils
from yade.wrapper import (ForceEngine, ForceResetter, GlobalStiffnessTimeStepper,
                          KinemCNDEngine, NewtonIntegrator, PyRunner, RotationEngine,
                          TranslationEngine)

A = 1e-3            # grain side [m]
T = 1e-3            # slice thickness [m]
G = 9.81
MARK = "CAPNMM_YADE_RESULT "


def grain_scene(damping, gravity=True, lift=1e-6):
    """One deformable square grain [0, A]^2, `lift` [m] up, in capnmm with its usual engines."""
    mat = capnmm.GrainMat(young=1e8, poisson=0.25, density=2650,
                          frictionAngle=math.radians(30))
    S = capnmm.O
    S.reset()
    grain = capnmm.Grain([(0, lift), (A, lift), (A, A + lift), (0, A + lift)], material=mat,
                         spacing=A / 3)
    S.bodies.append(grain)
    S.gravity = (0, -G) if gravity else (0, 0)
    S.engines = [capnmm.ForceResetter(), capnmm.AabbCollider(),
                 capnmm.InteractionLoop(
                     [capnmm.Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.02 * A)],
                     [capnmm.Ip2_GrainMat_GrainMat_ContactPhys()],
                     [capnmm.Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()]),
                 capnmm.NmmIntegrator(damping=damping)]
    return grain


def wall_mat():
    return capnmm.GrainMat(young=1e8, poisson=0.25, density=2650, frictionAngle=0.0)


def yade_floor():
    """A fixed YADE Box under [-A, 2A] x [-A, 0]; returns its id."""
    return O.bodies.append(utils.box((0.5 * A, -0.5 * A, 0), (1.5 * A, 0.5 * A, 0.5 * T),
                                     fixed=True))


def yade_plate(mass, bottom=A + 2e-6):
    """A YADE Box [0, A] x [bottom, bottom + 0.2 A], free along y only, `mass` [kg]; returns
    its id."""
    pid = O.bodies.append(utils.box((0.5 * A, bottom + 0.1 * A, 0), (0.5 * A, 0.1 * A, 0.5 * T),
                                    fixed=False))
    O.bodies[pid].state.blockedDOFs = "xzXYZ"
    O.bodies[pid].state.mass = mass
    return pid


def engines(damping, gravity, extra=()):
    O.engines = [ForceResetter(), *extra, NewtonIntegrator(gravity=gravity, damping=damping)]


def floor():
    grain = grain_scene(0.3)
    O.reset()
    fid = yade_floor()
    engines(0.0, (0, 0, 0))
    capnmm.O.dt = 0.5 * capnmm.O.criticalTimeStep()
    wall = capnmm.yade.wall_from_yade(fid, material=wall_mat())
    cosim = capnmm.yade.CoSimulation([(fid, wall)], thickness=T)
    while O.iter < 100000:
        O.run(1000, True)
        if O.iter > 5000 and capnmm.O.unbalancedForce < 1e-5:
            break
    f = O.forces.f(fid)
    return dict(weight=grain.mass * G, floorForce=list(f), torque=list(O.forces.t(fid)),
                wallVertices=wall._core.vertices.tolist(), steps=O.iter,
                capnmmIter=capnmm.O.iter, yadeDt=O.dt, capnmmDt=capnmm.O.dt,
                critical=cosim.criticalTimeStep, unbalanced=capnmm.O.unbalancedForce,
                floorContactForce=list(wall.force))


def yade_slice(b):
    """Vertices of a YADE Box or Facet slice as capnmm.yade builds them, at b's state now."""
    depth = 0.2 * A if type(b.shape).__name__ == "Facet" else None
    return capnmm.yade.wall_from_yade(b, depth=depth).vertices.tolist()


def kinematics():
    capnmm.O.reset()
    O.reset()
    box = O.bodies.append(utils.box((3 * A, 0.5 * A, 0), (0.5 * A, 0.5 * A, 0.5 * T), fixed=True))
    facet = O.bodies.append(utils.facet([(-A, 0, -T), (-A, 0, T), (0, A, 0)], fixed=True))
    seen = {"yade": [], "capnmm": []}

    def before():
        seen["yade"].append([yade_slice(O.bodies[i]) for i in (box, facet)])

    globals()["before"] = before
    engines(0.0, (0, 0, 0), [
        TranslationEngine(ids=[box], translationAxis=(1, -2, 0), velocity=0.05),
        RotationEngine(ids=[facet], rotationAxis=(0, 0, 1), angularVelocity=20.0,
                       rotateAroundZero=True, zeroPoint=(-2 * A, 0.5 * A, 0)),
        PyRunner(command="before()", iterPeriod=1, initRun=True)])
    walls = [capnmm.yade.wall_from_yade(box), capnmm.yade.wall_from_yade(facet, depth=0.2 * A)]
    capnmm.O.engines = [lambda scene: seen["capnmm"].append(
        [w._core.vertices.tolist() for w in walls])]
    capnmm.O.dt = 1e-6
    capnmm.yade.CoSimulation([(box, walls[0]), (facet, walls[1])], thickness=T)
    O.run(300, True)
    return dict(seen=seen, steps=O.iter, dt=O.dt,
                boxMoved=[O.bodies[box].state.pos[k] - [3 * A, 0.5 * A][k] for k in (0, 1)],
                facetAngle=2 * math.atan2(O.bodies[facet].state.ori[2],
                                          O.bodies[facet].state.ori[3]))


def shearbox():
    """A 2A x A box of wall thickness 0.2 A: bottom and top Boxes, left and right Boxes between
    them, front and back Boxes off the slice (KinemCNDEngine needs all six; only the four
    crossing z = 0 are capnmm walls). Sheared at 0.05 m/s for 300 steps."""
    capnmm.O.reset()
    O.reset()
    w = 0.1 * A                                            # half thickness of a wall
    ids = dict(
        bottom=O.bodies.append(utils.box((A, -w, 0), (A + 2 * w, w, 0.5 * T), fixed=True)),
        top=O.bodies.append(utils.box((A, A + w, 0), (A + 2 * w, w, 0.5 * T), fixed=True)),
        left=O.bodies.append(utils.box((-w, 0.5 * A, 0), (w, 0.5 * A, 0.5 * T), fixed=True)),
        right=O.bodies.append(utils.box((2 * A + w, 0.5 * A, 0), (w, 0.5 * A, 0.5 * T),
                                        fixed=True)),
        front=O.bodies.append(utils.box((A, 0.5 * A, 0.5 * T + w), (A, 0.5 * A, w), fixed=True)),
        back=O.bodies.append(utils.box((A, 0.5 * A, -0.5 * T - w), (A, 0.5 * A, w), fixed=True)))
    coupled = ("bottom", "top", "left", "right")
    seen = {"yade": [], "capnmm": []}

    def before():
        seen["yade"].append([yade_slice(O.bodies[ids[k]]) for k in coupled])

    globals()["before"] = before
    speed = 0.05
    engines(0.0, (0, 0, 0), [
        KinemCNDEngine(shearSpeed=speed, gammalim=1.0, id_topbox=ids["top"],
                       id_boxbas=ids["bottom"], id_boxleft=ids["left"],
                       id_boxright=ids["right"], id_boxfront=ids["front"],
                       id_boxback=ids["back"]),
        PyRunner(command="before()", iterPeriod=1, initRun=True)])
    walls = [capnmm.yade.wall_from_yade(ids[k]) for k in coupled]
    capnmm.O.engines = [lambda scene: seen["capnmm"].append(
        [wall._core.vertices.tolist() for wall in walls])]
    O.dt = capnmm.O.dt = 1e-6
    capnmm.yade.CoSimulation([(ids[k], wall) for k, wall in zip(coupled, walls)], thickness=T)
    O.run(300, True)
    left = O.bodies[ids["left"]].state
    return dict(seen=seen, steps=O.iter, dt=O.dt, speed=speed, halfThickness=w,
                topMoved=O.bodies[ids["top"]].state.pos[0] - A,
                sideMoved=left.pos[0] + w, sideHeight=left.pos[1],
                sideAngle=2 * math.atan2(left.ori[2], left.ori[3]),
                rightAngle=2 * math.atan2(O.bodies[ids["right"]].state.ori[2],
                                          O.bodies[ids["right"]].state.ori[3]))


def plate():
    grain = grain_scene(0.3)
    O.reset()
    fid = yade_floor()
    mass = 2650 * A * 0.2 * A * T
    pid = yade_plate(mass)
    load = -50.0 * grain.mass * G * T
    engines(0.3, (0, -G, 0), [ForceEngine(ids=[pid], force=(0, load, 0))])
    capnmm.O.dt = 0.5 * capnmm.O.criticalTimeStep()
    cosim = capnmm.yade.CoSimulation(
        [(fid, capnmm.yade.wall_from_yade(fid, material=wall_mat())),
         (pid, capnmm.yade.wall_from_yade(pid, material=wall_mat()))], thickness=T)
    while O.iter < 200000:
        O.run(2000, True)
        if O.iter > 10000 and capnmm.O.unbalancedForce < 1e-5 \
                and abs(O.bodies[pid].state.vel[1]) < 1e-7:
            break
    return dict(grainWeight=grain.mass * G, plateMass=mass, load=load, g=G, t=T,
                floorForce=list(O.forces.f(fid)), plateForce=list(O.forces.f(pid)),
                plateVel=list(O.bodies[pid].state.vel), steps=O.iter,
                unbalanced=capnmm.O.unbalancedForce, dt=O.dt, critical=cosim.criticalTimeStep)


def plate_alone(damping, n):
    """The free capnmm plate's y per step on the grain (capnmm alone); returns (path, dt)."""
    grain_scene(damping, lift=0.0)
    floorC = capnmm.rectangle((-A, -A), (2 * A, 0), wall=True, material=wall_mat())
    plateC = capnmm.rectangle((0, A), (A, 1.2 * A), wall=True, material=wall_mat(),
                              blockedDOFs="xZ")
    capnmm.O.bodies.append([floorC, plateC])
    dt = 0.5 * capnmm.O.criticalTimeStep()
    capnmm.O.dt = dt
    alone = []
    for _ in range(n):
        capnmm.O.step()
        alone.append(plateC.position[1])
    return alone, dt


PLATE_MASS = 2650 * A * 0.2 * A        # [kg/m]


def leapfrog():
    """The plate's y per step, standalone (capnmm plate) and coupled (YADE plate), the coupled
    run stepped by O.run (the PyRunner) and by CoSimulation.run (an O.step loop): the plate
    starts touching the grain, which touches the floor, and bounces on it undamped."""
    n = 3000
    alone, dt = plate_alone(0.0, n)
    return dict(alone=alone, coupled=plate_coupled(n, dt, "runner"),
                coupledRun=plate_coupled(n, dt, "run"), dt=dt)


def damped():
    """As leapfrog with Cundall damping 0.3 (capnmm's NmmIntegrator alone; coupled, the YADE
    plate damped by CoSimulation(damping=0.3) or by YADE's NewtonIntegrator(damping=0.3))."""
    n = 3000
    alone, dt = plate_alone(0.3, n)
    return dict(alone=alone, coupled=plate_coupled(n, dt, "runner", cosim_damping=0.3),
                yadeDamped=plate_coupled(n, dt, "runner", yade_damping=0.3), dt=dt)


def plate_coupled(n, dt, hook, cosim_damping=0.0, yade_damping=0.0):
    """The YADE plate's y per step on the capnmm grain (coupled); hook: runner or run."""
    mass = PLATE_MASS
    grain_scene(max(cosim_damping, yade_damping), lift=0.0)
    O.reset()
    fid = yade_floor()
    pid = yade_plate(mass * T, bottom=A)
    # YADE's vel is v(n - 1/2): a plate at rest at t = 0 under gravity starts at +g dt/2
    # (capnmm's first step is a half kick from the synchronous v(0)).
    O.bodies[pid].state.vel = (0, 0.5 * G * dt, 0)
    path = []
    globals()["after"] = lambda: path.append(O.bodies[pid].state.pos[1])
    O.engines = [ForceResetter(), NewtonIntegrator(gravity=(0, -G, 0), damping=yade_damping),
                 PyRunner(command="after()", iterPeriod=1, initRun=True)]
    capnmm.O.dt = dt
    cosim = capnmm.yade.CoSimulation(
        [(fid, capnmm.yade.wall_from_yade(fid, material=wall_mat())),
         (pid, capnmm.yade.wall_from_yade(pid, material=wall_mat()))], thickness=T,
        damping=cosim_damping)
    if hook == "run":
        cosim.run(n)
    else:
        O.run(n, True)
    return path


def error_of(action):
    try:
        action()
    except Exception as e:      # noqa: BLE001 - the test reads the type and message
        return [type(e).__name__, str(e)]
    return None


def dt_errors():
    out = {}
    grain_scene(0.3)
    O.reset()
    fid = yade_floor()
    O.engines = [ForceResetter(), GlobalStiffnessTimeStepper(), NewtonIntegrator()]
    capnmm.O.dt = 0.5 * capnmm.O.criticalTimeStep()
    wall = capnmm.yade.wall_from_yade(fid, material=wall_mat())
    out["timestepper"] = error_of(lambda: capnmm.yade.CoSimulation([(fid, wall)], thickness=T))
    engines(0.0, (0, 0, 0))
    cosim = capnmm.yade.CoSimulation([(fid, wall)], thickness=T)
    O.run(10, True)
    O.dt = 1.5 * cosim.criticalTimeStep
    out["raised"] = error_of(lambda: O.run(10, True))
    out["raisedIter"] = O.iter
    out["critical"] = cosim.criticalTimeStep
    grain_scene(0.3)
    O.reset()
    fid = yade_floor()
    pid = yade_plate(1e-12)
    engines(0.0, (0, 0, 0))
    capnmm.O.dt = 0.5 * capnmm.O.criticalTimeStep()
    out["light"] = error_of(lambda: capnmm.yade.CoSimulation(
        [(fid, capnmm.yade.wall_from_yade(fid)), (pid, capnmm.yade.wall_from_yade(pid))],
        thickness=T))
    out["sphere"] = error_of(lambda: capnmm.yade.wall_from_yade(
        O.bodies.append(utils.sphere((0, 0, 0), A))))
    # YADE Walls: a slab behind the plane on the side that does not interact.
    below = O.bodies.append(utils.wall((0.5 * A, 0, 0), axis=1, sense=1))
    right = O.bodies.append(utils.wall((2 * A, 0, 0), axis=0, sense=-1))
    out["wallSlabs"] = [capnmm.yade.wall_from_yade(w, length=4 * A, depth=0.5 * A)
                        .vertices.tolist() for w in (below, right)]
    out["wallAxis2"] = error_of(lambda: capnmm.yade.wall_from_yade(
        O.bodies.append(utils.wall((0, 0, 0), axis=2, sense=1)), length=A, depth=A))
    out["wallBothSides"] = error_of(lambda: capnmm.yade.wall_from_yade(
        O.bodies.append(utils.wall((0, 0, 0), axis=0, sense=0)), length=A, depth=A))
    out["boxOffSlice"] = error_of(lambda: capnmm.yade.wall_from_yade(
        O.bodies.append(utils.box((0, 0, 5 * A), (A, A, A)))))
    pid = yade_plate(1.0)
    out["badDamping"] = error_of(lambda: capnmm.yade.CoSimulation(
        [(pid, capnmm.yade.wall_from_yade(pid))], thickness=T, damping=1.0))
    cosim = capnmm.yade.CoSimulation([(pid, capnmm.yade.wall_from_yade(pid))], thickness=T,
                                     damping=0.2)
    out["runDamped"] = error_of(lambda: cosim.run(1))
    return out


MODES = {"floor": floor, "kinematics": kinematics, "shearbox": shearbox, "plate": plate,
         "leapfrog": leapfrog, "damped": damped, "dt": dt_errors}
mode = sys.argv[1] if len(sys.argv) > 1 else ""
if mode not in MODES:
    raise SystemExit(f"cosim_checks.py: unknown mode {mode!r} (one of {sorted(MODES)})")
print(MARK + json.dumps(MODES[mode]()), flush=True)
