# SPDX-License-Identifier: MIT
"""The CLI rejects bad usage and bad input with exit code 2 and a message naming the field."""

import json
import math
import subprocess

import pytest

from conftest import SQUARE_A, SQUARE_B


def run(cli, *args):
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=300)


def write_input(tmp_path, doc, name="in.json"):
    path = tmp_path / name
    path.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return path


def squares(**body_extra):
    return {
        "surface_tension": 0.07275,
        "bodies": [{"vertices": [list(p) for p in SQUARE_A], **body_extra},
                   {"vertices": [list(p) for p in SQUARE_B]}],
    }


def assert_usage_error(proc, *needles):
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    for needle in needles:
        assert needle in proc.stderr, f"{needle!r} not in stderr: {proc.stderr!r}"


def test_help_and_version(cli):
    p = run(cli, "--help")
    assert p.returncode == 0 and "capnmm capillary IN.json" in p.stdout
    p = run(cli, "--version")
    assert p.returncode == 0 and p.stdout.startswith("capnmm ")


def test_missing_input_file(cli, tmp_path):
    missing = tmp_path / "nope.json"
    assert_usage_error(run(cli, "capillary", missing, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       str(missing), "cannot open")
    assert not (tmp_path / "o.json").exists()


def test_bad_json(cli, tmp_path):
    path = write_input(tmp_path, '{"surface_tension": 0.07275, "bodies": [')
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       str(path), "invalid JSON")


def test_deeply_nested_json_is_refused_not_a_crash(cli, tmp_path):
    # 100 000 nested brackets ended in SIGSEGV (a recursive dump in the error message)
    path = write_input(tmp_path, '{"surface_tension": 0.07275, "bodies": ' + "[" * 100000
                       + "]" * 100000 + "}")
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       str(path), "nested deeper than 64 levels")
    assert not (tmp_path / "o.json").exists()


def test_pore_area_that_holds_less_than_the_water_without_a_domain(cli, tmp_path):
    # Without a domain the water is counted everywhere: Sr = 36 790 used to reach the output
    doc = squares()
    doc["pore_area"] = 1e-14
    path = write_input(tmp_path, doc)
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       "pore_area", "without a domain")
    assert not (tmp_path / "o.json").exists()


def test_non_convex_body(cli, tmp_path):
    doc = squares()
    doc["bodies"][1]["vertices"] = [(0, 0), (2e-3, 1e-3), (0, 2e-3), (1e-3, 1e-3)]
    path = write_input(tmp_path, doc)
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       "bodies[1]", "not convex")


def test_too_few_vertices(cli, tmp_path):
    doc = squares()
    doc["bodies"][0]["vertices"] = [(0, 0), (1e-3, 0)]
    path = write_input(tmp_path, doc)
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       "bodies[0]", "at least 3 vertices", "got 2")


def test_nan_coordinate(cli, tmp_path):
    doc = squares()
    doc["bodies"][1]["vertices"][2] = (math.nan, 1e-3)
    path = write_input(tmp_path, json.dumps(doc))  # Python writes the token NaN
    assert "NaN" in path.read_text()
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       "bodies[1].vertices[2][0]", "finite", "NaN")


@pytest.mark.parametrize("angle", [200, -5])
def test_contact_angle_out_of_range(cli, tmp_path, angle):
    path = write_input(tmp_path, squares(contact_angle_deg=angle))
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       "bodies[0].contact_angle_deg", f"got {angle}")


def test_unknown_key_and_missing_bodies(cli, tmp_path):
    doc = squares()
    doc["gravity"] = 9.81
    path = write_input(tmp_path, doc)
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       "gravity", "unknown key")
    path = write_input(tmp_path, {"surface_tension": 0.07275})
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       "bodies", "missing")


def test_bad_surface_tension(cli, tmp_path):
    doc = squares()
    doc["surface_tension"] = -1
    path = write_input(tmp_path, doc)
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", tmp_path / "o.json"),
                       "surface_tension", "-1")


def test_two_control_options(cli, tmp_path):
    path = write_input(tmp_path, squares())
    p = run(cli, "capillary", path, "--radius", 1e-4, "--suction", 100, "-o", tmp_path / "o.json")
    assert_usage_error(p, "--radius", "--suction", "exactly one")


def test_no_control_option(cli, tmp_path):
    path = write_input(tmp_path, squares())
    assert_usage_error(run(cli, "capillary", path, "-o", tmp_path / "o.json"), "exactly one",
                       "none")


@pytest.mark.parametrize("option,value", [("--radius", "-1e-4"), ("--radius", "0"),
                                          ("--suction", "-5"), ("--water-area", "0")])
def test_non_positive_control(cli, tmp_path, option, value):
    path = write_input(tmp_path, squares())
    assert_usage_error(run(cli, "capillary", path, option, value, "-o", tmp_path / "o.json"),
                       option, value)
    assert not (tmp_path / "o.json").exists()


@pytest.mark.parametrize("value", ["abc", "1e-4x", "nan", "inf", ""])
def test_non_numeric_control(cli, tmp_path, value):
    path = write_input(tmp_path, squares())
    assert_usage_error(run(cli, "capillary", path, "--radius", value, "-o", tmp_path / "o.json"),
                       "--radius", "number")


def test_usage_errors(cli, tmp_path):
    path = write_input(tmp_path, squares())
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4), "-o")
    assert_usage_error(run(cli, "capillary", path, "--radius"), "--radius", "missing value")
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "--bogus", "-o", "x.json"),
                       "--bogus", "unknown option")
    assert_usage_error(run(cli, "frobnicate"), "frobnicate")
    assert_usage_error(run(cli), "missing command")
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "--guess-radius", 1e-4,
                           "-o", tmp_path / "o.json"), "--guess-radius")
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4,
                           "-o", tmp_path / "no" / "dir" / "o.json"), "does not exist")


def test_failed_run_leaves_existing_output_untouched(cli, tmp_path):
    out = tmp_path / "o.json"
    out.write_text("previous result\n")
    path = write_input(tmp_path, squares(contact_angle_deg=200))
    assert_usage_error(run(cli, "capillary", path, "--radius", 1e-4, "-o", out), "contact_angle")
    assert out.read_text() == "previous result\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.json", "o.json"]


def test_success_writes_result(cli, tmp_path):
    out = tmp_path / "o.json"
    out.write_text("previous result\n")
    path = write_input(tmp_path, squares())
    p = run(cli, "capillary", path, "--suction", 727.5, "-o", out)
    assert p.returncode == 0, p.stderr
    assert len(p.stdout.strip().splitlines()) == 1
    for word in ("r =", "Sm =", "water area =", "Sr =", "N =", "chi =", "iterations ="):
        assert word in p.stdout
    res = json.loads(out.read_text())
    assert set(res) == {"radius", "suction", "water_area", "pore_area", "saturation", "n_menisci",
                        "chi", "iterations", "area_matched", "bodies", "menisci", "water",
                        "balance"}
    assert res["balance"]["relative_force"] < 1e-10
    assert res["radius"] == pytest.approx(0.07275 / 727.5, rel=1e-12)
    assert res["suction"] == pytest.approx(727.5, rel=1e-12)
    assert res["water_area"] > 0
    assert len(res["bodies"]) == 2
    assert set(res["bodies"][0]) == {"wetted_length", "perimeter", "force", "force_suction",
                                     "force_tension", "torque", "n_contact_lines"}
    assert res["bodies"][0]["perimeter"] == pytest.approx(4e-3, rel=1e-12)
    for m in res["menisci"]:
        assert set(m) == {"centre", "point1", "point2", "body1", "body2", "sweep"}
    for w in res["water"]:
        assert set(w) == {"outer", "holes"} and len(w["outer"]) >= 3

    # Volume-controlled run back to the same water area recovers the radius.
    out2 = tmp_path / "o2.json"
    p = run(cli, "capillary", path, "--water-area", res["water_area"], "-o", out2)
    assert p.returncode == 0, p.stderr
    res2 = json.loads(out2.read_text())
    assert res2["radius"] == pytest.approx(res["radius"], rel=1e-6)
    assert res2["iterations"] > 0
