# SPDX-License-Identifier: MIT
# yade_capillary_table.py: writes the capillary table `M(r=1)` that YADE's
# Law2_ScGeom_CapillaryPhys_Capillarity reads, from exact Laplace-Young bridges between equal
# spheres (Debian's solveLaplace_uc.py rows), for scripts/yade_capillary_worker.py.
"""The file layout YADE's reader expects (Tableau / TableauD in its
Law2_ScGeom_CapillaryPhys_Capillarity.cpp): a first line `R n_D` (R = radius ratio, here 1;
n_D distance blocks); then n_D blocks in increasing distance, each a line with its row count
followed by rows `D P V F delta1 delta2 nn11 nn33` in increasing P, D the block's distance / R2,
P = Sm R2 / gamma, V / R2^3, F / (2 pi gamma R2), filling angles [deg], and two fabric terms.
YADE interpolates linearly in D between blocks and in P within a block; a P outside a block's
range, or a block of one row, gives no bridge, so the table must hold suctions on both sides of
those it is run at. Only equal spheres (radius ratio 1) are written: for those YADE
reads no other file (the nine other M(r=...) files are then reported missing and left empty).
"""

import numpy as np

COLUMNS = (0, 1, 2, 3, 4, 5, 7, 8)  # solveLaplace_uc's columns without the free energy (6)


def branch(rows):
    """The stable bridges at one suction, sorted by distance (columns as solveLaplace_uc)."""
    a = np.asarray(rows, dtype=float)
    return a[np.argsort(a[:, 0])]


def at_distance(b, d):
    """The bridge of branch `b` at distance d / R (linear in distance, extrapolated below the
    closest solved bridge); None beyond the branch's rupture distance."""
    if d > b[-1, 0]:
        return None
    k = max(1, int(np.searchsorted(b[:, 0], d)))
    k = min(k, len(b) - 1)
    w = (d - b[k - 1, 0]) / (b[k, 0] - b[k - 1, 0])
    row = (1 - w) * b[k - 1] + w * b[k]
    row[0] = d
    return row


def write_table(path, laplace, n_distances):
    """Writes `path` from laplace = [(u, rows), ...] (any order); n_distances blocks evenly
    spaced from contact to the largest rupture distance. Returns the distances / R."""
    branches = sorted((u, branch(rows)) for u, rows in laplace)
    d_max = max(b[-1, 0] for _, b in branches)
    distances = np.linspace(0.0, d_max, n_distances)
    lines = [f"1 {n_distances}"]
    for d in distances:
        block = [at_distance(b, d) for _, b in branches]
        block = [row[list(COLUMNS)] for row in block if row is not None]
        lines.append(str(len(block)))
        lines += [" ".join(f"{x:.10g}" for x in row) for row in block]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return distances
