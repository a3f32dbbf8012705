# SPDX-License-Identifier: MIT
"""scripts/nmm_settling.py --quick: the settling example runs, reaches rest with the floor
carrying the weight (its own check, repeated here from results.json) and writes its outputs."""

import json

from conftest import run_script


def test_quick_settling_run_reaches_rest_and_writes_outputs(tmp_path):
    run = run_script("nmm_settling.py", "--quick", "--out", tmp_path)
    assert "check ok" in run.stdout
    results = json.loads((tmp_path / "results.json").read_text())
    assert results["unbalanced"] < 1e-3
    assert abs(results["reactionOverWeight"] - 1) < 5e-3
    assert results["contacts"] >= results["grains"]      # every grain rests on something
    for name in ("history.txt", "history.png", "packing.png", "vtk/settling-grains.pvd"):
        assert (tmp_path / name).is_file(), name
    header = (tmp_path / "history.txt").read_text().splitlines()[0]
    assert header == "# step time unbalanced reaction kinetic"
