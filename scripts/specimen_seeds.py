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
    """Wet / dry - 1 per seed, with the mean and +- one standard error."""
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for k, (name, r) in enumerate(results.items()):
        x = [k + 0.1 * (i - 0.5 * (len(r["seeds"]) - 1)) for i in range(len(r["seeds"]))]
        ax.plot(x, [100 * v for v in r["ratio"]], "o", label=f"{name}: one seed each")
        if r["ratio_error"] is not None:
            ax.errorbar([k], [100 * r["ratio_mean"]], yerr=[100 * r["ratio_error"]], fmt="k_",
                        capsize=8, markersize=20)
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_xticks(range(len(results)), list(results))
    ax.set_ylabel("wet / dry settlement - 1 [%]")
    ax.set_title("Compression to 300 kPa, wet at Sr 45 %: seeds and mean +- s.e.")
    ax.legend(fontsize=8)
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
