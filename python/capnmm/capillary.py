# SPDX-License-Identifier: MIT
"""Capillary water in YADE's idiom (``CapillaryEngine``) and as a function (``solve_capillary``).

SI units: radius [m], suction [Pa], areas [m^2], surface tension [N/m], forces [N/m].
"""

import numpy as np

from . import _capnmm
from . import _checks
from .bodies import Polygon

_CONTROLS = ("radius", "suction", "waterArea")


def _solve(bodies, control, target, surface_tension, pore_area, domain, guess_radius,
           contact_tolerance):
    """bodies: list of _capnmm.CapillaryBody; control in _CONTROLS; inputs already validated."""
    options = _capnmm.CapillaryOptions(surface_tension, pore_area, domain)
    options.contactTolerance = contact_tolerance
    solver = _capnmm.CapillarySolver(bodies, options)
    if control == "radius":
        return solver.solveRadius(target)
    if control == "suction":
        return solver.solveSuction(target)
    return solver.solveWaterArea(target, guess_radius)


def solve_capillary(bodies, radius=None, suction=None, water_area=None, surface_tension=0.07275,
                    pore_area=None, domain=None, guess_radius=None, contact_tolerance=0.0):
    """Solves for the capillary water on `bodies` with exactly one of radius [m], suction [Pa]
    or water_area [m^2] given. bodies: Polygon objects or (N, 2) vertex arrays (contact angle 0).
    contact_tolerance [m] >= 0: bodies closer than this touch (no film of water between them).
    Returns a _capnmm.CapillaryResult. Raises ValueError naming the field on bad input."""
    control, target = _checks.one_control(
        [("radius", radius), ("suction", suction), ("water_area", water_area)], "solve_capillary")
    control = {"water_area": "waterArea"}.get(control, control)
    surface_tension = _checks.positive("surface_tension", surface_tension)
    pore_area = _checks.optional_positive("pore_area", pore_area)
    domain = _checks.optional_points("domain", domain)
    guess_radius = _checks.optional_positive("guess_radius", guess_radius)
    contact_tolerance = _non_negative("contact_tolerance", contact_tolerance)
    if isinstance(bodies, Polygon) or isinstance(bodies, np.ndarray):
        raise ValueError("bodies: must be a list of bodies (got a single "
                         f"{type(bodies).__name__})")
    try:
        bodies = list(bodies)
    except TypeError:
        raise ValueError(f"bodies: must be a list of bodies (got {bodies!r})") from None
    if not bodies:
        raise ValueError("bodies: at least one body is required (got [])")
    converted = []
    for i, b in enumerate(bodies):
        label = f"bodies[{i}]"
        if not isinstance(b, Polygon):
            b = Polygon(_checks.points(label, b))
        converted.append(b.capillaryBody(label))
    return _solve(converted, control, target, surface_tension, pore_area, domain, guess_radius,
                  contact_tolerance)


def _non_negative(name, value):
    v = _checks.number(name, value)
    if v < 0:
        raise ValueError(f"{name}: must be >= 0 (got {value!r})")
    return v


class CapillaryEngine:
    """Capillary water on the scene's bodies, and its forces on them, every updatePeriod steps.

    Give exactly one control: ``radius`` [m], ``suction`` [Pa] or ``waterArea`` [m^2]. Setting
    one of these attributes later selects it as the control with that target. With
    ``conserveWater=True`` a radius or suction control holds, from the first solve on, the water
    area of that solve (the water is conserved as the grains move). After a run, the same
    attributes read the result (``radius``, ``suction``, ``waterArea``), together with
    ``poreArea, saturation, nMenisci, chi, iterations, areaMatched``, per-body numpy arrays
    ``wettedLength (N,), perimeter (N,), force (N, 2), forceSuction (N, 2), forceTension (N, 2),
    torque (N,), nContactLines (N,)``, ``menisci`` (list of dicts with centre, point1, point2,
    body1, body2, sweep), ``water`` (list of (outer (M, 2) array, [hole arrays])) and ``result``
    (the raw _capnmm.CapillaryResult). Before the first run they are None.

    In the engine list (after the InteractionLoop, before the integrator) the solve uses the
    bodies where they are now (deformed grains: their current boundaries) and every step adds
    suction on the wetted pieces and surface tension at the contact lines to the bodies (grains:
    onto their patches through the weights; fixed bodies are not moved by it). Volume-controlled
    runs start the root search from the previous radius (or ``guessRadius``).
    """

    _RESULTS = ("saturation", "nMenisci", "chi", "iterations", "areaMatched", "wettedLength",
                "perimeter", "force", "forceSuction", "forceTension", "torque", "nContactLines")

    def __init__(self, surfaceTension=0.07275, radius=None, suction=None, waterArea=None,
                 poreArea=None, domain=None, guessRadius=None, label=None, dead=False,
                 updatePeriod=1, conserveWater=False, contactTolerance=None):
        self._core = _capnmm.CapillaryEngine()
        self._control, self._target = _checks.one_control(
            [("radius", radius), ("suction", suction), ("waterArea", waterArea)],
            "CapillaryEngine")
        self._surfaceTension, self._poreArea, self._domain = 0.07275, None, None
        self._contactTolerance = None
        self.surfaceTension = surfaceTension
        self.poreArea = poreArea
        self.domain = domain
        self.guessRadius = guessRadius
        self.label = label
        self.dead = dead
        self.updatePeriod = updatePeriod
        self.conserveWater = conserveWater
        self.contactTolerance = contactTolerance
        self._push_control()

    # -- inputs ------------------------------------------------------------------------------

    @property
    def control(self):
        """Which quantity is held fixed: 'radius', 'suction' or 'waterArea'."""
        return self._control

    @property
    def target(self):
        """The value the control is held at."""
        return self._target

    def _push_control(self):
        self._core.radius = self._target if self._control == "radius" else 0.0
        self._core.suction = self._target if self._control == "suction" else 0.0
        self._core.waterArea = self._target if self._control == "waterArea" else 0.0

    def _set_control(self, name, value):
        self._target = _checks.positive(name, value)
        self._control = name
        self._push_control()

    def _get_controlled(self, name):
        if self.result is not None:
            return getattr(self.result, name)
        return self._target if self._control == name else None

    radius = property(lambda self: self._get_controlled("radius"),
                      lambda self, v: self._set_control("radius", v),
                      doc="meniscus radius r [m]: result after a run; setting it makes r the control")
    suction = property(lambda self: self._get_controlled("suction"),
                       lambda self, v: self._set_control("suction", v),
                       doc="matric suction Sm [Pa]: result after a run; setting it makes Sm the control")
    waterArea = property(lambda self: self._get_controlled("waterArea"),
                         lambda self, v: self._set_control("waterArea", v),
                         doc="water area [m^2]: result after a run; setting it makes it the control")

    def _push_options(self):
        options = _capnmm.CapillaryOptions(self._surfaceTension, self._poreArea, self._domain)
        options.contactTolerance = self._contactTolerance or 0.0
        self._core.options = options

    @property
    def contactTolerance(self):
        """Bodies closer than this [m] touch: no film of water between their faces. None (the
        default): 1e-6 of the median body size, found at each update; 0: only overlapping
        bodies touch (the stand-alone solver's default)."""
        return self._contactTolerance

    @contactTolerance.setter
    def contactTolerance(self, value):
        if value is None:
            self._contactTolerance = None
            self._core.relativeContactTolerance = 1e-6
        else:
            self._contactTolerance = _non_negative("contactTolerance", value)
            self._core.relativeContactTolerance = 0.0
        self._push_options()

    @property
    def surfaceTension(self):
        return self._surfaceTension

    @surfaceTension.setter
    def surfaceTension(self, value):
        self._surfaceTension = _checks.positive("surfaceTension", value)
        self._push_options()

    @property
    def poreArea(self):
        """Pore area for Sr [m^2]: the input if given, else (after a run) the solver's value."""
        if self._poreArea is None and self.result is not None:
            return self.result.poreArea
        return self._poreArea

    @poreArea.setter
    def poreArea(self, value):
        self._poreArea = _checks.optional_positive("poreArea", value)
        self._push_options()

    @property
    def domain(self):
        return self._domain

    @domain.setter
    def domain(self, value):
        self._domain = _checks.optional_points("domain", value)
        self._push_options()

    @property
    def guessRadius(self):
        return self._core.guessRadius

    @guessRadius.setter
    def guessRadius(self, value):
        self._core.guessRadius = _checks.optional_positive("guessRadius", value)

    @property
    def updatePeriod(self):
        """Steps between water updates (the loads of the last update act in between)."""
        return self._core.updatePeriod

    @updatePeriod.setter
    def updatePeriod(self, value):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ValueError(f"updatePeriod: must be an integer >= 1 (got {value!r})")
        self._core.updatePeriod = value

    @property
    def conserveWater(self):
        return self._core.conserveWater

    @conserveWater.setter
    def conserveWater(self, value):
        self._core.conserveWater = _checks.flag("conserveWater", value)

    @property
    def dead(self):
        return self._core.dead

    @dead.setter
    def dead(self, value):
        self._core.dead = _checks.flag("dead", value)

    # -- results -----------------------------------------------------------------------------

    @property
    def result(self):
        """The last solve (_capnmm.CapillaryResult), or None before the first."""
        return self._core.result

    @property
    def updates(self):
        """Solves so far."""
        return self._core.updates

    @property
    def execTime(self):
        """Wall time of this engine's steps while O.timingEnabled [ns]."""
        return self._core.execTime

    @property
    def execCount(self):
        """Steps this engine ran while O.timingEnabled."""
        return self._core.execCount

    def __getattr__(self, name):
        if name in CapillaryEngine._RESULTS:
            r = self.__dict__["_core"].result
            return None if r is None else getattr(r, name)
        raise AttributeError(f"CapillaryEngine has no attribute {name!r}")

    @property
    def menisci(self):
        r = self.result
        if r is None:
            return None
        return [dict(centre=m.centre, point1=m.point1, point2=m.point2, body1=m.body1,
                     body2=m.body2, sweep=m.sweep) for m in r.menisci]

    @property
    def water(self):
        r = self.result
        return None if r is None else [(w.outer, list(w.holes)) for w in r.water]

    def __repr__(self):
        return (f"<CapillaryEngine control={self._control}={self._target:g} "
                f"surfaceTension={self._surfaceTension:g}>")
