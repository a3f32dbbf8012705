# SPDX-License-Identifier: MIT
"""Tests of scripts/nmm_figures.py and the NMM bindings it draws from.

Run:
    PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python/test_nmm_figures.py -q

Description:
    doc/theory.md §11's figures build with all their checks passing, and the bindings they use
    (capnmm._capnmm.nmmCover, vertexEdgeContacts, nmmTimeSteps) agree with closed-form
    geometry: a node's star, element areas, partition of unity, edge-to-edge squares, a vertex
    in an edge, the time-step ordering; bad input raises ValueError.
"""

import importlib.util
import math

import numpy as np
import pytest

import capnmm
from conftest import REPO, run_script

_C = capnmm._capnmm
FIGURES = ["nmm_cover.png", "nmm_contacts.png", "nmm_time_step.png"]
QUARTZ = dict(youngModulus=70e9, poissonRatio=0.25, density=2650.0)


def test_figure_script_writes_every_figure_and_passes_its_checks(tmp_path):
    out = tmp_path / "figures"
    proc = run_script("nmm_figures.py", "--out", out)
    lines = proc.stdout.splitlines()
    assert "all checks passed" in lines
    checks = [line for line in lines if line.startswith("check: ")]
    assert checks and all(line.endswith("... ok") for line in checks)
    for needle in ["element areas sum to the grain area", "partition of unity",
                   "one physical patch per mesh node", "carry a physical patch in each grain",
                   "angle-edge: contacts ['AngleEdge']", "angle-angle: contacts ['AngleAngle']",
                   "edge-edge: contacts ['EdgeEdge', 'EdgeEdge']",
                   "Gershgorin step 2/omega_hat <= exact 2/omega_max",
                   "exact 2/omega_max <= the lightest patch's bound",
                   "altitude rule above the exact limit (unsafe)",
                   "matches doc/integrator.md"]:
        assert any(needle in line for line in checks), needle
    for name in FIGURES:
        path = out / name
        assert path.is_file(), name
        size = path.stat().st_size
        assert 0 < size < 300 * 1024, (name, size)
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
    assert sorted(p.name for p in out.iterdir()) == sorted(FIGURES)  # no temporary files left


def test_figure_script_exits_non_zero_with_a_message_when_a_check_fails(tmp_path, capsys):
    path = REPO / "scripts" / "nmm_figures.py"
    spec = importlib.util.spec_from_file_location("nmm_figures", path)
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    script.AREA_TOL = -1.0  # no area sum can pass
    assert script.main(["--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert "check failed: left grain: element areas sum to the grain area" in err
    assert list(tmp_path.iterdir()) == []


# -- cover -----------------------------------------------------------------------------------

def star_of_a_node(h):
    """A mesh over [0, 3h]^2 and the hexagon (star) of one of its interior nodes."""
    box = np.array([[0.0, 0.0], [3 * h, 3 * h]])
    mesh = _C.nmmCover([(0, 0), (h, 0), (0, h)], h, box=box)
    # Node ids: n = j columns + i; rows at y = j h sqrt(3)/2, odd rows shifted by h/2.
    cols = mesh["columns"]
    node = 2 * cols + 3
    j, i = divmod(node, cols)
    centre = np.array([-h + (i + 0.5 * (j % 2)) * h, j * h * math.sqrt(3) / 2])
    k = np.arange(6) * math.pi / 3
    return box, centre, centre + h * np.c_[np.cos(k), np.sin(k)], node


def test_grain_equal_to_a_node_star_has_six_elements_and_seven_patches():
    h = 0.5
    box, centre, star, node = star_of_a_node(h)
    cover = _C.nmmCover(star, h, box=box)
    assert cover["counts"] == {"physicalPatches": 7, "manifoldElements": 6}
    assert len(cover["elements"]) == 6 and len(cover["patches"]) == 7
    area = 3 * math.sqrt(3) / 2 * h * h
    assert cover["grainArea"] == pytest.approx(area, rel=1e-12)
    assert cover["area"] == pytest.approx(area, rel=1e-12)
    for e in cover["elements"]:  # the six whole equilateral triangles of the star
        assert e["area"] == pytest.approx(math.sqrt(3) / 4 * h * h, rel=1e-12)
        assert node in e["nodes"]
    centre_patch = [p for p in cover["patches"] if p["node"] == node]
    assert len(centre_patch) == 1
    np.testing.assert_allclose(centre_patch[0]["position"], centre, atol=1e-15)
    assert sorted(centre_patch[0]["elements"]) == list(range(6))
    # The six rim patches sit on the hexagon's corners and weight two elements each.
    rim = [p for p in cover["patches"] if p["node"] != node]
    for p in rim:
        assert np.linalg.norm(star - p["position"], axis=1).min() < 1e-14
        assert len(p["elements"]) == 2


@pytest.mark.parametrize("h", [0.13, 0.4, 1.1])
def test_element_areas_sum_to_the_polygon_area_and_weights_are_a_partition_of_unity(h):
    k = np.arange(7)
    grain = np.c_[np.cos(2 * math.pi * k / 7 + 0.3), 0.6 * np.sin(2 * math.pi * k / 7 + 0.3)]
    area = capnmm.ConvexPolygon(grain).area
    pts = np.random.default_rng(3).uniform(-0.5, 0.5, (200, 2)) * (1, 0.5)
    cover = _C.nmmCover(grain, h, points=pts)
    assert sum(e["area"] for e in cover["elements"]) == pytest.approx(area, rel=1e-12)
    assert cover["area"] == pytest.approx(area, rel=1e-12)
    at = cover["pointWeights"]
    assert (at["element"] >= 0).all()
    np.testing.assert_allclose(at["weights"].sum(axis=1), 1.0, atol=1e-12)
    pos = np.array([p["position"] for p in cover["patches"]])
    np.testing.assert_allclose(np.einsum("ik,ikd->id", at["weights"], pos[at["patches"]]), pts,
                               atol=1e-12)


def test_a_point_outside_the_grain_has_no_element():
    at = _C.nmmCover([(0, 0), (1, 0), (0, 1)], 0.3, points=[(2.0, 2.0)])["pointWeights"]
    assert at["element"][0] == -1 and (at["patches"][0] == -1).all()


@pytest.mark.parametrize("kwargs,needle", [
    (dict(spacing=0.0), "spacing"),
    (dict(spacing=math.inf), "spacing"),
    (dict(vertices=[(0, 0), (1, 0)]), "vertices"),
    (dict(box=[[0, 0]]), "box"),
    (dict(box=[[0.2, 0.2], [1, 1]]), ""),  # grain outside the mesh
    (dict(points=[1, 2, 3]), "points"),
])
def test_cover_binding_rejects_bad_input(kwargs, needle):
    args = dict(vertices=[(0, 0), (1, 0), (0, 1)], spacing=0.3)
    args.update(kwargs)
    with pytest.raises(ValueError, match=needle):
        _C.nmmCover(**args)


# -- contacts --------------------------------------------------------------------------------

@pytest.mark.parametrize("shift", [0.0, 0.5, 1.5])
def test_square_resting_on_a_square_gives_two_edge_edge_contacts_at_the_overlap_ends(shift):
    # A square of side 1 on the top edge of a square of side 2, sunk by delta, its left edge at
    # x = shift: the overlap is [shift, min(shift + 1, 2)].
    delta = 1e-3
    lower = [(0, 0), (2, 0), (2, 2), (0, 2)]
    upper = [(shift, 2 - delta), (shift + 1, 2 - delta), (shift + 1, 3 - delta),
             (shift, 3 - delta)]
    contacts = _C.vertexEdgeContacts(lower, upper)
    assert [c["kind"] for c in contacts] == ["EdgeEdge", "EdgeEdge"]
    lo, hi = shift, min(shift + 1, 2.0)
    xs = sorted(c["point"][0] for c in contacts)
    np.testing.assert_allclose(xs, [lo, hi], atol=1e-12)
    for c in contacts:
        assert c["gap"] == pytest.approx(-delta, abs=1e-12)
        assert c["point"][1] == pytest.approx(2 - delta / 2, abs=1e-12)
        assert c["length"] == pytest.approx((hi - lo) / 2, abs=1e-12)
        up = 1.0 if c["edgeBody"] == 0 else -1.0  # outward normal of the edge body's edge
        np.testing.assert_allclose(c["normal"], [0, up], atol=1e-12)
        np.testing.assert_allclose(c["point"], c["vertex"] - 0.5 * c["gap"] * c["normal"],
                                   atol=1e-15)


def test_vertex_into_an_edge_is_one_angle_edge_contact():
    tip = np.array([0.4, 0.99])
    diamond = [tip, tip + (0.3, 0.3), tip + (0, 0.6), tip + (-0.3, 0.3)]
    (c,) = _C.vertexEdgeContacts(diamond, [(0, 0), (1, 0), (1, 1), (0, 1)], bodyA=4, bodyB=9)
    assert (c["kind"], c["vertexBody"], c["vertexIndex"], c["edgeBody"], c["edgeIndex"]) == \
        ("AngleEdge", 4, 0, 9, 2)
    assert c["gap"] == pytest.approx(-0.01, abs=1e-12)
    assert c["t"] == pytest.approx(0.6, abs=1e-12)
    np.testing.assert_allclose(c["point"], [0.4, 0.995], atol=1e-12)


def test_separated_polygons_have_contacts_only_within_reach():
    a, b = [(0, 0), (1, 0), (1, 1), (0, 1)], [(0.2, 1.1), (1.2, 1.1), (1.2, 2.1), (0.2, 2.1)]
    assert _C.vertexEdgeContacts(a, b) == []
    near = _C.vertexEdgeContacts(a, b, reach=0.15)
    assert len(near) == 2 and all(c["gap"] == pytest.approx(0.1, abs=1e-12) for c in near)
    with pytest.raises(ValueError, match="reach"):
        _C.vertexEdgeContacts(a, b, reach=-1.0)


# -- time step -------------------------------------------------------------------------------

def test_time_steps_of_a_square_order_as_documented():
    r = 1e-5
    square = [(0, 0), (2 * r, 0), (2 * r, 2 * r), (0, 2 * r)]
    s = _C.nmmTimeSteps(square, 0.45 * r, withMatrices=True, **QUARTZ)
    e, nu, rho = QUARTZ["youngModulus"], QUARTZ["poissonRatio"], QUARTZ["density"]
    cp = math.sqrt(e * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho))
    assert s["pWaveSpeed"] == pytest.approx(cp, rel=1e-14)
    assert s["altitudeTimeStep"] == pytest.approx(math.sqrt(3) / 2 * 0.45 * r / cp, rel=1e-12)
    assert s["criticalTimeStep"] == pytest.approx(2 / s["maxFrequencyBound"], rel=1e-15)
    k, m = s["stiffness"], s["lumpedMass"]
    n = 2 * s["counts"]["physicalPatches"]
    assert k.shape == (n, n) and m.shape == (n,)
    np.testing.assert_allclose(m.sum() / 2, rho * 4 * r * r, rtol=1e-12)
    inv = 1 / np.sqrt(m)
    omega_max = math.sqrt(np.linalg.eigvalsh(k * inv[:, None] * inv[None, :]).max())
    assert s["maxFrequencyBound"] >= omega_max
    assert s["altitudeTimeStep"] > 2 / omega_max  # the altitude rule is unsafe here
    with pytest.raises(ValueError, match="planeModel"):
        _C.nmmTimeSteps(square, 0.45 * r, planeModel="plate", **QUARTZ)
    with pytest.raises(ValueError, match="poisson"):
        _C.nmmTimeSteps(square, 0.45 * r, youngModulus=e, poissonRatio=0.5, density=rho)
