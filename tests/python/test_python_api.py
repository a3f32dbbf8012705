# SPDX-License-Identifier: MIT
"""The Python front end: validation (ValueError naming the field), a real solve, YADE idiom."""

import math

import numpy as np
import pytest

import capnmm
from capnmm import O, CapillaryEngine, Polygon, solve_capillary
from conftest import SIDE, SQUARE_A, SQUARE_B

TS = 0.07275


@pytest.fixture(autouse=True)
def fresh_scene():
    O.reset()
    yield
    O.reset()


def two_squares():
    return [Polygon(SQUARE_A), Polygon(SQUARE_B)]


# -- validation ------------------------------------------------------------------------------

@pytest.mark.parametrize("vertices,needle", [
    ([(0, 0), (1, 0), (1, 1, 0)], "vertices"),           # ragged
    (np.zeros((4, 3)), "vertices"),                       # wrong shape
    ([(0, 0), (1, 0)], "at least 3"),                     # too few
    ([(0, 0), (1, math.nan), (1, 1)], "vertices[1][1]"),  # NaN
    ([(0, 0), (1, math.inf), (1, 1)], "vertices[1][1]"),  # inf
    ([(0, 0), (2, 1), (0, 2), (1, 1)], "not convex"),     # from C++ (InputError -> ValueError)
    ("square", "vertices"),
])
def test_polygon_rejects_bad_vertices(vertices, needle):
    with pytest.raises(ValueError) as info:
        Polygon(vertices)
    assert needle in str(info.value)


@pytest.mark.parametrize("angle", [-0.1, 3.2, math.nan, "0"])
def test_polygon_rejects_bad_contact_angle(angle):
    with pytest.raises(ValueError) as info:
        Polygon(SQUARE_A, contactAngle=angle)
    assert "contactAngle" in str(info.value)


def test_polygon_rejects_bad_wall():
    with pytest.raises(ValueError, match="wall"):
        Polygon(SQUARE_A, wall="yes")


@pytest.mark.parametrize("kwargs,needles", [
    ({}, ["exactly one", "none"]),
    ({"radius": 1e-4, "suction": 10.0}, ["radius=", "suction="]),
    ({"radius": -1e-4}, ["radius", "-0.0001"]),
    ({"suction": 0}, ["suction", "0"]),
    ({"waterArea": math.nan}, ["waterArea", "nan"]),
    ({"radius": "big"}, ["radius", "'big'"]),
    ({"radius": 1e-4, "surfaceTension": 0}, ["surfaceTension"]),
    ({"radius": 1e-4, "poreArea": -1.0}, ["poreArea", "-1"]),
    ({"radius": 1e-4, "domain": [(0, 0), (1, 0)]}, ["domain"]),
    ({"waterArea": 1e-9, "guessRadius": math.inf}, ["guessRadius"]),
])
def test_engine_rejects_bad_inputs(kwargs, needles):
    with pytest.raises(ValueError) as info:
        CapillaryEngine(**kwargs)
    for needle in needles:
        assert needle in str(info.value)


def test_engine_setters_validate():
    e = CapillaryEngine(radius=1e-4)
    with pytest.raises(ValueError, match="suction"):
        e.suction = -3
    assert e.control == "radius"
    e.waterArea = 2e-9
    assert (e.control, e.target) == ("waterArea", 2e-9)


def test_solve_capillary_rejects_bad_inputs():
    with pytest.raises(ValueError, match="water_area"):
        solve_capillary(two_squares(), water_area=-1.0)
    with pytest.raises(ValueError, match="exactly one"):
        solve_capillary(two_squares(), radius=1e-4, water_area=1e-9)
    with pytest.raises(ValueError, match="surface_tension"):
        solve_capillary(two_squares(), radius=1e-4, surface_tension=math.inf)
    with pytest.raises(ValueError, match=r"bodies\[1\]"):
        solve_capillary([SQUARE_A, [(0, 0), (1, 0)]], radius=1e-4)
    with pytest.raises(ValueError, match="bodies"):
        solve_capillary([], radius=1e-4)


def test_cpp_input_errors_are_value_errors():
    with pytest.raises(ValueError, match="grain7"):
        capnmm.ConvexPolygon([(0, 0), (1, 0)], "grain7")
    shape = capnmm.ConvexPolygon(SQUARE_A, "a")
    with pytest.raises(ValueError):
        capnmm.CapillarySolver([capnmm.CapillaryBody(shape, 0.0)]).solveRadius(-1.0)


def test_engine_needs_bodies():
    O.engines = [CapillaryEngine(radius=1e-4)]
    with pytest.raises(ValueError, match="O.bodies"):
        O.run()


# -- a real solve ----------------------------------------------------------------------------

def test_two_touching_squares_radius():
    r = 1e-4
    res = solve_capillary(two_squares(), radius=r)
    assert res.radius == pytest.approx(r, rel=1e-12)
    assert res.suction == pytest.approx(TS / r, rel=1e-12)
    # Two 90-degree corners, contact angle 0: each holds a fillet of area r^2 (1 - pi/4).
    assert res.waterArea == pytest.approx(2 * r * r * (1 - math.pi / 4), rel=1e-2)
    assert res.nMenisci == 2
    assert res.iterations == 0
    assert 0 < res.chi < 1
    assert res.force.shape == (2, 2) and res.torque.shape == (2,)
    for arr in (res.force, res.forceSuction, res.forceTension, res.torque, res.wettedLength):
        assert np.all(np.isfinite(arr))
    np.testing.assert_allclose(res.perimeter, [4 * SIDE, 4 * SIDE], rtol=1e-12)
    np.testing.assert_allclose(res.force, res.forceSuction + res.forceTension, atol=1e-12)
    # The water is in equilibrium: what it pulls on one square it pulls back on the other.
    np.testing.assert_allclose(res.force[0], -res.force[1], atol=1e-2 * TS)
    assert np.linalg.norm(res.force[0]) > 0
    assert len(res.water) >= 1
    assert res.water[0].outer.ndim == 2 and res.water[0].outer.shape[1] == 2


def test_scene_idiom_and_volume_control():
    ids = O.bodies.append(two_squares())
    assert ids == [0, 1]
    wall = capnmm.rectangle((-1e-3, -1e-3), (3e-3, -0.5e-3), wall=True)
    assert O.bodies.append(wall) == 2
    assert len(O.bodies) == 3 and O.bodies[2] is wall and O.bodies[-1].wall
    assert [b.id for b in O.bodies] == [0, 1, 2]

    calls = []
    engine = CapillaryEngine(radius=1e-4)
    O.engines = [engine, lambda scene: calls.append(scene.iter)]
    assert engine.radius == 1e-4 and engine.waterArea is None and engine.force is None
    O.run(2)
    assert O.iter == 2 and calls == [0, 1]
    assert engine.radius == pytest.approx(1e-4)
    assert engine.suction == pytest.approx(TS / 1e-4)
    assert engine.waterArea > 0 and engine.nMenisci >= 2
    assert engine.force.shape == (3, 2) and engine.wettedLength.shape == (3,)
    assert engine.torque.shape == (3,)
    assert all(np.isfinite(engine.force).ravel())
    assert isinstance(engine.menisci, list) and {"centre", "body1", "sweep"} <= set(engine.menisci[0])
    outer, holes = engine.water[0]
    assert outer.shape[1] == 2 and isinstance(holes, list)
    area = engine.waterArea

    # Volume control: back to the same water area gives back the radius; reruns warm-start.
    engine.waterArea = area
    O.run(1)
    assert engine.control == "waterArea"
    assert engine.radius == pytest.approx(1e-4, rel=1e-6)
    assert engine.waterArea == pytest.approx(area, rel=1e-8)
    assert engine.iterations > 0 and engine.areaMatched
    O.run(1)
    assert engine.radius == pytest.approx(1e-4, rel=1e-6)

    O.reset()
    assert len(O.bodies) == 0 and O.engines == [] and O.iter == 0


def test_contact_tolerance_turns_a_hairline_film_into_a_contact():
    # Two 36-gons face to face 1e-10 R apart: a film of water between the flats pulls them
    # together with Sm over the whole flat; within the tolerance they touch, the flat is solid,
    # and the pull drops by exactly Sm times the flat's length 2 R sin(5 deg).
    R = 1e-5
    a, gap, r = R * math.cos(math.pi / 36), 1e-10 * R, 0.1 * R
    pair = [capnmm.regularPolygon((x, 0.0), R, 36, rotation=math.pi / 36).vertices
            for x in (-a - gap / 2, a + gap / 2)]
    film = solve_capillary(pair, radius=r)
    contact = solve_capillary(pair, radius=r, contact_tolerance=1e-6 * R)
    flat = 2 * R * math.sin(math.pi / 36)
    assert film.bodies[0].force[0] - contact.bodies[0].force[0] == pytest.approx(
        0.07275 / r * flat, rel=1e-4)
    with pytest.raises(ValueError, match="contact_tolerance"):
        solve_capillary(pair, radius=r, contact_tolerance=-1.0)
    with pytest.raises(ValueError, match="contactTolerance"):
        CapillaryEngine(radius=r, contactTolerance=-1.0)


def test_threads_round_trip_and_refuse_less_than_one():
    before = capnmm.threads()
    assert before >= 1
    try:
        capnmm.setThreads(3)
        assert capnmm.threads() == 3
        with pytest.raises(ValueError, match="threads.*got 0"):
            capnmm.setThreads(0)
        assert capnmm.threads() == 3
    finally:
        capnmm.setThreads(before)


def test_balance_reports_newtons_third_law_and_loads_sum_to_the_forces():
    # The bay of doc/theory.md Figure 4 at r = 0.5, where crossed menisci used to leave 30 % of
    # the largest grain force unbalanced: the result measures its own balance, in Python and in
    # the CLI's JSON, and its loads add up to each body's force and torque.
    bay = [capnmm.regularPolygon((-1.9, 0), 0.9, 10), capnmm.regularPolygon((0, 0), 1.0, 12),
           capnmm.regularPolygon((0, 2.1), 1.1, 8)]
    res = solve_capillary(bay, radius=0.5)
    b = res.balance
    largest = np.linalg.norm(res.force, axis=1).max()
    assert b.netForce.shape == (2,)
    assert np.linalg.norm(b.netForce) == pytest.approx(np.linalg.norm(res.force.sum(axis=0)),
                                                       abs=1e-15 * largest)
    assert b.relativeForce < 1e-10 and b.relativeTorque < 1e-10
    assert b.closedChains == 0 and b.closureForce == 0
    for i, body in enumerate(res.bodies):
        loads = [l for l in res.loads if l.body == i]
        total = sum((l.force for l in loads), np.zeros(2))
        assert np.allclose(total, body.force, rtol=0, atol=1e-12 * largest)
        centroid = np.asarray(bay[i].vertices, float).mean(axis=0)  # regular: vertex mean
        torque = sum(np.cross(l.point - centroid, l.force) for l in loads)
        assert torque == pytest.approx(body.torque, abs=1e-12 * largest)
    data = __import__("json").loads(res.toJson())
    assert set(data["balance"]) == {"net_force", "net_torque", "relative_force",
                                    "relative_torque", "closed_chains", "closure_force"}
    assert data["balance"]["relative_force"] == b.relativeForce
