#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Soil skeletons of specimens A and B: the generated grains and their grading against the target.

Run
===

    PYTHONPATH=build/python /usr/bin/python3 scripts/skeleton_gsd.py
    PYTHONPATH=build/python /usr/bin/python3 scripts/skeleton_gsd.py --quick --out /tmp/skel

    --quick     one seed per specimen (for CI); default: also 20 more seeds for the spread
    --out DIR   output folder (default: out/skeleton under the repository root)
    --seed N    seed of the pictured skeletons (default 1)
    --size M    grain size the grading refers to: area (default, sqrt(4A/pi)), feret_max or
                feret_min (largest, smallest caliper width)

Description
===========

Specimens A and B of issue 5: a 0.55 mm x 0.6 mm box, porosity 21 %, d50 = 0.053 mm and
d60/d10 = 2.7 (A) or 1.3 (B), log-normal by mass. capnmm.pack.generate draws the grain sizes,
fits a power diagram whose cells have the grains' areas over (1 - porosity), and cuts each
cell to its grain with the default cut="contact": chosen neighbours keep their shared cell edge
and touch along it, the other edges move inward (doc/skeleton.md). Grain size d is the
area-equivalent diameter sqrt(4A/pi), or the caliper width chosen with --size.

Check (exit status 1 if it fails), for every skeleton made: porosity within 1 percentage point
of the target, d50 within 5 %, d60/d10 within 10 %.

Outputs in DIR: packing.png (both skeletons, grains coloured by size, the contact network in
red), gsd.png (mass passing against size, achieved and target, semi-log), results.json (per
specimen: grains, porosity, d10, d50, d60, cu, mean vertices per grain, mean longest-chord / d,
contacts, coordination number, grains without contacts, mean and least contact length / d
(d of the smaller grain), the contact list [i, j, length], run time; with the spread over
seeds unless --quick).
"""

import argparse
import json
import pathlib
import sys
import time

import numpy as np

from script_support import REPO, atomic_write, import_capnmm, save_png

WIDTH, HEIGHT, POROSITY, D50 = 0.55e-3, 0.6e-3, 0.21, 0.053e-3  # [m], [-], [m]
SPECIMENS = {"A": 2.7, "B": 1.3}                                 # d60/d10
SPREAD_SEEDS = range(100, 120)
SIZE_LABELS = {"area": "d = sqrt(4A/pi)", "feret_max": "largest caliper width d",
               "feret_min": "smallest caliper width d"}


def parse_args(argv=None):
    p = argparse.ArgumentParser(description="Skeletons of specimens A and B and their grading.")
    p.add_argument("--quick", action="store_true", help="one seed per specimen (for CI)")
    p.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "skeleton", metavar="DIR",
                   help="output folder (default: %(default)s)")
    p.add_argument("--seed", type=int, default=1,
                   help="seed of the pictures (default: %(default)s)")
    p.add_argument("--size", choices=SIZE_LABELS, default="area",
                   help="grain-size measure of the grading (default: %(default)s)")
    return p.parse_args(argv)


def errors(s, cu):
    """(porosity error [percentage points], d50 error [%], cu error [%])."""
    return (100 * (s.porosity - POROSITY), 100 * (s.d50 / D50 - 1), 100 * (s.cu / cu - 1))


def within_targets(s, cu):
    dn, d50, dcu = errors(s, cu)
    return abs(dn) <= 1 and abs(d50) <= 5 and abs(dcu) <= 10


def longest_chord(v):
    return max(np.linalg.norm(v[:, None, :] - v[None, :, :], axis=2).ravel())


def contact_lengths_over_d(s):
    """Each contact's length over the smaller grain's size."""
    return np.array([length / min(s.sizes[i], s.sizes[j]) for i, j, length in s.contacts])


def summary(s, seconds):
    touching = {k for i, j, _ in s.contacts for k in (i, j)}
    lengths = contact_lengths_over_d(s)
    return {"grains": s.count, "porosity": s.porosity, "d10": s.d10, "d50": s.d50, "d60": s.d60,
            "cu": s.cu, "verticesPerGrain": float(np.mean([len(v) for v in s.polygons])),
            "longestChordOverD": float(np.mean([longest_chord(v) / d
                                                for v, d in zip(s.polygons, s.sizes)])),
            "contacts": len(s.contacts), "coordination": s.coordination,
            "grainsWithoutContacts": s.count - len(touching),
            "meanContactLengthOverD": float(lengths.mean()) if len(lengths) else 0.0,
            "minContactLengthOverD": float(lengths.min()) if len(lengths) else 0.0,
            "contactList": [[i, j, length] for i, j, length in s.contacts],
            "seconds": seconds}


def plot_packings(skeletons, path):
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection
    fig, axes = plt.subplots(1, len(skeletons), figsize=(5 * len(skeletons), 5.3))
    for ax, (name, s) in zip(axes, skeletons.items()):
        polys = PolyCollection([v * 1e3 for v in s.polygons], array=s.sizes * 1e3, cmap="viridis",
                               edgecolors="k", linewidths=0.3)
        ax.add_collection(polys)
        centres = np.array([v.mean(axis=0) for v in s.polygons]) * 1e3
        ax.add_collection(LineCollection([(centres[i], centres[j]) for i, j, _ in s.contacts],
                                         colors="r", linewidths=0.6))
        ax.plot([0, WIDTH * 1e3, WIDTH * 1e3, 0, 0], [0, 0, HEIGHT * 1e3, HEIGHT * 1e3, 0], "k-",
                lw=0.8)
        fig.colorbar(polys, ax=ax, shrink=0.8, label="d [mm]")
        ax.set_aspect("equal")
        ax.set_xlim(-0.01, WIDTH * 1e3 + 0.01), ax.set_ylim(-0.01, HEIGHT * 1e3 + 0.01)
        ax.set_xlabel("x [mm]"), ax.set_ylabel("y [mm]")
        ax.set_title(f"specimen {name}: {s.count} grains, porosity {100 * s.porosity:.2f} %,\n"
                     f"{len(s.contacts)} contacts (red), coordination {s.coordination:.2f}",
                     fontsize=10)
    fig.tight_layout()
    save_png(fig, path)


def plot_grading(skeletons, measure, path):
    import matplotlib.pyplot as plt
    import matplotlib
    import matplotlib.ticker
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for (name, s), colour in zip(skeletons.items(), ("C0", "C1")):
        d = np.geomspace(s.target.minSize, s.target.maxSize, 200)
        ax.semilogx(d * 1e3, 100 * s.target.passingAtSize(d), "--", color=colour,
                    label=f"{name} target (d50 {D50 * 1e3:.3f} mm, cu {SPECIMENS[name]})")
        size, passing = s.grading()
        size, passing = np.r_[size[0], size], np.r_[0, passing]
        ax.step(size * 1e3, 100 * passing, where="post", color=colour,
                label=f"{name} generated (d50 {s.d50 * 1e3:.4f} mm, cu {s.cu:.3f})")
    ax.axhline(50, color="0.7", lw=0.5)
    ax.set_xlabel(f"grain size: {SIZE_LABELS[measure]} [mm]")
    ax.set_ylabel("mass passing [%]")
    ax.set_ylim(0, 100)
    ax.xaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda x, _: f"{x:g}"))
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Grading of the skeletons (mass = area in 2D)")
    fig.tight_layout()
    save_png(fig, path)


def main(argv=None):
    args = parse_args(argv)
    capnmm = import_capnmm("skeleton_gsd.py")
    args.out.mkdir(parents=True, exist_ok=True)

    # 1. One skeleton per specimen, pictured.
    skeletons, results, ok = {}, {}, True
    for name, cu in SPECIMENS.items():
        t = time.perf_counter()
        s = capnmm.pack.generate(WIDTH, HEIGHT, POROSITY, d50=D50, cu=cu, seed=args.seed,
                                 size=args.size)
        seconds = time.perf_counter() - t
        skeletons[name], results[name] = s, summary(s, seconds)
        ok = ok and within_targets(s, cu)
        dn, d50, dcu = errors(s, cu)
        print(f"specimen {name}: {s.count} grains, porosity {100 * s.porosity:.3f} % "
              f"({dn:+.3f} pp), d10 {s.d10 * 1e3:.4f} mm, d50 {s.d50 * 1e3:.4f} mm ({d50:+.2f} %), "
              f"d60 {s.d60 * 1e3:.4f} mm, cu {s.cu:.3f} ({dcu:+.2f} %), "
              f"{len(s.contacts)} contacts, coordination {s.coordination:.2f}, {seconds * 1e3:.0f} ms")

    # 2. The spread over more seeds.
    if not args.quick:
        for name, cu in SPECIMENS.items():
            errs = []
            for seed in SPREAD_SEEDS:
                s = capnmm.pack.generate(WIDTH, HEIGHT, POROSITY, d50=D50, cu=cu, seed=seed,
                                         size=args.size)
                ok = ok and within_targets(s, cu)
                errs.append(errors(s, cu) + (s.count, s.coordination))
            e = np.array(errs)
            results[name]["spread"] = {
                "seeds": len(SPREAD_SEEDS),
                "maxAbsPorosityErrorPp": float(abs(e[:, 0]).max()),
                "maxAbsD50ErrorPercent": float(abs(e[:, 1]).max()),
                "maxAbsCuErrorPercent": float(abs(e[:, 2]).max()),
                "grains": [int(e[:, 3].min()), int(e[:, 3].max())],
                "coordination": [float(e[:, 4].min()), float(e[:, 4].mean()),
                                 float(e[:, 4].max())]}
            print(f"specimen {name}, {len(SPREAD_SEEDS)} seeds: max |error| porosity "
                  f"{abs(e[:, 0]).max():.2e} pp, d50 {abs(e[:, 1]).max():.2f} %, "
                  f"cu {abs(e[:, 2]).max():.2f} %, coordination {e[:, 4].min():.2f} to "
                  f"{e[:, 4].max():.2f} (mean {e[:, 4].mean():.2f})")

    # 3. Figures and results.
    plot_packings(skeletons, args.out / "packing.png")
    plot_grading(skeletons, args.size, args.out / "gsd.png")
    text = (json.dumps(results, indent=2) + "\n").encode()
    atomic_write(args.out / "results.json", lambda f: f.write(text))
    print("check ok" if ok else "check FAILED: a target was missed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
