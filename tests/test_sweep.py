"""Sweeps: frozen grids, resumability, failures, executors and seeds."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from bridgesim.config.loader import read_yaml
from bridgesim.io.hdf5 import read_result
from bridgesim.sweep import expand, parse_grid, run_sweep, sweep_directory


def _sweep(cfg: Path, grid: list[str], **kw):
    data, lines = read_yaml(cfg)
    axes = parse_grid(grid)
    points = expand(data, axes, lines=lines, source=str(cfg))
    d = sweep_directory(points[0].config["output"]["dir"], points[0].config["name"], points, axes)
    return points, run_sweep(points, axes, d, **kw)


def test_grid_specs_expand_to_a_cartesian_product(girder_config):
    axes = parse_grid(["load.speed=0.25:0.40:4", "load.count=1,5,10"])
    assert np.allclose(axes["load.speed"], [0.25, 0.30, 0.35, 0.40]) and axes["load.count"] == [1, 5, 10]
    data, _ = read_yaml(girder_config())
    points = expand(data, axes)
    assert len(points) == 12 and len({p.directory for p in points}) == 12
    assert [p.config["seed_spawn_key"] for p in points[:3]] == [[0], [1], [2]]


def test_a_sweep_run_twice_computes_nothing_the_second_time(girder_config):
    cfg = girder_config(analysis={"kind": "time_history", "output_every": 10}, solver={"kind": "rk4", "dt": 0.1, "t_end": 60.0})
    points, first = _sweep(cfg, ["load.speed=0.2,0.3", "load.count=1,2"])
    assert (first.total, first.done, first.reused, first.failed) == (4, 4, 0, 0)
    _, second = _sweep(cfg, ["load.speed=0.2,0.3", "load.count=1,2"])
    assert (second.done, second.reused) == (0, 4)
    manifest = [json.loads(l) for l in (second.directory / "manifest.jsonl").read_text().splitlines()]
    assert [m["status"] for m in manifest] == ["reused"] * 4
    combined = read_result(second.directory / "sweep.h5")
    amp = combined.variables["steady_amplitude"]
    assert amp.dims == ("load_speed", "load_count") and amp.data.shape == (2, 2) and np.isfinite(amp.data).all()
    assert combined.variables["displacement"].dims == ("load_speed", "load_count", "time")
    # the point run and the combined file hold the same number
    run = read_result(Path(points[3].directory) / "run.h5")
    assert amp.data[1, 1] == run.variables["steady_amplitude"].data.item()


def test_a_failed_point_does_not_stop_the_others(girder_config, monkeypatch):
    cfg = girder_config(analysis={"kind": "time_history", "output_every": 10}, solver={"kind": "rk4", "dt": 0.1, "t_end": 40.0})
    import bridgesim.experiments.girder as g

    real = g.time_history

    def flaky(exp, progress):
        if exp.load.speed > 0.25:
            raise RuntimeError("diverged")
        return real(exp, progress)

    monkeypatch.setattr(g, "time_history", flaky)  # the registry imports the target by name
    _, summary = _sweep(cfg, ["load.speed=0.2,0.3"])
    assert (summary.done, summary.failed, summary.ok) == (1, 1, False)
    ok = read_result(summary.directory / "sweep.h5").variables["point_ok"].data
    assert list(ok) == [1, 0]
    _, ff = _sweep(cfg, ["load.speed=0.3,0.31,0.32"], fail_fast=True)
    assert ff.failed == 3 and ff.done == 0  # one failed, the rest never ran


def _monte_carlo_like(cfg_factory):
    return cfg_factory(load={"kind": "moving_loads", "count": 1, "speed": 0.3, "speed_noise": 0.3, "window": False},
                       analysis={"kind": "time_history", "output_every": 10},
                       solver={"kind": "srk4", "dt": 0.1, "t_end": 50.0, "paths": 1})


def test_point_results_do_not_depend_on_the_worker_count(girder_config, tmp_path):
    cfg = _monte_carlo_like(girder_config)
    grid = ["load.speed=0.2,0.3,0.4"]
    _, serial = _sweep(cfg, grid)
    a = read_result(serial.directory / "sweep.h5").variables["displacement"].data
    before = {k: os.environ.get(k) for k in ("NUMBA_NUM_THREADS", "OMP_NUM_THREADS")}
    _, parallel = _sweep(cfg, grid, workers=2, force=True)
    assert parallel.done == 3
    # the workers' thread pinning is undone here: numba would refuse this process's next compile
    assert {k: os.environ.get(k) for k in before} == before
    b = read_result(parallel.directory / "sweep.h5").variables["displacement"].data
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a[0], a[1])  # spawned seeds differ between points


@pytest.mark.slow
def test_dask_executor_gives_the_same_points(girder_config):
    pytest.importorskip("distributed")
    cfg = _monte_carlo_like(girder_config)
    _, serial = _sweep(cfg, ["load.speed=0.2,0.3"])
    a = read_result(serial.directory / "sweep.h5").variables["displacement"].data
    _, dk = _sweep(cfg, ["load.speed=0.2,0.3"], executor="dask", workers=2, force=True)
    assert dk.done == 2
    np.testing.assert_array_equal(a, read_result(dk.directory / "sweep.h5").variables["displacement"].data)


def test_worker_threads_are_the_cores_shared_out_and_a_smaller_user_value_is_kept(monkeypatch):
    import bridgesim.sweep as sw

    monkeypatch.setattr(sw, "_usable_cores", lambda: 8)
    monkeypatch.setattr(sw, "_USER_NUMBA_THREADS", None)
    for var in ("NUMBA_NUM_THREADS", *sw.THREAD_VARS):
        monkeypatch.delenv(var, raising=False)

    def pinned(workers: int) -> int:
        with sw._pinned_threads(workers) as n:
            assert os.environ["NUMBA_NUM_THREADS"] == str(n) and os.environ["OMP_NUM_THREADS"] == "1"
        assert "NUMBA_NUM_THREADS" not in os.environ and "OMP_NUM_THREADS" not in os.environ  # put back
        return n

    assert [pinned(w) for w in (1, 2, 3, 8, 16)] == [8, 4, 2, 1, 1]
    monkeypatch.setattr(sw, "_USER_NUMBA_THREADS", "3")
    assert [pinned(w) for w in (1, 2, 4)] == [3, 3, 2]  # never more than the user asked for
    monkeypatch.setattr(sw, "_USER_NUMBA_THREADS", "lots")
    assert pinned(2) == 4


def test_cli_sweep_workers_fork_share_the_cores_and_reproduce_the_serial_points(girder_config, tmp_path):
    cfg = girder_config(load={"kind": "moving_loads", "count": 1, "speed": 0.3, "speed_noise": 0.3, "window": False},
                        analysis={"kind": "monte_carlo", "axis": "speed", "values": {"start": 0.3, "stop": 0.3, "num": 1}},
                        solver={"kind": "srk4", "dt": 0.05, "t_end": 20.0, "transient": 10.0, "paths": 300})
    grid = ["--grid", "load.speed_noise=0.1,0.2,0.3"]
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_NUM_THREADS"}
    out = {}
    for w in ("1", "2"):
        r = subprocess.run([sys.executable, "-m", "bridgesim", "sweep", str(cfg), *grid, "--workers", w, "--force"],
                           capture_output=True, text=True, env=env, timeout=300)
        assert r.returncode == 0, r.stderr
        d = Path(r.stdout.strip().splitlines()[-1])
        out[w] = read_result(d / "sweep.h5").variables["mean_square"].data
        rows = [json.loads(l) for l in (d / "manifest.jsonl").read_text().splitlines()]
        threads = {read_result(Path(m["directory"]) / "run.h5").attrs["numba_threads"] for m in rows}
        cores = len(os.sched_getaffinity(0))
        assert threads == {cores if w == "1" else max(1, cores // 2)}
    np.testing.assert_array_equal(out["1"], out["2"])
    assert np.all(np.isfinite(out["1"])) and len(np.unique(out["1"])) == 3
