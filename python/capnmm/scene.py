"""A minimal YADE-like scene: ``O.bodies``, ``O.engines``, ``O.run(n)``, ``O.reset()``."""

from .bodies import Polygon


class BodyContainer:
    """List-like container of bodies; ``append`` returns the new id (its index)."""

    def __init__(self):
        self._bodies = []

    def append(self, body):
        """Adds a body (or a list of bodies) and returns its id (or the list of ids)."""
        if isinstance(body, (list, tuple)):
            return [self.append(b) for b in body]
        if not isinstance(body, Polygon):
            raise TypeError(f"O.bodies.append: expected a Polygon (got {type(body).__name__})")
        if any(b is body for b in self._bodies):
            raise ValueError(f"O.bodies.append: body is already in O.bodies (id={body.id})")
        body.id = len(self._bodies)
        self._bodies.append(body)
        return body.id

    def clear(self):
        for b in self._bodies:
            b.id = None
        self._bodies = []

    def __len__(self):
        return len(self._bodies)

    def __getitem__(self, index):
        return self._bodies[index]

    def __iter__(self):
        return iter(self._bodies)

    def __repr__(self):
        return f"<BodyContainer with {len(self._bodies)} bodies>"


class Scene:
    """Omega-like scene. Engines are callables ``engine(scene)`` or objects with ``step(scene)``;
    an engine with ``dead = True`` is skipped. ``O.run`` is synchronous."""

    def __init__(self):
        self.reset()

    def reset(self):
        """Removes all bodies and engines and sets the iteration counter to 0."""
        self.bodies = BodyContainer()
        self.engines = []
        self.iter = 0

    @property
    def engines(self):
        return self._engines

    @engines.setter
    def engines(self, engines):
        engines = list(engines)
        for i, e in enumerate(engines):
            if not (callable(e) or callable(getattr(e, "step", None))):
                raise ValueError(
                    f"O.engines[{i}]: must be callable as engine(scene) or have step(scene) "
                    f"(got {type(e).__name__})"
                )
        self._engines = engines

    def run(self, n=1, wait=True):
        """Runs every engine n times, in order (`wait` is accepted for YADE compatibility)."""
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"n: must be an integer >= 0 (got {n!r})")
        for _ in range(n):
            for e in list(self._engines):
                if getattr(e, "dead", False):
                    continue
                if callable(getattr(e, "step", None)):
                    e.step(self)
                else:
                    e(self)
            self.iter += 1

    def step(self):
        """One iteration: ``O.run(1)``."""
        self.run(1)

    def __repr__(self):
        return f"<Scene iter={self.iter}, {len(self.bodies)} bodies, {len(self._engines)} engines>"
