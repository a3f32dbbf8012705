# SPDX-License-Identifier: MIT
# test_specimen_seeds_script.py: scripts/specimen_seeds.py --quick on specimen B, two seeds: each
# compression dry and wet ends with the floor carrying the load, the ratios and their statistics follow from the
# settlements, the seeds give different skeletons, and bad arguments exit 2.
import json
import math
import subprocess
import sys

import pytest

from conftest import REPO, run_script

HEIGHT, PRESSURE = 0.45e-3, 300e3
M_GRAIN = 10e9 * 0.7 / (1.3 * 0.4)       # plane-strain constrained modulus of the grains [Pa]


@pytest.fixture(scope="module")
def seeds(tmp_path_factory):
    out = tmp_path_factory.mktemp("seeds")
    run_script("specimen_seeds.py", "--quick", "--specimens", "B", "--seeds", 1, 2, "--out", out,
               timeout=1800)
    assert (out / "seeds.png").stat().st_size > 0
    return json.loads((out / "seeds.json").read_text())["B"]


def test_every_compression_ends_loaded_and_is_softer_than_solid_grain(seeds):
    assert seeds["equilibrium_dry"] == [True, True]
    # The floor carries the plate's load and the weight: the skeleton has stopped yielding.
    for balance in seeds["floor_balance_dry"] + seeds["floor_balance_wet"]:
        assert balance == pytest.approx(1, abs=0.02)
    for s in seeds["settlement_dry"] + seeds["settlement_wet"]:
        assert PRESSURE * HEIGHT / M_GRAIN < s < 0.1 * HEIGHT


def test_ratios_and_their_standard_error_follow_from_the_settlements(seeds):
    dry, wet = seeds["settlement_dry"], seeds["settlement_wet"]
    ratios = [w / d - 1 for w, d in zip(wet, dry)]
    assert seeds["ratio"] == pytest.approx(ratios, rel=1e-12, abs=1e-15)
    assert seeds["ratio_mean"] == pytest.approx(sum(ratios) / 2, abs=1e-15)
    assert seeds["ratio_error"] == pytest.approx(abs(ratios[0] - ratios[1]) / 2, rel=1e-12)


def test_seeds_give_different_skeletons(seeds):
    assert seeds["seeds"] == [1, 2]
    assert seeds["settlement_dry"][0] != seeds["settlement_dry"][1]
    assert all(math.isfinite(s) and s > 0 for s in seeds["suction"])


@pytest.mark.parametrize("args", [["--seeds", "1", "1"], ["--seeds", "-1"], ["--specimens", "C"]])
def test_bad_arguments_exit_2(args):
    proc = subprocess.run([sys.executable, str(REPO / "scripts" / "specimen_seeds.py"), *args],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "--seeds" in proc.stderr or "--specimens" in proc.stderr
