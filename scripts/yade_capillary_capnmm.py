# SPDX-License-Identifier: MIT
# yade_capillary_capnmm.py: the capnmm half of scripts/compare_yade_capillary.py, two fine
# polygonised disks (regular 360-gons touching vertex to vertex) wetted by the CT solver and by
# the pairwise pendular law, at a given suction, over a list of surface gaps.
"""All forces are the attraction on the left grain along +x, per unit thickness [N/m]."""

import math

N_SIDES = 360  # vertex spacing 1 deg: the wedge at the contact vertex is 1 deg wide


def pair(capnmm, R, gap, **kw):
    """Two regular N_SIDES-gons of circumradius R, vertex to vertex, `gap` [m] apart."""
    return [capnmm.regularPolygon((-R, 0.0), R, N_SIDES, **kw),
            capnmm.regularPolygon((R + gap, 0.0), R, N_SIDES, **kw)]


def ct_fixed_suction(capnmm, R, Ts, suction, gaps):
    """CT solver at a fixed suction: (forces, menisci counts) per gap."""
    forces, menisci = [], []
    for gap in gaps:
        res = capnmm.solve_capillary([p.vertices for p in pair(capnmm, R, gap)],
                                     suction=suction, surface_tension=Ts)
        forces.append(float(res.force[0][0]))
        menisci.append(int(res.nMenisci))
    return forces, menisci


def ct_fixed_area(capnmm, R, Ts, area, gaps):
    """CT solver at a fixed water area [m^2] (the 2D counterpart of a bridge of fixed volume):
    (forces, meniscus radii) per gap; 0 and None once the solver finds no bridge."""
    forces, radii = [], []
    for gap in gaps:
        try:
            res = capnmm.solve_capillary([p.vertices for p in pair(capnmm, R, gap)],
                                         water_area=area, surface_tension=Ts)
            ok = res.nMenisci > 0 and res.areaMatched
        except (ValueError, RuntimeError):
            ok = False
        forces.append(float(res.force[0][0]) if ok else 0.0)
        radii.append(float(res.radius) if ok else None)
    return forces, radii


def pendular_law(capnmm, R, Ts, suction, gaps):
    """The pendular law on the engine list: the bridge forms at contact (one step), then the
    right grain (free, the left one fixed) is moved to each gap in one step and the forces of
    the next step are read. Returns (forces on the left grain, forces on the right grain along
    +x, bridge counts) per gap; gaps must increase (a broken bridge does not re-form)."""
    O = capnmm.O
    O.reset()
    left, right = pair(capnmm, R, 0.0)
    right.blockedDOFs = ""
    O.bodies.append([left, right])
    law = capnmm.Law2_VertexEdgeGeom_ContactPhys_PendularCapillary(suction=suction,
                                                                   surfaceTension=Ts)
    O.engines = [capnmm.ForceResetter(), capnmm.AabbCollider(),
                 capnmm.InteractionLoop([capnmm.Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.01 * R)],
                                        [capnmm.Ip2_GrainMat_GrainMat_ContactPhys()], [law]),
                 capnmm.NmmIntegrator()]
    O.dt = 1e-9  # the right grain drifts by ~1e-7 R in the measuring step
    O.run(1)
    f_left, f_right, bridges = [], [], []
    for gap in gaps:
        right.velocity = ((R + gap - right.position[0]) / O.dt, 0.0)
        O.run(1)
        right.velocity = (0.0, 0.0)
        O.run(1)
        f_left.append(float(left.force[0]))
        f_right.append(float(right.force[0]))
        bridges.append(int(law.nBridges))
    O.reset()
    return f_left, f_right, bridges


def area_equivalent_radius(capnmm, R):
    """Radius of the disk with the N_SIDES-gon's area, the pendular law's disk [m]."""
    return math.sqrt(capnmm.regularPolygon((0.0, 0.0), R, N_SIDES).area / math.pi)
