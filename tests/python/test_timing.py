# SPDX-License-Identifier: MIT
"""Per-engine timing from Python (YADE's O.timingEnabled, engine.execTime [ns], execCount)."""

import pytest

from capnmm import (O, AabbCollider, CapillaryEngine, ForceResetter, InteractionLoop,
                    NmmIntegrator, regularPolygon)

R = 1e-5  # grain radius [m]


@pytest.fixture(autouse=True)
def fresh_scene():
    O.reset()
    yield
    O.reset()


def test_engines_are_timed_only_while_timing_is_enabled():
    for x in (-1.1 * R, 1.1 * R):
        O.bodies.append(regularPolygon((x, 0), R, 12))
    capillary = CapillaryEngine(suction=0.07275 / (0.5 * R))
    O.engines = [ForceResetter(), AabbCollider(), InteractionLoop(), capillary, NmmIntegrator()]
    assert O.timingEnabled is False
    O.run(2)
    assert all(e.execCount == 0 and e.execTime == 0 for e in O.engines)
    O.timingEnabled = True
    O.run(3)
    assert [e.execCount for e in O.engines] == [3] * 5
    assert all(e.execTime > 0 for e in O.engines)
    assert capillary.updates == 5
    O.engines[0].execTime = 0  # reset, as yade.timing.reset() does
    assert O.engines[0].execTime == 0
    with pytest.raises(ValueError, match="timingEnabled"):
        O.timingEnabled = "yes"
    O.reset()
    assert O.timingEnabled is False
