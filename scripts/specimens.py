#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Specimens A and B: water retention and 300 kPa compression of generated soil skeletons,
dry and wet (issue 5; the report is doc/study.md).

Run
===

    PYTHONPATH=build/python /usr/bin/python3 scripts/specimens.py              # full study
    PYTHONPATH=build/python /usr/bin/python3 scripts/specimens.py --resume     # after a kill
    PYTHONPATH=build/python /usr/bin/python3 scripts/specimens.py --quick --out /tmp/spec

    --quick               0.45 mm x 0.45 mm specimens (A's largest grain needs twice its
                          0.21 mm), four saturations, a coarser cover, shorter stages (for CI)
    --out DIR             output folder (default: out/specimens under the repository root)
    --seed N              skeleton seed (default 1)
    --size S              the grain size the grading refers to: area (default; the area-
                          equivalent diameter), feret_max or feret_min (doc/skeleton.md)
    --fabric F            contact (default): neighbours touch along shared faces; loose: every
                          power cell shrunk to its grain, a gap between all neighbours
    --specimens A B       which specimens (default both)
    --checkpoint-every S  wall seconds between checkpoints of a compression (default 60)
    --resume              continue from DIR/checkpoints: finished parts are read back, a
                          compression in progress restarts from its last checkpoint and runs
                          on bit for bit as if never stopped

Description
===========

1. Skeleton: capnmm.pack (0.55 mm x 0.6 mm, porosity 21 %, d50 = 0.053 mm, d60/d10 = 2.7 for A
   and 1.3 for B; doc/skeleton.md) in the sample box of outer size 0.9 mm x 0.8 mm: bottom
   plate, side walls and a loading plate resting on the top faces (contact angle 60 deg, E 200
   GPa, frictionless), grains with the seed's Table 2 properties (E 10 GPa, nu 0.3, rho 2650,
   phi 25 deg, theta 4 deg), Ts = 72.75 mN/m.
2. SWCC: for each target saturation Sr the capillary solver finds, by volume control, the common
   meniscus radius whose water fills Sr of the pore space of the specimen rectangle (warm-started
   from the last point): suction Sm = Ts / r, menisci N, chi = wetted length / grain perimeter,
   suction stress chi Sm. Faces closer than 1e-6 d50 count as contact (no water between), so
   with touching grains chi can only approach the pore-facing share of the perimeter,
   1 - contact_fraction - wall_face_fraction.
3. Compression (specimen_compression.py): NMM grains (cover side 0.8 d50), gravity, a free
   loading plate; settle to equilibrium, ramp the plate's load to 300 kPa, hold it to equilibrium
   (unbalanced force < 1e-3) or a step limit; dry, and wet at the suction that holds Sr = 45 %
   in the uncompressed specimen (a suction-controlled test: the water is re-solved at that
   suction every 500 steps as the grains move). Settlement = the plate's descent after settling.
4. SWCC after compression: the sweep of 2. on the wet specimen's deformed grains and plate.

Outputs in DIR: results.json ({A, B}: grains, porosity, d50, cu, coordination, contact_fraction,
wall_face_fraction, swcc and swcc_after_compression {saturation, suction, radius, n_menisci, chi,
suction_stress, matched, net_force (|sum of the capillary forces| / largest body force)},
settlement_dry, settlement_wet [m], wet_suction, wet_saturation, compression {dry, wet}: settlement history, floor reaction, steps, equilibrium, wall seconds),
swcc.png, menisci_chi.png, compression.png, before_after.png (SWCC, chi and chi Sm before and
after compression), water_<specimen>_<Sr>.png and water_<specimen>_<Sr>_after.png.
Progress: one line per 2000 steps (stage, step, time, load, settlement, unbalanced, ETA bound).
"""

import argparse
import json
import math
import pathlib
import shutil
import sys
import time

import numpy as np

from script_support import REPO, atomic_write, import_capnmm, save_png
from specimen_compression import (PRESSURE, Compression, box_parts, clear_checkpoints,
                                  pore_area, specimen_domain)

POROSITY, D50, TS = 0.21, 0.053e-3, 0.07275
SPECIMENS = {"A": 2.7, "B": 1.3}               # d60/d10
GRAIN_ANGLE, WALL_ANGLE = math.radians(4), math.radians(60)
SR_WET = 0.45                                    # saturation of the wet compression
SPACING, QUICK_SPACING = 0.8, 1.0                # NMM cover side / d50 (full, --quick)
FABRICS = {"contact": "contact", "loose": "shrink"}   # --fabric -> capnmm.pack cut
PICTURES = (0.035, 0.35, 0.65, 0.95)
CONTACT_TOLERANCE = 1e-6 * D50                   # faces this close touch: no water between [m]


def parse_args(argv=None):
    p = argparse.ArgumentParser(description="Water retention of specimens A and B.")
    p.add_argument("--quick", action="store_true", help="small specimens, few points (for CI)")
    p.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "specimens", metavar="DIR",
                   help="output folder (default: %(default)s)")
    p.add_argument("--seed", type=int, default=1, help="skeleton seed (default: %(default)s)")
    p.add_argument("--fabric", choices=sorted(FABRICS), default="contact",
                   help="contact: neighbours touch along shared faces (default); loose: every "
                        "cell shrunk, a gap between all neighbours")
    p.add_argument("--size", choices=("area", "feret_max", "feret_min"), default="area",
                   help="grain size the grading refers to (capnmm.pack; default: %(default)s)")
    p.add_argument("--specimens", nargs="+", choices=sorted(SPECIMENS), default=sorted(SPECIMENS),
                   help="which specimens to run (default: both)")
    p.add_argument("--checkpoint-every", type=float, default=60.0, metavar="SECONDS",
                   help="wall time between checkpoints of a compression (default: %(default)s)")
    p.add_argument("--resume", action="store_true",
                   help="continue from DIR/checkpoints (a killed run) instead of starting over")
    return p.parse_args(argv)


def saturations(quick):
    """Target Sr of the SWCC, dense where the curve bends (pendular start, near saturation)."""
    if quick:
        return list(PICTURES)
    return [0.01, 0.02, 0.035, 0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.35, 0.45, 0.55, 0.65, 0.75,
            0.85, 0.9, 0.95, 0.97]


def specimen_bodies(polygons, width, top):
    """Rigid polygons of the grains and of the sample box (bottom plate, side walls, loading
    plate resting at height `top`) around the specimen [0, width] x [0, top]."""
    from capnmm import Polygon, rectangle
    grains = [Polygon(v, contactAngle=GRAIN_ANGLE) for v in polygons]
    walls = [rectangle(*corners, contactAngle=WALL_ANGLE, wall=True)
             for corners in box_parts(width, top).values()]
    return grains, walls


def wall_face_length(polygons, width, height):
    """Length of the grains' edges on the sample box (sides, bottom, loading plate) [m]."""
    eps = 1e-9 * width
    total = 0.0
    for v in polygons:
        w = np.roll(v, -1, axis=0)
        for coord, value in ((0, 0.0), (0, width), (1, 0.0), (1, height)):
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


def swcc(capnmm, label, grains, walls, width, top, targets, pictures, log):
    """Volume-controlled sweep over the target saturations of the specimen [0, width] x [0, top]
    (warm-started from the last radius); returns the swcc dict. pictures: {Sr: png path}."""
    pore, domain = pore_area(width, top, grains), specimen_domain(width, top)
    rows = {k: [] for k in ("saturation", "suction", "radius", "n_menisci", "chi",
                            "suction_stress", "matched", "net_force")}
    guess, start = None, time.monotonic()
    for k, sr in enumerate(targets):
        res = capnmm.solve_capillary(grains + walls, water_area=sr * pore, surface_tension=TS,
                                     domain=domain, pore_area=pore, guess_radius=guess,
                                     contact_tolerance=CONTACT_TOLERANCE)
        guess = res.radius
        for key, value in (("saturation", res.saturation), ("suction", res.suction),
                           ("radius", res.radius), ("n_menisci", res.nMenisci),
                           ("chi", res.chi), ("suction_stress", res.chi * res.suction),
                           ("matched", res.areaMatched),
                           ("net_force", res.balance.relativeForce)):
            rows[key].append(value)
        elapsed = time.monotonic() - start
        log(f"  {label}: Sr {res.saturation:.3f} (target {sr:.3f}), "
            f"Sm {res.suction / 1e3:8.2f} kPa, "
            f"N {res.nMenisci:4d}, chi {res.chi:.3f}; point {k + 1}/{len(targets)}, "
            f"ETA {elapsed / (k + 1) * (len(targets) - k - 1):.0f} s")
        if sr in pictures:
            draw_water(res, grains, walls, pictures[sr],
                       f"{label}: Sr = {res.saturation:.1%}, Sm = {res.suction / 1e3:.1f} kPa")
    return rows


def swcc_knees(saturation, suction):
    """The two knees of an SWCC: where the adjacent lines of the best three-segment
    least-squares fit of log10 Sm against Sr cross (segments of >= 2 consecutive points); they
    split the curve into the seed's three stages."""
    x, y = np.asarray(saturation, dtype=float), np.log10(np.asarray(suction, dtype=float))
    best_cost, best = math.inf, None
    for i in range(2, len(x) - 3):
        for j in range(i + 2, len(x) - 1):
            parts = (slice(0, i), slice(i, j), slice(j, None))
            lines = [np.polyfit(x[p], y[p], 1) for p in parts]
            cost = sum(float(np.sum((np.polyval(l, x[p]) - y[p]) ** 2))
                       for l, p in zip(lines, parts))
            if cost < best_cost and all(l1[0] != l2[0] for l1, l2 in zip(lines, lines[1:])):
                best_cost = cost
                best = [float((l2[1] - l1[1]) / (l1[0] - l2[0]))
                        for l1, l2 in zip(lines, lines[1:])]
    return best


def cached(store, key, compute):
    """compute()'s JSON-able result, kept in store/key.json so that a resumed run skips it."""
    path = store / f"{key}.json"
    if path.exists():
        return json.loads(path.read_text())
    value = compute()
    text = json.dumps(value).encode()
    atomic_write(path, lambda f: f.write(text))
    return value


def wet_suction(capnmm, grains, walls, width, height):
    """The suction at which the uncompressed specimen holds SR_WET of its pores [Pa]."""
    pore = pore_area(width, height, grains)
    res = capnmm.solve_capillary(grains + walls, water_area=SR_WET * pore, surface_tension=TS,
                                 domain=specimen_domain(width, height), pore_area=pore,
                                 contact_tolerance=CONTACT_TOLERANCE)
    return dict(suction=res.suction, saturation=res.saturation)


def specimen(capnmm, name, cu, args, store, log):
    """Everything about one specimen: skeleton, SWCC, dry and wet compression, SWCC after."""
    width, height = (0.45e-3, 0.45e-3) if args.quick else (0.55e-3, 0.6e-3)
    targets = saturations(args.quick)
    skeleton = capnmm.pack.generate(width, height, porosity=POROSITY, d50=D50, cu=cu,
                                    seed=args.seed, cut=FABRICS[args.fabric], size=args.size)
    log(f"specimens: {name}: {skeleton.count} grains, porosity {skeleton.porosity:.4f}, "
        f"d50 {skeleton.d50 * 1e3:.4f} mm, d60/d10 {skeleton.cu:.3f} ({args.size} size), "
        f"fabric {args.fabric}")
    polygons = [v.tolist() for v in skeleton.polygons]
    grains, walls = specimen_bodies(polygons, width, height)
    perimeter = sum(g.perimeter for g in grains)
    touching = 2 * sum(length for _, _, length in skeleton.contacts) / perimeter
    on_walls = wall_face_length(skeleton.polygons, width, height) / perimeter
    pictures = {sr: args.out / f"water_{name}_{100 * sr:g}.png" for sr in PICTURES}
    before = cached(store, f"swcc_{name}", lambda: swcc(
        capnmm, f"specimen {name}", grains, walls, width, height, targets, pictures, log))
    wet = cached(store, f"wet_{name}", lambda: wet_suction(capnmm, grains, walls, width, height))
    spacing = (QUICK_SPACING if args.quick else SPACING) * D50
    runs = {}
    for state, suction in (("dry", None), ("wet", wet["suction"])):
        def compress():
            held = f" at Sm {suction / 1e3:.2f} kPa (Sr {wet['saturation']:.3f})" if suction else ""
            log(f"specimens: {name} {state}: compression to {PRESSURE / 1e3:.0f} kPa{held}")
            test = Compression(polygons, width, height, spacing, GRAIN_ANGLE, WALL_ANGLE, suction,
                               CONTACT_TOLERANCE, args.quick)
            result = test.run(f"{name} {state}", store / f"{name}_{state}", args.checkpoint_every,
                              log)
            log(f"specimens: {name} {state}: settlement {result['settlement']:.4e} m after "
                f"{result['steps']} steps ({result['wall_seconds']:.0f} s), equilibrium "
                f"{result['equilibrium']}")
            return result
        runs[state] = cached(store, f"compression_{name}_{state}", compress)
        clear_checkpoints(store / f"{name}_{state}")
    top = runs["wet"]["plate_bottom"]
    grains_after, walls_after = specimen_bodies(runs["wet"]["polygons"], width, top)
    pictures_after = {sr: args.out / f"water_{name}_{100 * sr:g}_after.png" for sr in PICTURES}
    after = cached(store, f"swcc_after_{name}", lambda: swcc(
        capnmm, f"specimen {name} after compression", grains_after, walls_after, width, top,
        targets, pictures_after, log))
    compression = {state: {k: v for k, v in r.items() if k != "polygons"}
                   for state, r in runs.items()}
    return dict(grains=skeleton.count, porosity=skeleton.porosity, d50=skeleton.d50,
                cu=skeleton.cu, width=width, height=height, seed=args.seed, fabric=args.fabric,
                size=args.size,
                coordination=skeleton.coordination, contact_fraction=touching,
                wall_face_fraction=on_walls, swcc=before,
                settlement_dry=runs["dry"]["settlement"], settlement_wet=runs["wet"]["settlement"],
                wet_suction=wet["suction"], wet_saturation=wet["saturation"],
                compression=compression, swcc_after_compression=after,
                swcc_knees=swcc_knees(before["saturation"], before["suction"]),
                swcc_knees_after=swcc_knees(after["saturation"], after["suction"]))


def plot_study(results, out):
    """swcc.png, menisci_chi.png, compression.png and before_after.png from the results."""
    import matplotlib.pyplot as plt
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

    fig, axes = plt.subplots(1, len(results), figsize=(5 * len(results), 4), squeeze=False)
    for ax, (name, r) in zip(axes[0], results.items()):
        for state, style in (("dry", "k-"), ("wet", "b-")):
            run = r["compression"][state]
            h = run["history"]
            ax.plot(np.array(h["step"]) / 1e3, np.array(h["settlement"]) * 1e6, style,
                    label=f"{state}: {run['settlement'] * 1e6:.3f} um")
        ax.set(xlabel="step / 1000", ylabel="settlement of the loading plate [um]",
               title=f"specimen {name}: {PRESSURE / 1e3:.0f} kPa")
        ax.legend()
    fig.tight_layout()
    save_png(fig, out / "compression.png")

    fig, axes = plt.subplots(len(results), 3, figsize=(14, 4 * len(results)), squeeze=False)
    for row, (name, r) in zip(axes, results.items()):
        for key, style, text in (("swcc", "o-", "before"),
                                 ("swcc_after_compression", "s--", "after compression")):
            c = {k: np.array(v, dtype=float) for k, v in r[key].items()}
            sm = c["suction"] / 1e3
            row[0].semilogx(sm, c["saturation"], style, label=text)
            row[1].semilogx(sm, c["chi"], style, label=text)
            row[2].semilogx(sm, c["suction_stress"] / 1e3, style, label=text)
        row[0].set(xlabel="Sm [kPa]", ylabel="Sr", title=f"specimen {name}: SWCC", ylim=(0, 1))
        row[1].set(xlabel="Sm [kPa]", ylabel="chi", title="effective stress parameter",
                   ylim=(0, 1))
        row[2].set(xlabel="Sm [kPa]", ylabel="suction stress chi Sm [kPa]",
                   title="suction stress")
        for ax in row:
            ax.legend()
    fig.tight_layout()
    save_png(fig, out / "before_after.png")


def main(argv=None):
    args = parse_args(argv)
    capnmm = import_capnmm("specimens")
    import matplotlib
    matplotlib.use("Agg")
    out = args.out
    store = out / "checkpoints"
    if not args.resume and store.exists():
        shutil.rmtree(store)
    store.mkdir(parents=True, exist_ok=True)

    def log(text):
        print(text, flush=True)

    results = {name: specimen(capnmm, name, SPECIMENS[name], args, store, log)
               for name in args.specimens}
    plot_study(results, out)
    text = (json.dumps(results, indent=2) + "\n").encode()
    atomic_write(out / "results.json", lambda f: f.write(text))
    # Where area(r) jumps across a target (a bridge forming across a gap starts with a finite
    # water area) the solve keeps the state without that bridge: each point is still a
    # consistent (Sr, Sm) pair, a little drier than aimed at.
    targets = saturations(args.quick)
    misses = [f"{n} {t:.3f} -> {s:.4f}" for n, r in results.items()
              for t, s in zip(targets, r["swcc"]["saturation"]) if abs(s - t) > 1e-4]
    log("specimens: done" + (f"; in a jump of area(r): {', '.join(misses)}" if misses else ""))
    for name, r in results.items():
        c = r["swcc"]
        peak = int(np.argmax(c["n_menisci"]))
        knees = ", ".join(f"{k:.3f}" for k in r["swcc_knees"]) if r["swcc_knees"] else "-"
        log(f"specimens: {name}: SWCC knees at Sr {knees}; N peaks at {c['n_menisci'][peak]} "
            f"(Sr {c['saturation'][peak]:.3f}); chi {c['chi'][0]:.3f} ... {c['chi'][-1]:.3f}")
        log(f"specimens: {name}: settlement dry {r['settlement_dry']:.4e} m, wet "
            f"{r['settlement_wet']:.4e} m (wet / dry - 1 = "
            f"{r['settlement_wet'] / r['settlement_dry'] - 1:+.2%})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
