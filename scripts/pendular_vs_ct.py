#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The pairwise pendular capillary law against the CT solver, on the same grains.

Run
===

    PYTHONPATH=build/python /usr/bin/python3 scripts/pendular_vs_ct.py
    PYTHONPATH=build/python /usr/bin/python3 scripts/pendular_vs_ct.py --quick --out /tmp/pvc

    --quick     fewer points (for CI; a few seconds)
    --out DIR   output folder (default: out/pendular_vs_ct under the repository root)

Without PYTHONPATH the script falls back to the package built in <repo>/build/python.

Description
===========

The classic DEM capillary law gives every contact its own bridge, with a closed-form force and
a rupture distance, and never lets bridges meet; the CT solver computes the water of the whole
packing at one meniscus radius r (suction Sm = Ts / r), fusing menisci that meet and filling
pores. Both run here on regular 36-gons of circumradius R = 0.01 mm touching vertex to vertex,
contact angle 0, Ts = 72.75 mN/m, at the same suction:

  (a) an isolated pair: the attraction on one grain (CT: capnmm.solve_capillary; pendular:
      Law2_VertexEdgeGeom_ContactPhys_PendularCapillary in the mechanical engine list, one step
      of free rigid bodies, the bridge's force) against r / R;
  (b) the 2x2 square of Case 1 (centres (+-R, +-R)): the force on one grain along the diagonal
      towards the pore centre. The four menisci of the central pore meet at a radius r_f found
      here by bisection on the CT solver's meniscus count (8 below, 4 above); it lies just below
      the pore's inscribed radius R (sqrt 2 - cos 5 deg) = 0.41802 R, above which no air disk
      fits (for disks both are R (sqrt 2 - 1) = 0.41421 R). Above r_f the CT solver fills the pore
      and the pendular law keeps four separate bridges. Without fusion each grain carries two
      bridges like the isolated pair's, at right angles: sqrt 2 times the pair's force; the
      script reports how far each method's 2x2 force departs from that superposition.

The pendular law treats each grain as a disk of its area-equivalent radius (0.99746 R for a
36-gon) at the polygons' real gap, so (a) measures the disk model's error for a 36-gon and (b)
adds the error of ignoring fusion. Writes results.json (the arrays and the agreement measures)
and pendular_vs_ct.png into the output folder. Discussion: doc/validation.md, "Pairwise
pendular law against the CT solver".
"""

import argparse
import json
import math
import pathlib
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
from script_support import atomic_write, import_capnmm, save_png  # noqa: E402

R = 1e-5        # circumradius of the 36-gons [m]
N_SIDES = 36
TS = 0.07275    # surface tension [N/m]

FULL_Q = np.concatenate([np.geomspace(0.02, 0.4, 24), [0.41, 0.415, 0.417, 0.419, 0.42, 0.425],
                         np.linspace(0.44, 1.0, 15)])
QUICK_Q = np.array([0.03, 0.05, 0.1, 0.2, 0.3, 0.4, 0.41, 0.425, 0.5, 0.7, 1.0])


def parse_args(argv=None):
    p = argparse.ArgumentParser(description="Pairwise pendular law against the CT solver.")
    p.add_argument("--quick", action="store_true", help="fewer points (for CI)")
    p.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "pendular_vs_ct",
                   metavar="DIR", help="output folder (default: %(default)s)")
    return p.parse_args(argv)


def gon(capnmm, centre, **kw):
    return capnmm.regularPolygon(centre, R, N_SIDES, **kw)


def ct_forces(capnmm, centres, r):
    """Force (N, 2) on every grain and the number of menisci from the CT solver at Sm = Ts / r."""
    res = capnmm.solve_capillary([gon(capnmm, c).vertices for c in centres], suction=TS / r,
                                 surface_tension=TS)
    return np.array(res.force), res.nMenisci


def pendular_forces(capnmm, centres, r):
    """Force (N, 2) on every grain and the number of bridges after one step of the pendular law
    (free rigid grains, no gravity: the step's forces are the bridges')."""
    O = capnmm.O
    O.reset()
    grains = [gon(capnmm, c, blockedDOFs="") for c in centres]
    O.bodies.append(grains)
    law = capnmm.Law2_VertexEdgeGeom_ContactPhys_PendularCapillary(suction=TS / r,
                                                                   surfaceTension=TS)
    O.engines = [capnmm.ForceResetter(), capnmm.AabbCollider(),
                 capnmm.InteractionLoop([capnmm.Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.01 * R)],
                                        [capnmm.Ip2_GrainMat_GrainMat_ContactPhys()], [law]),
                 capnmm.NmmIntegrator()]
    O.run(1)
    forces = np.array([g.force for g in grains])
    n = law.nBridges
    O.reset()
    return forces, n


SQUARE = [(-R, -R), (R, -R), (R, R), (-R, R)]


def pore_inscribed_radius(capnmm):
    """Distance from the 2x2 pore centre (0, 0) to the grain at (R, R): no air disk of radius r
    fits in the central pore above it, so the pore's menisci have met by then [m]."""
    return gon(capnmm, (R, R)).shape.signedDistance((0.0, 0.0))


def ct_fusion_radius(capnmm, upper, tol=1e-5):
    """The radius where the CT solver's four pore menisci fuse (8 menisci below, fewer above), by
    bisection between 0.9 upper and upper (the pore's inscribed radius) [m]."""
    lo, hi = 0.9 * upper, upper
    assert ct_forces(capnmm, SQUARE, lo)[1] == 8 and ct_forces(capnmm, SQUARE, hi)[1] < 8
    while hi - lo > tol * upper:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ct_forces(capnmm, SQUARE, mid)[1] == 8 else (lo, mid)
    return 0.5 * (lo + hi)


def sweep(capnmm, qs):
    pair = [(-R, 0.0), (R, 0.0)]
    square = SQUARE
    diagonal = np.array([1.0, 1.0]) / math.sqrt(2.0)  # grain 0 towards the pore centre
    out = {k: [] for k in ("pair_ct", "pair_pendular", "square_ct", "square_pendular",
                           "square_ct_menisci", "square_pendular_bridges")}
    for q in qs:
        r = q * R
        f_ct, _ = ct_forces(capnmm, pair, r)
        f_pl, n_pl = pendular_forces(capnmm, pair, r)
        assert n_pl == 1, f"pair: {n_pl} bridges at r/R = {q}"
        out["pair_ct"].append(f_ct[0, 0])
        out["pair_pendular"].append(f_pl[0, 0])
        f_ct, m_ct = ct_forces(capnmm, square, r)
        f_pl, n_pl = pendular_forces(capnmm, square, r)
        out["square_ct"].append(float(f_ct[0] @ diagonal))
        out["square_pendular"].append(float(f_pl[0] @ diagonal))
        out["square_ct_menisci"].append(int(m_ct))
        out["square_pendular_bridges"].append(int(n_pl))
        print(f"r/R {q:6.4f}: pair CT {out['pair_ct'][-1]:.5f} pendular "
              f"{out['pair_pendular'][-1]:.5f} N/m; 2x2 CT {out['square_ct'][-1]:.5f} "
              f"({m_ct} menisci) pendular {out['square_pendular'][-1]:.5f} N/m ({n_pl} bridges)",
              flush=True)
    return {k: np.array(v) for k, v in out.items()}


def relative(a, b):
    return (a - b) / np.abs(b)


def plot(qs, res, q_fusion, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True,
                             gridspec_kw={"height_ratios": [3, 1.3]})
    panels = [("pair", "(a) isolated pair: attraction on one grain"),
              ("square", "(b) 2x2 square: force on one grain towards the pore")]
    for col, (key, title) in enumerate(panels):
        ax, rel_ax = axes[0, col], axes[1, col]
        ax.plot(qs, res[key + "_ct"], "o", ms=4, color="tab:blue", label="CT solver")
        ax.plot(qs, res[key + "_pendular"], "-", color="tab:red", label="pendular law")
        rel_ax.plot(qs, 100 * relative(res[key + "_pendular"], res[key + "_ct"]), "-o", ms=3,
                    color="k", label="pendular / CT - 1")
        if key == "square":
            rel_ax.plot(qs, 100 * (res["square_ct"] / (math.sqrt(2.0) * res["pair_ct"]) - 1), "-s",
                        ms=3, color="tab:blue", label="CT: 2x2 / (sqrt 2 x pair) - 1")
            rel_ax.legend(loc="lower left", fontsize=8)
        rel_ax.axhline(0, color="0.6", lw=0.8)
        for a in (ax, rel_ax):
            a.set_xscale("log")
            a.grid(True, which="both", alpha=0.3)
            if key == "square":
                a.axvline(q_fusion, color="tab:green", ls="--", lw=1)
                a.axvspan(q_fusion, qs.max() * 1.05, color="tab:green", alpha=0.08)
        if key == "square":
            ax.text(q_fusion * 1.03, 0.92, f"pore menisci fuse\nr = {q_fusion:.4f} R",
                    transform=ax.get_xaxis_transform(), va="top", color="tab:green")
        ax.set_title(title)
        ax.set_ylabel("force [N/m]")
        ax.legend(loc="lower left")
        rel_ax.set_ylabel("difference [%]")
        rel_ax.set_xlabel("meniscus radius r / R")
    fig.suptitle("Pairwise pendular law vs CT solver, 36-gons R = 0.01 mm, theta = 0")
    fig.tight_layout()
    save_png(fig, path)


def main(argv=None):
    args = parse_args(argv)
    capnmm = import_capnmm("pendular_vs_ct")
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    qs = QUICK_Q if args.quick else FULL_Q
    q_pore = pore_inscribed_radius(capnmm) / R
    q_fusion = ct_fusion_radius(capnmm, q_pore * R) / R
    print(f"2x2 pore: inscribed radius {q_pore:.5f} R, CT menisci fuse at {q_fusion:.5f} R")
    res = sweep(capnmm, qs)
    below = qs < q_fusion * (1 - 1e-3)
    above = qs > q_fusion * (1 + 1e-3)
    pair_rel = relative(res["pair_pendular"], res["pair_ct"])
    square_rel = relative(res["square_pendular"], res["square_ct"])
    # Without fusion each grain of the square carries its two neighbours' bridges, each that of
    # the isolated pair, along the two axes: sqrt 2 times the pair's force along the diagonal.
    # The pendular law has this by construction; in the CT solver it measures the fusion.
    ct_superposition = res["square_ct"] / (math.sqrt(2.0) * res["pair_ct"]) - 1
    pendular_superposition = res["square_pendular"] / (math.sqrt(2.0) * res["pair_pendular"]) - 1
    pendular_range = qs >= 0.05
    summary = {
        "fusion_radius_over_R": q_fusion,
        "pore_inscribed_radius_over_R": q_pore,
        "pair_max_abs_rel_diff": float(np.abs(pair_rel).max()),
        "pair_max_abs_rel_diff_r_above_0.05R": float(np.abs(pair_rel[pendular_range]).max()),
        "ct_superposition_max_abs_below_fusion": float(np.abs(ct_superposition[below]).max()),
        "ct_superposition_min_abs_above_fusion": float(np.abs(ct_superposition[above]).min()),
        "pendular_superposition_max_abs": float(np.abs(pendular_superposition).max()),
        "square_max_abs_rel_diff_below_fusion": float(np.abs(square_rel[below]).max()),
        "square_min_abs_rel_diff_above_fusion": float(np.abs(square_rel[above]).min()),
        "square_max_abs_rel_diff_above_fusion": float(np.abs(square_rel[above]).max()),
    }
    print("; ".join(f"{k} {v:.4g}" for k, v in summary.items()))
    data = {"R": R, "surface_tension": TS, "n_sides": N_SIDES, "r_over_R": qs.tolist(),
            **{k: v.tolist() for k, v in res.items()},
            "pair_rel_diff": pair_rel.tolist(), "square_rel_diff": square_rel.tolist(),
            "ct_superposition": ct_superposition.tolist(),
            "pendular_superposition": pendular_superposition.tolist(),
            **summary}
    text = json.dumps(data, indent=1, allow_nan=False).encode()
    atomic_write(out / "results.json", lambda f: f.write(text))
    plot(qs, res, q_fusion, out / "pendular_vs_ct.png")
    print(f"wrote {out / 'results.json'} and {out / 'pendular_vs_ct.png'}")


if __name__ == "__main__":
    main()
