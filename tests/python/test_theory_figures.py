# SPDX-License-Identifier: MIT
"""doc/theory.md's figures build, and the centre-trajectory bindings they use are right."""

import math

import numpy as np
import pytest

import capnmm
from capnmm import Polygon, solve_capillary
from conftest import run_script

_C = capnmm._capnmm
FIGURES = ["theory_ct.png", "theory_crossings.png", "theory_cluster.png", "theory_forces.png",
           "theory_neck.png"]


def test_figure_script_writes_every_figure(tmp_path):
    out = tmp_path / "figures"
    run_script("theory_figures.py", "--out", out)
    for name in FIGURES:
        path = out / name
        assert path.is_file(), name
        size = path.stat().st_size
        assert 0 < size < 150 * 1024, (name, size)
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name


SIDE = 2e-3
SQUARE = [(0.0, 0.0), (SIDE, 0.0), (SIDE, SIDE), (0.0, SIDE)]
RADIUS = 3e-4


@pytest.mark.parametrize("clockwise", [True, False])
def test_ct_of_square_at_zero_contact_angle_is_the_offset_curve(clockwise):
    square = capnmm.ConvexPolygon(SQUARE)
    pieces = _C.centreTrajectory(SQUARE, RADIUS, 0.0, clockwise)
    assert [p["arc"] for p in pieces] == [False, True] * 4
    points = np.vstack([p["points"] for p in pieces])
    assert len(points) > 50
    # Closed form: the locus of centres of circles of radius r tangent to the square from
    # outside is its offset curve, the set of points at distance r.
    distances = np.array([square.signedDistance(p) for p in points])
    np.testing.assert_allclose(distances, RADIUS, rtol=1e-12)
    # The pieces join into one closed curve.
    for k, piece in enumerate(pieces):
        nxt = pieces[(k + 1) % len(pieces)]
        np.testing.assert_allclose(piece["points"][-1], nxt["points"][0], atol=1e-15)


@pytest.mark.parametrize("clockwise", [True, False])
def test_ct_edges_at_thirty_degrees_sit_at_r_cos_theta(clockwise):
    theta = math.radians(30)
    square = capnmm.ConvexPolygon(SQUARE)
    v, normals = square.vertices, square.normals
    s = -1 if clockwise else +1
    pieces = _C.centreTrajectory(SQUARE, RADIUS, theta, clockwise)
    for piece in pieces:
        i = piece["index"]
        if piece["arc"]:
            # Vertex arcs: radius r about the vertex, sweeping the exterior angle (90 deg).
            d = np.linalg.norm(piece["points"] - v[i], axis=1)
            np.testing.assert_allclose(d, RADIUS, rtol=1e-12)
            assert piece["sweep"] == pytest.approx(math.pi / 2, rel=1e-12)
            continue
        n = normals[i]
        t = (v[(i + 1) % 4] - v[i]) / SIDE  # anticlockwise tangent, = perpLeft(n)
        # Distance from the edge line: r cos(theta); along the edge: shifted by -s r sin(theta)
        # (clockwise variant: the centre lags behind the contact, the water lies ahead).
        offset = (piece["points"] - v[i]) @ n
        np.testing.assert_allclose(offset, RADIUS * math.cos(theta), rtol=1e-12)
        np.testing.assert_allclose(piece["shift"] @ t, s * RADIUS * math.sin(theta),
                                   rtol=1e-12)
        np.testing.assert_allclose(piece["points"][0] - piece["shift"], v[i], atol=1e-15)


def test_concave_crossings_are_the_solvers_menisci():
    theta = math.radians(20)
    other = [(SIDE + 1e-4, 2e-4), (2 * SIDE, 2e-4), (2 * SIDE, SIDE + 2e-4), (SIDE + 1e-4, SIDE)]
    result = solve_capillary([Polygon(SQUARE, contactAngle=theta),
                              Polygon(other, contactAngle=theta)], radius=RADIUS)
    assert result.nMenisci == 2
    concave = []
    for first, second in [(SQUARE, other), (other, SQUARE)]:
        for c in _C.centreTrajectoryCrossings(first, theta, second, theta, RADIUS):
            dF, dS = c["pointFirst"] - c["centre"], c["pointSecond"] - c["centre"]
            for p in (c["pointFirst"], c["pointSecond"]):
                assert np.linalg.norm(p - c["centre"]) == pytest.approx(RADIUS, rel=1e-9)
            sweep = (math.atan2(dF[1], dF[0]) - math.atan2(dS[1], dS[0])) % (2 * math.pi)
            if 0 < sweep <= math.pi:
                concave.append(c["centre"])
    assert len(concave) == 2
    for m in result.menisci:
        assert min(np.linalg.norm(m.centre - c) for c in concave) < 1e-12


@pytest.mark.parametrize("kwargs,needle", [
    (dict(radius=-1.0), "radius"),
    (dict(radius=math.nan), "radius"),
    (dict(theta=4.0), "theta"),
    (dict(arcStep=0.0), "arcStep"),
])
def test_ct_binding_rejects_bad_input(kwargs, needle):
    args = dict(vertices=SQUARE, radius=RADIUS, theta=0.0, clockwise=True)
    args.update(kwargs)
    with pytest.raises(ValueError, match=needle):
        _C.centreTrajectory(**args)
