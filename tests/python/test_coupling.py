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


def _bridge_radius(R, d, area):
    """Closed-form meniscus radius of a two-disk bridge of `area` at gap d (doc/derivations.md
    §1), by bisection between the neck pinch and flat menisci; None past the rupture."""
    from reference_geometry import disk_pair, disk_pair_min_radius
    lo = disk_pair_min_radius(R, d, 0.0) * (1 + 1e-12)
    if disk_pair(R, d, 0.0, lo)["area_bridge"] >= area:
        return None                                         # the neck pinches first: ruptured
    hi = 1e3 * R
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        if disk_pair(R, d, 0.0, mid)["area_bridge"] < area:
            lo = mid
        else:
            hi = mid
    return math.sqrt(lo * hi)


def test_bridge_between_separating_grains_follows_the_closed_form_until_it_breaks():
    from reference_geometry import disk_pair
    from capnmm import Polygon
    d0 = 0.05 * R
    mat = GrainMat(young=2e11, poisson=0.3, density=3000, frictionAngle=math.radians(25))
    left = Polygon(gon720(-R - d0 / 2), material=mat)       # fixed
    right = Polygon(gon720(R + d0 / 2), material=mat)       # driven: blocked, moving at v
    O.bodies.append([left, right])
    cap = CapillaryEngine(suction=TS / (0.3 * R), conserveWater=True)
    O.engines = loop(cap)
    step = 0.025 * R
    O.dt = 1e-9
    right.velocity = (step / 1e-9, 0)                       # one sample per step
    area, checked, broke, worst = None, 0, None, [0.0, 0.0]
    while broke is None and O.iter < 60:
        d = right.position[0] - left.position[0] - 2 * R
        O.run(1)                                            # solves at d, then moves the grain
        if area is None:
            area = cap.waterArea
        ref_r = _bridge_radius(R, d, area)
        bridged = cap.nMenisci == 2 and cap.areaMatched
        if not bridged:
            broke = d
            break
        assert ref_r is not None, f"bridge held at d = {d / R:.3f} R past the closed-form rupture"
        ref = disk_pair(R, d, 0.0, ref_r)
        f_right = right.force[0]                            # the bridge pulls it back: < 0
        assert cap.radius == pytest.approx(ref_r, rel=1e-2)
        assert -f_right == pytest.approx(ref["force"], rel=3e-2)
        assert abs(left.force[0] + f_right) < 1e-12 * abs(f_right)   # Newton's third law
        assert cap.waterArea == pytest.approx(area, rel=1e-6)
        worst = [max(worst[0], abs(cap.radius / ref_r - 1)),
                 max(worst[1], abs(-f_right / ref["force"] - 1))]
        checked += 1
    # The closed-form rupture: the gap where the pinched neck already holds the whole area.
    lo, hi = 0.0, 2 * R
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if _bridge_radius(R, mid, area) is not None else (lo, mid)
    print(f"pull-apart: {checked} gaps 0.05..{(broke - step) / R:.3f} R, max |r/r_ref - 1| "
          f"{worst[0]:.2e}, max |F/F_ref - 1| {worst[1]:.2e}; broke at {broke / R:.3f} R, "
          f"closed-form rupture {lo / R:.4f} R")
    assert broke is not None and checked > 20
    assert abs(broke - lo) <= step + 1e-3 * R, (broke / R, lo / R)


def gon720(x):
    return regularPolygon((x, 0), R, 720).vertices


def test_updating_the_water_every_k_steps_converges_as_k_goes_to_1():
    """The bridge draws two soft free grains together; the gap after a fixed time, with the water
    re-solved every k = 20, 5, 1 steps (the loads of the last solve acting in between), tends to
    the every-step result: the error shrinks with k, roughly in proportion (first order)."""
    mat = GrainMat(young=1e8, poisson=0.3, density=3000, frictionAngle=math.radians(25))

    def closure(k):
        O.reset()
        left = Grain(gon(-1.1 * R, 0), material=mat, spacing=0.5 * R)
        right = Grain(gon(1.1 * R, 0), material=mat, spacing=0.5 * R)
        O.bodies.append([left, right])
        cap = CapillaryEngine(suction=TS / (0.4 * R), conserveWater=True, updatePeriod=k)
        O.engines = loop(cap, damping=0.0)
        O.dt = 0.5 * O.criticalTimeStep()
        O.run(400)
        return right.centroidDisplacement[0] - left.centroidDisplacement[0], cap.updates

    (g1, n1), (g5, n5), (g20, n20) = closure(1), closure(5), closure(20)
    e5, e20 = abs(g5 - g1), abs(g20 - g1)
    print(f"k = 1, 5, 20: relative closure {g1:.6e}, {g5:.6e}, {g20:.6e} m; "
          f"|g_k - g_1| / |g_1| = {e5 / abs(g1):.2e}, {e20 / abs(g1):.2e}; solves {n1}, {n5}, {n20}")
    assert g1 < 0                                  # the grains approach
    assert (n1, n5, n20) == (400, 80, 20)
    assert e5 < e20 and e20 < 0.2 * abs(g1)
    assert e20 / e5 > 2                            # error ~ k: 4x the period, >2x the error
