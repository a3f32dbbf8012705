#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Specimens A and B: the water retention of generated soil skeletons (issue 5, hydraulic part).

Run
===

    PYTHONPATH=build/python /usr/bin/python3 scripts/specimens.py
    PYTHONPATH=build/python /usr/bin/python3 scripts/specimens.py --quick --out /tmp/spec

    --quick     0.45 mm x 0.45 mm specimens (A's largest grain needs twice its 0.21 mm), four
                saturations (for CI)
    --out DIR   output folder (default: out/specimens under the repository root)
    --seed N    skeleton seed (default 1)

Description
===========

Each specimen is a capnmm.pack skeleton (0.55 mm x 0.6 mm, porosity 21 %, d50 = 0.053 mm,
d60/d10 = 2.7 for A and 1.3 for B; doc/skeleton.md) standing in the sample box of outer size
0.9 mm x 0.8 mm (a bottom plate and two side walls, contact angle 60 deg) with the seed's
Table 2 grain contact angle 4 deg and Ts = 72.75 mN/m. For each target saturation Sr the
capillary solver finds, by volume control, the common meniscus radius whose water fills Sr of
the specimen's pore space (the domain is the specimen rectangle), warm-started from the last
point: suction Sm = Ts / r, the number of menisci N and chi = wetted length / grain perimeter.

The skeleton's grains touch along shared faces (coordination ~2.9 for A, ~3.3 for B;
doc/skeleton.md); faces closer than 1e-6 d50 count as contact, with no water between them, so
chi can only approach the grains' pore-facing share of their perimeter, 1 - contact_fraction -
wall_face_fraction. The compression study and the comparison with the seed
(doc/study.md) follow in the same script later (issue 5).

Outputs in DIR: results.json ({A, B}: grains, porosity, d50, cu, coordination, contact_fraction
(grain-grain contact length / grain perimeter), wall_face_fraction (grain faces on the walls), swcc {saturation, suction, n_menisci, chi}), swcc.png (Sr against log Sm), menisci_chi.png (N and chi against Sr),
water_<specimen>_<Sr>.png.
"""

import argparse
import json
import math
import pathlib
import sys
import time

import numpy as np

from script_support import REPO, atomic_write, import_capnmm, save_png

POROSITY, D50, TS = 0.21, 0.053e-3, 0.07275
SPECIMENS = {"A": 2.7, "B": 1.3}               # d60/d10
GRAIN_ANGLE, WALL_ANGLE = math.radians(4), math.radians(60)
BOX = (0.9e-3, 0.8e-3)                           # outer size of the sample box [m]
PICTURES = (0.035, 0.35, 0.65, 0.95)
CONTACT_TOLERANCE = 1e-6 * D50                   # faces this close touch: no water between [m]


def parse_args(argv=None):
    p = argparse.ArgumentParser(description="Water retention of specimens A and B.")
    p.add_argument("--quick", action="store_true", help="small specimens, few points (for CI)")
    p.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "specimens", metavar="DIR",
                   help="output folder (default: %(default)s)")
    p.add_argument("--seed", type=int, default=1, help="skeleton seed (default: %(default)s)")
    return p.parse_args(argv)


def saturations(quick):
    """Target Sr of the SWCC, dense where the curve bends (pendular start, near saturation)."""
    if quick:
        return list(PICTURES)
    return [0.01, 0.02, 0.035, 0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.35, 0.45, 0.55, 0.65, 0.75,
            0.85, 0.9, 0.95, 0.97]


def specimen_bodies(skeleton, width, height):
    """The grains and the sample box (bottom plate, side walls) around [0, width] x [0, height]."""
    from capnmm import Polygon, rectangle
    side = 0.5 * (BOX[0] - width)
    bottom = BOX[1] - height - 0.1e-3      # 0.1 mm left above the specimen for a loading plate
    grains = [Polygon(v, contactAngle=GRAIN_ANGLE) for v in skeleton.polygons]
    walls = [rectangle((-side, -bottom), (width + side, 0), contactAngle=WALL_ANGLE, wall=True),
             rectangle((-side, 0), (0, height + 0.1e-3), contactAngle=WALL_ANGLE, wall=True),
             rectangle((width, 0), (width + side, height + 0.1e-3), contactAngle=WALL_ANGLE,
                       wall=True)]
    return grains, walls


def wall_face_length(polygons, width):
    """Length of the grains' edges that lie on the sample box's walls (sides, bottom) [m]."""
    eps = 1e-9 * width
    total = 0.0
    for v in polygons:
        w = np.roll(v, -1, axis=0)
        for coord, value in ((0, 0.0), (0, width), (1, 0.0)):
            on = (np.abs(v[:, coord] - value) < eps) & (np.abs(w[:, coord] - value) < eps)
            total += np.hypot(*(w - v)[on].T).sum()
    return total


def draw_water(result, grains, walls, path, title):
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.2, 5.2))
    for b in walls:
        ax.fill(*b.shape.vertices.T, color="0.85", ec="0.5", lw=0.4)
    for g in grains:
        ax.fill(*g.shape.vertices.T, color="tan", ec="k", lw=0.3)
    for w in result.water:
        ax.fill(*np.asarray(w.outer).T, color="tab:blue", lw=0)
        for hole in w.holes:
            ax.fill(*np.asarray(hole).T, color="white", lw=0)
    lo = min(g.shape.vertices[:, 0].min() for g in grains)
    hi = max(g.shape.vertices[:, 0].max() for g in grains)
    top = max(g.shape.vertices[:, 1].max() for g in grains)
    ax.set(xlim=(lo - 0.02e-3, hi + 0.02e-3), ylim=(-0.02e-3, top + 0.02e-3), aspect="equal")
    ax.set_title(title, fontsize=10)
    ax.set_xticks([]), ax.set_yticks([])
    fig.tight_layout()
    save_png(fig, path)


def swcc(capnmm, name, grains, walls, width, height, targets, out, log):
    """Volume-controlled sweep over targets; returns the swcc dict and writes the pictures."""
    pore = width * height - sum(g.area for g in grains)
    domain = [(0, 0), (width, 0), (width, height), (0, height)]
    rows = {k: [] for k in ("saturation", "suction", "radius", "n_menisci", "chi", "matched")}
    guess, start = None, time.monotonic()
    for k, sr in enumerate(targets):
        res = capnmm.solve_capillary(grains + walls, water_area=sr * pore, surface_tension=TS,
                                     domain=domain, pore_area=pore, guess_radius=guess,
                                     contact_tolerance=CONTACT_TOLERANCE)
        guess = res.radius
        for key, value in (("saturation", res.saturation), ("suction", res.suction),
                           ("radius", res.radius), ("n_menisci", res.nMenisci),
                           ("chi", res.chi), ("matched", res.areaMatched)):
            rows[key].append(value)
        elapsed = time.monotonic() - start
        log(f"  {name}: Sr {res.saturation:.3f} (target {sr:.3f}), Sm {res.suction / 1e3:8.2f} kPa, "
            f"N {res.nMenisci:4d}, chi {res.chi:.3f}; point {k + 1}/{len(targets)}, "
            f"ETA {elapsed / (k + 1) * (len(targets) - k - 1):.0f} s")
        if sr in PICTURES:
            draw_water(res, grains, walls, out / f"water_{name}_{100 * sr:g}.png",
                       f"specimen {name}: Sr = {res.saturation:.1%}, Sm = {res.suction / 1e3:.1f} kPa")
    return rows


def main(argv=None):
    args = parse_args(argv)
    capnmm = import_capnmm("specimens")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    width, height = (0.45e-3, 0.45e-3) if args.quick else (0.55e-3, 0.6e-3)
    targets = saturations(args.quick)

    def log(text):
        print(text, flush=True)

    results = {}
    for name, cu in SPECIMENS.items():
        skeleton = capnmm.pack.generate(width, height, porosity=POROSITY, d50=D50, cu=cu,
                                        seed=args.seed)
        log(f"specimens: {name}: {skeleton.count} grains, porosity {skeleton.porosity:.4f}, "
            f"d50 {skeleton.d50 * 1e3:.4f} mm, d60/d10 {skeleton.cu:.3f}")
        grains, walls = specimen_bodies(skeleton, width, height)
        perimeter = sum(g.perimeter for g in grains)
        touching = 2 * sum(length for _, _, length in skeleton.contacts) / perimeter
        on_walls = wall_face_length(skeleton.polygons, width) / perimeter
        results[name] = dict(grains=skeleton.count, porosity=skeleton.porosity, d50=skeleton.d50,
                             cu=skeleton.cu, width=width, height=height, seed=args.seed,
                             coordination=skeleton.coordination, contact_fraction=touching,
                             wall_face_fraction=on_walls,
                             swcc=swcc(capnmm, name, grains, walls, width, height, targets, out,
                                       log))

    fig, ax = plt.subplots(figsize=(6, 4.2))
    for name, r in results.items():
        ax.semilogx(np.array(r["swcc"]["suction"]) / 1e3, r["swcc"]["saturation"], "o-",
                    label=f"specimen {name} ({r['grains']} grains)")
    ax.set(xlabel="matric suction Sm [kPa]", ylabel="degree of saturation Sr",
           title="SWCC (skeleton as generated)", ylim=(0, 1))
    ax.legend()
    fig.tight_layout()
    save_png(fig, out / "swcc.png")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for name, r in results.items():
        axes[0].plot(r["swcc"]["saturation"], r["swcc"]["n_menisci"], "o-", label=name)
        axes[1].plot(r["swcc"]["saturation"], r["swcc"]["chi"], "o-", label=name)
    axes[0].set(xlabel="Sr", ylabel="number of menisci N")
    axes[1].set(xlabel="Sr", ylabel="chi = wetted length / perimeter", ylim=(0, 1))
    for ax in axes:
        ax.legend()
    fig.tight_layout()
    save_png(fig, out / "menisci_chi.png")
    text = (json.dumps(results, indent=2) + "\n").encode()
    atomic_write(out / "results.json", lambda f: f.write(text))
    # Where area(r) jumps across a target (a bridge forming across a gap starts with a finite
    # water area) the solve keeps the state without that bridge: each point is still a
    # consistent (Sr, Sm) pair, a little drier than aimed at.
    misses = [f"{n} {t:.3f} -> {s:.4f}" for n, r in results.items()
              for t, s in zip(targets, r["swcc"]["saturation"]) if abs(s - t) > 1e-4]
    log("specimens: done" + (f"; in a jump of area(r): {', '.join(misses)}" if misses else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
