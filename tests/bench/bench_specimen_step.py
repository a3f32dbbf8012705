# SPDX-License-Identifier: MIT
"""Per-step cost of the specimens' 300 kPa compression (scripts/specimen_compression.py, dry) at
the full size, on a given number of threads. Results go to doc/benchmarks.md.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/bench_specimen_step.py \\
        [--specimen A|B] [--threads T ...] [--steps N] [--repeat R]

The skeleton and scene of scripts/specimens.py (seed 1), settled 10 000 steps, then the plate
loaded with the full 300 kPa and N steps timed (default 20 000), R rounds (default 3) with the
thread counts interleaved in each round (default 1 and 2); prints microseconds per step of
each round and their medians. The first round's scene is rebuilt for each count, so every
count times the same steps (the runs are bit-for-bit equal, doc/scene.md "Threads").
"""

import argparse
import pathlib
import statistics
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))

import capnmm  # noqa: E402
from specimen_compression import PRESSURE, Compression  # noqa: E402
from specimens import (CONTACT_TOLERANCE, D50, FABRICS, GRAIN_ANGLE, POROSITY,  # noqa: E402
                       SPACING, SPECIMENS, WALL_ANGLE)

WIDTH, HEIGHT = 0.55e-3, 0.6e-3        # the full specimen (specimens.specimen)


def timed(polygons, threads, steps):
    """Microseconds per step of `steps` loaded steps after 10 000 settling steps."""
    capnmm.setThreads(threads)
    test = Compression(polygons, WIDTH, HEIGHT, SPACING * D50, GRAIN_ANGLE, WALL_ANGLE, None,
                       CONTACT_TOLERANCE, False)
    test.O.run(10_000)
    test.plate.appliedForce = (0, -PRESSURE * WIDTH)
    start = time.perf_counter()
    test.O.run(steps)
    return (time.perf_counter() - start) / steps * 1e6


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--specimen", choices=sorted(SPECIMENS), default="A")
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    p.add_argument("--steps", type=int, default=20_000)
    p.add_argument("--repeat", type=int, default=3)
    args = p.parse_args(argv)
    sk = capnmm.pack.generate(WIDTH, HEIGHT, porosity=POROSITY, d50=D50,
                              cu=SPECIMENS[args.specimen], seed=1, cut=FABRICS["contact"],
                              size="area")
    polygons = [v.tolist() for v in sk.polygons]
    print(f"specimen {args.specimen}: {len(polygons)} grains, {args.steps} steps a round")
    rounds = {t: [] for t in args.threads}
    for r in range(args.repeat):
        for t in args.threads:
            rounds[t].append(timed(polygons, t, args.steps))
            print(f"  round {r + 1}, {t} thread(s): {rounds[t][-1]:.1f} us/step", flush=True)
    base = statistics.median(rounds[args.threads[0]])
    for t, values in rounds.items():
        m = statistics.median(values)
        print(f"{t} thread(s): median {m:.1f} us/step (min {min(values):.1f}, max "
              f"{max(values):.1f}); {args.threads[0]} thread(s) / this = {base / m:.2f}")


if __name__ == "__main__":
    main(sys.argv[1:])
