# SPDX-License-Identifier: MIT
"""A YADE-like scene: ``O.bodies``, ``O.engines``, ``O.run(n)``, ``O.reset()``.

The steps run in the C++ core (capnmm._capnmm.Scene); Python engines (callables taking the
scene, or objects with ``step(scene)``, such as CapillaryEngine) run in their place in the list.
"""

import sys
import time as _time

from . import _capnmm
from . import _checks


class BodyContainer:
    """List-like container of bodies; ``append`` returns the new id (its index)."""

    def __init__(self, core):
        self._core = core
        self._bodies = []

    def append(self, body):
        """Adds a body (or a list of bodies) and returns its id (or the list of ids)."""
        if isinstance(body, (list, tuple)):
            return [self.append(b) for b in body]
        core = getattr(body, "_core", None)
        if not isinstance(core, _capnmm.Body):
            raise TypeError(
                f"O.bodies.append: expected a Polygon or a Grain (got {type(body).__name__})")
        if any(b is body for b in self._bodies):
            raise ValueError(f"O.bodies.append: body is already in O.bodies (id={body.id})")
        self._core.addBody(core)
        self._bodies.append(body)
        return body.id

    def __len__(self):
        return len(self._bodies)

    def __getitem__(self, index):
        return self._bodies[index]

    def __iter__(self):
        return iter(self._bodies)

    def __repr__(self):
        return f"<BodyContainer with {len(self._bodies)} bodies>"


def _as_core_engine(engine, scene):
    """The C++ engine itself, or a CallbackEngine running a Python engine in its place."""
    if isinstance(engine, _capnmm.Engine):
        return engine
    if isinstance(getattr(engine, "_core", None), _capnmm.Engine):
        return engine._core  # a Python front end of a C++ engine (CapillaryEngine)
    run = engine.step if callable(getattr(engine, "step", None)) else engine

    def call():
        if not getattr(engine, "dead", False):
            run(scene)

    wrapper = _capnmm.CallbackEngine()
    wrapper.setCommand(call)
    return wrapper


class Scene:
    """Omega-like scene. ``O.run`` is synchronous; ``O.iter``, ``O.time``, ``O.dt`` come from
    the core. ``O.dt`` is automatic (timeStepSafety * critical step) unless set; setting a step
    above the critical one is an error."""

    def __init__(self):
        self._core = _capnmm.Scene()
        self.reset()

    def reset(self):
        """Removes all bodies and engines and sets the clock to 0."""
        self._core.clear()
        self.bodies = BodyContainer(self._core)
        self._engines = []
        self._wrappers = {}  # id(Python engine) -> (engine, its core engine)

    @property
    def engines(self):
        return self._engines

    def _sync_engines(self):
        """Hands the core the engine list as it is now (O.engines may have been edited in
        place); a Python engine keeps its CallbackEngine from one call to the next."""
        core = []
        for e in self._engines:
            wrapper = self._wrappers.get(id(e))
            if wrapper is None or wrapper[0] is not e:
                wrapper = (e, _as_core_engine(e, self))
                self._wrappers[id(e)] = wrapper
            core.append(wrapper[1])
        self._core.engines = core

    @engines.setter
    def engines(self, engines):
        engines = list(engines)
        for i, e in enumerate(engines):
            if not (isinstance(e, _capnmm.Engine) or callable(e)
                    or isinstance(getattr(e, "_core", None), _capnmm.Engine)
                    or callable(getattr(e, "step", None))):
                raise ValueError(
                    f"O.engines[{i}]: must be an engine, callable as engine(scene) or have "
                    f"step(scene) (got {type(e).__name__})")
        self._engines = engines
        self._wrappers = {}

    iter = property(lambda self: self._core.iter, doc="steps done")
    time = property(lambda self: self._core.time, doc="simulated time [s]")
    unbalancedForce = property(lambda self: self._core.unbalancedForce,
                               doc="mean net force of free DOF carriers / mean contact force")
    energy = property(lambda self: self._core.energy, doc="energy terms [J/m] (trackEnergy)")
    contacts = property(lambda self: self._core.contacts, doc="this step's contacts")

    @property
    def dt(self):
        """Time step [s]."""
        self._sync_engines()
        return self._core.dt

    @dt.setter
    def dt(self, value):
        v = _checks.number("dt", value)
        self._sync_engines()
        self._core.dt = v

    def criticalTimeStep(self):
        """Stable step bound of the present bodies and engines [s] (inf if nothing moves)."""
        self._sync_engines()
        return self._core.criticalTimeStep()

    def densityScaling(self, dt):
        """Raises the grains' inertia (not their weight) so that dt is stable, and fixes O.dt."""
        self._sync_engines()
        self._core.scaleDensityForTimeStep(_checks.positive("dt", dt))

    @property
    def gravity(self):
        """Gravitational acceleration (gx, gy) [m/s^2]."""
        return self._core.gravity

    @gravity.setter
    def gravity(self, value):
        self._core.gravity = value

    @property
    def trackEnergy(self):
        return self._core.trackEnergy

    @trackEnergy.setter
    def trackEnergy(self, value):
        self._core.trackEnergy = _checks.flag("trackEnergy", value)

    @property
    def timingEnabled(self):
        """When True, each C++ engine adds its wall time to ``execTime`` [ns] and its calls to
        ``execCount`` (YADE's O.timingEnabled); Python callables in O.engines are not timed."""
        return self._core.timingEnabled

    @timingEnabled.setter
    def timingEnabled(self, value):
        self._core.timingEnabled = _checks.flag("timingEnabled", value)

    def saveCheckpoint(self, path):
        """Writes the dynamic state (clock, every body's state, contact histories, engine
        counters, a CapillaryEngine's loads, targets and last result) to a JSON file,
        atomically, to resume a long run with loadCheckpoint."""
        self._sync_engines()
        self._core.saveCheckpoint(str(path))

    def loadCheckpoint(self, path):
        """Restores a saveCheckpoint file into this scene, which the script has built the same
        way (same bodies and engines, in order); the run then continues bit for bit."""
        self._sync_engines()
        self._core.loadCheckpoint(str(path))

    def coverCounts(self):
        """NMM cover sizes: {'patches', 'elements'} in total and 'perBody' (id -> (patches,
        elements)) for the deformable grains."""
        per = {b.id: (b.patchCount, b.elementCount) for b in self.bodies
               if b._core.isDeformable}
        return {"patches": sum(p for p, _ in per.values()),
                "elements": sum(e for _, e in per.values()), "perBody": per}

    def run(self, n=1, wait=True, progress=0):
        """Runs every engine n times, in order (`wait` is accepted for YADE compatibility).
        progress > 0 prints step, time, unbalanced force and ETA every `progress` steps."""
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"n: must be an integer >= 0 (got {n!r})")
        if isinstance(progress, bool) or not isinstance(progress, int) or progress < 0:
            raise ValueError(f"progress: must be an integer >= 0 (got {progress!r})")
        self._sync_engines()
        if not progress:
            self._core.run(n)
            return
        start, done = _time.monotonic(), 0
        while done < n:
            chunk = min(progress, n - done)
            self._core.run(chunk)
            done += chunk
            elapsed = _time.monotonic() - start
            eta = elapsed / done * (n - done)
            print(f"step {self.iter} ({done}/{n}), t = {self.time:.6g} s, "
                  f"unbalanced = {self.unbalancedForce:.3g}, ETA {eta:.1f} s",
                  file=sys.stderr, flush=True)

    def step(self):
        """One iteration: ``O.run(1)``."""
        self.run(1)

    def __repr__(self):
        return f"<Scene iter={self.iter}, {len(self.bodies)} bodies, {len(self._engines)} engines>"
