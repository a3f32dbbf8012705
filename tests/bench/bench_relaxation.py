# SPDX-License-Identifier: MIT
"""Steps and wall time to rest of the specimens' dry 300 kPa compression
(scripts/specimen_compression.py) with Cundall damping (today's protocol) and with FIRE
relaxation, over several skeletons: does FIRE reach rest in fewer steps, at the same
settlement within the skeleton-to-skeleton scatter? Results go to doc/benchmarks.md.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/bench_relaxation.py \\
        [--specimen A|B] [--seeds 1 2 3] [--quick] [--out DIR]

For each seed (the skeleton of scripts/specimens.py built with it), the two relaxations run in
turn (interleaved, the same machine state for both), one thread, no checkpoints. Prints per run
the settlement, steps, wall seconds, equilibrium and how the run ended, then per relaxation the
mean settlement and its standard error over the seeds, and per seed FIRE / damped - 1; writes
DIR/relaxation.json (atomically).
"""

import argparse
import json
import math
import pathlib
import statistics
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))

import capnmm  # noqa: E402
from script_support import atomic_write  # noqa: E402
from specimen_compression import RELAXATIONS, Compression  # noqa: E402
from specimens import (CONTACT_TOLERANCE, D50, GRAIN_ANGLE, POROSITY, QUICK_SPACING,  # noqa: E402
                       SPACING, SPECIMENS, WALL_ANGLE)


def compress(polygons, size, spacing, quick, relaxation, label):
    capnmm.setThreads(1)
    test = Compression(polygons, *size, spacing, GRAIN_ANGLE, WALL_ANGLE, None,
                       CONTACT_TOLERANCE, quick, relaxation=relaxation)
    with tempfile.TemporaryDirectory() as tmp:
        r = test.run(label, pathlib.Path(tmp) / "run", math.inf, lambda text: None)
    return {k: r[k] for k in ("settlement", "steps", "wall_seconds", "equilibrium", "ended")}


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--specimen", choices=sorted(SPECIMENS), default="B")
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--quick", action="store_true", help="the --quick specimens of specimens.py")
    p.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/bench_relaxation"))
    args = p.parse_args(argv)
    size = (0.45e-3, 0.45e-3) if args.quick else (0.55e-3, 0.6e-3)
    spacing = (QUICK_SPACING if args.quick else SPACING) * D50
    runs = {k: [] for k in RELAXATIONS}
    for seed in args.seeds:
        sk = capnmm.pack.generate(*size, porosity=POROSITY, d50=D50,
                                  cu=SPECIMENS[args.specimen], seed=seed)
        polygons = [v.tolist() for v in sk.polygons]
        for relaxation in RELAXATIONS:
            r = compress(polygons, size, spacing, args.quick, relaxation,
                         f"{args.specimen} seed {seed} {relaxation}")
            r["seed"] = seed
            runs[relaxation].append(r)
            print(f"{args.specimen} seed {seed} {relaxation:6s}: settlement {r['settlement']:.4e} m, "
                  f"{r['steps']} steps, {r['wall_seconds']:.0f} s, equilibrium "
                  f"{r['equilibrium']} ({r['ended']})", flush=True)
    summary = {}
    for relaxation, rs in runs.items():
        s = [r["settlement"] for r in rs]
        error = statistics.stdev(s) / math.sqrt(len(s)) if len(s) > 1 else None
        summary[relaxation] = dict(mean=statistics.mean(s), standard_error=error,
                                   median_steps=statistics.median(r["steps"] for r in rs))
        print(f"{relaxation:6s}: mean settlement {summary[relaxation]['mean']:.4e} m"
              + (f" +- {error:.2e} (s.e.)" if error else "")
              + f", median steps {summary[relaxation]['median_steps']:.0f}")
    ratios = [f["settlement"] / d["settlement"] - 1 for f, d in zip(runs["fire"], runs["damped"])]
    print("fire / damped - 1 per seed: " + ", ".join(f"{x:+.2%}" for x in ratios))
    args.out.mkdir(parents=True, exist_ok=True)
    result = dict(specimen=args.specimen, quick=args.quick, runs=runs, summary=summary,
                  fire_over_damped=ratios)
    atomic_write(args.out / "relaxation.json",
                 lambda f: f.write(json.dumps(result, indent=1).encode()))


if __name__ == "__main__":
    main(sys.argv[1:])
