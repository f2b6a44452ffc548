"""Sweeps under faults: a killed or interrupted parent, concurrent sweeps, corrupt point files, refused grids."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from bridgesim.cli import app
from bridgesim.config.loader import read_yaml
from bridgesim.io import runs
from bridgesim.io.hdf5 import read_result
from bridgesim.sweep import MAX_POINTS, expand, parse_grid, run_sweep, sweep_directory


def _slow_points(girder_config) -> Path:
    """Points that compute for many seconds: the sweep is signalled while they run."""
    return girder_config(analysis={"kind": "time_history", "output_every": 1000},
                         solver={"kind": "rk4", "dt": 0.001, "t_end": 20000.0})


def _children(pid: int) -> set[int]:
    out: set[int] = set()
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            out |= {int(c) for c in (task / "children").read_text().split()}
        except OSError:
            pass
    return out | {g for c in list(out) for g in _children(c)}


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _start_sweep(cfg: Path, env: dict[str, str] | None = None) -> tuple[subprocess.Popen, Path]:
    proc = subprocess.Popen([sys.executable, "-m", "bridgesim", "sweep", str(cfg), "--grid", "load.speed=0.2,0.25,0.3,0.35",
                             "--workers", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    root = Path(cfg).parent / "runs" / "t"
    deadline = time.time() + 120
    while len([p for p in root.glob("*/.lock") if "sweep-" not in str(p)]) < 2 and time.time() < deadline:
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.05)
    assert time.time() < deadline, "the workers never started"
    return proc, root


def test_workers_die_with_a_sigkilled_sweep(girder_config):
    proc, _ = _start_sweep(_slow_points(girder_config))
    kids = _children(proc.pid)
    assert len(kids) >= 2
    proc.kill()
    proc.wait(timeout=10)
    deadline = time.time() + 10
    while any(_alive(k) for k in kids) and time.time() < deadline:
        time.sleep(0.1)
    assert not [k for k in kids if _alive(k)], "orphaned workers or resource tracker"


def test_a_sigtermed_sweep_stops_writes_the_manifest_and_exits_130(girder_config):
    proc, root = _start_sweep(_slow_points(girder_config))
    t0 = time.monotonic()
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert time.monotonic() - t0 < 20  # "within seconds" (the queued points would take minutes)
    assert "Traceback" not in err
    (manifest,) = list(root.glob("sweep-*/manifest.jsonl"))
    status = [json.loads(line)["status"] for line in manifest.read_text().splitlines()]
    assert len(status) == 4 and set(status) <= {"done", "interrupted"} and "interrupted" in status
    assert not list(root.glob("*/.lock")) and not list(root.glob("*/*.partial"))


def test_a_sweep_sigtermed_while_its_workers_compile_stops_cleanly_without_a_traceback(girder_config, tmp_path):
    # a cold numba cache: the workers compile their kernels when the signal lands, and numba's compiler calls back
    # into Python from C, where an interrupt cannot be raised (it is re-sent until it lands in Python code)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cold-numba-cache")}
    proc, root = _start_sweep(_slow_points(girder_config), env=env)
    time.sleep(0.3)
    t0 = time.monotonic()
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert time.monotonic() - t0 < 20
    assert "Traceback" not in err and "Exception ignored" not in err, err
    assert not list(root.glob("*/.lock")) and not list(root.glob("*/*.partial"))


def _sweep_args(cfg: Path) -> list[str]:
    return ["sweep", str(cfg), "--grid", "load.speed=0.2,0.3"]


def _fast(girder_config) -> Path:
    return girder_config(analysis={"kind": "time_history", "output_every": 10}, solver={"kind": "rk4", "dt": 0.1, "t_end": 30.0})


def _points(cfg: Path, grid: list[str]):
    data, lines = read_yaml(cfg)
    axes = parse_grid(grid)
    points = expand(data, axes, lines=lines, source=str(cfg))
    return points, axes, sweep_directory(points[0].config["output"]["dir"], points[0].config["name"], points, axes)


def _hold(lock_dir: Path, proc: subprocess.Popen) -> None:
    lock_dir.mkdir(parents=True, exist_ok=True)
    (lock_dir / runs.LOCK).write_text(json.dumps({"pid": proc.pid, "start": runs._start_time(proc.pid),
                                                  "host": socket.gethostname()}))


def test_a_second_sweep_of_the_same_grid_is_refused_cleanly(girder_config, other_process):
    cfg = _fast(girder_config)
    _, _, directory = _points(cfg, ["load.speed=0.2,0.3"])
    _hold(directory, other_process)
    res = CliRunner().invoke(app, _sweep_args(cfg))
    assert res.exit_code == 2 and "another sweep of the same grid is running" in res.stderr
    assert res.exception is None or isinstance(res.exception, SystemExit)


def test_a_point_computed_by_another_process_is_reported_locked(girder_config, other_process):
    cfg = _fast(girder_config)
    points, axes, directory = _points(cfg, ["load.speed=0.2,0.3"])
    _hold(Path(points[1].directory), other_process)
    summary = run_sweep(points, axes, directory)
    assert (summary.done, summary.failed) == (1, 1)
    status = [json.loads(line)["status"] for line in (directory / "manifest.jsonl").read_text().splitlines()]
    assert status == ["done", "locked"]
    assert list(read_result(directory / "sweep.h5").variables["point_ok"].data) == [1, 0]


def test_a_truncated_or_foreign_point_file_is_recomputed_not_reused(girder_config):
    cfg = _fast(girder_config)
    points, axes, directory = _points(cfg, ["load.speed=0.2,0.3,0.4"])
    run_sweep(points, axes, directory)
    truncated, foreign, donor = (Path(p.directory) for p in points)
    os.truncate(truncated / runs.RESULT, 4000)
    (foreign / runs.RESULT).write_bytes((donor / runs.RESULT).read_bytes())  # another point's file and checksum
    (foreign / runs.CHECKSUM).write_bytes((donor / runs.CHECKSUM).read_bytes())
    summary = run_sweep(points, axes, directory)
    assert (summary.done, summary.reused, summary.failed) == (2, 1, 0)
    combined = read_result(directory / "sweep.h5")
    assert list(combined.variables["point_ok"].data) == [1, 1, 1]
    disp = combined.variables["displacement"].data
    assert not (disp[0] == disp[2]).all() and not (disp[1] == disp[2]).all()


@pytest.mark.parametrize(("grid", "what"), [
    ("output.dir=a,b", "output.* cannot be swept"),
    ("load.speed=[1,2", "malformed list"),
    ("seed_spawn_key=[1],[2]", "cannot be swept"),
    (f"load.speed=0:1:{MAX_POINTS + 1}", f"at most {MAX_POINTS} points"),
])
def test_grids_that_cannot_work_are_refused_with_exit_2(girder_config, grid, what):
    res = CliRunner().invoke(app, ["sweep", str(_fast(girder_config)), "--grid", grid])
    assert res.exit_code == 2 and what in res.stderr, res.stderr
    assert res.exception is None or isinstance(res.exception, SystemExit)


def test_a_huge_product_of_axes_is_refused_before_expanding(girder_config):
    res = CliRunner().invoke(app, ["sweep", str(_fast(girder_config)), "--grid", "load.speed=0.1:0.4:1000",
                                   "--grid", "seed=1:1000:1000"])
    assert res.exit_code == 2 and "the grid has 1000000 points" in res.stderr


def test_the_dask_executor_without_dask_says_how_to_install_it(girder_config):
    import importlib.util

    if importlib.util.find_spec("distributed") is not None:
        pytest.skip("dask is installed")
    res = CliRunner().invoke(app, [*_sweep_args(_fast(girder_config)), "--executor", "dask"])
    assert res.exit_code == 2 and "pip install 'bridgesim[dask]'" in res.stderr


def test_an_interrupted_serial_sweep_writes_the_manifest_of_what_finished(girder_config, monkeypatch):
    import bridgesim.sweep as sweep

    cfg = _fast(girder_config)
    points, axes, directory = _points(cfg, ["load.speed=0.2,0.3,0.4"])
    real = sweep.run_point
    calls = []

    def interrupted_second(*a, **k):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*a, **k)

    monkeypatch.setattr(sweep, "run_point", interrupted_second)
    with pytest.raises(KeyboardInterrupt):
        run_sweep(points, axes, directory)
    status = [json.loads(line)["status"] for line in (directory / "manifest.jsonl").read_text().splitlines()]
    assert status == ["done", "interrupted", "interrupted"]
    assert list(read_result(directory / "sweep.h5").variables["point_ok"].data) == [1, 0, 0]
    assert not (directory / runs.LOCK).exists()
