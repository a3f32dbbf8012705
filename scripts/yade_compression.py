# SPDX-License-Identifier: MIT
"""The specimens' 300 kPa dry compression with the sample box and loading plate as YADE bodies:
the grains in capnmm, the walls in YADE, the plate driven by YADE's ForceEngine, gravity and
NewtonIntegrator (issue 6); optionally beside the standalone capnmm run of the same specimen.

Run
===

    env -u DISPLAY PYTHONPATH=build/python yade -n -x scripts/yade_compression.py --quick
    env -u DISPLAY PYTHONPATH=build/python yade -n -x scripts/yade_compression.py --quick \\
        --standalone --specimens A B --out /tmp/yc

    --quick        the specimens' --quick size, cover and schedule (for CI)
    --specimens    A and/or B (default A)
    --seed N       skeleton seed (default 1)
    --thickness T  the slice thickness [m] YADE's 3D bodies have (default 1e-3; the results per
                   metre do not depend on it)
    --standalone   also run specimen_compression.Compression as it is, in capnmm alone
    --hold-max N   hold the load at most N steps (default: the schedule's, quick 200 000; A's
                   quick skeleton needs ~0.75 M to come to rest)
    --yade-damping the plate damped by YADE's NewtonIntegrator (Cundall's formula as YADE has
                   it) instead of CoSimulation(damping=DAMPING), capnmm's formula; with it the
                   steps run through CoSimulation.run (an O.step loop), else through O.run
    --out DIR      writes DIR/yade_compression.json (default: print only)

Description
===========

1. Skeleton and capnmm scene exactly as scripts/specimens.py builds them for its compression
   (capnmm.pack.generate with its constants; specimen_compression.Compression, density
   scaling included).
2. YADE: a fixed Box for the bottom plate and each side wall, a Box for the loading plate free
   along y (mass = its capnmm inertia per metre times t: if capnmm scaled the plate's inertia,
   State.mass is scaled too, since Debian's YADE 2023.02a NewtonIntegrator has no density
   scaling, and ForceEngine gives the extra weight back, so the plate's weight is its true one,
   as in capnmm); O.engines = ForceResetter,
   ForceEngine (the plate's load), the coupling PyRunner, NewtonIntegrator(gravity,
   damping = specimen_compression.DAMPING).
3. capnmm.yade.CoSimulation(damping=DAMPING) couples the four Boxes to Compression's capnmm
   walls, which become kinematic, and damps the plate as capnmm's NmmIntegrator does.
   Compression.run then drives the stages unchanged through YadeDriven: its O.run(n) sets
   ForceEngine's force to the plate load Compression chose (times t) and runs YADE n steps.
4. Settlement = the plate's descent after settling (YADE's plate); printed, with the
   standalone settlement and their ratio when --standalone.
Output: one line `YADE_COMPRESSION {json}` and, with --out, the same JSON in a file.
"""

import argparse
import inspect
import json
import math
import pathlib
import sys
import time

# YADE runs this file with its own __file__ (/usr/bin/yade); the code object knows the script.
sys.path.insert(0, str(pathlib.Path(inspect.currentframe().f_code.co_filename).resolve().parent))

from script_support import atomic_write, import_capnmm  # noqa: E402
from specimen_compression import (BOX_MAT, DAMPING, GRAVITY, Compression,  # noqa: E402
                                  box_parts)
from specimens import (CONTACT_TOLERANCE, D50, FABRICS, GRAIN_ANGLE, POROSITY,  # noqa: E402
                       QUICK_SPACING, SPACING, SPECIMENS, WALL_ANGLE)

QUICK_SIZE, FULL_SIZE = (0.45e-3, 0.45e-3), (0.55e-3, 0.6e-3)   # as specimens.specimen()


class YadeDriven:
    """Compression's scene when YADE runs the step loop: run(n) hands the plate load to YADE's
    ForceEngine and runs YADE n steps (the coupling steps capnmm once each); the clock and the
    unbalanced force are capnmm's."""

    def __init__(self, scene, cosim, force_engine, plate, loop, lift):
        # loop: CoSimulation.run (an O.step loop, no PyRunner) instead of O.run; lift: the
        # upward force that takes the scaled inertia's extra weight off YADE's plate [N]
        self.scene, self.cosim, self.force_engine, self.plate = scene, cosim, force_engine, plate
        self.loop, self.lift = loop, lift

    def run(self, n):
        from yade import O
        fx, fy = self.plate.appliedForce
        t = self.cosim.thickness
        self.force_engine.force = (t * fx, t * fy + self.lift, 0)
        if self.loop:
            self.cosim.run(n)
        else:
            O.run(n, True)
        self.cosim.sync()

    iter = property(lambda self: self.scene.iter)
    time = property(lambda self: self.scene.time)
    dt = property(lambda self: self.scene.dt)
    unbalancedForce = property(lambda self: self.scene.unbalancedForce)


def skeleton(capnmm, name, seed, quick):
    """The specimen's polygons and size as specimens.py generates them (contact fabric)."""
    width, height = QUICK_SIZE if quick else FULL_SIZE
    sk = capnmm.pack.generate(width, height, porosity=POROSITY, d50=D50, cu=SPECIMENS[name],
                              seed=seed, cut=FABRICS["contact"], size="area")
    return [v.tolist() for v in sk.polygons], width, height


def compression(polygons, width, height, quick, hold_max):
    spacing = (QUICK_SPACING if quick else SPACING) * D50
    return Compression(polygons, width, height, spacing, GRAIN_ANGLE, WALL_ANGLE, None,
                       CONTACT_TOLERANCE, quick, hold_max)


def yade_box(corners, thickness, free):
    """A YADE Box over the rectangle `corners` ((x0, y0), (x1, y1)) [m], t thick, of the box
    material's density; `free`: along y only, else fixed. Returns its id."""
    from yade import O, utils
    from yade.wrapper import FrictMat
    (x0, y0), (x1, y1) = corners
    mat = FrictMat(density=BOX_MAT["density"], young=BOX_MAT["young"],
                   poisson=BOX_MAT["poisson"], frictionAngle=BOX_MAT["frictionAngle"])
    b = utils.box((0.5 * (x0 + x1), 0.5 * (y0 + y1), 0),
                  (0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * thickness), fixed=not free,
                  material=mat)
    if free:
        b.state.blockedDOFs = "xzXYZ"
    return O.bodies.append(b)


def coupled(test, thickness, yade_damping, log):
    """Builds the YADE side around Compression `test`, couples it; returns the YadeDriven."""
    import capnmm.yade
    from yade import O
    from yade.wrapper import ForceEngine, ForceResetter, NewtonIntegrator
    O.reset()
    parts = box_parts(test.width, test.height)
    ids = [yade_box(parts[k], thickness, False) for k in ("bottom", "left", "right")]
    plate = yade_box(parts["plate"], thickness, True)
    state = O.bodies[plate].state
    if not math.isclose(state.mass, test.plate.mass * thickness, rel_tol=1e-9):
        raise RuntimeError(f"plate mass: YADE {state.mass} kg, capnmm {test.plate.mass} kg/m")
    newton = NewtonIntegrator(gravity=(0, -GRAVITY, 0), damping=DAMPING)
    state.mass *= test.plate.massScale          # capnmm's inertia; its extra weight lifted off
    lift = (state.mass - test.plate.mass * thickness) * GRAVITY
    load = ForceEngine(ids=[plate], force=(0, 0, 0))
    O.engines = [ForceResetter(), load, newton]
    cosim = capnmm.yade.CoSimulation(list(zip(ids + [plate], test.walls + [test.plate])),
                                     thickness=thickness, scene=test.O,
                                     damping=0.0 if yade_damping else DAMPING)
    log(f"  coupled: dt {O.dt:.4g} s (capnmm {test.O.dt:.4g} s), coupled critical step "
        f"{cosim.criticalTimeStep:.4g} s, plate massScale {test.plate.massScale:.4g}")
    return YadeDriven(test.O, cosim, load, test.plate, yade_damping, lift)


def run_one(capnmm, name, args, log):
    polygons, width, height = skeleton(capnmm, name, args.seed, args.quick)
    out = dict(grains=len(polygons), width=width, height=height)
    never = math.inf                             # no checkpoints: one process, one run
    if args.standalone:
        test = compression(polygons, width, height, args.quick, args.hold_max)
        start = time.monotonic()
        r = test.run(f"{name} standalone", pathlib.Path("/nonexistent/none"), never, log)
        out["standalone"] = dict(settlement=r["settlement"], steps=r["steps"],
                                 history=r["history"]["settlement"],
                                 wall_seconds=time.monotonic() - start,
                                 floor_reaction=r["floor_reaction"], dt=r["dt"],
                                 equilibrium=r["equilibrium"], plate_load=r["plate_load"],
                                 weight=r["weight"])
    test = compression(polygons, width, height, args.quick, args.hold_max)
    test.O = coupled(test, args.thickness, args.yade_damping, log)
    start = time.monotonic()
    r = test.run(f"{name} yade", pathlib.Path("/nonexistent/none"), never, log)
    from yade import O
    out["yade"] = dict(settlement=r["settlement"], steps=r["steps"], yade_iter=O.iter,
                       history=r["history"]["settlement"],
                       wall_seconds=time.monotonic() - start, dt=r["dt"],
                       floor_force=list(O.forces.f(0)), floor_reaction=r["floor_reaction"],
                       thickness=args.thickness,
                       yade_damping=args.yade_damping, equilibrium=r["equilibrium"],
                       plate_load=r["plate_load"], weight=r["weight"])
    if args.standalone:
        out["ratio"] = out["yade"]["settlement"] / out["standalone"]["settlement"]
    return out


def parse_args(argv):
    p = argparse.ArgumentParser(prog="yade_compression.py", description=__doc__.split("\n")[0])
    p.add_argument("--quick", action="store_true")
    p.add_argument("--specimens", nargs="+", choices=sorted(SPECIMENS), default=["A"])
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--thickness", type=float, default=1e-3)
    p.add_argument("--standalone", action="store_true")
    p.add_argument("--yade-damping", action="store_true")
    p.add_argument("--hold-max", type=int)
    p.add_argument("--out", type=pathlib.Path)
    args = p.parse_args(argv)
    if not (args.thickness > 0 and math.isfinite(args.thickness)):
        p.error(f"--thickness: must be a finite number > 0 [m] (got {args.thickness})")
    if args.hold_max is not None and args.hold_max < 1:
        p.error(f"--hold-max: must be an integer >= 1 [steps] (got {args.hold_max})")
    return args


def main(argv):
    args = parse_args(argv)
    capnmm = import_capnmm("yade_compression")

    def log(text):
        print(text, flush=True)

    results = {name: run_one(capnmm, name, args, log) for name in args.specimens}
    for name, r in results.items():
        line = f"yade_compression: {name}: settlement YADE-driven {r['yade']['settlement']:.5e} m"
        if "ratio" in r:
            line += (f", standalone {r['standalone']['settlement']:.5e} m "
                     f"(ratio - 1 = {r['ratio'] - 1:+.3%})")
        log(line)
    text = json.dumps(results)
    print("YADE_COMPRESSION " + text, flush=True)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        atomic_write(args.out / "yade_compression.json", lambda f: f.write(text.encode()))


main(sys.argv[1:])
