# SPDX-License-Identifier: MIT
"""Case 2 (the ideal direct shear of a wet 4 x 4 packing) with the shear box as YADE bodies: the
16 grains and the water in capnmm, the six box pieces YADE Boxes, the upper half driven by YADE's
TranslationEngine at the standalone test's ramped speed (issue 6); beside the standalone test.

Run
===

    env -u DISPLAY PYTHONPATH=build/python yade -n -x scripts/yade_case2.py --quick
    env -u DISPLAY PYTHONPATH=build/python yade -n -x scripts/yade_case2.py --quick \\
        --radius 0.05 --out /tmp/yc2

    --quick       the standalone script's --quick cover
    --radius RR   meniscus radius r / R of the suction Sm = Ts / r (default 0.15)
    --loop        step through CoSimulation.run (an O.step loop) instead of O.run's PyRunner
    --out DIR     writes DIR/yade_case2.json (default: print only)

Description
===========

1. case2_direct_shear.run_test runs both tests unchanged: settle under the water's pull, then
   shear at the ramped speed; the peak is its smoothed maximum of tau from the lower box's
   horizontal reaction.
2. For the YADE test, run_test builds YadeShearBox instead of ShearBox (the module's name is
   pointed at it for that call): the same capnmm scene, plus six fixed YADE Boxes, t thick, on
   the box pieces, coupled by capnmm.yade.CoSimulation; its O is YadeShearClock (O.run(n) runs
   YADE n steps) and drive(speed) sets the TranslationEngine's velocity on the upper Boxes.
3. Prints the two peaks, their ratio and YADE's horizontal force on the lower Boxes at the end
   against capnmm's times t. Output: one line `YADE_CASE2 {json}` (and DIR/yade_case2.json).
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

import case2_direct_shear as c2  # noqa: E402
import case2_reference as ref  # noqa: E402
from script_support import atomic_write, import_capnmm  # noqa: E402

QUICK_SPACING, SPACING = 0.6, 0.4        # cover side / R, as case2_direct_shear.main()
THICKNESS = 1e-3                         # slice thickness [m]


class YadeShearClock:
    """run_test's scene when YADE runs the loop: run(n) runs YADE n steps (each steps capnmm
    once), then puts capnmm's walls where YADE has them; the rest is capnmm's scene."""

    def __init__(self, scene, cosim, loop):
        self.scene, self.cosim, self.loop = scene, cosim, loop

    def run(self, n):
        from yade import O
        if self.loop:
            self.cosim.run(n)
        else:
            O.run(n, True)
        self.cosim.sync()

    def __getattr__(self, name):           # iter, time, dt, unbalancedForce, contacts, ...
        return getattr(self.scene, name)


class YadeShearBox(c2.ShearBox):
    """ShearBox whose six box pieces are fixed YADE Boxes; the upper three are moved by a YADE
    TranslationEngine along x."""

    loop = False

    def __init__(self, suction, spacing, update_period):
        super().__init__(suction, spacing, update_period)
        import capnmm.yade
        from yade import O, utils
        from yade.wrapper import (ForceResetter, FrictMat, NewtonIntegrator,
                                  TranslationEngine)
        O.reset()
        mat = FrictMat(density=9000, young=2e11, poisson=0.3, frictionAngle=0.0)
        self.yade_ids = []
        for piece in self.lower + self.upper:
            (x0, y0), (x1, y1) = piece.vertices.min(axis=0), piece.vertices.max(axis=0)
            self.yade_ids.append(O.bodies.append(utils.box(
                (0.5 * (x0 + x1), 0.5 * (y0 + y1), 0),
                (0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * THICKNESS), fixed=True, material=mat)))
        self.shear = TranslationEngine(ids=self.yade_ids[3:], translationAxis=(1, 0, 0),
                                       velocity=0.0)
        O.engines = [ForceResetter(), self.shear, NewtonIntegrator(damping=0.0)]
        self.cosim = capnmm.yade.CoSimulation(
            list(zip(self.yade_ids, self.lower + self.upper)), thickness=THICKNESS,
            scene=self.O)
        self.O = YadeShearClock(self.O, self.cosim, self.loop)

    def drive(self, speed):
        self.shear.velocity = speed

    def yade_lower_force(self):
        """YADE's horizontal force on the lower Boxes [N]."""
        from yade import O
        return sum(O.forces.f(i)[0] for i in self.yade_ids[:3])


def run(suction, spacing, yade, log):
    """run_test with ShearBox or YadeShearBox; returns (peak [Pa], box, wall seconds)."""
    start = time.monotonic()
    plain = c2.ShearBox
    c2.ShearBox = YadeShearBox if yade else plain
    try:
        _, peak, box = c2.run_test(suction, spacing, log=log)
    finally:
        c2.ShearBox = plain
    return peak, box, time.monotonic() - start


def parse_args(argv):
    p = argparse.ArgumentParser(prog="yade_case2.py", description=__doc__.split("\n")[0])
    p.add_argument("--quick", action="store_true")
    p.add_argument("--radius", type=float, default=0.15)
    p.add_argument("--loop", action="store_true")
    p.add_argument("--out", type=pathlib.Path)
    args = p.parse_args(argv)
    if not 0 < args.radius * ref.R < ref.wall_radius():
        p.error(f"--radius: r / R must be in (0, {ref.wall_radius() / ref.R:.3f}) "
                f"(got {args.radius})")
    return args


def main(argv):
    args = parse_args(argv)
    import_capnmm("yade_case2")

    def log(text):
        print(text, flush=True)

    suction = ref.TS / (args.radius * ref.R)
    spacing = (QUICK_SPACING if args.quick else SPACING) * ref.R
    YadeShearBox.loop = args.loop
    log(f"yade_case2: Sm = {suction / 1e3:.2f} kPa (r = {args.radius} R), standalone")
    alone, _, alone_s = run(suction, spacing, False, log)
    log("yade_case2: the same through YADE walls")
    peak, box, yade_s = run(suction, spacing, True, log)
    capnmm_lower = sum(b.force[0] for b in box.lower) * THICKNESS
    result = dict(suction=suction, radius=args.radius * ref.R, spacing=spacing,
                  standalone=dict(peak=alone, wall_seconds=alone_s),
                  yade=dict(peak=peak, wall_seconds=yade_s, loop=args.loop,
                            lower_force=box.yade_lower_force(), capnmm_lower_force=capnmm_lower,
                            steps=box.O.iter, reference=ref.tau_polygon(args.radius * ref.R)),
                  ratio=peak / alone, thickness=THICKNESS)
    log(f"yade_case2: peak tau YADE-driven {peak:.6g} Pa, standalone {alone:.6g} Pa "
        f"(ratio - 1 = {peak / alone - 1:+.4%}); wall {yade_s:.0f} s, {alone_s:.0f} s")
    text = json.dumps(result)
    print("YADE_CASE2 " + text, flush=True)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        atomic_write(args.out / "yade_case2.json", lambda f: f.write(text.encode()))
    return 0 if math.isfinite(peak) else 1


main(sys.argv[1:])
