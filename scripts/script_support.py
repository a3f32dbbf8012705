# SPDX-License-Identifier: MIT
"""Helpers shared by the user-facing scripts: finding the built capnmm package and writing
output files atomically (a failed run never leaves a half-written file)."""

import os
import pathlib
import sys
import tempfile

REPO = pathlib.Path(__file__).resolve().parents[1]


def import_capnmm(script):
    """capnmm from PYTHONPATH, else from <repo>/build/python; exits naming `script` if absent."""
    try:
        import capnmm
    except ImportError:
        sys.path.insert(0, str(REPO / "build" / "python"))
        try:
            import capnmm
        except ImportError as e:
            sys.exit(f"{script}: cannot import capnmm ({e}); build first "
                     "(cmake -S . -B build && cmake --build build) and set PYTHONPATH=build/python")
    return capnmm


def atomic_write(path, write):
    """Writes through write(file_object) into a temporary file next to `path`, then renames it."""
    path = pathlib.Path(path)
    fd, tmp = tempfile.mkstemp(prefix="." + path.name + ".", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp creates 0600
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def save_png(fig, path, dpi=120):
    """A matplotlib figure as a PNG, written atomically, then closed."""
    import matplotlib.pyplot as plt
    atomic_write(path, lambda f: fig.savefig(f, format="png", dpi=dpi))
    plt.close(fig)
