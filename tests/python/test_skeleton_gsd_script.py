# SPDX-License-Identifier: MIT
"""scripts/skeleton_gsd.py --quick: the skeletons of specimens A and B pass the script's own
check (porosity, d50, d60/d10 targets) and its outputs are written, also with --size feret_max;
results.json agrees with the targets it claims to meet, and its contact statistics agree with
its contact list."""

import json

from conftest import run_script


def test_quick_run_meets_targets_and_writes_outputs(tmp_path):
    run = run_script("skeleton_gsd.py", "--quick", "--out", tmp_path, timeout=300)
    assert "check ok" in run.stdout
    results = json.loads((tmp_path / "results.json").read_text())
    for name, cu in (("A", 2.7), ("B", 1.3)):
        r = results[name]
        assert abs(r["porosity"] - 0.21) <= 0.01
        assert abs(r["d50"] / 0.053e-3 - 1) <= 0.05
        assert abs(r["cu"] / cu - 1) <= 0.10
        assert r["cu"] == r["d60"] / r["d10"]
        assert r["grains"] > 50
        contacts = r["contactList"]
        assert r["contacts"] == len(contacts) > r["grains"]
        assert r["coordination"] == 2 * len(contacts) / r["grains"]
        assert all(0 <= i < j < r["grains"] and length > 0 for i, j, length in contacts)
        assert 0 <= r["grainsWithoutContacts"] < 0.1 * r["grains"]
        assert 0.1 <= r["minContactLengthOverD"] <= r["meanContactLengthOverD"] < 1.5
    for name in ("packing.png", "gsd.png"):
        assert (tmp_path / name).stat().st_size > 1000, name


def test_quick_run_with_feret_max_size_meets_targets_in_that_measure(tmp_path):
    run = run_script("skeleton_gsd.py", "--quick", "--size", "feret_max", "--out", tmp_path,
                     timeout=300)
    assert "check ok" in run.stdout
    results = json.loads((tmp_path / "results.json").read_text())
    for name, cu in (("A", 2.7), ("B", 1.3)):
        assert abs(results[name]["d50"] / 0.053e-3 - 1) <= 0.05
        assert abs(results[name]["cu"] / cu - 1) <= 0.10
