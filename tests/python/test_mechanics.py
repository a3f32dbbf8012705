# SPDX-License-Identifier: MIT
"""NMM mechanics from Python: a scene of grains, walls and engines built and run in YADE's idiom,
checked against physical laws (equilibrium, energy, Newton), plus output and bad input."""

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from capnmm import (O, AabbCollider, ForceResetter, Grain, GrainMat,
                    Ig2_Polygon_Polygon_VertexEdgeGeom, InteractionLoop,
                    Ip2_GrainMat_GrainMat_ContactPhys,
                    Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty, NmmIntegrator, Polygon,
                    PyRunner, VtkRecorder, plot, rectangle)

A = 1e-3        # grain size [m]
G = 9.81        # [m/s^2]
MAT = GrainMat(young=1e8, poisson=0.25, density=2650, frictionAngle=math.radians(30))
WALL = GrainMat(young=1e8, poisson=0.25, density=2650, frictionAngle=0.0)


@pytest.fixture(autouse=True)
def fresh_scene():
    O.reset()
    plot.reset()
    yield
    O.reset()
    plot.reset()


def square(x0, y0, side=A):
    return [(x0, y0), (x0 + side, y0), (x0 + side, y0 + side), (x0, y0 + side)]


def engines(damping=0.3, extra=(), rigidModeDamping=False):
    return [ForceResetter(), AabbCollider(),
            InteractionLoop([Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.02 * A)],
                            [Ip2_GrainMat_GrainMat_ContactPhys()],
                            [Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()]),
            NmmIntegrator(damping=damping, rigidModeDamping=rigidModeDamping), *extra]


@pytest.mark.parametrize("rigid_modes", [False, True])
def test_two_grain_column_settles_with_the_floor_carrying_the_weight(rigid_modes):
    floor = rectangle((-A, -A), (3 * A, 0), wall=True, material=WALL)
    O.bodies.append(floor)
    grains = [Grain(square(0.5 * A, 1e-6), material=MAT, spacing=A / 3),
              Grain(square(0.7 * A, 1.01 * A, 0.8 * A), material=MAT, spacing=A / 3)]
    O.bodies.append(grains)
    O.gravity = (0, -G)
    O.engines = engines(extra=[PyRunner(
        command=lambda: plot.addData(i=O.iter, unbalanced=O.unbalancedForce), iterPeriod=1000)],
        rigidModeDamping=rigid_modes)
    while O.iter < 300000 and not (O.iter > 5000 and O.unbalancedForce < 1e-4):
        O.run(1000)
    weight = sum(g.mass for g in grains) * G
    reaction = -floor.force[1]
    assert O.unbalancedForce < 1e-4
    assert reaction == pytest.approx(weight, rel=5e-3)
    assert len(plot.data["i"]) == O.iter // 1000
    assert grains[1].vertices[:, 1].min() > 0.99 * A   # the top grain rests on the bottom one


def test_driven_plate_work_goes_into_strain_and_damping():
    O.bodies.append(rectangle((-A, -A), (2 * A, 0), wall=True, material=WALL))
    plate = rectangle((-A, A), (2 * A, 2 * A), wall=True, material=WALL)
    O.bodies.append(plate)
    grain = Grain(square(0, 0), material=MAT, spacing=A / 4)
    O.bodies.append(grain)
    O.trackEnergy = True
    O.engines = engines()
    plate.velocity = (0, -0.01)
    O.run(int(1e-6 / 0.01 / O.dt))
    plate.velocity = (0, 0)
    O.run(2000)
    while O.iter < 200000 and not O.unbalancedForce < 1e-8:
        O.run(500)
    e = O.energy
    assert e["boundaryWork"] > 0
    assert abs(e["total"]) < 1e-2 * e["boundaryWork"]
    # Newton's third law through the grain: both plates carry the same force.
    assert O.bodies[0].force[1] == pytest.approx(-plate.force[1], rel=1e-3)
    sxx, syy, sxy = grain.meanStress
    assert syy == pytest.approx(-plate.force[1] / A, rel=1e-2)  # compression: -F / width
    assert abs(sxx) < 1e-2 * abs(syy)


def test_free_rigid_body_falls_with_g_and_a_fixed_one_stays():
    free = Polygon(square(0, 0), blockedDOFs="", material=MAT)
    fixed = Polygon(square(5 * A, 0), material=MAT)
    O.bodies.append([free, fixed])
    O.gravity = (0, -G)
    O.engines = engines(damping=0.0)
    O.dt = 0.5 * O.criticalTimeStep()
    O.run(100)
    t = O.time
    # Leapfrog: the velocity is at t - dt/2 (exact for a constant force); position to O(dt).
    assert free.velocity[1] == pytest.approx(-G * (t - 0.5 * O.dt), rel=1e-12)
    assert free.position[1] - A / 2 == pytest.approx(-0.5 * G * t * t, rel=1e-2)
    assert np.allclose(fixed.position, (5.5 * A, 0.5 * A))


def test_pyrunner_periods_string_commands_and_callables():
    import __main__
    __main__.capnmm_test_calls = []
    O.bodies.append(Grain(square(0, 0), material=MAT, spacing=A / 3))
    every3 = PyRunner(command="capnmm_test_calls.append(1)", iterPeriod=3)
    calls = []
    twice = PyRunner(command=lambda: calls.append(O.iter), iterPeriod=1, nDo=2)
    O.engines = engines() + [every3, twice]
    O.run(10)
    assert len(__main__.capnmm_test_calls) == 4      # iter 0, 3, 6, 9
    assert calls == [0, 1]
    assert every3.nDone == 4


def test_vtk_recorder_writes_elements_with_finite_stress(tmp_path):
    O.bodies.append(rectangle((-A, -A), (2 * A, 0), wall=True, material=WALL))
    grain = Grain(square(0, 1e-6), material=MAT, spacing=A / 3)
    O.bodies.append(grain)
    O.gravity = (0, -G)
    O.engines = engines(extra=[VtkRecorder(fileName=str(tmp_path / "run-"), iterPeriod=50)])
    O.run(101)
    files = sorted(p.name for p in tmp_path.iterdir())
    assert files.count("run-grains.pvd") == 1
    assert [f for f in files if f.startswith("run-grains.")][:3] == [
        "run-grains.00000000.vtu", "run-grains.00000050.vtu", "run-grains.00000100.vtu"]
    piece = ET.parse(tmp_path / "run-grains.00000100.vtu").getroot().find(".//Piece")
    assert int(piece.get("NumberOfCells")) == grain.elementCount
    stress = [a for a in piece.iter("DataArray") if a.get("Name") == "stress"][0]
    values = np.array(stress.text.split(), dtype=float)
    assert values.size == 9 * grain.elementCount and np.all(np.isfinite(values))
    pvd = ET.parse(tmp_path / "run-walls.pvd").getroot()
    assert len(pvd.findall(".//DataSet")) == 3


def test_progress_reports_step_time_unbalanced_and_eta(capsys):
    O.bodies.append(Grain(square(0, 0), material=MAT, spacing=A / 3))
    O.engines = engines()
    O.run(20, progress=10)
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and "step 20" in err[1] and "unbalanced" in err[1] and "ETA" in err[1]


def test_plot_table_is_written_atomically_with_empty_fields(tmp_path):
    plot.addData(a=1.0)
    plot.addData(a=2.0, b=3.0)
    out = tmp_path / "h.txt"
    plot.saveDataTxt(str(out))
    assert out.read_text().splitlines() == ["# a b", "1.0 ", "2.0 3.0"]
    with pytest.raises(ValueError, match="b: must be a finite number"):
        plot.addData(b=float("nan"))
    with pytest.raises(ValueError, match="columns"):
        plot.saveDataTxt(str(out), columns=["c"])
    assert out.read_text().splitlines()[0] == "# a b"   # the failed call left the file alone


@pytest.mark.parametrize("make,needle", [
    (lambda: GrainMat(poisson=0.5), "poisson"),
    (lambda: GrainMat(young=0), "young"),
    (lambda: GrainMat(density=-1), "density"),
    (lambda: GrainMat(frictionAngle=2.0), "frictionAngle"),
    (lambda: Grain(square(0, 0), material=MAT, spacing=0), "spacing"),
    (lambda: Grain(square(0, 0), material=MAT), "spacing"),
    (lambda: Grain([(0, 0), (1, 0), (0.5, 0.1), (1, 1), (0, 1)], material=MAT, spacing=0.3),
     "vertices"),
    (lambda: Polygon(square(0, 0), blockedDOFs="xq"), "blockedDOFs"),
    (lambda: NmmIntegrator(damping=1.0), "damping"),
    (lambda: NmmIntegrator(dampng=0.1), "dampng"),
    (lambda: NmmIntegrator(rigidModeDamping=1), "rigidModeDamping"),
    (lambda: NmmIntegrator(fire="yes"), "fire"),
    (lambda: NmmIntegrator(fire=True, fireAlphaStart=1.5), "fireAlphaStart"),
    (lambda: NmmIntegrator(fire=True, fireAlphaShrink=0.0), "fireAlphaShrink"),
    (lambda: NmmIntegrator(fire=True, fireDelay=-2), "fireDelay"),
    (lambda: PyRunner(command=3), "command"),
    (lambda: PyRunner(command="pass", iterPeriod=-1), "iterPeriod"),
    (lambda: VtkRecorder(fileName="/nonexistent-folder/x-"), "fileName"),
    (lambda: InteractionLoop([NmmIntegrator()]), "geoms"),
])
def test_bad_input_names_the_field(make, needle):
    with pytest.raises(ValueError, match=needle):
        make()


def test_time_step_above_the_critical_one_is_rejected():
    O.bodies.append(Grain(square(0, 0), material=MAT, spacing=A / 3))
    O.engines = engines()
    critical = O.criticalTimeStep()
    O.dt = 0.5 * critical
    assert O.dt == 0.5 * critical
    with pytest.raises(ValueError, match="dt: .* above the critical time step"):
        O.dt = 2 * critical
    O.densityScaling(2 * critical)
    assert O.dt == 2 * critical and O.bodies[0].massScale > 1


def test_loading_plate_under_300_kPa_compresses_the_grain_to_that_stress():
    # Stiff grains (strain 3e-5), so that the small-strain stress measures agree to 1e-4.
    p = 300e3
    stiff = GrainMat(young=1e10, poisson=0.25, density=2650)
    O.bodies.append(rectangle((-A, -A), (2 * A, 0), wall=True, material=stiff))
    plate = rectangle((0, A), (A, 1.2 * A), wall=True, material=stiff, blockedDOFs="xZ")
    plate.appliedForce = (0, -p * A)       # pressure times the plate's width, per unit thickness
    O.bodies.append(plate)
    grain = Grain(square(0, 0), material=stiff, spacing=A / 4)
    O.bodies.append(grain)
    O.engines = engines(damping=0.3)
    O.run(5000)
    while O.iter < 300000 and not O.unbalancedForce < 1e-8:
        O.run(1000)
    sxx, syy, sxy = grain.meanStress
    assert syy == pytest.approx(-p, rel=1e-3)
    assert abs(sxx) < 1e-3 * p and abs(sxy) < 1e-3 * p
    assert plate.force[1] == pytest.approx(p * A, rel=1e-3)   # the grain holds the plate up
    counts = O.coverCounts()
    assert counts["patches"] == grain.patchCount and counts["elements"] == grain.elementCount


def _falling_pair():
    O.reset()
    O.bodies.append(rectangle((-A, -A), (3 * A, 0), wall=True, material=WALL))
    O.bodies.append(Grain(square(0, 0), material=MAT, spacing=A / 3))
    top = Grain(square(0.3 * A, 1.05 * A, 0.7 * A), material=MAT, spacing=A / 3)
    O.bodies.append(top)
    top.velocities = np.tile([0.02, -0.2], (top.patchCount, 1))
    O.gravity = (0, -G)
    O.engines = engines(damping=0.1)


def test_checkpoint_resumes_bit_for_bit(tmp_path):
    _falling_pair()
    O.run(2000)
    O.saveCheckpoint(tmp_path / "state.json")
    O.run(1000)
    reference = [b.displacements.copy() for b in O.bodies[1:]]
    _falling_pair()
    O.loadCheckpoint(tmp_path / "state.json")
    assert O.iter == 2000
    O.run(1000)
    for b, u in zip(O.bodies[1:], reference):
        assert np.array_equal(b.displacements, u)
    O.reset()
    O.bodies.append(Grain(square(0, 0), material=MAT, spacing=A / 3))
    O.engines = engines()
    with pytest.raises(ValueError, match="bodies: 3 in the checkpoint, 1 in the scene"):
        O.loadCheckpoint(tmp_path / "state.json")
