# SPDX-License-Identifier: MIT
# yade_capillary_plots.py: the two figures of scripts/compare_yade_capillary.py, drawn from its
# results.json dictionary (forces over their dimension's contact scale, s / R, Sm R / Ts).
import numpy as np

STYLE = {"Willett_numeric": ("tab:blue", "-"), "Willett_analytic": ("tab:cyan", "--"),
         "Weigert": ("tab:olive", "-."), "Rabinovich": ("tab:purple", "-"),
         "Lambert": ("tab:pink", "--"), "Soulie": ("tab:brown", ":")}


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _wet(x, y):
    """The points with a bridge (a broken bridge's zero force is not drawn as a marker)."""
    x, y = np.asarray(x), np.asarray(y)
    return x[y != 0], y[y != 0]


def separation(data, path, save_png):
    plt = _pyplot()
    entries = data["separation"]
    fig, axes = plt.subplots(1, len(entries), figsize=(6.6 * len(entries), 5.0), squeeze=False)
    for ax, e in zip(axes[0], entries):
        s, f2, f3 = np.array(e["s_over_R"]), e["force_scale_2d"], e["force_scale_3d"]
        ax.plot(s, np.array(e["disk"]) / f2, "-", color="0.3", lw=3, alpha=0.35,
                label="2D disks, closed form (fixed Sm)")
        ax.plot(*_wet(s, np.array(e["ct"]) / f2), "o", ms=4, color="tab:red",
                label="2D capnmm CT solver (fixed Sm)")
        ax.plot(*_wet(s, np.array(e["pendular"]) / f2), "x", ms=5, color="k",
                label="2D capnmm pendular law (fixed Sm)")
        ax.plot(*_wet(s, np.array(e["ct_area"]) / f2), "s", ms=3, color="tab:orange",
                label="2D capnmm CT solver (fixed water area)")
        ly = e["laplace"]
        ax.plot(ly["s_over_R"], ly["force_over_scale"], "-", color="tab:green", lw=2,
                label="3D Laplace-Young exact (fixed Sm)")
        c = e["capillarity"]
        ax.plot(*_wet(c["s_over_R"], np.array(c["force"]) / f3), "+", ms=6, color="tab:green",
                label="3D YADE Capillarity, table from Laplace-Young (fixed Sm)")
        for m, (colour, ls) in STYLE.items():
            y = e["yade"][m]
            ax.plot(y["s_over_R"], np.array(y["force"]) / f3, ls, color=colour,
                    label=f"3D YADE {m} (fixed V)")
        ax.set(xlabel="separation s / R", ylabel="F / F* (3D: 2 pi R Ts; 2D: 2 sqrt(2 Ts R Sm))",
               title=f"Sm R / Ts = {e['u']:g} (2D r = {1 / e['u']:.3g} R; "
                     f"3D V = {e['toroid']['volume'] / data['R'] ** 3:.3g} R^3)")
        last = max(max(_wet(y["s_over_R"], y["force"])[0]) for y in e["yade"].values())
        last = max(last, max(_wet(s, e["ct_area"])[0]))
        ax.set_xlim(0, min(max(s), 1.1 * last))
        ax.set_ylim(0, 1.1)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5, loc="upper right")
    fig.suptitle("Two-grain capillary force vs separation, theta = 0, R = 0.01 mm")
    fig.tight_layout()
    save_png(fig, path)


def suction(data, path, save_png):
    plt = _pyplot()
    d = data["suction"]
    u, f2, f3 = np.array(d["u"]), np.array(d["force_scale_2d"]), data["force_scale_3d"]
    R, Ts = data["R"], data["surface_tension"]
    fig, axes = plt.subplots(1, 2, figsize=(12.5, 5.0))
    for ax, norm2, norm3, ylabel in (
            (axes[0], Ts, Ts * R, "F / Ts (2D, per unit thickness);  F / (Ts R) (3D)"),
            (axes[1], f2, f3, "F / F* (3D: 2 pi R Ts; 2D: 2 sqrt(2 Ts R Sm))")):
        ax.plot(u, np.array(d["disk"]) / norm2, "-", color="0.3", lw=3, alpha=0.35,
                label="2D disks, closed form")
        ax.plot(u, np.array(d["ct"]) / norm2, "o", ms=4, color="tab:red", label="2D CT solver")
        ax.plot(u, np.array(d["pendular"]) / norm2, "x", ms=5, color="k",
                label="2D pendular law")
        ax.plot(u, np.array(d["toroid_force"]) / norm3, "-", color="tab:gray",
                label="3D toroidal (gorge) force")
        ax.plot(u, np.array(d["laplace_force"]) / norm3, "-", color="tab:green", lw=2,
                label="3D Laplace-Young exact")
        for m, (colour, ls) in STYLE.items():
            ax.plot(u, np.array(d["yade"][m]) / norm3, ls, color=colour, marker=".",
                    label=f"3D YADE {m} (V = toroid volume)")
        ax.set_xscale("log")
        ax.set(xlabel="matric suction Sm R / Ts", ylabel=ylabel)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_yscale("log")
    axes[0].legend(fontsize=7)
    axes[0].set_title("contact force")
    axes[1].set_title("contact force over its small-bridge scale")
    fig.suptitle("Two touching grains: capillary force vs suction, theta = 0")
    fig.tight_layout()
    save_png(fig, path)


def shear(data, path, save_png):
    """T = F_shear / (4 tan(phi) F*) against suction: capnmm's Case 2 box, YADE's sphere box."""
    plt = _pyplot()
    rows = data["shear"]
    u = np.array([r["u"] for r in rows])
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    ax.plot(u, [r["T_capnmm_reference"] for r in rows], "-_", ms=14, color="tab:red", alpha=0.5,
            label="2D reference: 36-gons pressed flat to flat (Case 2)")
    if all(r["T_capnmm"] is not None for r in rows):
        ax.plot(u, [r["T_capnmm"] for r in rows], "o", color="tab:red",
                label="2D capnmm NMM + CT")
    ax.plot(u, [r["T_laplace_contact"] for r in rows], "-_", ms=14, color="tab:green", alpha=0.5,
            label="3D reference: Laplace-Young contact force")
    marks = {("Capillarity", "zXYZ"): ("s", "tab:green", "3D YADE Capillarity, no rotation"),
             ("Capillarity", "zXY"): ("D", "olive", "3D YADE Capillarity, free rotation")}
    seen = set()
    for r in rows:
        for y in r["yade"]:
            key = (y["law"], y["blocked"])
            if key in marks:
                m, c, label = marks[key]
            else:
                c = STYLE[y["law"]][0]
                m = "v" if y["tc_over_dt"] == 50 else "^"
                label = f"3D YADE {y['law']}, tc/dt = {y['tc_over_dt']}"
            ax.plot(r["u"], y["T"], m, color=c, ms=6, mfc="none" if m in "v^" else c,
                    label=None if (key, m) in seen else label)
            seen.add((key, m))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set(xlabel="matric suction Sm R / Ts", ylabel="T = F_shear / (4 tan(phi) F*)",
           title="Direct shear of a wet 4 x 4 packing: peak strength")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    save_png(fig, path)
