# SPDX-License-Identifier: MIT
"""Figures of doc/theory.md §11 (NMM mechanics), drawn from the C++ code and checked.

Run:
    PYTHONPATH=build/python /usr/bin/python3 scripts/nmm_figures.py [--out DIR]

Description:
    Writes nmm_cover.png, nmm_contacts.png and nmm_time_step.png to DIR (default doc/figures):
    (a) a grain cut by the mathematical cover (mesh, one hexagonal mathematical patch, its
    physical patch(es), manifold elements, counts), also for two grains sharing one mesh;
    (b) the three vertex-edge contact kinds as Ig2_Polygon_Polygon_VertexEdgeGeom returns them,
    with normals and gaps; (c) the explicit time-step estimates against the mesh spacing
    (Gershgorin bound, altitude rule, h / c_p, and the exact limit 2 / omega_max from a dense
    eigen-solve of the code's K and lumped M).
    Everything comes from the thin bindings capnmm._capnmm.nmmCover, vertexEdgeContacts and
    nmmTimeSteps. Before drawing, the script checks the data against closed-form geometry
    (areas, partition of unity, contact kinds, gaps and points, time-step ordering) and prints
    one line per check; a failing check ends it with exit status 1 and a message. PNGs are
    written to a temporary file and renamed, so a figure is never half written.
"""

import argparse
import math
import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402

import capnmm  # noqa: E402

_C = capnmm._capnmm
DPI = 90
AREA_TOL = 1e-12  # relative, sums of element areas
WEIGHT_TOL = 1e-12  # partition of unity; linear reproduction in units of h
GEOM_TOL = 1e-12  # contact geometry, units of the polygon size
PALETTE = ["#a6cee3", "#b2df8a", "#fdbf6f", "#cab2d6", "#fb9a99", "#ffff99", "#8dd3c7",
           "#bebada", "#fccde5", "#d9d9d9"]


class CheckFailed(Exception):
    """A drawn quantity disagrees with what the geometry dictates."""


def check(ok, what):
    """Prints 'check: what ... ok' or raises CheckFailed(what)."""
    if not ok:
        raise CheckFailed(what)
    print(f"check: {what} ... ok")


def save(fig, out, name):
    """Saves fig as out/name atomically (temporary file in the same folder, then rename)."""
    path = out / name
    tmp = out / f".{name}.{os.getpid()}.tmp"
    try:
        fig.savefig(tmp, format="png", dpi=DPI)
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        tmp.unlink(missing_ok=True)
    return path


def finish(ax, title):
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title, fontsize=9)


# -- (a) cover -------------------------------------------------------------------------------

def hexagon(centre, h):
    """The mathematical patch of a node: the regular hexagon of side h around it."""
    k = np.arange(6) * math.pi / 3
    return np.asarray(centre) + h * np.c_[np.cos(k), np.sin(k)]


def check_cover(cover, grain, box, label, rng):
    """Closed-form checks of one grain's cover; returns nothing, raises CheckFailed."""
    h = cover["spacing"]
    elements, patches = cover["elements"], cover["patches"]
    rel = abs(cover["area"] - grain.area) / grain.area
    check(rel <= AREA_TOL and abs(sum(e["area"] for e in elements) - grain.area)
          <= AREA_TOL * grain.area,
          f"{label}: element areas sum to the grain area (rel. diff {rel:.1e} <= {AREA_TOL:g})")
    check(len(elements) >= grain.area / (math.sqrt(3) / 4 * h * h),
          f"{label}: at least area / (sqrt(3)/4 h^2) elements ({len(elements)})")
    nodes = [p["node"] for p in patches]
    used = {int(n) for e in elements for n in e["nodes"]}
    check(len(set(nodes)) == len(nodes) and set(nodes) == used,
          f"{label}: one physical patch per mesh node whose star meets the convex grain "
          f"({len(nodes)})")
    ok = True
    for pid, p in enumerate(patches):
        mine = {i for i, e in enumerate(elements) if p["node"] in e["nodes"]}
        ok &= mine == set(int(i) for i in p["elements"])
        for i in mine:
            k = list(elements[i]["nodes"]).index(p["node"])
            ok &= int(elements[i]["patches"][k]) == pid
    check(ok, f"{label}: each patch weights exactly the elements of its node's star")
    lo, hi = grain.aabb.lo, grain.aabb.hi
    pts = lo + rng.random((4000, 2)) * (hi - lo)
    pts = pts[[grain.signedDistance(q) < -1e-9 * h for q in pts]]
    at = _C.nmmCover(grain.vertices, h, box=box, points=pts)["pointWeights"]
    w, pid = at["weights"], at["patches"]
    check((at["element"] >= 0).all(), f"{label}: every point inside lies in an element")
    pou = np.abs(w.sum(axis=1) - 1).max()
    check(pou <= WEIGHT_TOL and w.min() >= -WEIGHT_TOL,
          f"{label}: weights >= 0 and a partition of unity at {len(pts)} points "
          f"(max |sum w - 1| {pou:.1e})")
    node_pos = np.array([p["position"] for p in patches])
    lin = np.abs(np.einsum("ik,ikd->id", w, node_pos[pid]) - pts).max() / h
    check(lin <= WEIGHT_TOL, f"{label}: sum_k w_k X_k = x (linear completeness, max error "
                             f"{lin:.1e} h)")


def patch_area(cover, patch):
    return sum(cover["elements"][i]["area"] for i in patch["elements"])


def draw_cover(ax, covers, grains, node, colours):
    """Mesh, elements, grain outlines, patch nodes; node's hexagon and its physical patches."""
    h = covers[0]["spacing"]
    seen = set()
    for cover in covers:
        for t in cover["meshTriangles"]:
            if t["id"] not in seen:
                seen.add(t["id"])
                ax.add_patch(PolygonPatch(t["vertices"], fill=False, ec="0.7", lw=0.5, zorder=1))
    for g, cover in enumerate(covers):
        for i, e in enumerate(cover["elements"]):
            ax.add_patch(PolygonPatch(e["polygon"], fc=PALETTE[(i + 3 * g) % len(PALETTE)],
                                      ec="0.35", lw=0.4, zorder=2))
        ax.add_patch(PolygonPatch(grains[g].vertices, fill=False, ec="k", lw=1.3, zorder=4))
        pos = np.array([p["position"] for p in cover["patches"]])
        ax.plot(pos[:, 0], pos[:, 1], ".", color="0.2", ms=3, zorder=5)
        patch = next(p for p in cover["patches"] if p["node"] == node)
        for i in patch["elements"]:
            ax.add_patch(PolygonPatch(cover["elements"][i]["polygon"], fc="none", ec=colours[g],
                                      hatch="////", lw=0.0, zorder=3))
        centre = patch["position"]
    ax.add_patch(PolygonPatch(hexagon(centre, h), fill=False, ec="#c0392b", lw=1.6, ls="--",
                              zorder=6))
    ax.plot(*centre, "o", color="#c0392b", ms=5, zorder=7)


def fig_cover(out, rng):
    h = 0.5
    grain = capnmm.ConvexPolygon([(0.1, 0.05), (1.9, -0.3), (2.55, 0.7), (2.1, 1.95),
                                  (0.6, 2.1), (-0.25, 1.2)], "grain")
    right = capnmm.ConvexPolygon([(2.77, -0.1), (4.05, 0.2), (4.25, 1.6), (3.1, 1.85)], "right")
    box = np.array([[-0.3, -0.35], [4.35, 2.2]])
    two = [_C.nmmCover(g.vertices, h, box=box) for g in (grain, right)]
    for c, g, label in zip(two, (grain, right), ("left grain", "right grain")):
        check_cover(c, g, box, label, rng)
    one = two[0]
    # Highlight the patch of the node inside the grain nearest to its boundary (a cut star).
    inside = [p for p in one["patches"] if grain.signedDistance(p["position"]) < -0.1 * h]
    p_one = max(inside, key=lambda p: grain.signedDistance(p["position"]))
    star = [t["vertices"] for t in one["meshTriangles"] if p_one["node"] in t["nodes"]]
    corners = np.vstack([hexagon(p_one["position"], h), [p_one["position"]]])
    far = max(np.linalg.norm(corners - v, axis=1).min() for t in star for v in t)
    check(len(star) == 6 and far <= 1e-12 * h,
          f"left grain: the star of node {p_one['node']} is six mesh triangles spanning the "
          f"hexagon of side h (corner error {far:.1e} h)")
    hex_area = _C.intersectionArea(capnmm.ConvexPolygon(hexagon(p_one["position"], h)), grain)
    rel = abs(patch_area(one, p_one) - hex_area) / hex_area
    check(rel <= AREA_TOL and hex_area < 3 * math.sqrt(3) / 2 * h * h * (1 - 1e-6),
          f"left grain: physical patch of node {p_one['node']} = hexagon ∩ grain, a cut star "
          f"(rel. area diff {rel:.1e})")
    check(_C.intersectionArea(grain, right) == 0, "two grains: disjoint")
    shared = ({p["node"] for p in two[0]["patches"]} & {p["node"] for p in two[1]["patches"]})
    check(len(shared) > 0, f"two grains: {len(shared)} mesh nodes carry a physical patch in "
                           "each grain (independent DOFs)")
    # The shared node whose hexagon reaches furthest into both grains.
    def smaller_piece(n):
        return min(patch_area(c, next(p for p in c["patches"] if p["node"] == n)) for c in two)
    node_two = max(sorted(shared), key=smaller_piece)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), gridspec_kw=dict(width_ratios=[1, 1.6]))
    draw_cover(axes[0], [one], [grain], p_one["node"], ["#c0392b"])
    n1 = one["counts"]
    finish(axes[0], f"left grain alone, h = {h} R:\n{n1['physicalPatches']} physical patches, "
                    f"{n1['manifoldElements']} manifold elements")
    draw_cover(axes[1], two, [grain, right], node_two, ["#c0392b", "#1f4e9c"])
    c0, c1 = two[0]["counts"], two[1]["counts"]
    finish(axes[1], f"two grains on one mesh: {c0['physicalPatches']} + {c1['physicalPatches']}"
                    f" patches, {c0['manifoldElements']} + {c1['manifoldElements']} elements;\n"
                    f"the dashed hexagon (node {node_two}) gives one physical patch in each grain")
    fig.suptitle("Mathematical cover (grey triangles), hexagonal mathematical patch (dashed), "
                 "its physical patch(es) (hatched), manifold elements (coloured), patch nodes "
                 "(dots)", fontsize=9)
    fig.tight_layout()
    return save(fig, out, "nmm_cover.png")


# -- (b) contacts ----------------------------------------------------------------------------

def unit(a):
    return np.array([math.cos(a), math.sin(a)])


def contact_scenes():
    """(label, A, B, expected kinds, closed-form checks, view) of the three kinds."""
    square = np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])
    d = 0.05
    tip = np.array([0.4, 1 - d])
    diamond = np.array([tip, tip + (0.3, 0.3), tip + (0, 0.6), tip + (-0.3, 0.3)])
    e = 0.04
    v0 = np.array([1 - e, 1 - e])
    wedge = np.array([v0, v0 + 1.2 * unit(math.pi / 12), v0 + 1.2 * unit(5 * math.pi / 12)])
    s = 0.35
    upper = np.array([(s, 1 - d), (1 + s, 1 - d), (1 + s, 2 - d), (s, 2 - d)])
    return [
        ("angle-edge: vertex into the inside of an edge", square, diamond, ["AngleEdge"],
         [dict(gap=-d, point=(0.4, 1 - d / 2), normal=(0, 1))], (-0.1, 1.1, 0.45, 1.65)),
        ("angle-angle: corner against corner", square, wedge, ["AngleAngle"],
         [dict(gap=-math.sqrt(2) * e / 2)], (0.55, 1.35, 0.6, 1.4)),
        ("edge-edge: two angle-edge contacts at the overlap ends", square, upper,
         ["EdgeEdge", "EdgeEdge"],
         [dict(gap=-d, point=(1, 1 - d / 2), normal=(0, -1), length=(1 - s) / 2),
          dict(gap=-d, point=(s, 1 - d / 2), normal=(0, 1), length=(1 - s) / 2)],
         (-0.1, 1.5, 0.45, 1.65)),
    ]


def check_contacts(label, contacts, kinds, expected):
    short = label.split(":")[0]
    got = [c["kind"] for c in contacts]
    check(got == kinds, f"{short}: contacts {got} as the geometry dictates")
    for c, x in zip(contacts, expected):
        n = c["normal"]
        ok = abs(np.linalg.norm(n) - 1) <= GEOM_TOL
        ok &= np.abs(c["point"] - (c["vertex"] - 0.5 * c["gap"] * n)).max() <= GEOM_TOL
        ok &= abs(c["gap"] - x["gap"]) <= GEOM_TOL
        if "point" in x:
            ok &= np.abs(c["point"] - x["point"]).max() <= GEOM_TOL
            ok &= np.abs(n - x["normal"]).max() <= GEOM_TOL
        if "length" in x:
            ok &= abs(c["length"] - x["length"]) <= GEOM_TOL
        check(ok, f"{short}: vertex {c['vertexIndex']} of body {c['vertexBody']} on edge "
                  f"{c['edgeIndex']} of body {c['edgeBody']}, gap {c['gap']:.4f} = "
                  f"{x['gap']:.4f}, point = vertex - gap/2 n")


def fig_contacts(out):
    fig, axes = plt.subplots(1, 3, figsize=(11, 4.0))
    for ax, (label, a, b, kinds, expected, view) in zip(axes, contact_scenes()):
        contacts = _C.vertexEdgeContacts(a, b)
        check_contacts(label, contacts, kinds, expected)
        arrow = 0.2 * (view[1] - view[0])
        for poly, fc, name in ((a, "0.85", "A"), (b, "#f5c27a", "B")):
            ax.add_patch(PolygonPatch(poly, fc=fc, ec="0.2", lw=0.9, alpha=0.8, zorder=1))
            c = np.clip(poly.mean(axis=0), (view[0] + 0.1 * arrow, view[2] + 0.1 * arrow),
                        (view[1] - 0.3 * arrow, view[3] - 0.3 * arrow))
            ax.text(*c, name, fontsize=11, ha="center", va="center", zorder=3)
        bodies = (a, b)
        for c in contacts:
            edge = bodies[c["edgeBody"]]
            j = c["edgeIndex"]
            q = np.array([edge[j], edge[(j + 1) % len(edge)]])
            ax.plot(q[:, 0], q[:, 1], color="#1f4e9c", lw=2.5, zorder=2)
            ax.plot(*c["vertex"], "o", color="#c0392b", ms=5, zorder=4)
            ax.plot(*c["point"], "kx", ms=6, zorder=5)
            ax.annotate("", xy=c["point"] + arrow * c["normal"], xytext=c["point"],
                        arrowprops=dict(arrowstyle="->", color="#1f4e9c", lw=1.3), zorder=6)
            ax.text(*(c["point"] + 1.15 * arrow * c["normal"] + (0.03 * arrow, 0)),
                    f"{c['kind']}: vertex {'AB'[c['vertexBody']]}{c['vertexIndex']}\n"
                    f"on edge {'AB'[c['edgeBody']]}{c['edgeIndex']}, w = {c['gap']:.3f}",
                    fontsize=7, va="center")
        ax.set_xlim(view[0], view[1])
        ax.set_ylim(view[2], view[3])
        finish(ax, label)
    fig.suptitle("Vertex-edge contacts from Ig2_Polygon_Polygon_VertexEdgeGeom: vertex (dot), "
                 "chosen edge (blue), contact point x_c (x), edge normal n (arrow), gap w < 0",
                 fontsize=9)
    fig.tight_layout()
    return save(fig, out, "nmm_contacts.png")


# -- (c) time step ---------------------------------------------------------------------------

R = 1e-5  # grain size of the paper's Case 1 [m]
QUARTZ = dict(youngModulus=70e9, poissonRatio=0.25, density=2650.0)
# doc/integrator.md §3, square of side 2R at (0.13 R, -0.21 R), h = 0.45 R:
# 2/omega_max, altitude rule, 2/omega_hat [s].
DOC_AT_045 = (8.17e-11, 6.92e-10, 5.45e-11)


def exact_limit(steps):
    """2 / omega_max from the dense K and lumped M (symmetric form M^-1/2 K M^-1/2)."""
    k, m = steps["stiffness"], steps["lumpedMass"]
    s = 1 / np.sqrt(m)
    w2 = np.linalg.eigvalsh(k * s[:, None] * s[None, :]).max()
    return 2 / math.sqrt(w2)


def rim_patch_limit(square, h, steps):
    """Upper bound of 2 / omega_max from the lightest patch (Rayleigh quotient of that patch
    alone): with |g_k| = 1/a on every element (a = sqrt(3)/2 h) and mean weight
    wbar_k = m_k / (rho A_k) over the patch, omega_max^2 >= (M + G) / (2 rho a^2 wbar_k).
    Returns (bound [s], smallest wbar)."""
    rho, e, nu = QUARTZ["density"], QUARTZ["youngModulus"], QUARTZ["poissonRatio"]
    cover = _C.nmmCover(square, h)
    areas = np.array([patch_area(cover, p) for p in cover["patches"]])
    wbar = steps["lumpedMass"][0::2] / (rho * areas)
    m_mod, g_mod = rho * steps["pWaveSpeed"] ** 2, e / (2 * (1 + nu))
    a = math.sqrt(3) / 2 * h
    return 2 * a * math.sqrt(2 * rho * wbar.min() / (m_mod + g_mod)), wbar.min()


def fig_time_step(out):
    x0, y0 = 0.13 * R, -0.21 * R
    square = [(x0, y0), (x0 + 2 * R, y0), (x0 + 2 * R, y0 + 2 * R), (x0, y0 + 2 * R)]
    ratios = [0.2, 0.25, 0.3, 0.35, 0.45, 0.55, 0.7, 0.85, 1.0]
    rows = []
    for r in ratios:
        s = _C.nmmTimeSteps(square, r * R, withMatrices=True, **QUARTZ)
        rim, wbar = rim_patch_limit(square, r * R, s)
        rows.append((r, s["criticalTimeStep"], exact_limit(s), s["altitudeTimeStep"],
                     r * R / s["pWaveSpeed"], rim, wbar, s["counts"]["physicalPatches"]))
    hr, crit, exact, alt, hc, rim, wbar, _ = np.array(rows).T
    check((crit <= exact * (1 + 1e-12)).all(),
          f"Gershgorin step 2/omega_hat <= exact 2/omega_max for all {len(ratios)} spacings "
          f"(omega_hat/omega_max {(exact / crit).min():.2f}-{(exact / crit).max():.2f})")
    check((exact <= rim * (1 + 1e-12)).all(),
          "exact 2/omega_max <= the lightest patch's bound 2a sqrt(2 rho wbar / (M + G)) "
          f"(bound / exact {(rim / exact).min():.2f}-{(rim / exact).max():.2f}, smallest mean "
          f"weight wbar {wbar.min():.1e}-{wbar.max():.2f})")
    dev = np.abs(alt / (math.sqrt(3) / 2 * hc) - 1).max()
    check(dev <= 1e-12, f"altitude rule = (sqrt(3)/2) h / c_p (rel. diff {dev:.1e})")
    unsafe = int((alt > exact).sum())
    check(unsafe == len(ratios), f"altitude rule above the exact limit (unsafe) at {unsafe} of "
                                 f"{len(ratios)} spacings (factor {(alt / exact).min():.1f}-"
                                 f"{(alt / exact).max():.1f})")
    i = ratios.index(0.45)
    got = (exact[i], alt[i], crit[i])
    dev = max(abs(g / d - 1) for g, d in zip(got, DOC_AT_045))
    check(dev <= 6e-3, "h = 0.45 R matches doc/integrator.md §3 (2/omega_max, altitude, "
                       f"Gershgorin: {got[0]:.3g}, {got[1]:.3g}, {got[2]:.3g} s)")
    for r, c, e, a, q, b, w, n in rows:
        print(f"  h/R = {r:4.2f}: {int(n):3d} patches, smallest wbar {w:.3f}, "
              f"2/omega_hat = {c:.3e} s, 2/omega_max = {e:.3e} s, lightest-patch bound = "
              f"{b:.3e} s, altitude = {a:.3e} s, h/c_p = {q:.3e} s")

    fig, ax = plt.subplots(figsize=(6.6, 4.6))
    ax.loglog(hr, hc, "k:", label="$h / c_p$")
    ax.loglog(hr, alt, "s-", color="#d35400", label=r"altitude rule $(\sqrt{3}/2)\,h/c_p$")
    ax.loglog(hr, rim, "--", color="0.45",
              label=r"lightest patch: $2a\sqrt{2\rho\bar w_{min}/(M+G)}$")
    ax.loglog(hr, exact, "o-", color="#16a085", label=r"exact $2/\omega_{max}$ (eigen-solve)")
    ax.loglog(hr, crit, "^-", color="#1f4e9c",
              label=r"Gershgorin $2/\hat\omega$ (criticalTimeStep)")
    ax.set_xlabel("mesh spacing h / R")
    ax.set_ylabel("time step [s]")
    ax.set_title("Square grain of side 2R (R = 0.01 mm), quartz (E = 70 GPa, nu = 0.25), "
                 "plane strain", fontsize=9)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7.5, loc="lower right")
    fig.tight_layout()
    return save(fig, out, "nmm_time_step.png")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = pathlib.Path(__file__).resolve().parents[1] / "doc" / "figures"
    parser.add_argument("--out", type=pathlib.Path, default=default,
                        help=f"output folder (default {default})")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(7)
    try:
        paths = [fig_cover(args.out, rng), fig_contacts(args.out), fig_time_step(args.out)]
    except CheckFailed as failed:
        print(f"nmm_figures.py: check failed: {failed}", file=sys.stderr)
        return 1
    print("all checks passed")
    for path in paths:
        print(f"{path} ({path.stat().st_size // 1024} kB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
