# SPDX-License-Identifier: MIT
"""Figures of doc/theory.md, drawn from the solver's own output.

    PYTHONPATH=build/python /usr/bin/python3 scripts/theory_figures.py [--out DIR]

Writes theory_ct.png, theory_crossings.png, theory_cluster.png, theory_forces.png and
theory_neck.png to DIR (default doc/figures). Everything drawn comes from capnmm: centre
trajectories and their crossings from the thin bindings capnmm._capnmm.centreTrajectory /
centreTrajectoryCrossings, water, menisci and forces from solve_capillary. The few quantities
recomputed here (meniscus sweep and concavity, force directions) follow the C++ formulas and are
checked against the solver's results, so a figure cannot silently disagree with the code.
Lengths are in units of a grain size R (the solver is scale-free); Ts = 0.07275 N/m.
"""

import argparse
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import PathPatch  # noqa: E402
from matplotlib.path import Path  # noqa: E402

import capnmm  # noqa: E402
from capnmm import Polygon, regularPolygon, solve_capillary  # noqa: E402

_C = capnmm._capnmm
TS = 0.07275
R = 1.0  # grain size; results are scale-free
DPI = 90

GRAIN = dict(fc="0.82", ec="0.25", lw=0.8, zorder=2)
WATER = dict(fc="#8db8e8", ec="#2f6db5", lw=0.6, zorder=1)
MENISCUS = dict(color="#c0392b", lw=1.4, zorder=4)
CW_COLOUR, CCW_COLOUR, ZERO_COLOUR = "#d35400", "#16a085", "#34495e"


# -- drawing helpers -------------------------------------------------------------------------

def ring_path(rings):
    verts, codes = [], []
    for ring in rings:
        ring = np.asarray(ring)
        verts += list(ring) + [ring[0]]
        codes += [Path.MOVETO] + [Path.LINETO] * (len(ring) - 1) + [Path.CLOSEPOLY]
    return Path(verts, codes)


def draw_grains(ax, polys, labels=True):
    for i, p in enumerate(polys):
        ax.add_patch(PathPatch(ring_path([p.shape.vertices]), **GRAIN))
        if labels:
            c = p.shape.centroid
            ax.text(c[0], c[1], str(i), ha="center", va="center", fontsize=9, zorder=3,
                    clip_on=True)


def draw_water(ax, result, **style):
    kw = dict(WATER, **style)
    for w in result.water:
        ax.add_patch(PathPatch(ring_path([w.outer] + list(w.holes)), **kw))


def arc_points(centre, start, sweep, radius, clockwise=True, n=None):
    n = n or max(8, int(abs(sweep) / 0.02))
    t = np.linspace(0.0, sweep, n)
    ang = start - t if clockwise else start + t
    return np.asarray(centre) + radius * np.c_[np.cos(ang), np.sin(ang)]


def meniscus_arc(centre, p1, sweep, radius):
    """The meniscus as the C++ stores it: from point1 clockwise about the centre by sweep."""
    d = np.asarray(p1) - centre
    return arc_points(centre, math.atan2(d[1], d[0]), sweep, radius)


def draw_menisci(ax, result, centres=True):
    for m in result.menisci:
        pts = meniscus_arc(m.centre, m.point1, m.sweep, result.radius)
        ax.plot(pts[:, 0], pts[:, 1], **MENISCUS)
        if centres:
            ax.plot(*m.centre, "+", color=MENISCUS["color"], ms=6, zorder=4)


def finish(ax, lim=None, title=None):
    ax.set_aspect("equal")
    if lim is not None:
        ax.set_xlim(lim[0], lim[1])
        ax.set_ylim(lim[2], lim[3])
    else:
        ax.autoscale_view()
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=9)


def save(fig, out, name):
    path = out / name
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def sweep_of(centre, p_first, p_second):
    """Clockwise angle from the first contact to the second about the centre, as
    makeMeniscus / MeniscusSearch::find compute it; concave iff 0 < sweep <= pi."""
    dF, dS = np.asarray(p_first) - centre, np.asarray(p_second) - centre
    start = math.atan2(dF[1], dF[0])
    return (start - math.atan2(dS[1], dS[0])) % (2 * math.pi)


def unit(a):
    return np.array([math.cos(a), math.sin(a)])


def rotate(v, a):
    c, s = math.cos(a), math.sin(a)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def perp_left(v):
    return np.array([-v[1], v[0]])


def perp_right(v):
    return np.array([v[1], -v[0]])


# -- (a) centre trajectories -----------------------------------------------------------------

PENTAGON = np.array([(0.0, 0.0), (2.0, -0.3), (2.6, 1.2), (1.3, 2.2), (-0.2, 1.4)])


def draw_ct(ax, vertices, radius, theta, clockwise, colour, label):
    first = True
    for piece in _C.centreTrajectory(vertices, radius, theta, clockwise):
        p = piece["points"]
        ax.plot(p[:, 0], p[:, 1], color=colour, lw=1.8 if not piece["arc"] else 1.1,
                ls="-" if not piece["arc"] else (0, (3, 1.5)), zorder=3 if label else 2,
                label=label if first else None)
        first = False


def contact_example(ax, vertices, edge, t, radius, theta, s, colour):
    """A meniscus circle whose contact P lies on `edge` at fraction t, for variant s (-1: cw,
    +1: ccw): centre O = P + r R(s theta) n; the water side of P is marked on the boundary and
    the start of the meniscus is drawn through it."""
    shape = _C.ConvexPolygon(vertices)
    v = shape.vertices
    a, b = v[edge], v[(edge + 1) % len(v)]
    n = shape.normals[edge]
    P = a + t * (b - a)
    O = P + radius * rotate(n, s * theta)
    ax.add_patch(plt.Circle(O, radius, fill=False, ec=colour, lw=0.7, ls=":", zorder=3))
    ax.plot(*O, "o", color=colour, ms=3.5, zorder=5)
    ax.plot([O[0], P[0]], [O[1], P[1]], color=colour, lw=0.6, zorder=3)
    # Water ahead of P along the anticlockwise boundary for s = -1, behind it for s = +1.
    tangent = (b - a) / np.linalg.norm(b - a)
    wet_dir = tangent if s < 0 else -tangent
    W = P + 0.35 * radius * wet_dir
    ax.plot([P[0], W[0]], [P[1], W[1]], color="#2f6db5", lw=4, solid_capstyle="butt", zorder=4)
    # The meniscus leaves P into the water: clockwise about O for s = -1 (the body is the
    # meniscus's first body), anticlockwise for s = +1 (its second body).
    d = P - O
    arc = arc_points(O, math.atan2(d[1], d[0]), 0.9, radius, clockwise=(s < 0))
    ax.plot(arc[:, 0], arc[:, 1], color=MENISCUS["color"], lw=1.6, zorder=5)
    ax.plot(*P, "k.", ms=4, zorder=6)


def corner_examples(ax, vertex, radius, theta, s, colour, angles):
    """Centres on a vertex arc: the corner is a rounded corner of vanishing radius, so the
    contact stays at the vertex while the normal sweeps the exterior angle."""
    for ang in angles:
        O = vertex + radius * unit(ang + s * theta)
        ax.add_patch(plt.Circle(O, radius, fill=False, ec=colour, lw=0.7, ls=":", zorder=3))
        ax.plot(*O, "o", color=colour, ms=3.5, zorder=5)
        ax.plot([O[0], vertex[0]], [O[1], vertex[1]], color=colour, lw=0.6, zorder=3)


def fig_ct(out):
    r = 0.55
    theta = math.radians(30)
    poly = Polygon(PENTAGON)
    lim = (-1.2, 3.6, -1.3, 3.4)
    fig, axes = plt.subplots(1, 3, figsize=(11.0, 4.0))
    panels = [(0.0, -1, ZERO_COLOUR, r"$\theta = 0$: both variants coincide (offset by $r$)"),
              (theta, -1, CW_COLOUR, r"$\theta = 30°$, clockwise ($s=-1$): water ahead of $P$"),
              (theta, +1, CCW_COLOUR,
               r"$\theta = 30°$, anticlockwise ($s=+1$): water behind $P$")]
    for ax, (th, s, colour, title) in zip(axes, panels):
        draw_grains(ax, [poly], labels=False)
        if th > 0:
            draw_ct(ax, PENTAGON, r, 0.0, True, "0.75", None)
        draw_ct(ax, PENTAGON, r, th, s < 0, colour, None)
        for edge, t in [(0, 0.5), (2, 0.5)]:
            contact_example(ax, PENTAGON, edge, t, r, th, s, colour)
        # Vertex 3; its exterior angle spans the normals of edges 2 and 3.
        n = _C.ConvexPolygon(PENTAGON).normals
        a2, a3 = math.atan2(n[2][1], n[2][0]), math.atan2(n[3][1], n[3][0])
        corner_examples(ax, PENTAGON[3], r, th, s, colour, [a2 + 0.3 * (a3 - a2)])
        ax.annotate("", xy=(1.3, -0.05), xytext=(0.5, 0.07),
                    arrowprops=dict(arrowstyle="->", color="0.35", lw=0.8))
        ax.text(0.35, 0.22, "anticlockwise\nboundary", fontsize=6.5, color="0.35")
        finish(ax, lim, title)
    fig.tight_layout()
    return save(fig, out, "theory_ct.png")


# -- (b) crossings of two CTs -----------------------------------------------------------------

GRAIN_A = np.array([(-1.9, -0.7), (-0.6, -0.8), (-0.05, -0.1), (-0.25, 0.7), (-1.2, 1.0),
                    (-2.0, 0.3)])
GRAIN_B = np.array([(0.1, -0.5), (1.3, -0.9), (2.0, 0.1), (1.4, 0.9), (0.3, 0.6)])


def fig_crossings(out):
    r, theta = 0.5, math.radians(30)
    polys = [Polygon(GRAIN_A, contactAngle=theta), Polygon(GRAIN_B, contactAngle=theta)]
    result = solve_capillary(polys, radius=r, surface_tension=TS)
    solver_centres = [m.centre for m in result.menisci]
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 4.0))
    pairs = [(0, 1), (1, 0)]
    found = 0
    for ax, (i, j) in zip(axes, pairs):
        P, Q = (GRAIN_A, GRAIN_B)[i], (GRAIN_A, GRAIN_B)[j]
        draw_water(ax, result, fc="#cfe0f5", ec="none")
        draw_grains(ax, polys)
        draw_ct(ax, P, r, theta, True, CW_COLOUR, f"clockwise CT of {i}")
        draw_ct(ax, Q, r, theta, False, CCW_COLOUR, f"anticlockwise CT of {j}")
        for c in _C.centreTrajectoryCrossings(P, theta, Q, theta, r):
            O, F, S = c["centre"], c["pointFirst"], c["pointSecond"]
            sweep = sweep_of(O, F, S)
            concave = 1e-9 < sweep <= math.pi * (1 + 1e-9)
            arc = meniscus_arc(O, F, sweep, r)
            if concave:
                ax.plot(arc[:, 0], arc[:, 1], **MENISCUS)
                ax.plot(*O, "o", color=MENISCUS["color"], ms=6, zorder=6)
                ax.annotate(f"concave\n{math.degrees(sweep):.0f}°", O, xytext=(8, -4),
                            textcoords="offset points", fontsize=7, color=MENISCUS["color"])
                # The solver keeps exactly this meniscus.
                assert min(np.linalg.norm(O - m) for m in solver_centres) < 1e-9, O
                found += 1
            else:
                ax.plot(arc[:, 0], arc[:, 1], color="0.45", lw=0.9, ls="--", zorder=4)
                ax.plot(*O, "o", mfc="w", mec="0.3", ms=6, zorder=6)
                ax.annotate(f"convex\n{math.degrees(sweep):.0f}°", O, xytext=(8, -4),
                            textcoords="offset points", fontsize=7, color="0.3")
            ax.plot(*np.array([F, S]).T, "k.", ms=4, zorder=6)
        finish(ax, (-2.6, 2.6, -1.8, 2.2),
               f"first = {i} (clockwise), second = {j} (anticlockwise)")
        ax.legend(loc="lower left", fontsize=7, frameon=False, ncol=2)
    assert found == len(solver_centres) == 2, (found, len(solver_centres))
    fig.suptitle(r"$\theta = 30°$ on both grains, $r = 0.5$: four crossings, two concave menisci",
                 fontsize=9)
    fig.tight_layout()
    return save(fig, out, "theory_crossings.png")


# -- (c) cluster at increasing r ---------------------------------------------------------------

def bay_cluster():
    """Grain 1 touches grains 0 and 2 vertex to vertex; 0 and 2 leave a wide gap, so the pore
    between them is open to the outside until a 0-2 bridge closes it."""
    rb, ra, rc = 1.0, 0.9, 1.1
    return [regularPolygon((-(ra + rb), 0.0), ra, 10), regularPolygon((0.0, 0.0), rb, 12),
            regularPolygon((0.0, rb + rc), rc, 8)]


def fig_cluster(out):
    polys = bay_cluster()
    stages = [(0.30, "separate bridges"), (0.50, "crossed arcs merged: one 0-2 meniscus"),
              (0.65, "0-2 half bridge closes the pore: filled")]
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 4.3))
    for ax, (r, label) in zip(axes, stages):
        res = solve_capillary(polys, radius=r, surface_tension=TS)
        # Newton's third law holds at every stage (doc/theory.md §6); at r = 0.5 the crossed
        # inner arcs of 0-1 and 1-2 have given way to one meniscus from grain 0 to grain 2.
        residual = np.linalg.norm(res.force.sum(axis=0))
        largest = np.linalg.norm(res.force, axis=1).max()
        assert residual < 1e-9 * largest, (r, residual, largest)
        if r == 0.50:
            assert any({m.body1, m.body2} == {0, 2} for m in res.menisci), res.menisci
            label += f"\nforces sum to {residual / largest:.0e} of the largest"
        # No outlines: result.water holds each cluster and each filled pocket as its own
        # polygon; the real water-air interfaces are the surviving menisci, drawn in red.
        draw_water(ax, res, ec="none")
        for w in res.water:
            for h in w.holes:  # air cut off by the fused arcs; filled with the bay, drawn over
                ring = np.vstack([h, h[:1]])
                ax.plot(ring[:, 0], ring[:, 1], color="0.2", lw=0.7, ls=":", zorder=3)
                c = h.mean(axis=0)
                ax.annotate("between the fused arcs:\nfilled with the bay", c,
                            xytext=(-2.9, 2.6), fontsize=7,
                            arrowprops=dict(arrowstyle="->", lw=0.6, color="0.2"))
        draw_grains(ax, polys)
        draw_menisci(ax, res)
        finish(ax, (-3.0, 1.5, -1.4, 3.4),
               f"r = {r:.2f}: {label}\nN = {res.nMenisci} menisci, water area = "
               f"{res.waterArea:.3f}")
    fig.tight_layout()
    return save(fig, out, "theory_cluster.png")


# -- (d) forces on a grain ---------------------------------------------------------------------

def inside_water(result, p):
    for w in result.water:
        if Path(w.outer).contains_point(p) and not any(Path(h).contains_point(p)
                                                        for h in w.holes):
            return True
    return False


def wetted_samples(result, poly, step, push):
    """Midpoints, lengths and outward normals of the boundary pieces of `poly` that border
    water (each piece tested a hair outside the boundary)."""
    v = poly.shape.vertices
    normals = poly.shape.normals
    out = []
    for e in range(len(v)):
        a, b = v[e], v[(e + 1) % len(v)]
        length = np.linalg.norm(b - a)
        n_pieces = max(1, int(math.ceil(length / step)))
        for k in range(n_pieces):
            mid = a + (k + 0.5) / n_pieces * (b - a)
            if inside_water(result, mid + push * normals[e]):
                out.append((mid, length / n_pieces, normals[e]))
    return out


def fig_forces(out):
    r = 0.3
    theta = math.radians(20)
    polys = [Polygon(p.vertices, contactAngle=theta) for p in bay_cluster()]
    res = solve_capillary(polys, radius=r, surface_tension=TS)
    body = 1
    sm = TS / r
    # Suction: Sm ds along the outward normal on every wetted piece.
    samples = wetted_samples(res, polys[body], step=0.02, push=1e-7)
    f_suction = sum(sm * ds * n for _, ds, n in samples)
    # Tension: Ts along the meniscus at each contact line, pointing into the meniscus.
    tension = []
    for m in res.menisci:
        if m.body1 == body:
            tension.append((m.point1, TS * perp_right(m.point1 - m.centre) / r))
        if m.body2 == body:
            tension.append((m.point2, TS * perp_left(m.point2 - m.centre) / r))
    f_tension = sum(f for _, f in tension)
    b = res.bodies[body]
    # The reconstruction reproduces the solver's totals (suction up to the sampling).
    assert np.allclose(f_tension, b.forceTension, rtol=1e-9, atol=1e-12)
    assert np.linalg.norm(f_suction - b.forceSuction) < 0.02 * np.linalg.norm(b.forceSuction)
    assert np.linalg.norm(res.force.sum(axis=0)) < 1e-9 * np.abs(res.force).max()

    fig, ax = plt.subplots(figsize=(6.2, 5.2))
    draw_water(ax, res)
    draw_grains(ax, polys)
    draw_menisci(ax, res, centres=False)
    scale_s = 0.18 / sm      # arrow length per unit pressure
    for p, ds, n in wetted_samples(res, polys[body], step=0.07, push=1e-7):
        ax.annotate("", xy=p + scale_s * sm * n, xytext=p, zorder=6,
                    arrowprops=dict(arrowstyle="->", color="#1f4e9c", lw=0.8,
                                    mutation_scale=7))
    scale_t = 0.45 / TS
    for p, f in tension:
        ax.annotate("", xy=p + scale_t * f, xytext=p,
                    arrowprops=dict(arrowstyle="-|>", color=MENISCUS["color"], lw=1.4),
                    zorder=7)
        ax.plot(*p, "k.", ms=5, zorder=8)
    c = polys[body].shape.centroid
    total = b.force
    scale_f = 0.6 / np.linalg.norm(total)
    ax.annotate("", xy=c + scale_f * total, xytext=c,
                arrowprops=dict(arrowstyle="-|>", color="k", lw=2.0), zorder=8)
    ax.plot([], [], color="#1f4e9c", label=r"suction $S_m\,ds\,n$ (outward normal)")
    ax.plot([], [], color=MENISCUS["color"], label=r"tension $T_s\,t_m$ at contact lines")
    ax.plot([], [], color="k", lw=2, label="net force on grain 1 (not to scale)")
    ax.legend(loc="lower right", fontsize=7, frameon=True)
    finish(ax, (-1.6, 1.3, -1.1, 1.6),
           rf"$r = {r}$, $\theta = 20°$: forces on grain 1 "
           f"({b.nContactLines} contact lines, wetted {b.wettedLength:.2f})")
    fig.tight_layout()
    return save(fig, out, "theory_forces.png")


# -- (e) gap, touching, overlapping ------------------------------------------------------------

def neck_pair(gap):
    """Two 20-gons of circumradius 1, vertex to vertex along x; gap < 0 overlaps."""
    return [regularPolygon((0.0, 0.0), R, 20), regularPolygon((2 * R + gap, 0.0), R, 20)]


def boundary_crossings(pa, pb):
    """Where the boundaries of two convex polygons cross (the neck of an overlapping pair)."""
    out = []
    va, vb = pa.shape.vertices, pb.shape.vertices
    for i in range(len(va)):
        a, b = va[i], va[(i + 1) % len(va)]
        for j in range(len(vb)):
            c, d = vb[j], vb[(j + 1) % len(vb)]
            e, f = b - a, d - c
            den = e[0] * f[1] - e[1] * f[0]
            if abs(den) < 1e-14:
                continue
            w = c - a
            t = (w[0] * f[1] - w[1] * f[0]) / den
            u = (w[0] * e[1] - w[1] * e[0]) / den
            if 0 <= t <= 1 and 0 <= u <= 1:
                out.append(a + t * e)
    return out


def fig_neck(out):
    r = 0.12
    overlap_depth = 0.015 * R
    cases = [(0.04 * R, "gap 0.04: one bridge, closed by both menisci"),
             (0.0, "touching: halves closed at the contact"),
             (-overlap_depth, "overlap 1.5 %: halves closed at the crossings")]
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.9))
    for ax, (gap, label) in zip(axes, cases):
        polys = neck_pair(gap)
        res = solve_capillary(polys, radius=r, surface_tension=TS)
        palette = ["#8db8e8", "#f5c27a", "#a8d8a0", "#d7a8e0"]
        for k, w in enumerate(res.water):
            ax.add_patch(PathPatch(ring_path([w.outer] + list(w.holes)),
                                   fc=palette[k % 4], ec="#2f6db5", lw=0.6, zorder=1))
        draw_grains(ax, polys, labels=False)
        # Redraw the overlap lens on top, hatched.
        if gap < 0:
            lens = [p for p in polys[0].shape.vertices if polys[1].shape.containsStrictly(p)]
            lens += [p for p in polys[1].shape.vertices if polys[0].shape.containsStrictly(p)]
            lens += boundary_crossings(polys[0], polys[1])
            lens = np.array(lens)
            c = lens.mean(axis=0)
            lens = lens[np.argsort(np.arctan2(lens[:, 1] - c[1], lens[:, 0] - c[0]))]
            ax.add_patch(PathPatch(ring_path([lens]), fc="0.55", ec="k", lw=0.5, zorder=3))
            for x in boundary_crossings(polys[0], polys[1]):
                ax.plot(*x, "kx", ms=7, mew=1.5, zorder=8)
        elif gap == 0:
            ax.plot(R, 0.0, "kx", ms=7, mew=1.5, zorder=8)
        draw_menisci(ax, res)
        finish(ax, (R - 0.55, R + 0.55 + max(gap, 0), -0.6, 0.6),
               f"{label}\n{len(res.water)} water polygon(s), N = {res.nMenisci}")
    fig.suptitle(rf"Two 20-gons, $r = {r}$, $\theta = 0$; x: neck points", fontsize=9)
    fig.tight_layout()
    return save(fig, out, "theory_neck.png")


FIGURES = [fig_ct, fig_crossings, fig_cluster, fig_forces, fig_neck]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = pathlib.Path(__file__).resolve().parents[1] / "doc" / "figures"
    parser.add_argument("--out", type=pathlib.Path, default=default,
                        help=f"output folder (default {default})")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for make in FIGURES:
        path = make(args.out)
        print(f"{path} ({path.stat().st_size // 1024} kB)")


if __name__ == "__main__":
    main()
