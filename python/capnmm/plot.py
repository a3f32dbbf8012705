# SPDX-License-Identifier: MIT
"""Data recording in the manner of YADE's ``yade.plot``: ``addData(**values)`` from a PyRunner,
``saveDataTxt(path)`` for a table, ``data`` for the columns.

    from capnmm import plot
    def record():
        plot.addData(i=O.iter, t=O.time, unbalanced=O.unbalancedForce)
    O.engines += [PyRunner(command=record, iterPeriod=100)]
    ...
    plot.saveDataTxt("out/history.txt")

Every column has one entry per addData call; a column absent from a call gets None (written as
an empty field), never a NaN. Files are written atomically.
"""

import math
import numbers
import os
import tempfile

data = {}
"""Recorded columns: name -> list of values, all of the same length."""


def _rows():
    return len(next(iter(data.values()))) if data else 0


def addData(**values):
    """Appends one row; new names start with None in the earlier rows."""
    for name, value in values.items():
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise ValueError(f"{name}: must be a number (got {value!r})")
        if not math.isfinite(float(value)):
            raise ValueError(f"{name}: must be a finite number (got {value!r})")
    rows = _rows()
    for name in values:
        if name not in data:
            data[name] = [None] * rows
    for name, column in data.items():
        column.append(float(values[name]) if name in values else None)


def reset():
    """Forgets every column."""
    data.clear()


def saveDataTxt(path, columns=None):
    """Writes a whitespace-separated table with a '# name ...' header row, atomically."""
    names = list(data) if columns is None else list(columns)
    for name in names:
        if name not in data:
            raise ValueError(f"columns: no recorded column {name!r} (have {sorted(data)})")
    lines = ["# " + " ".join(names)]
    for i in range(_rows()):
        lines.append(" ".join("" if data[n][i] is None else repr(data[n][i]) for n in names))
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".txt")
    try:
        with os.fdopen(fd, "w") as f:
            f.write("\n".join(lines) + "\n")
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
