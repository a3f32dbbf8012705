#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Two-grain capillary force: capnmm's CT solver and pendular law (2D) beside YADE's capillary
laws (3D spheres), against separation and against suction.

Run
===

    PYTHONPATH=build/python /usr/bin/python3 scripts/compare_yade_capillary.py
    PYTHONPATH=build/python /usr/bin/python3 scripts/compare_yade_capillary.py --quick --out /tmp/c

    --quick     fewer points and one suction for the separation sweep (for CI; ~15 s)
    --out DIR   output folder (default: out/compare_yade_capillary under the repository root)

Needs Debian's `yade` on PATH (2023.02a). Two processes: this one (capnmm, the closed forms,
the plots) and one `env -u DISPLAY yade -n -x scripts/yade_capillary_worker.py` that runs every
YADE sphere pair and Debian's Laplace-Young solver; they exchange JSON files in a temporary
folder, which is also YADE's working directory.

Description
===========

Grains of radius R = 0.01 mm, contact angle 0, Ts = 72.75 mN/m. 2D: regular 360-gons touching
vertex to vertex (capnmm, per unit thickness). 3D: YADE spheres, both fixed, the second put at
each separation s in turn, the bridge created at contact; Law2_ScGeom_ViscElCapPhys_Basic with
each CapillarType that needs no data files. Matching (doc/yade_capillary.md): equal matric
suction Sm; YADE's models take a bridge volume, the toroidal volume at contact at that suction
(scripts/yade_capillary_theory.py). Normalisation: s / R; Sm R / Ts; forces over the small-bridge
contact force of their dimension, 2 pi R Ts (3D) and 2 sqrt(2 Ts R Sm) (2D, per unit thickness).

(a) force vs separation at fixed Sm R / Ts: CT solver at fixed suction and at the fixed water area
    of the contact bridge; pendular law; the disk closed form; YADE's models at fixed volume; the
    exact Laplace-Young bridge at fixed suction (Debian's solveLaplace_uc.py).
(b) contact force vs suction: the same methods at contact (YADE: s = 1e-6 R, since the law adds
    no capillary force to overlapping spheres), plus the toroidal force.

Writes results.json, yade_capillary_separation.png and yade_capillary_suction.png into DIR.
"""

import argparse
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import yade_capillary_capnmm as cap2d
import yade_capillary_theory as th
from case1_reference import ref
from script_support import REPO, atomic_write, import_capnmm, save_png

R = 1e-5
TS = 0.07275
MODELS = ("Willett_numeric", "Willett_analytic", "Weigert", "Rabinovich", "Lambert", "Soulie")
CONTACT_GAP = 1e-6  # YADE's contact reading, s / R
HERE = pathlib.Path(__file__).resolve().parent
WORKER = HERE / "yade_capillary_worker.py"


def parse_args(argv=None):
    p = argparse.ArgumentParser(description="capnmm CT / pendular law vs YADE capillary laws.")
    p.add_argument("--quick", action="store_true", help="fewer points (for CI)")
    p.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "compare_yade_capillary",
                   metavar="DIR", help="output folder (default: %(default)s)")
    args = p.parse_args(argv)
    if args.out.exists() and not args.out.is_dir():
        p.error(f"--out: {str(args.out)!r} exists and is not a folder")
    return args


def settings(quick):
    """Dimensionless suctions u = Sm R / Ts of the two sweeps, the separations s / R, the
    filling-angle step of the Laplace-Young solutions [deg], the table's distance blocks; for
    the shear tests: meniscus radii r / R (u = R / r), ViscElCap models, YADE's settle and
    shear steps, samples and shear displacement / R, capnmm's cover spacing / R (None: no NMM
    shear test, only its closed-form reference: Case 2's own test checks the NMM box)."""
    if quick:
        return dict(u_sep=[10.0], u_suc=[5.0, 10.0, 30.0, 100.0], delta_step=0.2,
                    table_distances=40, shear_r=[0.15], shear_models=["Willett_numeric"],
                    shear_steps=(3000, 24000, 100, 0.03), grain_spacing=None,
                    s=np.concatenate([[0.0], np.linspace(0.02, 0.4, 12)]))
    return dict(u_sep=[10.0, 40.0], u_suc=list(np.geomspace(4.0, 400.0, 13)), delta_step=0.1,
                table_distances=100, shear_r=[0.05, 0.1, 0.15, 0.2], shear_models=list(MODELS),
                shear_steps=(5000, 40000, 200, 0.05), grain_spacing=0.4,
                s=np.concatenate([[0.0], np.linspace(0.005, 0.45, 90)]))


def willett_rupture(volume):
    """[Willett2000] eq. (15) at theta = 0, the rupture separation YADE's documentation gives:
    (V*^(1/3) + 0.1 V*^(2/3)) R, V* = V / R^3 [m]; used only to place two sweep points."""
    v = volume / R ** 3
    return (v ** (1 / 3) + 0.1 * v ** (2 / 3)) * R


def run_yade(request):
    yade = shutil.which("yade")
    if yade is None:
        sys.exit("compare_yade_capillary: `yade` not on PATH (apt-get install yade; "
                 "scripts/install_deps.sh installs it)")
    with tempfile.TemporaryDirectory(prefix="yade_capillary_") as tmp:
        tmp = pathlib.Path(tmp)
        (tmp / "request.json").write_text(json.dumps(request))
        env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
        proc = subprocess.run([yade, "-n", "-x", str(WORKER), "request.json", "reply.json"],
                              cwd=tmp, env=env, capture_output=True, text=True, timeout=900)
        if proc.returncode != 0 or not (tmp / "reply.json").is_file():
            sys.exit(f"compare_yade_capillary: yade failed ({proc.returncode}):\n"
                     f"{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
        return json.loads((tmp / "reply.json").read_text())


def laplace_branch(rows):
    """(s / R, F / (2 pi R Ts), V / R^3) of Debian's Laplace-Young bridges at one suction,
    sorted by separation (one row per filling angle: a single branch from contact to the
    largest separation)."""
    a = np.array(rows)
    order = np.argsort(a[:, 0])
    return a[order, 0], a[order, 3], a[order, 2]


def yade_forces(pair):
    """Forces along +x on sphere 0 and sphere 1 and the bridge flags of one YADE pair run."""
    fa = np.array([row["fa"][0] for row in pair["rows"]])
    fb = np.array([row["fb"][0] for row in pair["rows"]])
    return fa, fb, [row["alive"] for row in pair["rows"]]


def two_d_separation(capnmm, u, s):
    suction, gaps = u * TS / R, s * R
    ct, menisci = cap2d.ct_fixed_suction(capnmm, R, TS, suction, gaps)
    area = capnmm.solve_capillary([p.vertices for p in cap2d.pair(capnmm, R, 0.0)],
                                  suction=suction, surface_tension=TS).waterArea
    ct_area, ct_area_radius = cap2d.ct_fixed_area(capnmm, R, TS, area, gaps)
    pl, pl_right, bridges = cap2d.pendular_law(capnmm, R, TS, suction, gaps)
    disk = [ref.disk_pair(R, g, 0.0, TS / suction, Ts=TS) for g in gaps]
    return dict(ct=ct, ct_menisci=menisci, ct_area=ct_area, ct_area_radius=ct_area_radius,
                water_area=area, pendular=pl, pendular_right=pl_right, pendular_bridges=bridges,
                disk=[d["force"] if d["valid"] else 0.0 for d in disk])


def shear_requests(cfg, u_shear, tor_shear):
    """YADE shear tests per suction: Capillarity without and with rotation; each ViscElCap model
    at the toroid's volume, tc / dt = 50; Willett_numeric also at tc / dt = 200."""
    settle, steps, samples, displacement = cfg["shear_steps"]
    base = dict(settle_steps=settle, shear_steps=steps, samples=samples,
                displacement=displacement * R)
    out = []
    for u, t in zip(u_shear, tor_shear):
        out += [dict(base, law="Capillarity", u=u, blocked=b) for b in ("zXYZ", "zXY")]
        out += [dict(base, law=m, u=u, volume=t["volume"], blocked="zXYZ", tc_over_dt=50)
                for m in cfg["shear_models"]]
        out.append(dict(base, law="Willett_numeric", u=u, volume=t["volume"], blocked="zXYZ",
                        tc_over_dt=200))
    return out


def peak(force):
    """Largest value of the force averaged over 1/20 of the test (Case 2's definition) and
    where it is reached (index of the window's last sample)."""
    f = np.asarray(force)
    w = max(1, len(f) // 20)
    smooth = np.convolve(f, np.ones(w) / w, mode="valid")
    return float(smooth.max()), int(np.argmax(smooth)) + w - 1


def residual(force):
    """Mean over the last quarter of the test (Case 2's sliding strength)."""
    f = np.asarray(force)
    return float(f[-len(f) // 4:].mean())


def shear_results(cfg, u_shear, yade_tests, laplace):
    """Peak shear forces normalised as T = F_shear / (4 tan(phi) F*): the crossing bridges'
    contact force over F* if the shear plane's 4 contacts slide under the bridges' pull alone."""
    import case2_direct_shear as case2
    import case2_reference as ref2
    f3, tan_phi = th.force_scale_3d(R, TS), math.tan(ref2.FRICTION)
    rows = []
    for u in u_shear:
        sm = u * TS / R
        f2 = th.force_scale_2d(R, TS, sm)
        tau = tau_residual = None
        if cfg["grain_spacing"] is not None:
            print(f"shear: capnmm Case 2 box at Sm R / Ts = {u:.3g}", flush=True)
            history, tau, _ = case2.run_test(sm, cfg["grain_spacing"] * R)
            tau_residual = history["residual"]
        plane = ref2.plane_length() / (4 * tan_phi * f2)
        ly_s, ly_f, _ = laplace[u]
        w = ly_s[1] / (ly_s[1] - ly_s[0])
        row = dict(u=u, suction=sm, tau_capnmm=tau, plane_length=ref2.plane_length(),
                   T_capnmm=None if tau is None else tau * plane,
                   T_capnmm_residual=None if tau is None else tau_residual * plane,
                   T_capnmm_reference=ref2.polygon_force(R / u) / f2,
                   T_disk_reference=ref2.disk_force(R / u) / f2,
                   T_laplace_contact=float(w * ly_f[0] + (1 - w) * ly_f[1]), yade=[])
        for q in (t for t in yade_tests if t["u"] == u):
            top, at = peak(q["force"])
            row["yade"].append(dict(law=q["law"], blocked=q["blocked"],
                                    tc_over_dt=q.get("tc_over_dt"), dt=q["dt"], peak_force=top,
                                    T=top / (4 * tan_phi * f3),
                                    T_residual=residual(q["force"]) / (4 * tan_phi * f3),
                                    peak_displacement_m=q["displacement_m"][at],
                                    grainInteractions=q["grainInteractions"],
                                    displacement_m=q["displacement_m"], force=q["force"]))
        rows.append(row)
        print(f"  T capnmm {row['T_capnmm']} (reference {row['T_capnmm_reference']:.4f}); YADE "
              + ", ".join(
                  f"{y['law']} {y['blocked']} {y['tc_over_dt'] or ''} {y['T']:.4f}"
                  for y in row["yade"]), flush=True)
    return rows


def main(argv=None):
    args = parse_args(argv)
    capnmm = import_capnmm("compare_yade_capillary")
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    cfg = settings(args.quick)
    s = cfg["s"]
    f3 = th.force_scale_3d(R, TS)

    # 1. The bridge volume of each suction: the toroidal bridge at contact.
    tor_sep = [th.toroid_at_suction(R, TS, u * TS / R) for u in cfg["u_sep"]]
    tor_suc = [th.toroid_at_suction(R, TS, u * TS / R) for u in cfg["u_suc"]]

    # 2. YADE: every model at each volume, over the separations / at contact; Laplace-Young.
    pairs = []
    for t in tor_sep:
        rupture = willett_rupture(t["volume"])
        grid = sorted(set((s * R).tolist()[1:] + [0.999 * rupture, 1.001 * rupture]))
        grid = [CONTACT_GAP * R] + grid
        pairs += [dict(model=m, volume=t["volume"], separations=grid) for m in MODELS]
    pairs += [dict(model=m, volume=t["volume"], separations=[CONTACT_GAP * R])
              for t in tor_suc for m in MODELS]
    # Laplace-Young: filling angles up to 1.3 x the toroid's at contact (the exact bridge's is
    # within a few per cent of it) + 2 deg; the bridges at larger angles would overlap.
    # Law2_ScGeom_CapillaryPhys_Capillarity's table needs suctions on both sides of each u_sep
    # and shear suction.
    u_shear = [1.0 / r for r in cfg["shear_r"]]
    tor_shear = [th.toroid_at_suction(R, TS, u * TS / R) for u in u_shear]
    psi = {u: t["psi"] for u, t in zip(cfg["u_sep"] + cfg["u_suc"] + u_shear,
                                       tor_sep + tor_suc + tor_shear)}
    for u in cfg["u_sep"] + u_shear:
        for k in (0.8, 1.25):
            psi.setdefault(k * u, th.toroid_at_suction(R, TS, k * u * TS / R)["psi"])
    laplace = [dict(u=u, step=cfg["delta_step"], delta_max=1.3 * math.degrees(p) + 2.0)
               for u, p in sorted(psi.items())]
    capillarity = [dict(u=u, separations=[CONTACT_GAP * R] + (s[1:] * R).tolist())
                   for u in cfg["u_sep"]]
    reply = run_yade(dict(R=R, gamma=TS, theta=0.0, scripts=str(HERE), pairs=pairs,
                          laplace=laplace, capillarity=capillarity,
                          capillarity_distances=cfg["table_distances"],
                          shear=shear_requests(cfg, u_shear, tor_shear)))
    runs = iter(reply["pairs"])
    capillarity = iter(reply["capillarity"])
    laplace = {row["u"]: laplace_branch(row["rows"]) for row in reply["laplace"]}

    # 3. Separation sweeps.
    separation = []
    for u, t in zip(cfg["u_sep"], tor_sep):
        f2 = th.force_scale_2d(R, TS, u * TS / R)
        entry = dict(u=u, suction=u * TS / R, radius=R / u, force_scale_2d=f2,
                     force_scale_3d=f3, toroid=t, s_over_R=s.tolist(),
                     **two_d_separation(capnmm, u, s))
        models = {}
        for m in MODELS:
            run = next(runs)
            fa, fb, alive = yade_forces(run)
            models[m] = dict(s_over_R=[row["s"] / R for row in run["rows"]], force=fa.tolist(),
                             force_other=fb.tolist(), alive=alive,
                             sCrit_over_R=run["sCrit"] / R, created=run["created"],
                             penetration=[row["penetration"] for row in run["rows"]])
        entry["yade"] = models
        run = next(capillarity)
        fa, fb, alive = yade_forces(run)
        entry["capillarity"] = dict(s_over_R=[row["s"] / R for row in run["rows"]],
                                    force=fa.tolist(), force_other=fb.tolist(), alive=alive,
                                    created=run["created"])
        ly_s, ly_f, ly_v = laplace[u]
        entry["laplace"] = dict(s_over_R=ly_s.tolist(), force_over_scale=ly_f.tolist(),
                                volume_over_R3=ly_v.tolist())
        separation.append(entry)
        print(f"u = {u:g}: toroid V = {t['volume'] / R ** 3:.4g} R^3; rupture s/R: "
              + ", ".join(f"{m} {models[m]['sCrit_over_R']:.4f}" for m in MODELS), flush=True)

    # 4. Contact force vs suction.
    suction = dict(u=cfg["u_suc"], ct=[], pendular=[], disk=[], water_area=[],
                   toroid_force=[t["force"] for t in tor_suc],
                   toroid_volume=[t["volume"] for t in tor_suc],
                   toroid_psi=[t["psi"] for t in tor_suc], laplace_force=[],
                   laplace_gap=[], laplace_volume=[], yade={m: [] for m in MODELS},
                   yade_other={m: [] for m in MODELS})
    for u in cfg["u_suc"]:
        sm = u * TS / R
        ct, _ = cap2d.ct_fixed_suction(capnmm, R, TS, sm, [0.0])
        pl, _, _ = cap2d.pendular_law(capnmm, R, TS, sm, [0.0])
        suction["ct"].append(ct[0])
        suction["pendular"].append(pl[0])
        contact = th.disk_contact(R, TS, sm)
        suction["disk"].append(contact["force"])
        suction["water_area"].append(contact["area"])
        ly_s, ly_f, ly_v = laplace[u]
        # contact: linear extrapolation to s = 0 from the two bridges of smallest separation
        w = ly_s[1] / (ly_s[1] - ly_s[0])
        suction["laplace_gap"].append(float(ly_s[0]))
        suction["laplace_force"].append(float(w * ly_f[0] + (1 - w) * ly_f[1]) * f3)
        suction["laplace_volume"].append(float(w * ly_v[0] + (1 - w) * ly_v[1]) * R ** 3)
        for m in MODELS:
            fa, fb, _ = yade_forces(next(runs))
            suction["yade"][m].append(float(fa[0]))
            suction["yade_other"][m].append(float(fb[0]))
    suction["force_scale_2d"] = [th.force_scale_2d(R, TS, u * TS / R) for u in cfg["u_suc"]]

    # 5. Direct shear: capnmm's Case 2 box and YADE's sphere box at the same suctions.
    shear = shear_results(cfg, u_shear, reply["shear"], laplace)

    # 6. Outputs.
    data = dict(R=R, surface_tension=TS, theta=0.0, n_sides=cap2d.N_SIDES, models=list(MODELS),
                contact_gap_over_R=CONTACT_GAP, force_scale_3d=f3,
                area_equivalent_radius=cap2d.area_equivalent_radius(capnmm, R),
                yade_version=reply["yadeVersion"], separation=separation, suction=suction,
                capillarity_table_distances=reply["capillarity_distances"], shear=shear)
    text = json.dumps(data, indent=1, allow_nan=False).encode()
    atomic_write(out / "results.json", lambda f: f.write(text))
    import yade_capillary_plots as plots
    plots.separation(data, out / "yade_capillary_separation.png", save_png)
    plots.suction(data, out / "yade_capillary_suction.png", save_png)
    plots.shear(data, out / "yade_capillary_shear.png", save_png)
    print(f"wrote {out / 'results.json'} and the two figures")
    return 0


if __name__ == "__main__":
    sys.exit(main())
