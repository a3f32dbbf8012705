#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Deformable NMM grains settling under gravity in a box: the mechanics pipeline end to end.

Run
===

    PYTHONPATH=build/python /usr/bin/python3 scripts/nmm_settling.py
    PYTHONPATH=build/python /usr/bin/python3 scripts/nmm_settling.py --quick --out /tmp/settle

    --quick     mesh side h = 0.3 mm (for CI; a few seconds); default h = 0.15 mm
    --out DIR   output folder (default: out/nmm_settling under the repository root)
    --seed N    random seed of the grain shapes (default 1)

Description
===========

Six random convex polygons (5-8 corners on a circle, diameters 0.8-1.2 mm, the longest edge
down) are placed on a 3 x 2 grid inside a box of rigid walls (a floor and two frictionless side
walls), each a deformable NMM grain (plane strain, E = 100 MPa, nu = 0.25, rho = 2650 kg/m^3,
mesh side h = 0.15 mm, or 0.3 mm with --quick; interface friction 30 deg). Gravity pulls them
down; Cundall damping 0.3 brings the packing to rest; selective density scaling (inertia added
to the light rim patches only) triples the time step. A PyRunner records the history
(plot.addData), a VtkRecorder writes ParaView files. The run stops when the unbalanced force
is below 1e-3. Larger layouts run the same way but may need far more steps: a grain balanced
on a single corner of the one below is an inverted pendulum that starts from a tiny tilt and
topples only after many e-folding times (doc/scene.md, limits).

Check (exit status 1 if it fails): with frictionless side walls the floor carries the whole
weight of the grains, so floor reaction / total weight = 1 within 0.5 %.

Outputs in DIR: history.txt (step, time, unbalanced force, floor reaction / weight, kinetic
energy), history.png, packing.png (deformed grains coloured by their mean vertical stress,
contact forces as lines between grain centres), results.json, vtk/*.vtu and *.pvd.
"""

import argparse
import json
import math
import pathlib
import sys

import numpy as np

from script_support import REPO, atomic_write, import_capnmm, save_png
SIZE = 1e-3       # mean grain diameter [m]
GRAVITY = 9.81    # [m/s^2]


def parse_args(argv=None):
    p = argparse.ArgumentParser(description="Deformable NMM grains settling in a box.")
    p.add_argument("--quick", action="store_true", help="coarser mesh (for CI)")
    p.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "nmm_settling",
                   metavar="DIR", help="output folder (default: %(default)s)")
    p.add_argument("--seed", type=int, default=1, help="random seed (default: %(default)s)")
    return p.parse_args(argv)


def random_grain(rng, centre, diameter):
    """A convex polygon: 5-8 corners at random angles on a circle (always convex), turned so
    that its longest edge lies flat at the bottom (as a grain comes to rest on a face)."""
    n = int(rng.integers(5, 9))
    gaps = rng.uniform(0.5, 1.5, n)
    angles = 2 * math.pi * np.cumsum(gaps) / gaps.sum()
    k = int(np.argmax(np.diff(np.append(angles, angles[0] + 2 * math.pi))))
    angles += -0.5 * math.pi - 0.5 * (angles[k] + angles[(k + 1) % n] + (k == n - 1) * 2 * math.pi)
    return centre + 0.5 * diameter * np.column_stack((np.cos(angles), np.sin(angles)))


def main(argv=None):
    args = parse_args(argv)
    import_capnmm("nmm_settling")
    from capnmm import (O, AabbCollider, ForceResetter, Grain, GrainMat,
                        Ig2_Polygon_Polygon_VertexEdgeGeom, InteractionLoop,
                        Ip2_GrainMat_GrainMat_ContactPhys,
                        Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty, NmmIntegrator, PyRunner,
                        VtkRecorder, plot, rectangle)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = args.out
    (out / "vtk").mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(args.seed)

    # 1. Materials: grains and frictionless walls.
    grainMat = GrainMat(young=1e8, poisson=0.25, density=2650, frictionAngle=math.radians(30))
    wallMat = GrainMat(young=1e8, poisson=0.25, density=2650, frictionAngle=0.0)

    # 2. The box: floor and side walls, rigid and fixed.
    columns, rows = 3, 2
    spacing = (0.3 if args.quick else 0.15) * SIZE
    width = columns * 1.25 * SIZE
    O.reset()
    plot.reset()
    floor = rectangle((-SIZE, -SIZE), (width + SIZE, 0), wall=True, material=wallMat)
    O.bodies.append(floor)
    O.bodies.append(rectangle((-SIZE, 0), (0, 3 * rows * SIZE), wall=True, material=wallMat))
    O.bodies.append(rectangle((width, 0), (width + SIZE, 3 * rows * SIZE), wall=True,
                              material=wallMat))

    # 3. Grains on a grid, each meshed by its own cover of side h.
    grains = []
    for j in range(rows):
        for i in range(columns):
            centre = np.array([(i + 0.5) * 1.25 * SIZE, (j + 0.55) * 1.25 * SIZE])
            d = SIZE * rng.uniform(0.8, 1.2)
            grains.append(Grain(random_grain(rng, centre, d), material=grainMat,
                                spacing=spacing))
    O.bodies.append(grains)
    weight = sum(g.mass for g in grains) * GRAVITY
    counts = O.coverCounts()

    # 4. Engines: the YADE loop, a recorder and the ParaView output.
    def record():
        plot.addData(step=O.iter, time=O.time, unbalanced=O.unbalancedForce,
                     reaction=-floor.force[1] / weight, kinetic=O.energy["kinetic"])

    O.gravity = (0, -GRAVITY)
    O.trackEnergy = True
    O.engines = [
        ForceResetter(),
        AabbCollider(),
        InteractionLoop([Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.015 * SIZE)],
                        [Ip2_GrainMat_GrainMat_ContactPhys()],
                        [Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()]),
        NmmIntegrator(damping=0.3),
        PyRunner(command=record, iterPeriod=500),
        VtkRecorder(fileName=str(out / "vtk" / "settling-"), iterPeriod=20000),
    ]
    # Quasi-static: selective density scaling lets the light rim patches take a 3x larger step
    # (their inertia grows, the weight does not).
    dt0 = O.dt
    O.densityScaling(3 * dt0)
    print(f"nmm_settling: {len(grains)} grains, {counts['patches']} patches, "
          f"{counts['elements']} elements, dt = {O.dt:.3e} s (automatic {dt0:.3e} s)", flush=True)

    # 5. Run until the packing is at rest.
    chunk, limit = 5000, 2_000_000
    while O.iter < limit:
        O.run(chunk)
        if not args.quick and O.iter % 100_000 == 0:
            print(f"  step {O.iter}, t = {O.time:.4g} s, unbalanced {O.unbalancedForce:.3g}",
                  flush=True)
        if O.iter > 20000 and O.unbalancedForce < 1e-3:
            break
    reaction = -floor.force[1]
    ratio = reaction / weight
    record()

    # 6. Outputs: history table and plot, packing picture, results.
    plot.saveDataTxt(str(out / "history.txt"))
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    ax[0].semilogy(plot.data["step"], plot.data["unbalanced"])
    ax[0].axhline(1e-3, color="k", ls=":")
    ax[0].set(xlabel="step", ylabel="unbalanced force", title="approach to equilibrium")
    ax[1].plot(plot.data["step"], plot.data["reaction"])
    ax[1].axhline(1, color="k", ls=":")
    ax[1].set(xlabel="step", ylabel="floor reaction / weight", ylim=(0, 2))
    fig.tight_layout()
    save_png(fig, out / "history.png")

    fig, ax = plt.subplots(figsize=(6, 5))
    stresses = np.array([g.meanStress[1] for g in grains])
    norm = matplotlib.colors.Normalize(stresses.min(), max(stresses.max(), stresses.min() + 1))
    cmap = matplotlib.colormaps["viridis_r"]
    for g, s in zip(grains, stresses):
        ax.fill(*g.vertices.T, color=cmap(norm(s)), ec="k", lw=0.5)
    for b in O.bodies[:3]:
        ax.fill(*b.shape.vertices.T, color="0.8", ec="k", lw=0.5)
    centres = {b.id: b.vertices.mean(axis=0) for b in O.bodies}
    forces = [c for c in O.contacts if c["state"] != "open"]
    fmax = max((c["normalForce"] for c in forces), default=1)
    for c in forces:
        a, b = centres[c["vertexBody"]], c["point"]
        ax.plot([a[0], b[0]], [a[1], b[1]], color="r", lw=3 * c["normalForce"] / fmax)
    ax.set_aspect("equal")
    ax.set_ylim(-0.5 * SIZE, (rows + 0.5) * 1.25 * SIZE)
    ax.set_title(f"{len(grains)} NMM grains at rest (red: contact forces)")
    fig.colorbar(matplotlib.cm.ScalarMappable(norm, cmap), ax=ax,
                 label="mean vertical stress [Pa]")
    save_png(fig, out / "packing.png")

    results = dict(grains=len(grains), patches=counts["patches"], elements=counts["elements"],
                   steps=O.iter, time=O.time, dt=O.dt, unbalanced=O.unbalancedForce,
                   contacts=len(forces), weight=weight, floorReaction=reaction,
                   reactionOverWeight=ratio)
    text = (json.dumps(results, indent=2) + "\n").encode()
    atomic_write(out / "results.json", lambda f: f.write(text))
    print(f"nmm_settling: {O.iter} steps ({O.time:.4f} s), unbalanced {O.unbalancedForce:.2e}, "
          f"{len(forces)} contacts, floor reaction / weight - 1 = {ratio - 1:+.2e}")
    if O.unbalancedForce >= 1e-3 or abs(ratio - 1) > 5e-3:
        print("nmm_settling: check failed: not at rest or floor reaction != weight (0.5 %)",
              file=sys.stderr)
        return 1
    print("nmm_settling: check ok (floor reaction = weight within 0.5 %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
