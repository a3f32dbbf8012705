"""The capillary engine inside the mechanical engine list: with fixed grains (Case 1's mode) the
full loop gives the stand-alone solve's water exactly, and the water's forces reach the grains'
patches: a bridge between two free grains pulls them together with equal and opposite forces."""

import math

import numpy as np
import pytest

from capnmm import (O, AabbCollider, CapillaryEngine, ForceResetter, Grain, GrainMat,
                    Ig2_Polygon_Polygon_VertexEdgeGeom, InteractionLoop,
                    Ip2_GrainMat_GrainMat_ContactPhys,
                    Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty, NmmIntegrator,
                    regularPolygon, solve_capillary)

R = 1e-5
TS = 0.07275


@pytest.fixture(autouse=True)
def fresh_scene():
    O.reset()
    yield
    O.reset()


def gon(x, y):
    return regularPolygon((x, y), R, 36).vertices


def loop(capillary, damping=0.3):
    return [ForceResetter(), AabbCollider(),
            InteractionLoop([Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.01 * R)],
                            [Ip2_GrainMat_GrainMat_ContactPhys()],
                            [Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()]),
            capillary, NmmIntegrator(damping=damping)]


def test_fixed_grains_in_the_full_loop_give_the_standalone_solution():
    mat = GrainMat(young=2e11, poisson=0.3, density=3000, frictionAngle=math.radians(25))
    centres = [(-R, -R), (R, -R), (R, R), (-R, R)]          # Case 1: four touching 36-gons
    grains = [Grain(gon(*c), material=mat, spacing=0.5 * R, fixed=True) for c in centres]
    O.bodies.append(grains)
    cap = CapillaryEngine(suction=TS / (0.2 * R))
    O.engines = loop(cap)
    O.run(3)
    alone = solve_capillary([gon(*c) for c in centres], suction=TS / (0.2 * R))
    assert cap.updates == 3
    assert cap.waterArea == pytest.approx(alone.waterArea, rel=1e-12)
    assert cap.nMenisci == alone.nMenisci == 8
    assert np.allclose(cap.force, alone.force, rtol=0, atol=1e-12 * np.abs(alone.force).max())
    for g in grains:                                        # fixed: not moved by the water
        assert np.array_equal(g.displacements, np.zeros_like(g.displacements))


def test_bridge_pulls_two_free_grains_together_with_opposite_forces():
    mat = GrainMat(young=1e9, poisson=0.3, density=3000, frictionAngle=math.radians(25))
    left = Grain(gon(-1.1 * R, 0), material=mat, spacing=0.5 * R)
    right = Grain(gon(1.1 * R, 0), material=mat, spacing=0.5 * R)
    O.bodies.append([left, right])
    cap = CapillaryEngine(suction=TS / (0.4 * R), conserveWater=True)
    O.engines = loop(cap, damping=0.0)
    O.run(1)
    f = cap.force
    assert f[0, 0] > 0 and f[1, 0] < 0                      # attraction
    assert np.allclose(f[0] + f[1], 0, atol=1e-12 * abs(f[0, 0]))
    area = cap.waterArea
    O.run(2000)
    assert left.centroidVelocity[0] > 0 and right.centroidVelocity[0] < 0
    # Momentum: the only forces are the bridge's pair, so the two grains' momenta cancel.
    p = left.mass * left.centroidVelocity + right.mass * right.centroidVelocity
    assert np.abs(p).max() < 1e-9 * left.mass * abs(left.centroidVelocity[0])
    assert cap.waterArea == pytest.approx(area, rel=1e-6)   # the water is conserved
