#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Case 2: the ideal direct shear model, the two-way soil-water coupling against a closed form.

Run
===

    PYTHONPATH=build/python /usr/bin/python3 scripts/case2_direct_shear.py
    PYTHONPATH=build/python /usr/bin/python3 scripts/case2_direct_shear.py --quick --out /tmp/c2

    --quick     coarser cover, three suctions and the dry test (for CI)
    --out DIR   output folder (default: out/case2 under the repository root)

Description
===========

Sixteen regular 36-gons (circumradius R = 0.01 mm, turned 5 deg so that neighbours touch flat
to flat) in a 4 x 4 square packing fill a rigid shear box of outer size 0.15 mm x 0.09 mm
(doc/validation.md, Case 2, for the layout). The lower half (bottom plate and two side walls)
is fixed; the upper half (two side walls and the lid) moves to the right. The two halves are
split at the shear plane, between grain rows 2 and 3, by a gap of 0.05 R. There is no normal
load: the lid clears the top row by 0.02 R, so it never presses on the grains. Materials: the
seed's Table 1 (grains rho 3000 kg/m^3, E 200 GPa, nu 0.3, phi 25 deg, theta 0; box rho 9000
kg/m^3, E 200 GPa, phi 0, theta 180 deg: the box stays dry). Gravity acts (its effect is 1e-5 of
the capillary forces).

Each test: the capillary water at a fixed suction Sm (CapillaryEngine, re-solved every
50 steps on the deformed grains; faces closer than 1e-6 R touch, with no film of water between
them) pulls the packing together until it is at rest;
then the upper box is driven at a slowly ramped speed through a shear displacement of a few
1e-10 m, many times the elastic displacement at which the contacts across the shear plane start
to slide. The shear force is the horizontal reaction on the fixed lower box (the moving upper
box also feels the damping drag of the grains it carries), tau = force / A with A the plane's
length 8 R cos(5 deg). The peak is the largest value of tau averaged over a window of 1/20 of
the test (the mean over the last quarter, the sliding strength, is reported too). The same
test without water gives the dry strength, and two suctions (one with
--quick) are repeated at half the shear rate.

The suctions span the pendular range of this box: from r = 0.04 R up to the wall radius
0.248 R (Sm = 29 kPa), where the outer menisci of the grains along the box reach the dry walls
(below the fusion radius 0.409 R of the pores).

Checks (exit status 1 if one fails): dry |tau| < 1 % of the smallest wet peak; each wet peak
within 10 % of the derived reference tau_cap = (4 F / A) tan(phi), F the 36-gons' exact bridge
force (scripts/case2_reference.py); the half-rate peak within 5 % of the full-rate one.

Outputs in DIR: results.json (equal-length arrays suction, saturation, radius, nMenisci, chi,
tau_cap, tau_residual, sigma_cap, tau_reference, tau_disk, tau_published; the rate checks),
tau_vs_suction.png, shear_curves.png, failure_*.png (water and contact states at the end of a
test; displacements magnified), history_<Sm>kPa.txt.
"""

import argparse
import json
import math
import pathlib
import sys

import numpy as np

import case2_reference as ref
from script_support import REPO, atomic_write, import_capnmm, save_png

GAP = 0.05 * ref.R        # gap between the box halves at the shear plane [m]
CLEARANCE = 0.02 * ref.R  # lid above the top row: no normal load [m]
OUTER = (0.15e-3, 0.09e-3)  # box outer size [m]
SETTLE_STEPS = 6000       # capillary pull-in before shearing
SHEAR_DISPLACEMENT = 2e-10  # [m]
SHEAR_TIME = 2e-6         # [s] at the full rate (the ramp takes the first fifth)
RAMP = 0.2


def parse_args(argv=None):
    p = argparse.ArgumentParser(description="Ideal direct shear test of a wet 4 x 4 packing.")
    p.add_argument("--quick", action="store_true", help="coarse cover, short sweep (for CI)")
    p.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "case2", metavar="DIR",
                   help="output folder (default: %(default)s)")
    return p.parse_args(argv)


def sweep(quick):
    """Meniscus radii r / R of the wet tests, all below the wall radius 0.248 R where the bridges
    are isolated (case2_reference.wall_radius: beyond it the outer menisci reach the dry box
    and the closed form no longer describes the packing)."""
    radii = [0.05, 0.15, 0.22] if quick else [0.04, 0.06, 0.08, 0.1, 0.13, 0.16, 0.2, 0.23]
    assert max(radii) * ref.R < ref.wall_radius()
    return radii


class ShearBox:
    """The 16 grains, the six rigid box pieces and the engine list of one test."""

    def __init__(self, suction, spacing, update_period):
        from capnmm import (O, AabbCollider, CapillaryEngine, ForceResetter, Grain, GrainMat,
                            Ig2_Polygon_Polygon_VertexEdgeGeom, InteractionLoop,
                            Ip2_GrainMat_GrainMat_ContactPhys,
                            Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty, NmmIntegrator,
                            regularPolygon, rectangle)
        self.O = O
        O.reset()
        R, a = ref.R, ref.inradius()
        grain_mat = GrainMat(young=2e11, poisson=0.3, density=3000, frictionAngle=ref.FRICTION)
        box_mat = GrainMat(young=2e11, poisson=0.3, density=9000, frictionAngle=0.0)
        # Grains: column i, row j (rows 0-1 below the shear plane y = 0, rows 2-3 above).
        self.grains = []
        for i in range(4):
            for j in range(4):
                shape = regularPolygon((-3 * a + 2 * a * i, -3 * a + 2 * a * j), R, 36,
                                       rotation=math.pi / 36)
                self.grains.append(Grain(shape.vertices, material=grain_mat, spacing=spacing))
        O.bodies.append(self.grains)
        self.lower_ids = [4 * i + j for i in range(4) for j in (0, 1)]
        self.upper_ids = [4 * i + j for i in range(4) for j in (2, 3)]
        # Box: each half is three rigid rectangles moving together, dry and frictionless.
        X, Y, W = 0.5 * OUTER[0], 0.5 * OUTER[1], 4 * a

        def piece(x0, y0, x1, y1):
            return rectangle((x0, y0), (x1, y1), contactAngle=math.pi, wall=True,
                             material=box_mat)

        self.lower = [piece(-X, -Y, X, -W), piece(-X, -W, -W, -GAP / 2),
                      piece(W, -W, X, -GAP / 2)]
        self.upper = [piece(-X, W + CLEARANCE, X, Y), piece(-X, GAP / 2, -W, W + CLEARANCE),
                      piece(W, GAP / 2, X, W + CLEARANCE)]
        O.bodies.append(self.lower + self.upper)
        self.pore_area = (8 * a) ** 2 - 16 * ref.ref.regular_polygon_area(R, 36)
        self.capillary = None
        engines = [ForceResetter(), AabbCollider(),
                   InteractionLoop([Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.01 * R)],
                                   [Ip2_GrainMat_GrainMat_ContactPhys()],
                                   [Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()])]
        if suction is not None:
            # Contacts open and close by ~1e-13 m as the flats rock: closer than 1e-6 R they
            # touch, so no water film switches the suction on the pressed flats on and off.
            self.capillary = CapillaryEngine(suction=suction, poreArea=self.pore_area,
                                             updatePeriod=update_period,
                                             contactTolerance=1e-6 * R)
            engines.append(self.capillary)
        engines.append(NmmIntegrator(damping=0.3))
        O.engines = engines
        O.gravity = (0, -9.81)
        O.dt = 0.8 * O.criticalTimeStep()

    def tau_lower(self):
        """Shear stress from the lower box's horizontal reaction [Pa]."""
        return sum(b.force[0] for b in self.lower) / ref.plane_length()

    def tau_upper(self):
        """Shear stress from the force the upper box needs [Pa]."""
        return -sum(b.force[0] for b in self.upper) / ref.plane_length()

    def sigma_lid(self):
        """Normal stress the lid carries (the grains pushing it up) [Pa]."""
        return self.upper[0].force[1] / ref.plane_length()

    def plane_stresses(self):
        """(sigma_n, tau) on the shear plane from the contacts crossing it, and the capillary
        normal stress sigma_cap, the water's pull of the lower grains on the upper ones [Pa]."""
        upper = set(self.upper_ids)
        lower = set(self.lower_ids)
        f = np.zeros(2)
        for c in self.O.contacts:
            a, b = c["vertexBody"], c["edgeBody"]
            if a in upper and b in lower:
                f += c["force"]
            elif a in lower and b in upper:
                f -= c["force"]
        A = ref.plane_length()
        cap = 0.0
        if self.capillary is not None and self.capillary.force is not None:
            cap = -self.capillary.force[self.upper_ids, 1].sum()
        return f[1] / A, -f[0] / A, cap / A

    def drive(self, speed):
        for b in self.upper:
            b.velocity = (speed, 0.0)


def run_test(suction, spacing, rate=1.0, update_period=50, samples=400, log=None):
    """One test at suction [Pa] (None: dry) and `rate` times the full shear rate. Returns the
    history (dict of arrays), the peak tau [Pa] and the box (for the pictures)."""
    box = ShearBox(suction, spacing, update_period)
    O = box.O
    O.run(SETTLE_STEPS)
    settled_unbalanced = O.unbalancedForce
    duration = SHEAR_TIME / rate
    steps = int(round(duration / O.dt))
    chunk = max(1, steps // samples)
    speed = SHEAR_DISPLACEMENT / (duration * (1 - 0.5 * RAMP))
    x0, t0 = box.upper[0].position[0], O.time
    keys = ("displacement", "tau", "tauUpper", "sigmaLid", "sigmaPlane", "tauPlane", "sigmaCap",
            "unbalanced")
    history = {k: [] for k in keys}
    while O.time - t0 < duration:
        box.drive(speed * min(1.0, (O.time - t0) / (RAMP * duration)))
        O.run(chunk)
        sigma, tau_plane, sigma_cap = box.plane_stresses()
        row = (box.upper[0].position[0] - x0, box.tau_lower(), box.tau_upper(), box.sigma_lid(),
               sigma, tau_plane, sigma_cap, O.unbalancedForce)
        for k, v in zip(keys, row):
            history[k].append(v)
        if log and len(history["tau"]) % (samples // 4) == 0:
            log(f"    step {O.iter}, shear {row[0]:.3e} m, tau {row[1]:.1f} Pa, "
                f"lid {row[3]:.1f} Pa, unbalanced {row[7]:.2e}")
    history = {k: np.array(v) for k, v in history.items()}
    window = max(1, len(history["tau"]) // 20)
    smooth = np.convolve(history["tau"], np.ones(window) / window, mode="valid")
    history["settledUnbalanced"] = settled_unbalanced
    history["residual"] = float(history["tau"][-len(history["tau"]) // 4:].mean())
    return history, float(smooth.max()), box


def draw_failure(box, path, title):
    """Two panels at the end of a test: the water, the contacts crossing the shear plane and
    their states; the grains' displacements since the start, magnified, with their rotation."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    R = ref.R
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    ax = axes[0]
    for b in box.lower + box.upper:
        ax.fill(*b.shape.vertices.T, color="0.85", ec="0.5", lw=0.5)
    for g in box.grains:
        ax.fill(*np.array(g.vertices).T, color="tan", ec="k", lw=0.4)
    if box.capillary is not None and box.capillary.water:
        for outer, holes in box.capillary.water:
            ax.fill(*np.asarray(outer).T, color="tab:blue", alpha=0.8, lw=0)
    colours = {"sliding": "red", "locked": "tab:green"}
    for c in box.O.contacts:
        if c["state"] in colours:
            ax.plot(*c["point"], "o", ms=3, color=colours[c["state"]])
    ax.axhline(0, color="k", ls=":", lw=0.8)
    ax.set(xlim=(-5 * R, 5 * R), ylim=(-4.6 * R, 4.6 * R), aspect="equal")
    ax.set_title(f"{title}: water, contacts (red sliding, green locked)", fontsize=10)
    ax.set_xticks([]), ax.set_yticks([])
    ax = axes[1]
    moved = [np.array(g.vertices) - np.array(g.referenceVertices) for g in box.grains]
    largest = max(np.abs(m).max() for m in moved)
    scale = 0.2 * R / largest if largest > 0 else 0.0
    for g, m in zip(box.grains, moved):
        start = np.array(g.referenceVertices)
        ax.fill(*start.T, fill=False, ec="0.6", lw=0.4, ls="--")
        ax.fill(*(start + scale * m).T, color="tan", ec="k", lw=0.4, alpha=0.85)
    ax.axhline(0, color="k", ls=":", lw=0.8)
    ax.set(xlim=(-5 * R, 5 * R), ylim=(-4.6 * R, 4.6 * R), aspect="equal")
    ax.set_title(f"displacements x {scale:.2g} (largest {largest:.2g} m)", fontsize=10)
    ax.set_xticks([]), ax.set_yticks([])
    fig.tight_layout()
    save_png(fig, path)


def write_history(history, path):
    keys = [k for k, v in history.items() if isinstance(v, np.ndarray)]
    table = np.column_stack([history[k] for k in keys])
    atomic_write(path, lambda f: np.savetxt(f, table, header=" ".join(keys)))


def main(argv=None):
    args = parse_args(argv)
    import_capnmm("case2_direct_shear")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    R = ref.R
    spacing = (0.6 if args.quick else 0.4) * R
    radii = sweep(args.quick)

    def log(text):
        print(text, flush=True)

    # 1. Dry: no water, so nothing presses the grains together.
    log("case2: dry test")
    dry, dry_peak, box = run_test(None, spacing, log=log)
    patches = box.O.coverCounts()["patches"]
    draw_failure(box, out / "failure_dry.png", "dry")

    # 2. Wet: one test per suction, at the full shear rate.
    rows, curves = [], []
    for k, rr in enumerate(radii):
        r = rr * R
        suction = ref.TS / r
        log(f"case2: Sm = {suction / 1e3:.2f} kPa (r = {rr:.2f} R)")
        history, peak, box = run_test(suction, spacing, log=log)
        cap = box.capillary
        rows.append(dict(suction=suction, radius=r, saturation=cap.saturation,
                         nMenisci=cap.nMenisci, chi=cap.chi, tau_cap=peak,
                         tau_residual=history["residual"],
                         sigma_cap=float(history["sigmaCap"][-1]),
                         tau_reference=ref.tau_polygon(r), tau_disk=ref.tau_disk(r),
                         tau_published=ref.tau_published(r)))
        curves.append((suction, history))
        write_history(history, out / f"history_{suction / 1e3:.1f}kPa.txt")
        if k in (0, len(radii) - 1):
            draw_failure(box, out / f"failure_{suction / 1e3:.1f}kPa.png",
                         f"Sm = {suction / 1e3:.1f} kPa")
        reference = rows[-1]["tau_reference"]
        log(f"    peak tau {peak:.1f} Pa, reference {reference:.1f} Pa "
            f"({peak / reference - 1:+.2%}; last quarter {history['residual'] / reference - 1:+.2%}"
            f"), Sr = {cap.saturation:.4f}, N = {cap.nMenisci}")

    # 3. Rate: the same test at half the shear rate.
    rate_checks = []
    for rr in ([0.15] if args.quick else [0.1, 0.2]):
        k = radii.index(rr)
        log(f"case2: half rate at Sm = {rows[k]['suction'] / 1e3:.2f} kPa")
        _, slow, _ = run_test(rows[k]["suction"], spacing, rate=0.5, log=log)
        rate_checks.append(dict(suction=rows[k]["suction"], tau_full=rows[k]["tau_cap"],
                                tau_half=slow, change=slow / rows[k]["tau_cap"] - 1))
        log(f"    half-rate peak {slow:.1f} Pa ({rate_checks[-1]['change']:+.2%})")

    # 4. Plots: tau_cap(Sm) against the references; shear curves.
    sm = np.array([row["suction"] for row in rows])
    fine = np.geomspace(ref.TS / ref.wall_radius(), ref.TS / (0.03 * R), 200)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.plot(fine / 1e3, [ref.tau_polygon(ref.TS / s) / 1e3 for s in fine], "k-",
            label="derived, 36-gons pressed flat to flat (reference)")
    ax.plot(fine / 1e3, [ref.tau_disk(ref.TS / s) / 1e3 for s in fine], "k--",
            label="derived, touching disks")
    ax.plot(fine / 1e3, [ref.tau_published(ref.TS / s) / 1e3 for s in fine], "k:",
            label="seed Eq. (14)")
    ax.plot(sm / 1e3, [row["tau_cap"] / 1e3 for row in rows], "o", color="tab:red",
            label="NMM + CT solver (peak)")
    ax.axvline(ref.TS / ref.wall_radius() / 1e3, color="0.6", lw=0.8)
    ax.text(ref.TS / ref.wall_radius() / 1e3, ax.get_ylim()[1], " r = wall radius", fontsize=7,
            va="top", color="0.4")
    ax.set(xlabel="matric suction Sm [kPa]", ylabel="tau_cap [kPa]",
           title="Case 2: suction-induced shear strength")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, out / "tau_vs_suction.png")
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.plot(dry["displacement"] * 1e9, dry["tau"] / 1e3, "k--", label="dry")
    for suction, history in curves:
        ax.plot(history["displacement"] * 1e9, history["tau"] / 1e3,
                label=f"Sm = {suction / 1e3:.1f} kPa")
    ax.set(xlabel="shear displacement [nm]", ylabel="tau [kPa]", title="Shear stress curves")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    save_png(fig, out / "shear_curves.png")

    # 5. results.json and the checks.
    results = dict(
        grains=16, patches=patches, spacing=spacing, plane_length=ref.plane_length(),
        friction_angle=ref.FRICTION, surface_tension=ref.TS, dry_tau_peak=dry_peak,
        shear_displacement=SHEAR_DISPLACEMENT, shear_time=SHEAR_TIME, rate_checks=rate_checks,
        **{key: [row[key] for row in rows] for key in rows[0]})
    text = (json.dumps(results, indent=2) + "\n").encode()
    atomic_write(out / "results.json", lambda f: f.write(text))
    errors = [row["tau_cap"] / row["tau_reference"] - 1 for row in rows]
    smallest = min(row["tau_cap"] for row in rows)
    log(f"case2: {patches} patches; dry peak {dry_peak:.3g} Pa; wet peak vs reference: "
        + ", ".join(f"{e:+.2%}" for e in errors)
        + "; half rate: " + ", ".join(f"{c['change']:+.2%}" for c in rate_checks))
    failed = []
    if abs(dry_peak) > 0.01 * smallest:
        failed.append(f"dry peak {dry_peak:.3g} Pa is not ~0 (1 % of {smallest:.3g} Pa)")
    failed += [f"Sm = {row['suction']:.4g} Pa: peak {e:+.2%} off the reference (10 %)"
               for row, e in zip(rows, errors) if abs(e) > 0.10]
    failed += [f"Sm = {c['suction']:.4g} Pa: half rate changes the peak {c['change']:+.2%} (5 %)"
               for c in rate_checks if abs(c["change"]) > 0.05]
    for message in failed:
        print(f"case2: check failed: {message}", file=sys.stderr)
    if failed:
        return 1
    log("case2: checks ok (dry ~0, wet within 10 % of the reference, half rate within 5 %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
