# SPDX-License-Identifier: MIT
"""capnmm.yade: a capnmm scene advanced inside YADE's loop, YADE bodies as its walls.

Inside ``yade -n -x script.py`` (PYTHONPATH at the capnmm package)::

    import capnmm, capnmm.yade
    floor = O.bodies.append(utils.box((0, -5e-4, 0), (2e-3, 5e-4, 5e-4), fixed=True))
    capnmm.O.bodies.append(capnmm.Grain(...))              # grains live in capnmm
    capnmm.O.engines = [...]                               # capnmm's own engine list
    O.engines = [ForceResetter(), NewtonIntegrator(gravity=(0, -9.81, 0))]
    cosim = capnmm.yade.CoSimulation([(floor, capnmm.yade.wall_from_yade(floor))],
                                     thickness=1e-3)
    O.run(10000, True)                                      # capnmm steps with YADE

CoSimulation inserts one ``PyRunner(iterPeriod=1, initRun=True)`` before YADE's
NewtonIntegrator. Each step it imposes every coupled YADE body's position, velocity and z
rotation on its capnmm wall (kinematic in capnmm), steps capnmm once, and returns the contact
force and z torque capnmm found on each wall to YADE through ``O.forces.addF/addT``. Only wall
states and forces cross; grains never do. capnmm is 2D per unit thickness: forces [N/m] are
multiplied by the slice thickness t [m]; YADE walls are per slice too (a free wall's YADE
mass is its capnmm mass per metre times t). The leapfrog stagger is YADE's and capnmm's alike:
in step n the contact forces come from the walls at x(n), and NewtonIntegrator takes YADE's
walls from x(n) to x(n+1) with them. YADE's names are imported on first use, so
``import capnmm`` never needs YADE. The proxies (capnmm.yade_proxies) and the exchange of
packings (capnmm.yade_exchange) are re-exported here. doc/yade.md is the user's guide.
"""

import math

from .bodies import Polygon
from .yade_exchange import (area_ratio, disk_polygons, grains_from_spheres, near_pairs,
                            read_spheres, to_yade)
from .yade_proxies import PROXY_MASK, Proxies, place_prism, polyhedra_mat, prism_vertices

__all__ = ["CoSimulation", "wall_from_yade", "area_ratio", "disk_polygons",
           "grains_from_spheres", "near_pairs", "read_spheres", "to_yade", "PROXY_MASK",
           "Proxies", "place_prism", "polyhedra_mat", "prism_vertices"]


def _wrapper():
    """YADE's wrapper module (Omega, PyRunner, ...), imported when first needed."""
    try:
        import yade.wrapper
    except ImportError as e:
        raise ImportError("capnmm.yade needs YADE: run the script with `yade -n -x script.py` "
                          "(Debian: apt-get install yade)") from e
    return yade.wrapper


def _body(body, field="body"):
    """A YADE Body from a Body or an id in O.bodies."""
    w = _wrapper()
    if isinstance(body, w.Body):
        return body
    if isinstance(body, bool) or not isinstance(body, int):
        raise ValueError(f"{field}: must be a YADE Body or its id (got {body!r})")
    bodies = w.Omega().bodies
    if not 0 <= body < len(bodies) or bodies[body] is None:
        raise ValueError(f"{field}: no YADE body with id {body} (O.bodies has {len(bodies)})")
    return bodies[body]


def _z_angle(q, field):
    """Rotation angle about z of a YADE quaternion [rad]; ValueError if it tilts the slice."""
    if abs(q[0]) > 1e-12 or abs(q[1]) > 1e-12:
        raise ValueError(f"{field}: the YADE body is rotated out of the x-y plane (orientation "
                         f"{q}); only rotations about z map to 2D")
    return 2 * math.atan2(q[2], q[3])


def _rotate(x, y, angle):
    c, s = math.cos(angle), math.sin(angle)
    return c * x - s * y, s * x + c * y


def wall_from_yade(body, material=None, contactAngle=0.0, length=None, depth=None):
    """A capnmm wall (rigid Polygon, wall=True) on the slice z = 0 of a YADE Box, Wall or Facet.

    Box: the rectangle of its x-y extents (rotations about z only; the box must cross z = 0).
    Wall (infinite plane, axis 0 or 1, sense +1 or -1): a slab `depth` [m] thick behind the
    plane on the side that does not interact, `length` [m] long along it, centred at its pos.
    Facet crossing z = 0: a slab `depth` [m] thick behind the segment it cuts from the slice, on
    the side opposite its normal (capnmm walls are solid; YADE facets have no inside).
    material: capnmm GrainMat of the wall's contacts (default GrainMat()); the wall takes the
    YADE body's material density instead of the GrainMat's, so that its capnmm mass per metre
    times t is YADE's mass. contactAngle [rad] for the water.
    """
    from .mechanics import GrainMat
    b = _body(body)
    kind = type(b.shape).__name__
    builders = {"Box": _box_vertices, "Wall": _wall_vertices, "Facet": _facet_vertices}
    if kind not in builders:
        raise ValueError(f"body: a YADE {kind} has no 2D capnmm wall (Box, Wall or Facet)")
    vertices = builders[kind](b, length, depth)
    m = GrainMat() if material is None else material
    if not isinstance(m, GrainMat):
        raise ValueError(f"material: must be a capnmm GrainMat (got {type(m).__name__})")
    m = GrainMat(young=m.young, poisson=m.poisson, density=b.material.density,
                 frictionAngle=m.frictionAngle, cohesion=m.cohesion, planeStress=m.planeStress)
    return Polygon(vertices, contactAngle=contactAngle, wall=True, material=m)


def _box_vertices(b, length, depth):
    if length is not None or depth is not None:
        raise ValueError("length, depth: only for a YADE Wall or Facet (got a Box)")
    p, e = b.state.pos, b.shape.extents
    if abs(p[2]) >= e[2]:
        raise ValueError(f"body: the YADE Box spans z in [{p[2] - e[2]:g}, {p[2] + e[2]:g}] "
                         "m and does not cross the slice z = 0")
    a = _z_angle(b.state.ori, "body")
    corners = [(-e[0], -e[1]), (e[0], -e[1]), (e[0], e[1]), (-e[0], e[1])]
    return [(p[0] + dx, p[1] + dy) for dx, dy in (_rotate(x, y, a) for x, y in corners)]


def _slab(p1, p2, nx, ny, depth):
    """Rectangle behind segment p1-p2, opposite the unit normal (nx, ny), `depth` thick."""
    return [p1, p2, (p2[0] - depth * nx, p2[1] - depth * ny),
            (p1[0] - depth * nx, p1[1] - depth * ny)]


def _positive(name, value, shape):
    if value is None or isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not value > 0 or not math.isfinite(value):
        raise ValueError(f"{name}: a YADE {shape} needs a finite {name} > 0 [m] (got {value!r})")
    return float(value)


def _wall_vertices(b, length, depth):
    length, depth = _positive("length", length, "Wall"), _positive("depth", depth, "Wall")
    axis, sense, p = b.shape.axis, b.shape.sense, b.state.pos
    if axis not in (0, 1):
        raise ValueError(f"body: a YADE Wall with axis {axis} is parallel to the slice z = 0; "
                         "only axis 0 (normal x) or 1 (normal y) maps to 2D")
    if sense not in (-1, 1):
        raise ValueError(f"body: a YADE Wall with sense {sense} interacts on both sides; a "
                         "capnmm wall is solid on one: set sense to +1 or -1")
    n = (float(sense), 0.0) if axis == 0 else (0.0, float(sense))
    t = (-n[1], n[0])
    half = 0.5 * length
    p1 = (p[0] - half * t[0], p[1] - half * t[1])
    p2 = (p[0] + half * t[0], p[1] + half * t[1])
    return _slab(p1, p2, n[0], n[1], depth)


def _facet_vertices(b, length, depth):
    if length is not None:
        raise ValueError("length: the slice of a YADE Facet is its own length (got length)")
    depth = _positive("depth", depth, "Facet")
    p, q = b.state.pos, b.state.ori
    v = [p + q * u for u in b.shape.vertices]
    cut = []
    for i in range(3):
        a, c = v[i], v[(i + 1) % 3]
        if (a[2] < 0) != (c[2] < 0):
            s = a[2] / (a[2] - c[2])
            cut.append((a[0] + s * (c[0] - a[0]), a[1] + s * (c[1] - a[1])))
    if len(cut) != 2:
        raise ValueError(f"body: the YADE Facet (z of its vertices {[u[2] for u in v]}) does "
                         "not cross the slice z = 0")
    normal = (v[1] - v[0]).cross(v[2] - v[0])
    nx, ny = normal[0], normal[1]
    size = math.hypot(nx, ny)
    if size <= 1e-12 * normal.norm():
        raise ValueError("body: the YADE Facet lies in the slice z = 0; it has no 2D wall")
    return _slab(cut[0], cut[1], nx / size, ny / size, depth)


class _Link:
    """One coupled pair: a YADE body's state and its capnmm wall, with the frame offset."""
    __slots__ = ("id", "state", "core", "rx", "ry", "theta0", "angle0", "theta", "ox", "oy",
                 "free", "mass", "inertia", "weight")

    def __init__(self, yid, state, core, field):
        self.id, self.state, self.core = yid, state, core
        p, c = state.pos, core.position
        self.theta0 = self.theta = _z_angle(state.ori, field)
        self.rx, self.ry = _rotate(c[0] - p[0], c[1] - p[1], -self.theta0)   # body frame
        self.ox, self.oy = c[0] - p[0], c[1] - p[1]                         # global frame
        self.angle0 = core.angle
        self.free = ()                     # damped here: free DOFs (0 x, 1 y, 2 z rotation)


class CoSimulation:
    """Steps a capnmm scene inside YADE's loop, coupled YADE bodies acting as capnmm walls.

    walls: [(yade_id, capnmm_wall), ...]; each wall a rigid capnmm Polygon (wall_from_yade
    makes one), appended to `scene` here if it is not in it yet, and made kinematic
    (blockedDOFs "xyZ"): YADE moves it. thickness: slice thickness t [m] > 0. scene: the capnmm
    Scene (default capnmm.O). damping: 0 leaves the free YADE walls to NewtonIntegrator's
    damping; alpha in (0, 1) damps them instead as capnmm's NmmIntegrator damps its rigid
    bodies (Cundall's f (1 - alpha sign(f v)) on each half kick, v(n-1/2) then v(n)), by a force
    the PyRunner adds to O.forces, the bodies made undamped in YADE (State.isDamped = False):
    the same dynamics as the standalone capnmm run with NmmIntegrator(damping=alpha). The
    shared step is capnmm's O.dt (fix it first, e.g. with densityScaling); it must not exceed
    criticalTimeStep, capnmm's critical step with the free YADE bodies' inertia (mass / t:
    Debian's YADE 2023.02a NewtonIntegrator has no density scaling, and setting its
    `densityScaling` is silently ignored, so a scaled wall needs a larger State.mass); YADE's
    O.dt is set to it. A later change of YADE's O.dt above it, or
    any active YADE TimeStepper (GlobalStiffnessTimeStepper), raises. The hook is `runner`,
    inserted before NewtonIntegrator; reassigning O.engines drops it (put `runner` back).
    """

    _count = 0

    def __init__(self, walls, thickness, scene=None, damping=0.0):
        import capnmm
        w = _wrapper()
        self._O = w.Omega()
        self.scene = capnmm.O if scene is None else scene
        if isinstance(thickness, bool) or not isinstance(thickness, (int, float)) \
                or not thickness > 0 or not math.isfinite(thickness):
            raise ValueError(f"thickness: must be a finite number > 0 [m] (got {thickness!r})")
        self.thickness = float(thickness)
        if isinstance(damping, bool) or not isinstance(damping, (int, float)) \
                or not 0 <= damping < 1:
            raise ValueError(f"damping: must be a number in [0, 1) (got {damping!r})")
        self.damping = float(damping)
        walls = list(walls)
        if not walls:
            raise ValueError("walls: needs at least one (yade_id, capnmm_wall) pair (got [])")
        self._links = []
        for i, pair in enumerate(walls):
            self._links.append(self._link(i, pair))
        self._check_engines()
        if self.damping > 0:
            self._damped = [k for k in self._links if self._damp(k)]
        else:
            self._damped = []
        self.criticalTimeStep = self._critical_step()
        self._dt = self.scene.dt
        if not self._dt <= self.criticalTimeStep:
            raise ValueError(
                f"dt: capnmm's step {self._dt:g} s is above the coupled critical step "
                f"{self.criticalTimeStep:g} s (a free YADE wall is too light for it: give "
                "capnmm.O a smaller dt or densityScaling, or the YADE body more mass)")
        self.scene.dt = self._dt
        self._O.dt = self._dt
        self._engines, self._count_engines = None, 0   # capnmm's engine list the core has
        CoSimulation._count += 1
        name = f"_capnmmCoSim{CoSimulation._count}"
        import __main__
        setattr(__main__, name, self.step)
        self.runner = w.PyRunner(command=f"{name}()", iterPeriod=1, initRun=True,
                                 label=name.lstrip("_"))
        engines = list(self._O.engines)
        k = next(i for i, e in enumerate(engines) if isinstance(e, w.NewtonIntegrator))
        self._O.engines = engines[:k] + [self.runner] + engines[k:]

    def _link(self, i, pair):
        field = f"walls[{i}]"
        try:
            yid, wall = pair
        except (TypeError, ValueError):
            raise ValueError(f"{field}: must be a (yade_id, capnmm_wall) pair (got {pair!r})") \
                from None
        b = _body(yid, f"{field}[0]")
        if not isinstance(wall, Polygon):
            raise ValueError(f"{field}[1]: must be a rigid capnmm Polygon (got "
                             f"{type(wall).__name__}); deformable grains stay in capnmm")
        if any(k.core is wall._core for k in self._links):
            raise ValueError(f"{field}[1]: this capnmm wall is coupled twice")
        if b.dynamic:
            out = set(b.state.blockedDOFs) ^ set("xyzXYZ")
            if out & set("zXY"):
                raise ValueError(f"{field}[0]: YADE body {b.id} may move out of the x-y plane "
                                 f"(blockedDOFs {b.state.blockedDOFs!r}); block 'zXY'")
        bodies = self.scene.bodies
        if wall.id is None:
            bodies.append(wall)
        elif wall.id >= len(bodies) or bodies[wall.id] is not wall:
            raise ValueError(f"{field}[1]: the wall is in another capnmm scene")
        wall.blockedDOFs = "xyZ"
        return _Link(b.id, b.state, wall._core, field)

    def _damp(self, k):
        """Takes a free YADE body's damping over (True), or leaves a fixed one (False)."""
        b = self._O.bodies[k.id]
        k.free = tuple(i for i, c in enumerate("xyZ") if b.dynamic and c not in b.state.blockedDOFs)
        if not k.free:
            return False
        newton = self._newton()
        k.mass = b.state.mass                        # the inertia NewtonIntegrator divides by
        k.inertia = b.state.inertia[2]
        g = newton.gravity
        k.weight = (b.state.mass * g[0], b.state.mass * g[1])
        b.state.isDamped = False
        return True

    def _newton(self):
        w = _wrapper()
        found = [e for e in self._O.engines if isinstance(e, w.NewtonIntegrator)]
        if len(found) != 1:
            raise ValueError(f"O.engines: needs one NewtonIntegrator (found {len(found)})")
        return found[0]

    def _check_engines(self):
        w = _wrapper()
        self._newton()
        for e in self._O.engines:
            if isinstance(e, w.TimeStepper) and not e.dead:
                raise RuntimeError(
                    f"O.engines: an active {type(e).__name__} changes YADE's O.dt, which must "
                    "stay capnmm's step; remove it (or set dead=True)")

    def _critical_step(self):
        """capnmm's critical step with each free YADE body's inertia per unit thickness."""
        saved = []
        try:
            for k in self._links:
                b = self._O.bodies[k.id]
                if not b.dynamic:
                    continue
                free = "".join(c for c in "xyZ" if c not in b.state.blockedDOFs)
                if not free:
                    continue
                mass = b.state.mass / self.thickness            # inertia per metre [kg/m]
                scale = mass / k.core.mass
                if scale < 1 - 1e-9:
                    raise ValueError(
                        f"walls: YADE body {k.id} has {mass:g} kg/m of inertia per metre of "
                        f"slice, below its capnmm wall's {k.core.mass:g} kg/m, which capnmm "
                        "cannot check; make the wall's capnmm density (wall_from_yade takes "
                        "YADE's material density) at most YADE's mass / (t area)")
                saved.append((k.core, k.core.massScale))
                k.core.blockedDOFs = "".join(c for c in "xyZ" if c not in free)
                k.core.massScale = max(1.0, scale)
            return self.scene.criticalTimeStep()
        finally:
            for core, scale in saved:
                core.massScale = scale
                core.blockedDOFs = "xyZ"

    def _retime(self, dt):
        """YADE's O.dt changed: follow it if allowed, else raise."""
        self._check_engines()
        if not dt <= self.criticalTimeStep:
            raise ValueError(f"O.dt: {dt:g} s is above the coupled critical step "
                             f"{self.criticalTimeStep:g} s of capnmm's scene")
        self.scene.dt = dt
        self._dt = dt

    def sync(self):
        """Puts the capnmm walls where YADE has its bodies now. After a step the two differ by
        dt (v(n+1/2) - v(n-1/2)): capnmm moved its walls with the velocity they were given, YADE
        with the new one. step() imposes YADE's state first anyway; call this only to read
        capnmm's walls after O.run."""
        for k in self._links:
            s = k.core
            p, v = k.state.pos, k.state.vel
            w = k.state.angVel[2]
            theta = 2 * math.atan2(k.state.ori[2], k.state.ori[3])
            if theta != k.theta:
                k.theta = theta
                k.ox, k.oy = _rotate(k.rx, k.ry, theta)
                s.angle = k.angle0 + theta - k.theta0
            s.position = (p[0] + k.ox, p[1] + k.oy)
            s.velocity = (v[0] - w * k.oy, v[1] + w * k.ox)
            s.angularVelocity = w

    def step(self):
        """One coupled step (the PyRunner's command): walls to capnmm, step, forces to YADE."""
        forces = self._O.forces
        self._exchange(forces.addF, forces.addT)

    def run(self, n):
        """Runs YADE n steps by O.step() from this Python loop, each the coupled step of the
        PyRunner, which is off meanwhile: about 40 us a step cheaper (doc/benchmarks.md).
        The walls' forces go in as O.forces permanent forces (ForceResetter keeps them) before
        each O.step(); at the end they become ordinary forces, which O.forces shows until the
        next step's ForceResetter, as after O.run."""
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"n: must be an integer >= 0 (got {n!r})")
        if self._damped:
            raise ValueError("CoSimulation.run: damping > 0 needs every force of the step, "
                             "which only the PyRunner sees; use O.run(n, True)")
        O = self._O
        forces, dead = O.forces, self.runner.dead
        self.runner.dead = True
        try:
            for _ in range(n):
                self._exchange(forces.setPermF, forces.setPermT)
                O.step()
        finally:
            self.runner.dead = dead
            for k in self._links:           # the last step's forces, as O.run leaves them
                f, tq = forces.permF(k.id), forces.permT(k.id)
                forces.setPermF(k.id, (0.0, 0.0, 0.0))
                forces.setPermT(k.id, (0.0, 0.0, 0.0))
                forces.addF(k.id, f)
                forces.addT(k.id, tq)

    def _exchange(self, addF, addT):
        """Walls to capnmm, one capnmm step, capnmm's wall forces to YADE through addF/addT."""
        O = self._O
        if O.dt != self._dt:
            self._retime(O.dt)
        self.sync()
        # The core's step, not capnmm.O.step(): Scene.run re-checks the critical step of all
        # grains each call (~100 us for 150 grains); this scene's was checked at coupling and
        # is re-checked when O.dt changes. A new capnmm.O.engines list is handed over here.
        scene = self.scene
        if scene._engines is not self._engines or len(scene._engines) != self._count_engines:
            scene._sync_engines()
            self._engines, self._count_engines = scene._engines, len(scene._engines)
        scene._core.step()
        t = self.thickness
        for k in self._links:
            f = k.core.force
            addF(k.id, (t * f[0], t * f[1], 0.0))
            addT(k.id, (0.0, 0.0, t * (k.core.torque + k.ox * f[1] - k.oy * f[0])))
        for k in self._damped:
            self._add_damping(k, O.forces)

    def _add_damping(self, k, forces):
        """capnmm's two damped half kicks as one YADE kick: with s1 = sign(F v(n-1/2)) and
        s2 = sign(F v(n)), v(n) = v(n-1/2) + dt/2 F (1 - alpha s1) / m, the force
        -alpha F (s1 + s2) / 2 added to F (all of this step's forces and the weight) gives
        v(n+1/2) as capnmm's NmmIntegrator would."""
        f, tq = forces.f(k.id, True), forces.t(k.id, True)
        v, w = k.state.vel, k.state.angVel[2]
        total = (f[0] + k.weight[0], f[1] + k.weight[1], tq[2])
        now, inertia = (v[0], v[1], w), (k.mass, k.mass, k.inertia)
        h, alpha = 0.5 * self._dt, self.damping
        damp = [0.0, 0.0, 0.0]
        for i in k.free:
            F, u = total[i], now[i]
            s1 = (F * u > 0) - (F * u < 0)
            mid = u + h * F * (1 - alpha * s1) / inertia[i]
            s2 = (F * mid > 0) - (F * mid < 0)
            damp[i] = -0.5 * alpha * F * (s1 + s2)
        forces.addF(k.id, (damp[0], damp[1], 0.0))
        forces.addT(k.id, (0.0, 0.0, damp[2]))
