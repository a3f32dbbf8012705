# SPDX-License-Identifier: MIT
"""The 300 kPa compression of a specimen in its sample box, dry or wet at a held suction, with
progress lines and resumable checkpoints (used by specimens.py; issue 5)."""

import json
import math
import pathlib
import time

from script_support import atomic_write

BOX = (0.9e-3, 0.8e-3)            # outer size of the sample box [m]
HEADROOM = 0.1e-3                  # room above the specimen for the loading plate [m]
PRESSURE = 300e3                   # on the loading plate [Pa]
GRAVITY = 9.81
GRAIN_MAT = dict(young=10e9, poisson=0.3, density=2650, frictionAngle=math.radians(25))
BOX_MAT = dict(young=200e9, poisson=0.3, density=9000, frictionAngle=0.0)   # Table 2
DAMPING = 0.5                      # Cundall's local damping, rigid modes apart (doc/study.md)
RELAXATIONS = ("damped", "fire")   # Cundall damping DAMPING, or FIRE without it (doc/integrator.md)
STEP_SCALE = 100                   # time step / critical step, by selective density scaling
TOLERANCE = 1e-4                   # unbalanced force at equilibrium ...
CALM_CHECKS = 3                    # ... at this many checks in a row; or else a plate
STILL = (25, 1e-4, 1e-3)           # still over 25 checks (< 1e-4 of the settlement), the
                                   # median unbalanced < 1e-3: at rest but for water updates
CHUNK = 2000                       # steps between progress lines and checks
VERLET = 0.02                      # collider's Verlet distance / cover side (the contact reach)
WATER_PERIOD = 500                 # steps between water updates (CHUNK is a multiple)
# Steps: (settle min, settle max, load ramp, hold min, hold max).
SCHEDULE = {"full": (10_000, 100_000, 40_000, 10_000, 2_000_000),
            "quick": (4_000, 20_000, 10_000, 4_000, 200_000)}


def box_parts(width, height):
    """(lo, hi) corners of the bottom plate, side walls and loading plate around the specimen
    [0, width] x [0, height]: the box's outer size is BOX, the plate rests on the top faces."""
    side = 0.5 * (BOX[0] - width)
    bottom = BOX[1] - height - HEADROOM
    top = height + HEADROOM
    return {"bottom": ((-side, -bottom), (width + side, 0)),
            "left": ((-side, 0), (0, top)),
            "right": ((width, 0), (width + side, top)),
            "plate": ((0, height), (width, top))}


class Compression:
    """One compression test: NMM grains (Table 2) in the rigid sample box, a free loading plate
    on top, gravity, and (wet) the capillary water at a held suction re-solved every
    WATER_PERIOD steps. Stages: settle (no load) to equilibrium, ramp the plate's load to
    PRESSURE, hold it to equilibrium (or `hold_max` steps, default SCHEDULE's); the settlement
    is the plate's descent after settling. relaxation: "damped" (Cundall damping DAMPING on
    rigid modes and deformation apart) or "fire" (FIRE relaxation, no damping)."""

    def __init__(self, polygons, width, height, spacing, grain_angle, wall_angle, suction,
                 contact_tolerance, quick, hold_max=None, relaxation="damped"):
        if relaxation not in RELAXATIONS:
            raise ValueError(f"relaxation: one of {RELAXATIONS} (got {relaxation!r})")
        from capnmm import (O, AabbCollider, CapillaryEngine, ForceResetter, Grain, GrainMat,
                            Ig2_Polygon_Polygon_VertexEdgeGeom, InteractionLoop,
                            Ip2_GrainMat_GrainMat_ContactPhys,
                            Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty, NmmIntegrator,
                            Polygon, rectangle)
        self.O = O
        self.width, self.height = width, height
        self.schedule = SCHEDULE["quick" if quick else "full"]
        if hold_max is not None:                       # a longer (or shorter) hold limit
            self.schedule = self.schedule[:4] + (hold_max,)
        O.reset()
        grain_mat, box_mat = GrainMat(**GRAIN_MAT), GrainMat(**BOX_MAT)
        self.grains = [Grain(v, material=grain_mat, spacing=spacing, contactAngle=grain_angle)
                       for v in polygons]
        O.bodies.append(self.grains)
        parts = box_parts(width, height)
        self.walls = [rectangle(*parts[k], contactAngle=wall_angle, wall=True, material=box_mat)
                      for k in ("bottom", "left", "right")]
        self.plate = rectangle(*parts["plate"], contactAngle=wall_angle, wall=True,
                               material=box_mat, blockedDOFs="xZ")
        O.bodies.append(self.walls + [self.plate])
        self.plate_rest = self.plate.position[1]      # centre of the plate resting at `height`
        engines = [ForceResetter(), AabbCollider(verletDistance=VERLET * spacing),
                   InteractionLoop([Ig2_Polygon_Polygon_VertexEdgeGeom(reach=0.02 * spacing)],
                                   [Ip2_GrainMat_GrainMat_ContactPhys()],
                                   [Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty()])]
        self.capillary = None
        if suction:
            pore = pore_area(width, height, [Polygon(v) for v in polygons])
            self.capillary = CapillaryEngine(
                suction=suction, poreArea=pore, updatePeriod=WATER_PERIOD,
                domain=specimen_domain(width, height), contactTolerance=contact_tolerance)
            engines.append(self.capillary)
        fire = relaxation == "fire"
        engines.append(NmmIntegrator(damping=0.0 if fire else DAMPING, rigidModeDamping=True,
                                     fire=fire))
        O.engines = engines
        O.gravity = (0, -GRAVITY)
        self.critical_step = O.criticalTimeStep()
        O.densityScaling(STEP_SCALE * self.critical_step)
        self.state = dict(stage="settle", iter=0, y0=None, ramp_start=None, wall=0.0,
                          history=dict(step=[], time=[], pressure=[], settlement=[],
                                       unbalanced=[]))

    def _pressure(self):
        """Plate pressure of the coming chunk [Pa]: 0 while settling, then the linear ramp."""
        s = self.state
        if s["stage"] == "settle":
            return 0.0
        ramp = self.schedule[2]
        return PRESSURE * min(1.0, (self.O.iter + CHUNK - s["ramp_start"]) / ramp)

    def _advance_stage(self):
        """Moves settle -> ramp -> hold -> done when the stage's condition is met; calm: the
        unbalanced force below TOLERANCE at CALM_CHECKS checks in a row within the stage."""
        settle_min, settle_max, ramp, hold_min, hold_max = self.schedule
        s, it = self.state, self.O.iter
        s["calm"] = s.get("calm", 0) + 1 if self.O.unbalancedForce < TOLERANCE else 0
        balanced = s["calm"] >= CALM_CHECKS
        still = s["stage"] == "hold" and not balanced and self._still()
        calm = balanced or still
        if s["stage"] == "settle" and it >= settle_min and (calm or it >= settle_max):
            s.update(stage="ramp", y0=self.plate.position[1], ramp_start=it,
                     settled=bool(calm), calm=0)
        elif s["stage"] == "ramp" and it - s["ramp_start"] >= ramp:
            s.update(stage="hold", hold_start=it, calm=0)
        elif s["stage"] == "hold" and it - s["hold_start"] >= hold_min and (
                calm or it - s["hold_start"] >= hold_max):
            s.update(stage="done", equilibrium=bool(calm),
                     ended="balanced" if balanced else "still" if still else "limit")

    def _still(self):
        """The plate has moved less than STILL[1] of the settlement over the last STILL[0]
        checks of the hold, with the median unbalanced force there below STILL[2]: the
        skeleton is at rest, what is left of the unbalanced force being the nudges of the water
        updates (a wet run's bridges are re-solved on grains that moved by nanometres; a bridge
        that forms or fuses kicks the ratio up for a check or two)."""
        checks, drift, unbalanced = STILL
        h, s = self.state["history"], self.state
        if len(h["step"]) < checks or h["step"][-checks] <= s["hold_start"]:
            return False
        window = h["settlement"][-checks:]
        return (sorted(h["unbalanced"][-checks:])[checks // 2] < unbalanced
                and max(window) - min(window) < drift * abs(window[-1]))

    def _eta(self, rate):
        """Seconds left at `rate` steps/s, up to the stage limits (an upper bound)."""
        settle_min, settle_max, ramp, hold_min, hold_max = self.schedule
        s, it = self.state, self.O.iter
        if s["stage"] == "settle":
            left = settle_max - it + ramp + hold_max
        elif s["stage"] == "ramp":
            left = s["ramp_start"] + ramp - it + hold_max
        else:
            left = s["hold_start"] + hold_max - it
        return max(left, 0) / rate

    def run(self, label, checkpoint, every, log):
        """Runs (or resumes from `checkpoint`, a path stem, saved every `every` seconds of wall
        time) to the end; returns the results."""
        O, s = self.O, self.state
        sidecar = pathlib.Path(str(checkpoint) + ".state.json")
        if sidecar.exists():
            saved = json.loads(sidecar.read_text())
            O.loadCheckpoint(saved["checkpoint"])
            s.clear()
            s.update(saved["state"])
            log(f"  {label}: resumed at step {O.iter} ({s['stage']})")
        start, start_iter, last_save = time.monotonic(), O.iter, time.monotonic()
        while s["stage"] != "done":
            force = -self._pressure() * self.width
            self.plate.appliedForce = (0, force)
            O.run(CHUNK)
            settlement = 0.0 if s["y0"] is None else s["y0"] - self.plate.position[1]
            h = s["history"]
            for key, value in (("step", O.iter), ("time", O.time),
                               ("pressure", -force / self.width), ("settlement", settlement),
                               ("unbalanced", O.unbalancedForce)):
                h[key].append(value)
            self._advance_stage()
            now = time.monotonic()
            rate = (O.iter - start_iter) / max(now - start, 1e-9)
            cap = self.capillary
            water = f", Sm {cap.suction / 1e3:.2f} kPa Sr {cap.saturation:.3f}" if cap else ""
            log(f"  {label}: step {O.iter} t {O.time:.3e} s, {s['stage']}, "
                f"p {h['pressure'][-1] / 1e3:.0f} kPa, settlement {settlement:.4e} m, "
                f"unbalanced {O.unbalancedForce:.3g}{water}, ETA <= {self._eta(rate):.0f} s")
            if now - last_save > every and s["stage"] != "done":
                s["wall"] += now - last_save
                self._save(checkpoint, sidecar)
                last_save = now
        s["wall"] += time.monotonic() - last_save
        return self._results()

    def _save(self, checkpoint, sidecar):
        """The scene at this step and the run's own state, as a pair: the sidecar names the
        checkpoint file of the same step, so a kill between the two writes loses nothing."""
        path = pathlib.Path(f"{checkpoint}.{self.O.iter}.json")
        self.O.saveCheckpoint(path)
        old = json.loads(sidecar.read_text())["checkpoint"] if sidecar.exists() else None
        text = json.dumps(dict(checkpoint=str(path), state=self.state)).encode()
        atomic_write(sidecar, lambda f: f.write(text))
        if old and old != str(path):
            pathlib.Path(old).unlink(missing_ok=True)

    def _results(self):
        """Settlement and its history, the equilibrium reached, the deformed specimen."""
        s = self.state
        weight = GRAVITY * (sum(g.mass for g in self.grains) + self.plate.mass)
        out = dict(settlement=s["history"]["settlement"][-1], history=s["history"],
                   plate_load=PRESSURE * self.width, weight=weight,
                   floor_reaction=float(self.walls[0].force[1]),
                   plate_velocity=float(self.plate.velocity[1]),
                   settled=s["settled"], equilibrium=s["equilibrium"], ended=s.get("ended"),
                   steps=self.O.iter,
                   dt=self.O.dt, critical_step=self.critical_step, wall_seconds=s["wall"],
                   polygons=[g.vertices.tolist() for g in self.grains],
                   plate_bottom=self.height + self.plate.position[1] - self.plate_rest)
        if self.capillary:
            out.update(suction=self.capillary.suction, saturation=self.capillary.saturation)
        return out


def specimen_domain(width, top):
    """The specimen rectangle [0, width] x [0, top], the capillary solver's domain."""
    return [(0, 0), (width, 0), (width, top), (0, top)]


def pore_area(width, top, grains):
    """Void area of the specimen rectangle around `grains` (bodies with .area) [m^2]."""
    return width * top - sum(g.area for g in grains)


def clear_checkpoints(checkpoint):
    """Removes a finished run's checkpoint pair."""
    sidecar = pathlib.Path(str(checkpoint) + ".state.json")
    if sidecar.exists():
        pathlib.Path(json.loads(sidecar.read_text())["checkpoint"]).unlink(missing_ok=True)
        sidecar.unlink()
