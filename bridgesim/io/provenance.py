"""Provenance of a run: code version, git commit, environment, time."""

from __future__ import annotations

import datetime as _dt
import platform
import socket
import subprocess
import sys
from pathlib import Path
from typing import Any

import bridgesim


def _git(*args: str) -> str | None:
    root = Path(bridgesim.__file__).resolve().parent.parent
    try:
        out = subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() if out.returncode == 0 else None


def git_state() -> tuple[str, int]:
    """(commit hash or ``"unknown"``, dirty flag 1/0/-1 for unknown)."""
    commit = _git("rev-parse", "HEAD")
    if commit is None:
        return "unknown", -1
    status = _git("status", "--porcelain", "--untracked-files=no")
    return commit, (1 if status else 0) if status is not None else -1


def provenance(argv: list[str] | None = None) -> dict[str, Any]:
    """Root attributes describing how and where a run was made (str/int only)."""
    import h5py
    import numpy
    import scipy

    commit, dirty = git_state()
    out = {
        "bridgesim_version": bridgesim.__version__,
        "git_commit": commit,
        "git_dirty": dirty,
        "created_utc": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "argv": " ".join(sys.argv if argv is None else argv),
        "host": socket.gethostname(),
        "platform": platform.platform(),
        "python_version": platform.python_version(),
        "numpy_version": numpy.__version__,
        "scipy_version": scipy.__version__,
        "h5py_version": h5py.__version__,
    }
    nb = sys.modules.get("numba")
    if nb is not None:  # only where a kernel ran: asking numba would otherwise start its threads
        out["numba_version"] = nb.__version__
        par = sys.modules.get("numba.np.ufunc.parallel")
        if par is not None and getattr(par, "_is_initialized", False):
            out["numba_threads"] = int(nb.get_num_threads())
    return out
