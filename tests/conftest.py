"""Shared fixtures."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def girder_config(tmp_path: Path):
    """Write a small, fast girder config and return a function making variants of it."""

    def make(**sections) -> Path:
        cfg = {
            "name": "t",
            "seed": 1,
            "model": {"kind": "girder", "dimensionless": {"lam": 0.05, "beta": -0.3, "Gamma": 0.01}},
            "load": {"kind": "moving_loads", "count": 1, "speed": 0.3, "window": False},
            "analysis": {"kind": "frequency_response", "method": "averaging", "speed": {"start": 0.2, "stop": 0.4, "num": 5}},
            "solver": {"kind": "rk4", "dt": 0.05, "t_end": 200.0},
            "output": {"dir": str(tmp_path / "runs")},
        }
        for k, v in sections.items():
            cfg[k] = v
        path = tmp_path / f"cfg{len(list(tmp_path.glob('cfg*.yaml')))}.yaml"
        path.write_text(yaml.safe_dump(cfg, sort_keys=False))
        return path

    return make


@pytest.fixture
def other_process():
    """A live process that is not bridgesim (a lock naming it is held, not stale)."""
    proc = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    yield proc
    proc.kill()
    proc.wait()


#: ``python -c`` program: the bridgesim CLI whose HDF5 writer sleeps after each variable, so that a test can
#: signal or kill a run while ``run.h5.partial`` exists (the delay is injected here, not in the writer)
_SLOW_WRITER = """
import sys, time
import h5netcdf.core
_create = h5netcdf.core.Group.create_variable
def _slow(self, *args, **kwargs):
    var = _create(self, *args, **kwargs)
    time.sleep(DELAY)
    return var
h5netcdf.core.Group.create_variable = _slow
from bridgesim.cli import main
sys.argv[0] = "bridgesim"
main()
"""


@pytest.fixture
def slow_writer():
    """Argv prefix of a ``bridgesim`` whose result writer sleeps ``delay`` seconds per variable."""
    import sys

    def make(delay: float = 1.0) -> list[str]:
        return [sys.executable, "-c", _SLOW_WRITER.replace("DELAY", repr(float(delay)))]

    return make
