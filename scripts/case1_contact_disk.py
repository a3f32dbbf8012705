#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Case 1: the ideal contact-disk model (four touching grains in a 2x2 square).

Run
===

    PYTHONPATH=build/python /usr/bin/python3 scripts/case1_contact_disk.py
    PYTHONPATH=build/python /usr/bin/python3 scripts/case1_contact_disk.py --quick --out /tmp/c1

    --quick     fewer points (for CI; a few seconds)
    --out DIR   output folder (default: out/case1 under the repository root)

Without PYTHONPATH the script falls back to the package built in <repo>/build/python.

Description
===========

The validation case of section 4.1 of the paper: four equal grains, radius R = 0.01 mm, centres
at (+-R, +-R), touching their two neighbours at one point; contact angle 0, surface tension
Ts = 72.75 mN/m, grains fixed. As in the paper the grains are regular 36-gons with their vertices
on the circles of radius R and a vertex pointing at each neighbour, so neighbours touch vertex to
vertex.

Every meniscus has the same radius r (suction Sm = Ts / r). For disks, r = R (sec a - 1) with a
the half-filling angle, each meniscus holds A_m = R^2 [tan a - a - (sec a - 1)^2 (pi/2 - a)], and
the cluster holds 8 A_m (4 menisci in the central pore, 4 outside) until the four central-pore
menisci meet at a = 45 deg, r = R (sqrt 2 - 1), where the central pore fills
(doc/derivations.md §3). The exact 36-gon geometry (doc/derivations.md §4) is computed as well:
at the same r a 36-gon wedge holds between 0.27x and 1.6x the disk's water (a = 2 ... 45 deg),
and its pore fills at its inscribed radius R (sqrt 2 - cos 5 deg) = 0.41802 R (a = 45.15 deg)
instead. Results and discussion: doc/validation.md.

The script runs

  (a) a suction-controlled sweep: for a from 2 to 44 deg and a few points past 45 deg,
      Sm = Ts / (R (sec a - 1)); it reports r, Sm, the water area of the whole cluster, the exact
      disk (8 A_m) and 36-gon areas, the menisci and chi; and the degree of saturation of the
      central pore (a second solve with domain = the square joining the four centres, so the
      pore area is the central pore 4R^2 - A(36-gon); Sr there is 4 wedges / central pore) and
      of the 4R x 4R bounding square (the reference area of the published Sr);
  (b) a volume-controlled sweep: for each point the exact 36-gon water area is the target and the
      solver finds r, which is compared with the exact r; one more target inside the jump of
      area(r) at the pore filling shows what the root search returns there;

and writes results.json (equal-length arrays, one entry per sweep point), table.md and the
figures area_vs_radius.png, swcc.png and water_distribution.png into the output folder.
"""

import argparse
import json
import math
import pathlib
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
import case1_reference as ref  # noqa: E402  (scripts/case1_reference.py)
from script_support import atomic_write, import_capnmm  # noqa: E402

DEG = math.pi / 180.0

# Sweep points (half-filling angles of the disk model [deg]). Past 45 deg the disk pore is full;
# 45.1 deg (r = 0.4168 R) lies between the disk's and the 36-gon's critical radius.
FULL_ALPHAS = [float(a) for a in range(2, 45)] + [44.5, 45.0, 45.1, 46.0, 48.0, 50.0, 55.0, 60.0]
QUICK_ALPHAS = [2.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 44.0, 45.0, 46.0, 50.0, 55.0]
PICTURE_ALPHAS = [10.0, 30.0, 44.0, 50.0]  # water distribution figure


def parse_args(argv=None):
    p = argparse.ArgumentParser(
        description="Case 1 validation: four touching 36-gons (ideal contact-disk model).")
    p.add_argument("--quick", action="store_true", help="fewer points (for CI)")
    p.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "case1", metavar="DIR",
                   help="output folder (default: %(default)s)")
    return p.parse_args(argv)


def to_json(x):
    """numpy scalars to Python, non-finite numbers to null."""
    if isinstance(x, dict):
        return {k: to_json(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [to_json(v) for v in x]
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(x) else None
    return x


def main(argv=None):
    args = parse_args(argv)
    capnmm = import_capnmm("case1_contact_disk")
    t_start = time.perf_counter()
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    alphas = QUICK_ALPHAS if args.quick else FULL_ALPHAS
    R, TS = ref.R, ref.TS
    print(f"case1: capnmm {capnmm.__version__}, {'quick' if args.quick else 'full'} mode, "
          f"{len(alphas)} points, output in {out}")

    # 1. Build the grains
    # Regular 36-gons, vertices on the circles of radius R, vertex 0 at angle 0: the vertices at
    # 0/90/180/270 deg point at the neighbours, which they touch. Contact angle 0, fixed grains.
    grains = [capnmm.regularPolygon(c, R, ref.N_SIDES, rotation=0.0, contactAngle=0.0)
              for c in ref.centres(R)]
    centre_sq = ref.centre_square(R)  # domain for the central pore's Sr
    bound_sq = ref.bounding_square(R)  # domain for the published (bounding-square) Sr

    def solve(**control):
        return capnmm.solve_capillary(grains, surface_tension=TS, **control)

    # 2. Exact references
    rc_disk, rc_poly = ref.disk_critical_radius(R), ref.polygon_critical_radius(R)
    pore_disk, pore_poly = ref.disk_pore_area(R), ref.polygon_pore_area(R)
    bound_poly = ref.polygon_bounding_pore_area(R)
    print(f"  central pore: disks (4-pi)R^2 = {pore_disk:.5e} m^2, 36-gons 4R^2-A = "
          f"{pore_poly:.5e} m^2; critical radius: disks {rc_disk / R:.5f} R, 36-gons "
          f"{rc_poly / R:.5f} R")

    # 3. Suction-controlled sweep
    # Three solves per point at the same suction: the whole cluster (no domain: area, menisci,
    # chi, forces), domain = centre square (central-pore Sr), domain = 4R x 4R square (Sr of the
    # published reference area).
    keys = ["alpha_deg", "radius", "suction", "water_area", "water_area_exact",
            "water_area_exact_36gon", "saturation", "saturation_exact", "saturation_exact_disk",
            "saturation_published", "saturation_bounding_square", "water_area_central_pore",
            "n_menisci", "chi", "pendular", "force_grain", "force_exact_36gon",
            "radius_exact", "radius_volume_controlled", "volume_target", "volume_iterations",
            "volume_area_matched", "radius_volume_controlled_disk_target"]
    res = {k: [] for k in keys}
    print("  (a) suction control:  alpha     r/R     Sm [kPa]   A [m^2]      A/A_36   "
          "A/A_disk  Sr(pore)  N  chi")
    for a_deg in alphas:
        a = a_deg * DEG
        r_exact = ref.disk_radius(a, R)
        sm = TS / r_exact
        whole = solve(suction=sm)
        pore = capnmm.solve_capillary(grains, suction=sm, surface_tension=TS, domain=centre_sq)
        bound = capnmm.solve_capillary(grains, suction=sm, surface_tension=TS, domain=bound_sq)
        r = whole.radius
        a36 = ref.polygon_cluster_water(r, R)
        adisk = ref.disk_cluster_water(r, R)
        pendular = r <= rc_poly
        row = dict(
            alpha_deg=a_deg, radius=r, suction=whole.suction, water_area=whole.waterArea,
            water_area_exact=adisk, water_area_exact_36gon=a36, saturation=pore.saturation,
            saturation_exact=ref.polygon_saturation(r, R),
            saturation_exact_disk=ref.disk_saturation(r, R),
            saturation_published=ref.published_saturation(a) if r <= rc_disk else None,
            saturation_bounding_square=bound.saturation,
            water_area_central_pore=pore.waterArea, n_menisci=whole.nMenisci, chi=whole.chi,
            pendular=pendular, force_grain=float(np.linalg.norm(whole.bodies[0].force)),
            # each grain carries two bridges at right angles: |F| = sqrt 2 x one bridge's force
            force_exact_36gon=math.sqrt(2.0) * ref.polygon_bridge_force(r, R) if pendular
            else None,
            radius_exact=r_exact)
        for k, v in row.items():
            res[k].append(v)
        print(f"      {a_deg:5.1f}  {r / R:8.5f}  {sm / 1e3:9.3f}  {whole.waterArea:.5e}  "
              f"{whole.waterArea / a36:8.6f}  {whole.waterArea / adisk:7.4f}  "
              f"{pore.saturation:7.4f}  {whole.nMenisci}  {whole.chi:.4f}", flush=True)

    # 4. Volume-controlled sweep
    # Target = the exact 36-gon water of each point; the root search on area(r) must return the
    # exact r. The volume solves use domain = the 4R x 4R square: without a domain the solver's
    # pore area is the enclosed central pore only and it rejects targets above it (past 45 deg
    # the cluster holds more: full pore + 4 outer wedges). Inside the square the water is the same.
    # Informative: the disk area 8 A_m as target gives the r at which 36-gons hold disk water.
    print("  (b) volume control:   alpha    target [m^2]   r/R (exact)  r/R (solver)   "
          "rel. err   iters")
    for i, a_deg in enumerate(alphas):
        r_exact = res["radius_exact"][i]
        target = ref.polygon_cluster_water(r_exact, R)
        v = capnmm.solve_capillary(grains, water_area=target, surface_tension=TS, domain=bound_sq)
        rd = None
        if r_exact <= rc_disk:
            rd = capnmm.solve_capillary(grains, water_area=ref.disk_cluster_water(r_exact, R),
                                        surface_tension=TS, domain=bound_sq).radius
        res["radius_volume_controlled"].append(v.radius)
        res["volume_target"].append(target)
        res["volume_iterations"].append(v.iterations)
        res["volume_area_matched"].append(v.areaMatched)
        res["radius_volume_controlled_disk_target"].append(rd)
        print(f"      {a_deg:5.1f}   {target:.6e}   {r_exact / R:9.6f}   {v.radius / R:9.6f}   "
              f"{v.radius / r_exact - 1:+.2e}   {v.iterations:3d}", flush=True)

    # A target inside the jump of area(r) at the 36-gon pore's inscribed radius: no r holds it;
    # the search returns the r of the jump with areaMatched = False.
    lo, hi = ref.polygon_jump(R)
    jump_target = 0.5 * (lo + hi)
    j = capnmm.solve_capillary(grains, water_area=jump_target, surface_tension=TS,
                               domain=bound_sq)
    jump = dict(target=jump_target, area_below=lo, area_above=hi, radius=j.radius,
                radius_exact=rc_poly, water_area=j.waterArea, area_matched=j.areaMatched,
                n_menisci=j.nMenisci, iterations=j.iterations)
    print(f"      jump: target {jump_target:.5e} in ({lo:.5e}, {hi:.5e}) -> "
          f"r = {j.radius / R:.6f} R"
          f" (inscribed radius {rc_poly / R:.6f} R, rel. {j.radius / rc_poly - 1:+.1e}), "
          f"areaMatched = {j.areaMatched}, N = {j.nMenisci}")

    # 5. Summary and results.json
    rr = np.array(res["radius"])
    pend = np.array(res["pendular"])
    wa, w36, wdisk = (np.array(res[k]) for k in ("water_area", "water_area_exact_36gon",
                                                  "water_area_exact"))
    err36 = np.abs(wa / w36 - 1)
    errdisk = wa / wdisk - 1
    rv = np.array(res["radius_volume_controlled"])
    err_rv = np.abs(rv / np.array(res["radius_exact"]) - 1)
    disk_pendular = rr <= rc_disk
    summary = dict(
        max_rel_area_error_vs_36gon=float(err36.max()),
        max_rel_area_error_vs_36gon_pendular=float(err36[pend].max()),
        max_abs_rel_area_difference_vs_disk_pendular=float(np.abs(errdisk[disk_pendular]).max()),
        rel_area_difference_vs_disk_range_pendular=[float(errdisk[disk_pendular].min()),
                                                     float(errdisk[disk_pendular].max())],
        max_rel_radius_error_volume_control=float(err_rv.max()),
        n_points=len(alphas), n_pendular=int(pend.sum()))
    runtime = time.perf_counter() - t_start  # solves only; the figures follow
    data = dict(
        case="Case 1: ideal contact-disk model, four touching regular 36-gons",
        mode="quick" if args.quick else "full",
        capnmm_version=capnmm.__version__,
        grain_radius=R, n_sides=ref.N_SIDES, surface_tension=TS, contact_angle=0.0,
        centres=ref.centres(R), domain_saturation=centre_sq, domain_bounding_square=bound_sq,
        pore_area_central=pore.poreArea, pore_area_central_exact_36gon=pore_poly,
        pore_area_central_exact_disk=pore_disk,
        pore_area_bounding_square=bound.poreArea, pore_area_bounding_square_exact_36gon=bound_poly,
        critical_radius_disk=rc_disk, critical_radius_36gon=rc_poly,
        notes={
            "water_area": "whole cluster (no domain), m^2",
            "water_area_exact": "disks: 8 A_m while r <= R(sqrt2-1), else (4-pi)R^2 + 4 A_m",
            "water_area_exact_36gon": "exact 36-gon geometry: 8 wedges while r <= 0.41802 R, "
                                      "else central pore + 4 wedges",
            "saturation": "central pore: solve with domain = square joining the 4 centres; "
                          "pore area = 4R^2 - A(36-gon)",
            "saturation_exact": "36-gon central pore, exact", "saturation_exact_disk":
            "disk central pore 4 A_m/((4-pi)R^2), 1 once full",
            "saturation_published": "2/(4-pi)[...] (alpha < 45 deg): 8 A_m over the 4R x 4R "
                                    "square's pore space, half the central-pore value",
            "saturation_bounding_square": "solver, domain = 4R x 4R square",
            "chi": "whole cluster: wetted length / perimeter of the 4 grains",
            "force_grain": "|force| on grain 0 [N/m]; exact: sqrt 2 x 2 Ts y0 / r (pendular)",
            "radius_volume_controlled": "volume-controlled r for target = water_area_exact_36gon"
                                        " at radius_exact (domain = 4R x 4R square)",
            "radius_volume_controlled_disk_target": "r at which the 36-gons hold 8 A_m "
                                                    "(alpha <= 45 deg)"},
        **res, volume_control_in_jump=jump, summary=summary, runtime_solves_s=runtime)
    text = json.dumps(to_json(data), indent=1, allow_nan=False).encode()
    atomic_write(out / "results.json", lambda f: f.write(text))
    atomic_write(out / "table.md", lambda f: f.write(markdown_table(res, R).encode()))
    print(f"  max |A/A_36 - 1| = {summary['max_rel_area_error_vs_36gon']:.2e}; A/A_disk - 1 in "
          f"[{summary['rel_area_difference_vs_disk_range_pendular'][0]:+.3f}, "
          f"{summary['rel_area_difference_vs_disk_range_pendular'][1]:+.3f}] (pendular); "
          f"max |r_vol/r - 1| = {summary['max_rel_radius_error_volume_control']:.2e}")
    print(f"  wrote {out / 'results.json'}, {out / 'table.md'} ({runtime:.2f} s)")

    # 6. Figures
    import matplotlib
    matplotlib.use("Agg")
    pictures = [(a, solve(radius=ref.disk_radius(a * DEG, R))) for a in PICTURE_ALPHAS]
    plot_area(out, res, R, rc_disk, rc_poly, n_curve=120 if args.quick else 400)
    plot_swcc(out, res, R, rc_disk, rc_poly, n_curve=120 if args.quick else 400)
    plot_water(out, pictures, grains, centre_sq, R)
    print(f"  wrote {out / 'area_vs_radius.png'}, {out / 'swcc.png'}, "
          f"{out / 'water_distribution.png'}")
    print(f"case1: done in {time.perf_counter() - t_start:.1f} s")
    return 0


def markdown_table(res, R):
    lines = ["| alpha [deg] | r/R | Sm [kPa] | A numeric [m^2] | A exact 36-gon [m^2] | "
             "err vs 36-gon | A exact disk [m^2] | A/A_disk - 1 | Sr pore | Sr pore exact | N | "
             "chi | r vol. ctrl err |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for i, a in enumerate(res["alpha_deg"]):
        A, A36, Ad = res["water_area"][i], res["water_area_exact_36gon"][i], \
            res["water_area_exact"][i]
        rv = res["radius_volume_controlled"][i] / res["radius_exact"][i] - 1
        lines.append(
            f"| {a:g} | {res['radius'][i] / R:.5f} | {res['suction'][i] / 1e3:.2f} | {A:.5e} | "
            f"{A36:.5e} | {A / A36 - 1:+.1e} | {Ad:.5e} | {A / Ad - 1:+.3f} | "
            f"{res['saturation'][i]:.4g} | {res['saturation_exact'][i]:.4g} | "
            f"{res['n_menisci'][i]} | {res['chi'][i]:.4f} | {rv:+.1e} |")
    return "\n".join(lines) + "\n"


def save(fig, path):
    atomic_write(path, lambda f: fig.savefig(f, format="png", dpi=100))
    import matplotlib.pyplot as plt
    plt.close(fig)


def plot_area(out, res, R, rc_disk, rc_poly, n_curve):
    """Water area of the cluster vs r: numeric points, exact disk and 36-gon curves."""
    import matplotlib.pyplot as plt
    um, um2 = 1e6, 1e12
    rmax = 1.05 * max(res["radius"])
    rs = np.unique(np.concatenate([np.geomspace(2e-4 * R, rmax, n_curve),
                                   [rc_disk, rc_poly, rc_disk * (1 + 1e-9),
                                    rc_poly * (1 + 1e-9)]]))
    disk = np.array([ref.disk_cluster_water(r, R) for r in rs])
    poly = np.array([ref.polygon_cluster_water(r, R) for r in rs])
    r = np.array(res["radius"])
    A = np.array(res["water_area"])
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.3))
    ax1.plot(rs * um, disk * um2, "k-", lw=1.2, label="exact, disks: 8 $A_m$ (eqs. 11-12)")
    ax1.plot(rs * um, poly * um2, "C0--", lw=1.2, label="exact, 36-gons")
    ax1.plot(r * um, A * um2, "o", mfc="none", color="C3", ms=5, label="capnmm, suction control")
    ax1.plot(np.array(res["radius_volume_controlled"]) * um, np.array(res["volume_target"]) * um2,
             "x", color="C2", ms=5, label="capnmm, volume control")
    ax1.axvline(rc_disk * um, color="0.6", lw=0.8, ls=":")
    ax1.text(rc_disk * um, 0.02 * A.max() * um2, r" $\alpha = 45°$: pore fills", fontsize=8,
             color="0.3")
    ax1.set_xlabel("meniscus radius r [µm]")
    ax1.set_ylabel("water area of the cluster [µm²]")
    ax1.set_title("Water area vs meniscus radius (R = 10 µm)")
    ax1.legend(fontsize=8, loc="upper left")
    ax1.grid(alpha=0.3)
    m = rs <= rc_disk
    ax2.semilogx(rs[m] / R, poly[m] / disk[m], "C0--", lw=1.2, label="exact 36-gon / disk")
    md = r <= rc_disk
    ax2.semilogx(r[md] / R, A[md] / np.array(res["water_area_exact"])[md], "o", mfc="none",
                 color="C3", ms=5, label="capnmm / disk")
    ax2.axhline(1.0, color="k", lw=0.8)
    ax2.set_xlabel("r / R")
    ax2.set_ylabel("area / disk area (same r)")
    ax2.set_title("36-gons vs disks, pendular range")
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3, which="both")
    fig.tight_layout()
    save(fig, out / "area_vs_radius.png")


def plot_swcc(out, res, R, rc_disk, rc_poly, n_curve):
    """Suction vs degree of saturation (log suction)."""
    import matplotlib.pyplot as plt
    a = np.linspace(0.5, 45.0, n_curve) * DEG
    sm_disk = ref.TS / np.array([ref.disk_radius(x, R) for x in a])
    sr_disk = np.array([ref.disk_saturation(ref.disk_radius(x, R), R) for x in a])
    sr_pub = np.array([ref.published_saturation(x) for x in a])
    rs = np.geomspace(ref.disk_radius(0.5 * DEG, R), rc_poly, n_curve)
    sr_poly = np.array([ref.polygon_saturation(r, R) for r in rs])
    kPa = 1e-3
    fig, ax = plt.subplots(figsize=(6.8, 4.8))
    ax.semilogy(100 * sr_disk, sm_disk * kPa, "k-", lw=1.2,
                label=r"analytic, disks, central pore: $4A_m/((4-\pi)R^2)$")
    ax.semilogy([100 * sr_disk[-1], 100], [sm_disk[-1] * kPa] * 2, "k:", lw=1.0)
    ax.semilogy(100 * sr_pub, sm_disk * kPa, "0.5", ls="-.", lw=1.2,
                label=r"published eq. 13: $2/(4-\pi)[\dots]$ (4R×4R square)")
    ax.semilogy(100 * sr_poly, ref.TS / rs * kPa, "C0--", lw=1.2,
                label="exact, 36-gons, central pore")
    Sr = np.array(res["saturation"])
    Sm = np.array(res["suction"])
    ax.semilogy(100 * Sr, Sm * kPa, "o", mfc="none", color="C3", ms=5,
                label="capnmm, central pore (domain = centre square)")
    ax.semilogy(100 * np.array(res["saturation_bounding_square"]), Sm * kPa, "s", mfc="none",
                color="C1", ms=4, label="capnmm, 4R×4R square")
    ax.set_xlabel("degree of saturation $S_r$ [%]")
    ax.set_ylabel("matric suction $S_m$ [kPa]")
    ax.set_title("SWCC of the four-grain cluster (R = 10 µm, θ = 0)")
    ax.set_xlim(0, 102)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7.5, loc="upper right")
    fig.tight_layout()
    save(fig, out / "swcc.png")


def plot_water(out, pictures, grains, centre_sq, R):
    """Grains, water polygons and menisci at a few radii."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import PathPatch, Polygon as MplPolygon
    from matplotlib.path import Path
    um = 1e6
    fig, axes = plt.subplots(1, len(pictures), figsize=(3.2 * len(pictures), 3.5))
    for ax, (a_deg, res) in zip(np.atleast_1d(axes), pictures):
        for g in grains:
            ax.add_patch(MplPolygon(g.vertices * um, closed=True, fc="0.85", ec="0.35", lw=0.6))
        for w in res.water:
            rings = [w.outer] + list(w.holes)
            verts = np.concatenate([np.vstack([x, x[:1]]) for x in rings]) * um
            codes = np.concatenate([[Path.MOVETO] + [Path.LINETO] * (len(x) - 1) + [Path.CLOSEPOLY]
                                    for x in rings])
            # opaque, outlined in its own colour: a filled pore comes as a ring with holes plus the
            # islands that fill them (see doc/validation.md), drawn here as their union
            ax.add_patch(PathPatch(Path(verts, codes), fc="#4a90d9", ec="#4a90d9", lw=0.6))
        for m in res.menisci:
            c, p1 = np.asarray(m.centre), np.asarray(m.point1)
            a1 = math.atan2(p1[1] - c[1], p1[0] - c[0])
            t = a1 - np.linspace(0.0, m.sweep, 60)  # sweep is clockwise about the centre
            ax.plot((c[0] + res.radius * np.cos(t)) * um, (c[1] + res.radius * np.sin(t)) * um,
                    color="C3", lw=0.9)
        sq = np.array(centre_sq + centre_sq[:1]) * um
        ax.plot(sq[:, 0], sq[:, 1], color="0.5", lw=0.6, ls="--")
        ax.set_aspect("equal")
        lim = 2.05 * R * um
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_title(f"α = {a_deg:g}°, r = {res.radius / R:.3f} R\n"
                     f"N = {res.nMenisci}, A = {res.waterArea * 1e12:.1f} µm²", fontsize=9)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("x [µm]", fontsize=8)
    fig.tight_layout()
    save(fig, out / "water_distribution.png")


if __name__ == "__main__":
    sys.exit(main())
