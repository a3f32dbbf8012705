# SPDX-License-Identifier: MIT
"""The capillary engine inside the mechanical engine list: with fixed grains (Case 1's mode) the
full loop gives the stand-alone solve's water exactly, and the water's forces reach the grains'
patches: a bridge between two free grains pulls them together with equal and opposite forces,
and two free grains held by one bridge and pulled apart by slow walls feel the closed-form bridge
force until the bridge breaks at the closed-form rupture gap."""

import math

import numpy as np
import pytest

from capnmm import (O, AabbCollider, CapillaryEngine, ForceResetter, Grain, GrainMat,
                    Ig2_Polygon_Polygon_VertexEdgeGeom, InteractionLoop,
                    Ip2_GrainMat_GrainMat_ContactPhys,
                    Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty, NmmIntegrator,
                    Polygon, PyRunner, regularPolygon, solve_capillary)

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
    # The engine's default contact tolerance: 1e-6 of the median body size (bounding-box
    # diagonal 2 sqrt(2) R for these 36-gons).
    alone = solve_capillary([gon(*c) for c in centres], suction=TS / (0.2 * R),
                            contact_tolerance=1e-6 * 2 * math.sqrt(2) * R)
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


def _rupture_gap(R, area):
    """Closed-form rupture gap: the widest gap at which a bridge of `area` still has a neck."""
    lo, hi = 0.0, 2 * R
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if _bridge_radius(R, mid, area) is not None else (lo, mid)
    return lo


def gon720(x):
    return regularPolygon((x, 0), R, 720).vertices


def _finger(centre, angle, material):
    """A small rigid triangle (never wetted: contact angle pi) whose tip touches the 720-gon about
    `centre` at the midpoint of its edge facing the polar angle `angle` (an odd multiple of
    0.25 deg), so that the frictionless contact pushes along that edge's normal, through the
    grain's centre (no torque)."""
    u = np.array([math.cos(angle), math.sin(angle)])
    t = np.array([-u[1], u[0]])
    tip = np.asarray(centre) + R * math.cos(math.pi / 720) * u
    return Polygon([tip, tip + 0.15 * R * u + 0.06 * R * t, tip + 0.15 * R * u - 0.06 * R * t],
                   material=material, contactAngle=math.pi)


def test_two_free_grains_pulled_apart_by_slow_walls_follow_the_closed_form_until_rupture():
    """Issue 4: two free deformable grains, A (left) and B (right), 720-gons of radius R, 0.05 R
    apart, held together by one bridge whose water area is conserved (r = 0.3 R at the start),
    are pulled apart by slow walls until the bridge breaks. Walls can only push, so four small
    rigid frictionless "fingers" (contact angle pi: never wetted) touch the grains' flanks from
    the gap side at +-65.25 deg from the line of centres, well above the meniscus (its contact
    lines stay below 38 deg): the two on A stand still and hold it against the bridge's pull, the
    two on B move to +x at a prescribed speed and push B away, top and bottom so that the
    vertical parts cancel. Each finger's tip presses on the middle of one edge of a 720-gon, so
    its force is along that edge's normal, through the grain's centre. No DOF of either grain is
    blocked; they are deformable NMM grains (E = 2e11 Pa, h = R: 12 patches each).

    Quasi-static: the grains first settle under the bridge with the fingers still (Cundall
    damping 0.3); the pushers are brought to V = 1 m/s by a C3-smooth ramp lasting ~55 periods
    of B on its finger contacts, with local damping off (near zero speed its sign switches ring
    those stiff contacts, and a jump in speed would too), then move at V with damping 0.3 again:
    the gap grows by 7e-4 R per period of that mode and by 0.0045 R between two water updates
    (updatePeriod). At every update the finger reactions on B and on A, averaged over the steps
    since the last one, balance the capillary force on that grain within 1 %: their difference
    is the grain's inertial (plus damping) force, which is therefore negligible.

    Checked at every water update until the bridge breaks:
    * the x force the moving fingers feel, at the step just before the update, against the
      closed-form two-disk force for the conserved area at the gap of that step (doc/
      derivations.md section 1), within 3 %. The disk formula applies: a 720-gon stays within
      1e-5 R of its circumscribed circle, and the grains deform by ~1e-7 R. (The load acting then
      is that of the last update, 0.0045 R earlier; this lag is most of the error);
    * Newton's third law on the water: F_A + F_B = 0 to 1e-12 of |F_B|;
    * the water area stays on target, the fingers stay dry (no force, wetted length or contact
      line on them; the menisci join A and B) and clear of the water;
    * the bridge holds until the closed-form rupture gap (within 1e-3 R) and is gone at the
      first update past it (within the 0.0045 R between two updates, + 1e-3 R)."""
    from reference_geometry import disk_pair
    d0, V = 0.05 * R, 1.0
    mat = GrainMat(young=2e11, poisson=0.3, density=3000)
    tip = GrainMat(young=2e11, poisson=0.3, density=3000, frictionAngle=0.0)
    cA, cB = np.array([-R - d0 / 2, 0.0]), np.array([R + d0 / 2, 0.0])
    A = Grain(gon720(cA[0]), material=mat, spacing=R)
    B = Grain(gon720(cB[0]), material=mat, spacing=R)
    phi = math.radians(65.25)
    holders = [_finger(cA, phi, tip), _finger(cA, -phi, tip)]                  # fixed
    pushers = [_finger(cB, math.pi - phi, tip), _finger(cB, math.pi + phi, tip)]  # driven
    O.bodies.append([A, B] + holders + pushers)
    assert (A.id, B.id) == (0, 1) and not A.fixed and not B.fixed
    finger_y = min(abs(y) for f in holders + pushers for y in f.vertices[:, 1])  # they move in x
    cap = CapillaryEngine(suction=TS / (0.3 * R), conserveWater=True)

    def gap():
        return (cB[0] + B.centroidDisplacement[0]) - (cA[0] + A.centroidDisplacement[0]) - 2 * R

    def smooth(s):                                          # C3 smoothstep from 0 to 1
        s = min(max(s, 0.0), 1.0)
        return s ** 4 * (35 - 84 * s + 70 * s * s - 20 * s ** 3)

    drive = dict(start=None, ramp=1, speed=0.0, sums=np.zeros(3))
    push, hold = [f._core for f in pushers], [f._core for f in holders]

    def hook():       # after this step's forces, before the move: the pushers' speed, reactions
        if drive["speed"] != V and drive["start"] is not None:
            drive["speed"] = V * smooth((O.iter - drive["start"]) / drive["ramp"])
            for f in push:
                f.velocity = (drive["speed"], 0.0)
        pushed = -(push[0].force[0] + push[1].force[0])      # B pushes them to -x
        drive["sums"] += (pushed, hold[0].force[0] + hold[1].force[0], 1.0)  # A: to +x
        drive["pushed"] = pushed

    integrator = NmmIntegrator(damping=0.3)
    O.engines = loop(cap)[:-1] + [PyRunner(command=hook, iterPeriod=1), integrator]
    dt = O.dt                                               # half the critical step
    k = round(0.0045 * R / (V * dt))
    cap.updatePeriod = k                                    # water updates every 0.0045 R
    O.run(10000)                                            # settle, fingers still
    area = cap.waterArea
    assert abs(gap() - d0) < 1e-4 * R
    integrator.damping = 0.0
    drive["start"], drive["ramp"] = O.iter, round(4e-7 / dt)
    O.run(drive["ramp"] + 1)
    assert drive["speed"] == V
    integrator.damping = 0.3
    while O.iter % k:                                       # the updates fall on multiples of k
        O.run(1)
    rupture = _rupture_gap(R, area)
    samples, first, last, broke, held = 0, None, None, None, None
    worst = dict(force=0.0, bal=0.0, solve=0.0, n3=0.0)
    while broke is None and O.iter < 10 ** 6:
        updates = cap.updates
        drive["sums"][:] = 0
        d = gap()
        O.run(1)                                            # the water is solved at gap d
        assert cap.updates == updates + 1
        if not cap.areaMatched:                             # no bridge holds the water
            broke, broken = d, (cap.nMenisci, cap.waterArea / area)
            break
        assert cap.nMenisci == 2, cap.nMenisci             # one bridge, two menisci
        held = d
        assert d < rupture + 1e-3 * R, f"bridge held at d = {d / R:.4f} R, past the rupture"
        f = cap.force
        fA, fB = f[0, 0], f[1, 0]
        assert fA > 0 > fB                                  # the bridge pulls them together
        n3 = np.abs(f[0] + f[1]).max() / abs(fB)            # Newton's third law on the water
        assert n3 < 1e-12, n3
        assert cap.waterArea == pytest.approx(area, rel=1e-6)
        assert not np.any(f[2:]) and not np.any(cap.wettedLength[2:])
        assert not np.any(cap.nContactLines[2:])           # the fingers stay dry
        assert all({m["body1"], m["body2"]} == {0, 1} for m in cap.menisci)
        assert max(np.abs(outer[:, 1]).max() for outer, _ in cap.water) < finger_y - 0.1 * R
        ref_r = _bridge_radius(R, d, area)
        if ref_r is not None:
            worst["solve"] = max(worst["solve"],
                                 abs(-fB / disk_pair(R, d, 0.0, ref_r)["force"] - 1))
        worst["n3"] = max(worst["n3"], n3)
        O.run(k - 2)                                        # the loads of this update act
        d = gap()
        O.run(1)                                            # the last step before the next
        pushed = drive["pushed"]
        mean_pushed, mean_holding, n = drive["sums"]
        bal = max(abs(mean_pushed / n / -fB - 1), abs(mean_holding / n / fA - 1))
        assert bal < 1e-2, (d / R, bal)                     # quasi-static: fingers = bridge
        worst["bal"] = max(worst["bal"], bal)
        ref_r = _bridge_radius(R, d, area)
        if ref_r is None:            # moved past the closed-form rupture since this update,
            continue                 # which found a bridge: the next one must find none
        ref = disk_pair(R, d, 0.0, ref_r)["force"]
        err = pushed / ref - 1
        assert abs(err) < 3e-2, (d / R, pushed, ref)
        worst["force"] = max(worst["force"], abs(err))
        first, last = (d if first is None else first), d
        samples += 1
    step = V * k * dt
    assert broke is not None and samples > 150, (broke, samples)
    print(f"two free grains pulled apart: {samples} samples at gaps {first / R:.4f} .. "
          f"{last / R:.4f} R, "
          f"max |F_fingers/F_ref - 1| {worst['force']:.2e} (solver alone {worst['solve']:.1e}), "
          f"max |fingers/bridge - 1| {worst['bal']:.1e}, max |F_A + F_B|/|F_B| "
          f"{worst['n3']:.0e}; held at the update at {held / R:.4f} R, broken at the next, "
          f"{broke / R:.4f} R ({broken[0]} menisci, water {broken[1]:.2f} of the target), "
          f"closed-form rupture {rupture / R:.4f} R; {O.iter} steps, {cap.updates} water updates")
    assert rupture - 1e-3 * R <= broke <= rupture + step + 1e-3 * R, (broke / R, rupture / R)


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


def test_engine_treats_faces_a_hair_apart_as_touching_by_default():
    # Two fixed 36-gons face to face 1e-10 R apart (a pressed contact that has just rocked open):
    # by default the engine lets them touch (tolerance 1e-6 of the body size), so the flat holds
    # no water and the pull is the pressed-contact closed form; with contactTolerance=0 the
    # hairline gap is a water film and the pull is larger by exactly Sm L.
    from reference_geometry import polygon_flat_pair_bridge
    mat = GrainMat(young=2e11, poisson=0.3, density=3000, frictionAngle=math.radians(25))
    a, gap, r = R * math.cos(math.pi / 36), 1e-10 * R, 0.1 * R
    pulls = {}
    for tolerance in (None, 0.0):
        O.reset()
        O.bodies.append([Grain(regularPolygon((x, 0), R, 36, rotation=math.pi / 36).vertices,
                               material=mat, spacing=0.5 * R, fixed=True)
                         for x in (-a - gap / 2, a + gap / 2)])
        cap = CapillaryEngine(radius=r, contactTolerance=tolerance)
        O.engines = loop(cap)
        O.run(1)
        pulls[tolerance] = cap.force[0, 0]
    bridge = polygon_flat_pair_bridge(R, 36, r, Ts=TS)
    assert pulls[None] == pytest.approx(bridge["force_contact"], rel=1e-4)
    assert pulls[0.0] == pytest.approx(bridge["force_film"], rel=1e-4)


def test_checkpoint_between_water_updates_resumes_bit_for_bit(tmp_path):
    """Saved 2 steps after a water update (updatePeriod 7) with the water held, a rebuilt scene
    that loads the file applies the same loads, solves at the same steps from the held area and
    ends with the uninterrupted run's DOFs and water."""
    mat = GrainMat(young=1e9, poisson=0.3, density=3000, frictionAngle=math.radians(25))

    def build():
        O.reset()
        O.bodies.append([Grain(gon(x, 0), material=mat, spacing=0.5 * R)
                         for x in (-1.1 * R, 1.1 * R)])
        cap = CapillaryEngine(suction=TS / (0.4 * R), conserveWater=True, updatePeriod=7)
        O.engines = loop(cap, damping=0.0)
        return cap

    build()
    O.run(100)
    O.saveCheckpoint(tmp_path / "state.json")
    O.run(60)
    reference = [b.displacements.copy() for b in O.bodies]
    cap = O.engines[3]
    updates, area, saturation = cap.updates, cap.waterArea, cap.saturation
    cap = build()
    O.loadCheckpoint(tmp_path / "state.json")
    assert O.iter == 100 and cap.updates == 15 and cap.nMenisci == 2   # the last solve's result
    O.run(60)
    for b, u in zip(O.bodies, reference):
        assert np.array_equal(b.displacements, u)
    assert (cap.updates, cap.waterArea, cap.saturation) == (updates, area, saturation)
