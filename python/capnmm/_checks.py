# SPDX-License-Identifier: MIT
"""Input checks shared by the Python front end; every failure is a ValueError naming the field."""

import math
import numbers

import numpy as np


def _show(value):
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def number(name, value):
    """A finite real number (not a bool)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name}: must be a number (got {_show(value)})")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{name}: must be a finite number (got {_show(value)})")
    return x


def positive(name, value):
    """A finite number > 0."""
    x = number(name, value)
    if not x > 0:
        raise ValueError(f"{name}: must be > 0 (got {_show(value)})")
    return x


def optional_positive(name, value):
    return None if value is None else positive(name, value)


def flag(name, value):
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name}: must be True or False (got {_show(value)})")
    return bool(value)


def points(name, value, min_points=3):
    """An (N, 2) array of finite floats with N >= min_points (a new, read-only copy)."""
    try:
        a = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: must be an (N, 2) array of numbers (got {_show(value)})") from None
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"{name}: must be an (N, 2) array of points (got shape {a.shape})")
    if a.shape[0] < min_points:
        raise ValueError(f"{name}: needs at least {min_points} points (got {a.shape[0]})")
    bad = np.argwhere(~np.isfinite(a))
    if len(bad):
        i, j = bad[0]
        raise ValueError(f"{name}[{i}][{j}]: must be a finite number (got {a[i, j]})")
    a.setflags(write=False)
    return a


def optional_points(name, value, min_points=3):
    return None if value is None else points(name, value, min_points)


def angle(name, value):
    """A contact angle in radians, in [0, pi]."""
    x = number(name, value)
    if not 0 <= x <= math.pi:
        raise ValueError(
            f"{name}: must be in [0, pi] radians (got {_show(value)}); "
            "use math.radians() to convert degrees"
        )
    return x


def one_control(names_values, owner):
    """Exactly one of the (name, value) pairs is not None; returns (name, positive value)."""
    given = [(n, v) for n, v in names_values if v is not None]
    if len(given) != 1:
        names = ", ".join(n for n, _ in names_values)
        got = " and ".join(f"{n}={_show(v)}" for n, v in given) or "none"
        raise ValueError(f"{owner}: exactly one of {names} must be given (got {got})")
    name, value = given[0]
    return name, positive(name, value)
