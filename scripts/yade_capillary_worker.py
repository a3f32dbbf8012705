# SPDX-License-Identifier: MIT
"""The YADE half of scripts/compare_yade_capillary.py; runs inside real YADE:

    env -u DISPLAY yade -n -x scripts/yade_capillary_worker.py REQUEST.json REPLY.json

REQUEST holds R [m], gamma [N/m], theta [deg], scripts (this folder) and four lists:
  pairs:   {model, volume [m^3], separations [m]}: two fixed spheres of radius R with
           ViscElCapMat(Capillar=True, CapillarType=model, Vb=volume); the bridge forms at
           contact (a 1e-9 R overlap, one step), then sphere 1 is put at each separation s in
           turn and one step is run. Per s: the force on each sphere (O.forces), the
           interaction's normal force, whether the bridge still exists; also YADE's sCrit.
  laplace: {u, step, delta_max [deg]}: the exact Laplace-Young bridges between two equal
           spheres at the dimensionless suction u = Sm R / gamma, for filling angles step,
           2 step, ... up to delta_max, from Debian's solveLaplace_uc.py (examples of
           Law2_ScGeom_CapillaryPhys_Capillarity), rows (distance / R, u, V / R^3,
           F / (2 pi gamma R), filling angles, ...).
  capillarity: {u, separations [m]}: the same two spheres (FrictMat) with
           Law2_ScGeom_CapillaryPhys_Capillarity at Sm = u gamma / R, reading the table M(r=1)
           written in the working folder from the laplace rows (scripts/yade_capillary_table.py;
           capillarity_distances blocks); the same sweep as for pairs.
  shear:   direct shear tests of 16 spheres (scripts/yade_capillary_shear.py), after the table.
Writes REPLY as JSON. YADE's global is `O`; capnmm is not used here.
"""

import json
import os
import sys

import numpy
from yade.utils import sphere
from yade.wrapper import (Bo1_Sphere_Aabb, ForceResetter, FrictMat, Ig2_Sphere_Sphere_ScGeom,
                          InsertionSortCollider, InteractionLoop,
                          Ip2_FrictMat_FrictMat_CapillaryPhys,
                          Ip2_ViscElCapMat_ViscElCapMat_ViscElCapPhys,
                          Law2_ScGeom_CapillaryPhys_Capillarity,
                          Law2_ScGeom_FrictPhys_CundallStrack, Law2_ScGeom_ViscElCapPhys_Basic,
                          NewtonIntegrator, Omega, ViscElCapMat)

O = Omega()  # the same singleton as YADE's global O

LAPLACE_DIR = "/usr/share/doc/yade/examples/capillaryLaplaceYoung"
OVERLAP = 1e-9  # initial overlap / R, so that the bridge is created (YADE needs contact)


def two_spheres(R, material, engines):
    """A fresh scene: two fixed spheres overlapping by OVERLAP R, the engine list, one step."""
    O.reset()
    mat = O.materials.append(material)
    a = O.bodies.append(sphere((0, 0, 0), R, material=mat, fixed=True))
    b = O.bodies.append(sphere((2 * R * (1 - 0.5 * OVERLAP), 0, 0), R, material=mat, fixed=True))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()])] + engines + [
        NewtonIntegrator(gravity=(0, 0, 0))]
    O.dt = 1e-9
    O.step()
    return a, b, O.interactions.has(a, b) and O.interactions[a, b].isReal


def pair_run(R, gamma, theta, model, volume, separations):
    material = ViscElCapMat(Capillar=True, Vb=volume, gamma=gamma, theta=theta,
                            CapillarType=model, tc=1e-7, en=0.7, et=0.7, density=2650.0,
                            frictionAngle=0.5)
    a, b, created = two_spheres(R, material, [
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom()],
                        [Ip2_ViscElCapMat_ViscElCapMat_ViscElCapPhys()],
                        [Law2_ScGeom_ViscElCapPhys_Basic()])])
    s_crit = O.interactions[a, b].phys.sCrit if created else None
    return dict(model=model, volume=volume, created=created, sCrit=s_crit,
                rows=sweep(R, a, b, separations, lambda i: i.phys.normalForce))


def capillarity_run(R, gamma, u, separations):
    """Law2_ScGeom_CapillaryPhys_Capillarity (a GlobalEngine) after a Cundall-Strack loop that
    keeps the separated interaction (neverErase); M(r=1) must be in the working folder."""
    a, b, created = two_spheres(R, FrictMat(young=1e9, poisson=0.3, frictionAngle=0.5), [
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_CapillaryPhys()],
                        [Law2_ScGeom_FrictPhys_CundallStrack(neverErase=True)]),
        Law2_ScGeom_CapillaryPhys_Capillarity(capillaryPressure=u * gamma / R)])
    return dict(u=u, created=created,
                rows=sweep(R, a, b, separations, lambda i: -i.phys.fCap))


def sweep(R, a, b, separations, normal_force):
    """Sphere b at each separation in turn (one step each); forces, flags, the law's force."""
    rows = []
    for s in separations:
        O.bodies[b].state.pos = (2 * R + s, 0, 0)
        O.step()
        alive = O.interactions.has(a, b) and O.interactions[a, b].isReal
        fa, fb = O.forces.f(a), O.forces.f(b)
        fn = normal_force(O.interactions[a, b]) if alive else (0, 0, 0)
        pen = O.interactions[a, b].geom.penetrationDepth if alive else None
        rows.append(dict(s=s, alive=alive, fa=list(fa), fb=list(fb), fn=list(fn),
                         penetration=pen))
    return rows


def laplace_runs(requests, theta):
    """Debian's Laplace-Young solver (run from its own folder: it execfiles its sibling)."""
    here = os.getcwd()
    os.chdir(LAPLACE_DIR)
    try:
        scope = dict(globals())  # the solver relies on YADE's script globals (numpy, math)
        exec(compile(open("solveLaplace_uc.py").read(), "solveLaplace_uc.py", "exec"), scope)
        out = []
        for q in requests:
            deltas = q["step"] * numpy.arange(1, int(min(q["delta_max"], 89.9) / q["step"]) + 1)
            data = scope["solveLaplace_uc"](theta, 1, q["u"], deltas, 1e-4, 0)
            out.append(dict(u=q["u"], rows=numpy.asarray(data, dtype=float).tolist()))
        return out
    finally:
        os.chdir(here)


def main(argv):
    with open(argv[0]) as f:
        req = json.load(f)
    import yade.config
    reply = dict(yadeVersion=str(yade.config.version))
    reply["pairs"] = [pair_run(req["R"], req["gamma"], req["theta"], p["model"], p["volume"],
                               p["separations"]) for p in req["pairs"]]
    reply["laplace"] = laplace_runs(req["laplace"], req["theta"]) if req["laplace"] else []
    reply["capillarity"] = []
    sys.path.insert(0, req["scripts"])
    if req["capillarity"]:
        import yade_capillary_table
        table = [(q["u"], q["rows"]) for q in reply["laplace"]]
        reply["capillarity_distances"] = yade_capillary_table.write_table(
            "M(r=1)", table, req["capillarity_distances"]).tolist()
        reply["capillarity"] = [capillarity_run(req["R"], req["gamma"], q["u"], q["separations"])
                                for q in req["capillarity"]]
    import yade_capillary_shear
    reply["shear"] = [yade_capillary_shear.run(req["R"], req["gamma"], q) for q in req["shear"]]
    tmp = argv[1] + ".tmp"
    with open(tmp, "w") as f:
        json.dump(reply, f)
    os.replace(tmp, argv[1])


main(sys.argv[1:])
