# SPDX-License-Identifier: MIT
"""CPU time of one capillary solve at a held suction on the study's full-size specimens (the
skeleton, box, domain, pore area and contact tolerance of scripts/specimens.py). Results go to
doc/benchmarks.md.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/bench_specimen_solve.py \\
        [--specimen A|B] [--suction KPA ...] [--seed S] [--repeat R]

For each suction (default 30, 12 and 8 kPa) it times R calls of capnmm.solve_capillary
(default 5; `time.process_time()`, which other loads on a shared machine inflate less than wall
time) and prints their median with the solve's Sr and number of menisci.
"""

import argparse
import pathlib
import statistics
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))

import capnmm  # noqa: E402
from specimen_compression import pore_area, specimen_domain  # noqa: E402
from specimens import (CONTACT_TOLERANCE, D50, FABRICS, POROSITY, SPECIMENS, TS,  # noqa: E402
                       specimen_bodies)

WIDTH, HEIGHT = 0.55e-3, 0.6e-3        # the full specimen (specimens.specimen)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--specimen", choices=sorted(SPECIMENS), default="A")
    p.add_argument("--suction", type=float, nargs="+", default=[30, 12, 8], help="[kPa]")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--repeat", type=int, default=5)
    args = p.parse_args(argv)
    sk = capnmm.pack.generate(WIDTH, HEIGHT, porosity=POROSITY, d50=D50,
                              cu=SPECIMENS[args.specimen], seed=args.seed,
                              cut=FABRICS["contact"], size="area")
    grains, walls = specimen_bodies([v.tolist() for v in sk.polygons], WIDTH, HEIGHT)
    for kpa in args.suction:
        times = []
        for _ in range(args.repeat):
            start = time.process_time()
            res = capnmm.solve_capillary(grains + walls, suction=kpa * 1e3, surface_tension=TS,
                                         domain=specimen_domain(WIDTH, HEIGHT),
                                         pore_area=pore_area(WIDTH, HEIGHT, grains),
                                         contact_tolerance=CONTACT_TOLERANCE)
            times.append(time.process_time() - start)
        print(f"{args.specimen} seed {args.seed} Sm {kpa:g} kPa: median CPU "
              f"{statistics.median(times) * 1e3:.1f} ms (min {min(times) * 1e3:.1f}, max "
              f"{max(times) * 1e3:.1f}), Sr {res.saturation:.3f}, {res.nMenisci} menisci",
              flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
