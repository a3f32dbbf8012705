# SPDX-License-Identifier: MIT
"""The pairwise pendular capillary law from Python: the bridge force of an isolated pair of
36-gons against the closed form of doc/derivations.md section 1 (reference_geometry.disk_pair,
independent of the C++), rupture at the closed-form gap as a pulled body separates, momentum
conservation, either law accepted by InteractionLoop, bad input named."""

import math

import numpy as np
import pytest

from capnmm import (O, _capnmm, AabbCollider, ForceResetter, GrainMat, Ig2_Polygon_Polygon_VertexEdgeGeom,
                    InteractionLoop, Ip2_GrainMat_GrainMat_ContactPhys,
                    Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty,
                    Law2_VertexEdgeGeom_ContactPhys_PendularCapillary, NmmIntegrator, PyRunner,
                    regularPolygon)
from reference_geometry import disk_pair, regular_polygon_area

R = 1e-5
TS = 0.07275
R_EQ = math.sqrt(regular_polygon_area(R, 36) / math.pi)   # area-equivalent radius of the 36-gon


@pytest.fixture(autouse=True)
def fresh_scene():
    O.reset()
    yield
    O.reset()


def pair(r, blocked="", contactAngle=0.0):
    """Fixed 36-gon at (-R, 0), free one at (R, 0) touching it vertex to vertex."""
    mat = GrainMat(young=1e8, density=2650)
    a = regularPolygon((-R, 0), R, 36, material=mat, contactAngle=contactAngle)
    b = regularPolygon((R, 0), R, 36, material=mat, blockedDOFs=blocked, contactAngle=contactAngle)
    O.bodies.append([a, b])
    law = Law2_VertexEdgeGeom_ContactPhys_PendularCapillary(suction=TS / r)
    O.engines = [ForceResetter(), AabbCollider(),
                 InteractionLoop([Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.01 * R)],
                                 [Ip2_GrainMat_GrainMat_ContactPhys()], [law]),
                 NmmIntegrator()]
    return a, b, law


@pytest.mark.parametrize("q", [0.05, 0.2, 0.5, 1.0])
@pytest.mark.parametrize("theta_deg", [0.0, 30.0])
def test_isolated_pair_force_is_the_closed_form(q, theta_deg):
    a, b, law = pair(q * R, contactAngle=math.radians(theta_deg))
    O.run(1)
    assert law.nBridges == 1
    ref = disk_pair(R_EQ, 0.0, math.radians(theta_deg), q * R, Ts=TS)
    br = law.bridges[0]
    print(f"r/R {q}: F {br.force:.6g} N/m, closed form {ref['force']:.6g} N/m")
    assert br.force == pytest.approx(ref["force"], rel=1e-9)
    assert b.force[0] == pytest.approx(-ref["force"], rel=1e-9)      # pulled towards a
    assert np.array_equal(a.force + b.force, np.zeros(2))            # Newton's third law
    assert np.allclose(br.normal, (1, 0), atol=1e-12)               # along the centre line,
    assert np.allclose(br.point1, (0, 0), atol=1e-12 * R)            # at the facing vertices
    assert np.allclose(br.point2, (0, 0), atol=1e-12 * R)


def test_unequal_disks_from_the_circle_intersection():
    """The closed form for R1 != R2, theta1 != theta2 against the meniscus centre found as the
    intersection of the circles of radius D_i about the two centres; the force from each disk's
    own suction + tension (doc/scene.md section 1) must be the same."""
    R1, R2, t1, t2, d, r = R, 2.2 * R, 0.2, 0.7, 0.03 * R, 0.35 * R
    L = R1 + R2 + d
    D1 = math.sqrt(R1 ** 2 + r ** 2 + 2 * R1 * r * math.cos(t1))
    D2 = math.sqrt(R2 ** 2 + r ** 2 + 2 * R2 * r * math.cos(t2))
    x1 = (L ** 2 + D1 ** 2 - D2 ** 2) / (2 * L)
    O_ = np.array([x1, math.sqrt(D1 ** 2 - x1 ** 2)])                # C1 = 0, C2 = (L, 0)
    # filling angles: the contact point P_i on disk i with O - P_i = r unit(psi_i + theta_i)
    # (outward normal turned by theta towards the air), found by a fine scan of psi_i
    def filling(C, Ri, ti, sign):
        p = np.linspace(0, math.pi / 2, 200001)
        x = C[0] + sign * (Ri * np.cos(p) + r * np.cos(p + ti)) - O_[0]
        y = Ri * np.sin(p) + r * np.sin(p + ti) - O_[1]
        return p[np.argmin(np.hypot(x, y))]
    p1 = filling(np.zeros(2), R1, t1, 1.0)
    p2 = filling(np.array([L, 0.0]), R2, t2, -1.0)
    F1 = TS / r * 2 * R1 * math.sin(p1) + 2 * TS * math.sin(p1 + t1)
    F2 = TS / r * 2 * R2 * math.sin(p2) + 2 * TS * math.sin(p2 + t2)
    b = _capnmm.pendularBridge(R1, R2, t1, t2, d, r, TS)
    assert b.valid
    assert b.height == pytest.approx(O_[1], rel=1e-12)
    assert b.filling1 == pytest.approx(p1, abs=2e-5) and b.filling2 == pytest.approx(p2, abs=2e-5)
    assert b.force == pytest.approx(F1, rel=1e-4) and b.force == pytest.approx(F2, rel=1e-4)
    assert b.force == pytest.approx(2 * TS * O_[1] / r, rel=1e-12)


def test_separation_of_polygons():
    sep = _capnmm.Law2_VertexEdgeGeom_ContactPhys_PendularCapillary.separation
    square = np.array([(0, 0), (1, 0), (1, 1), (0, 1)], float)
    assert sep(square, square + (1.25, 0.5)) == pytest.approx(0.25)      # edge to edge
    assert sep(square, square + (1.3, 1.4)) == pytest.approx(0.5)        # corner to corner
    assert sep(square, square + (0.9, 0.2)) == pytest.approx(-0.1)       # overlapping


def test_pulled_body_keeps_its_bridge_until_the_rupture_gap():
    r = 0.3 * R
    a, b, law = pair(r, blocked="yZ")
    b.appliedForce = (3.0, 0.0)        # [N/m], above the bridge's pull (0.4 N/m)
    rupture = 2 * (math.sqrt(R_EQ ** 2 + 2 * R_EQ * r) - R_EQ)       # doc: h = r at the neck
    seen = []                          # (gap, bridges, force) as the law saw them this step
    O.engines = O.engines[:3] + [PyRunner(command=lambda: seen.append(
        (b.position[0] - R, law.nBridges, law.bridges[0].force if law.nBridges else 0.0))),
        O.engines[3]]
    while b.position[0] - R < 1.5 * rupture:
        O.run(10)
    held = [g for g, n, _ in seen if n == 1]
    gone = [g for g, n, _ in seen if n == 0]
    assert held and gone and max(held) < min(gone)   # one rupture, never re-formed
    print(f"last held gap {max(held) / R:.5f} R, first broken {min(gone) / R:.5f} R, "
          f"closed form {rupture / R:.5f} R")
    assert max(held) <= rupture * (1 + 1e-9) and min(gone) >= rupture * (1 - 1e-9)
    assert min(gone) - max(held) < 0.02 * rupture
    for g, n, f in seen:
        if n == 1:
            assert f == pytest.approx(disk_pair(R_EQ, g, 0.0, r, Ts=TS)["force"], rel=1e-6)


def test_free_pair_conserves_momentum():
    a, b, law = pair(0.4 * R)
    a.blockedDOFs = ""
    O.run(1)
    assert a.velocity[0] > 0 > b.velocity[0]                      # drawn together
    O.run(200)                                                    # into contact and back
    assert law.nBridges == 1
    p = a.mass * a.velocity + b.mass * b.velocity
    impulse = law.bridges[0].force * O.time                       # the bridge's impulse
    assert np.abs(p).max() < 1e-12 * impulse


def test_no_bridge_for_non_wetting_bodies():
    a, b, law = pair(0.3 * R, contactAngle=math.radians(90))
    O.run(1)
    assert law.nBridges == 0


def test_interaction_loop_accepts_either_law():
    pendular = Law2_VertexEdgeGeom_ContactPhys_PendularCapillary(suction=1e4, surfaceTension=0.05)
    loop = InteractionLoop([Ig2_Polygon_Polygon_VertexEdgeGeom()],
                           [Ip2_GrainMat_GrainMat_ContactPhys()], [pendular])
    assert loop.pendularLaw is pendular
    assert pendular.meniscusRadius == pytest.approx(0.05 / 1e4)
    loop = InteractionLoop([Ig2_Polygon_Polygon_VertexEdgeGeom()],
                           [Ip2_GrainMat_GrainMat_ContactPhys()],
                           [Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()])
    assert loop.pendularLaw is None
    with pytest.raises(ValueError, match="InteractionLoop.laws"):
        InteractionLoop(None, None, [Ig2_Polygon_Polygon_VertexEdgeGeom()])


@pytest.mark.parametrize("kw, field", [
    (dict(suction=0.0), "suction"), (dict(suction=-5.0), "suction"),
    (dict(suction=float("nan")), "suction"), (dict(suction="1e3"), "suction"),
    (dict(suction=1e3, surfaceTension=0.0), "surfaceTension"),
    (dict(suction=1e3, surfaceTension=float("inf")), "surfaceTension"),
    (dict(suction=1e3, contactAngle=0.1), "contactAngle"),
])
def test_bad_input_is_named(kw, field):
    with pytest.raises(ValueError, match=field) as e:
        Law2_VertexEdgeGeom_ContactPhys_PendularCapillary(**kw)
    if field != "contactAngle":                                   # an unknown attribute
        assert repr(kw[field]) in str(e.value)
