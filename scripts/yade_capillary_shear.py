# SPDX-License-Identifier: MIT
# yade_capillary_shear.py: the YADE counterpart of Case 2's direct shear box (16 spheres in a
# 4 x 4 square packing, a rigid split box of six Box bodies, no normal load), imported by
# scripts/yade_capillary_worker.py inside real YADE.
"""Spheres of radius R, centres 2 R apart (overlapping by 2e-9 R, so that every bridge forms),
motion in the x-y plane (blockedDOFs 'zXYZ': no rotation, as the flat-pressed 36-gons of Case 2
barely roll; or 'zXY': free rotation about z). The box: lower half (bottom plate, two side
walls) fixed, upper half (lid, two side walls) driven in +x at constant speed; the halves are
split at the shear plane y = 0 by 0.05 R, the lid clears the top row by 0.02 R (as Case 2).
Walls are dry and frictionless. Capillarity:
  law "Capillarity": FrictMat spheres (phi 25 deg), Cundall-Strack contacts that keep separated
      interactions, Law2_ScGeom_CapillaryPhys_Capillarity at Sm (table M(r=1) in the working
      folder); the bridge force also acts between touching spheres.
  law = a ViscElCap model: ViscElCapMat(Capillar=True, CapillarType=law, Vb=volume, tc, en 0.3,
      et 0.3, phi 25 deg) and dry walls (Capillar=False); O.dt = tc / tc_over_dt.
Returns the shear displacement and the horizontal reaction of the lower box [N] over the test.
"""

import math

from yade.utils import PWaveTimeStep, box, sphere
from yade.wrapper import (Bo1_Box_Aabb, Bo1_Sphere_Aabb, ForceResetter, FrictMat,
                          Ig2_Box_Sphere_ScGeom, Ig2_Sphere_Sphere_ScGeom, InsertionSortCollider,
                          InteractionLoop, Ip2_FrictMat_FrictMat_CapillaryPhys,
                          Ip2_ViscElCapMat_ViscElCapMat_ViscElCapPhys,
                          Law2_ScGeom_CapillaryPhys_Capillarity,
                          Law2_ScGeom_FrictPhys_CundallStrack, Law2_ScGeom_ViscElCapPhys_Basic,
                          NewtonIntegrator, Omega, ViscElCapMat)

O = Omega()
PHI = math.radians(25.0)
TC = 2.5e-7  # ViscElCap contact time [s]: normal stiffness ~1e3 N/m, as the FrictMat's E R


def materials(q, gamma):
    if q["law"] == "Capillarity":
        kw = dict(young=1e8, poisson=0.3, density=2650.0)
        return FrictMat(frictionAngle=PHI, **kw), FrictMat(frictionAngle=0.0, **kw)
    kw = dict(tc=TC, en=0.3, et=0.3, density=2650.0, gamma=gamma, theta=0.0, Vb=q["volume"])
    return (ViscElCapMat(Capillar=True, CapillarType=q["law"], frictionAngle=PHI, **kw),
            ViscElCapMat(Capillar=False, frictionAngle=0.0, **kw))


def build(R, gamma, q):
    """The scene of one test; returns the ids of the lower and upper box pieces."""
    O.reset()
    grain_mat, wall_mat = (O.materials.append(m) for m in materials(q, gamma))
    pitch = 2 * R * (1 - 1e-9)
    for i in range(4):
        for j in range(4):
            b = sphere((pitch * (i - 1.5), pitch * (j - 1.5), 0), R, material=grain_mat)
            b.state.blockedDOFs = q["blocked"]
            O.bodies.append(b)
    w, t, gap, top = 1.5 * pitch + R, R, 0.05 * R, 1.5 * pitch + 1.02 * R

    def piece(x0, y0, x1, y1):
        return box((0.5 * (x0 + x1), 0.5 * (y0 + y1), 0),
                   (0.5 * (x1 - x0), 0.5 * (y1 - y0), 2 * R), fixed=True, material=wall_mat)

    lower = O.bodies.append([piece(-w - t, -w - t, w + t, -w), piece(-w - t, -w, -w, -gap / 2),
                             piece(w, -w, w + t, -gap / 2)])
    upper = O.bodies.append([piece(-w - t, top, w + t, top + t), piece(-w - t, gap / 2, -w, top),
                             piece(w, gap / 2, w + t, top)])
    geoms = [Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()]
    if q["law"] == "Capillarity":
        laws = [InteractionLoop(geoms, [Ip2_FrictMat_FrictMat_CapillaryPhys()],
                                [Law2_ScGeom_FrictPhys_CundallStrack(neverErase=True)]),
                Law2_ScGeom_CapillaryPhys_Capillarity(capillaryPressure=q["u"] * gamma / R)]
    else:
        laws = [InteractionLoop(geoms, [Ip2_ViscElCapMat_ViscElCapMat_ViscElCapPhys()],
                                [Law2_ScGeom_ViscElCapPhys_Basic()])]
    O.engines = ([ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()])]
                 + laws + [NewtonIntegrator(damping=0.3, gravity=(0, 0, 0))])
    O.dt = 0.2 * PWaveTimeStep() if q["law"] == "Capillarity" else TC / q["tc_over_dt"]
    return lower, upper


def run(R, gamma, q):
    """One test: settle, then shear by q["displacement"] [m] in q["shear_steps"] steps."""
    lower, upper = build(R, gamma, q)
    O.run(q["settle_steps"], True)
    bridges = sum(1 for i in O.interactions if i.isReal and i.id1 < 16 and i.id2 < 16)
    speed = q["displacement"] / (q["shear_steps"] * O.dt)
    for b in upper:
        O.bodies[b].state.vel = (speed, 0, 0)
    x0 = O.bodies[upper[0]].state.pos[0]
    chunk = max(1, q["shear_steps"] // q["samples"])
    displacement, force = [], []
    for _ in range(q["samples"]):
        O.run(chunk, True)
        displacement.append(O.bodies[upper[0]].state.pos[0] - x0)
        force.append(sum(O.forces.f(b)[0] for b in lower))
    return dict(q, dt=O.dt, grainInteractions=bridges, displacement_m=displacement,
                force=force)
