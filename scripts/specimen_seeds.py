#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Wet against dry settlement over several skeletons: is the difference the water or chance?

Run
===

    PYTHONPATH=build/python /usr/bin/python3 scripts/specimen_seeds.py --seeds 1 2 3 4
    PYTHONPATH=build/python /usr/bin/python3 scripts/specimen_seeds.py --quick --seeds 1 2

    --seeds N ...       skeleton seeds (default 1 2 3 4)
    --specimens A B     which specimens (default both)
    --quick             the 0.45 mm x 0.45 mm specimens of specimens.py --quick
    --out DIR           output folder (default out/specimen_seeds)
    --resume            read back the runs already finished in DIR/checkpoints

Description
===========

For each specimen and seed: the skeleton of scripts/specimens.py (capnmm.pack.generate with
that seed), the suction at which it holds Sr = 45 %, and the 300 kPa compression of
scripts/specimen_compression.py dry and wet at that suction, each run to equilibrium or its
step limit. One seed's wet / dry - 1 mixes the water's effect with the particular fabric that
collapses under the load; over the seeds, the mean and its standard error (sample standard
deviation / sqrt(n)) say whether the water's effect stands out of the scatter. Outputs
(written atomically): seeds.json (per specimen: seeds, settlement_dry, settlement_wet,
ratio = wet / dry - 1, equilibrium flags, floor_balance = floor force / (plate load + weight)
at the end, mean and standard error of the ratio) and seeds.png. A wet run rarely meets the
unbalanced-force test (every water update nudges the grains, doc/study.md); its floor balance
says how near rest it ended.
"""

import argparse
import json
import math
import pathlib
import shutil
import sys

from script_support import REPO, atomic_write, import_capnmm, save_png
from specimen_compression import Compression
from specimens import (CONTACT_TOLERANCE, D50, GRAIN_ANGLE, POROSITY, QUICK_SPACING, SPACING,
                       SPECIMENS, WALL_ANGLE, cached, specimen_bodies, wet_suction)


def parse_args(argv=None):
    p = argparse.ArgumentParser(prog="specimen_seeds.py", description=__doc__.split("\n")[0])
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4])
    p.add_argument("--specimens", nargs="+", choices=sorted(SPECIMENS), default=["A", "B"])
    p.add_argument("--quick", action="store_true", help="the --quick specimens of specimens.py")
    p.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "specimen_seeds")
    p.add_argument("--resume", action="store_true",
                   help="read back the runs already finished in DIR/checkpoints")
    args = p.parse_args(argv)
    if len(set(args.seeds)) != len(args.seeds) or min(args.seeds) < 0:
        p.error(f"--seeds: distinct integers >= 0 (got {args.seeds})")
    if args.out.exists() and not args.out.is_dir():
        p.error(f"--out: {args.out} is not a folder")
    return args


def one_seed(capnmm, name, seed, quick, store, log):
    """Dry and wet settlement of specimen `name` built with `seed`."""
    width, height = (0.45e-3, 0.45e-3) if quick else (0.55e-3, 0.6e-3)
    skeleton = capnmm.pack.generate(width, height, porosity=POROSITY, d50=D50,
                                    cu=SPECIMENS[name], seed=seed)
    polygons = [v.tolist() for v in skeleton.polygons]
    grains, walls = specimen_bodies(polygons, width, height)
    wet = cached(store, f"wet_{name}_{seed}",
                 lambda: wet_suction(capnmm, grains, walls, width, height))
    spacing = (QUICK_SPACING if quick else SPACING) * D50
    out = dict(grains=skeleton.count, suction=wet["suction"], saturation=wet["saturation"])
    for state, suction in (("dry", None), ("wet", wet["suction"])):
        def compress():
            test = Compression(polygons, width, height, spacing, GRAIN_ANGLE, WALL_ANGLE,
                               suction, CONTACT_TOLERANCE, quick)
            r = test.run(f"{name} seed {seed} {state}", store / f"run_{name}_{seed}_{state}",
                         math.inf, lambda text: None)
            log(f"specimen_seeds: {name} seed {seed} {state}: settlement "
                f"{r['settlement']:.4e} m, {r['steps']} steps, equilibrium {r['equilibrium']}, "
                f"{r['wall_seconds']:.0f} s")
            balance = -r["floor_reaction"] / (r["plate_load"] + r["weight"])
            return dict({k: r[k] for k in ("settlement", "steps", "equilibrium", "wall_seconds",
                                           "plate_velocity")}, floor_balance=balance)
        out[state] = cached(store, f"compression_{name}_{seed}_{state}", compress)
    return out


def summary(runs):
    """Per-seed ratios wet / dry - 1, their mean and standard error (None below 2 seeds)."""
    ratios = [r["wet"]["settlement"] / r["dry"]["settlement"] - 1 for r in runs]
    n = len(ratios)
    mean = sum(ratios) / n
    error = (math.sqrt(sum((x - mean) ** 2 for x in ratios) / (n - 1) / n) if n > 1 else None)
    return ratios, mean, error


def plot(results, path):
    """Wet against dry settlement per seed (log-log, the 1:1 line): how far each skeleton
    collapses, and whether the water moves it up or down; open markers: a run that ended at
    its step limit."""
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 5))
    low, high = math.inf, 0.0
    for name, r in results.items():
        dry = [1e6 * v for v in r["settlement_dry"]]
        wet = [1e6 * v for v in r["settlement_wet"]]
        rest = [a and b for a, b in zip(r["equilibrium_dry"], r["equilibrium_wet"])]
        line, = ax.plot([d for d, ok in zip(dry, rest) if ok],
                        [w for w, ok in zip(wet, rest) if ok], "o", label=f"{name}: both at rest")
        ax.plot([d for d, ok in zip(dry, rest) if not ok], [w for w, ok in zip(wet, rest) if not ok],
                "o", mfc="none", color=line.get_color(), label=f"{name}: a run at its limit")
        for seed, d, w in zip(r["seeds"], dry, wet):
            ax.annotate(str(seed), (d, w), textcoords="offset points", xytext=(4, 4), fontsize=7)
        low, high = min(low, *dry, *wet), max(high, *dry, *wet)
    ax.plot([low / 2, 2 * high], [low / 2, 2 * high], color="0.5", lw=0.8, label="wet = dry")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("dry settlement [um]")
    ax.set_ylabel("wet settlement (Sr 45 %) [um]")
    ax.set_title("300 kPa compression, one point per skeleton seed")
    ax.legend(fontsize=7)
    save_png(fig, path)


def main(argv=None):
    args = parse_args(argv)
    capnmm = import_capnmm("specimen_seeds")
    import matplotlib
    matplotlib.use("Agg")
    store = args.out / "checkpoints"
    if not args.resume and store.exists():
        shutil.rmtree(store)
    store.mkdir(parents=True, exist_ok=True)

    def log(text):
        print(text, flush=True)

    results = {}
    for name in args.specimens:
        runs = [one_seed(capnmm, name, seed, args.quick, store, log) for seed in args.seeds]
        ratios, mean, error = summary(runs)
        results[name] = dict(
            seeds=args.seeds, grains=[r["grains"] for r in runs],
            suction=[r["suction"] for r in runs],
            settlement_dry=[r["dry"]["settlement"] for r in runs],
            settlement_wet=[r["wet"]["settlement"] for r in runs],
            equilibrium_dry=[r["dry"]["equilibrium"] for r in runs],
            equilibrium_wet=[r["wet"]["equilibrium"] for r in runs],
            floor_balance_dry=[r["dry"]["floor_balance"] for r in runs],
            floor_balance_wet=[r["wet"]["floor_balance"] for r in runs],
            ratio=ratios, ratio_mean=mean, ratio_error=error)
        spread = f" +- {error:.2%}" if error is not None else ""
        log(f"specimen_seeds: {name}: wet / dry - 1 = {', '.join(f'{x:+.2%}' for x in ratios)};"
            f" mean {mean:+.2%}{spread} (s.e., {len(ratios)} seeds)")
    plot(results, args.out / "seeds.png")
    text = (json.dumps(results, indent=2) + "\n").encode()
    atomic_write(args.out / "seeds.json", lambda f: f.write(text))
    return 0


if __name__ == "__main__":
    sys.exit(main())
