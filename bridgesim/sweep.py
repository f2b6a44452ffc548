"""Parameter sweeps: a grid of frozen configs, run point by point, combined into ``sweep.h5``.

Every point is an ordinary run (``<out>/<name>/<hash8>/``), so a point that is
already complete is skipped and a rerun computes nothing.  Points are frozen
(validated, seeded) before anything runs.  Point ``i`` gets the seed spawn key
``(*seed_spawn_key, i)`` of ``numpy.random.SeedSequence(seed)``, so its result
does not depend on the executor or the number of workers.
"""

from __future__ import annotations

import contextlib
import itertools
import json
import os
import sys
import time
import types
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from bridgesim.config import ConfigError, ConfigProblem, Experiment, apply_overrides, validate
from bridgesim.config.loader import set_dotted
from bridgesim.io import runs

THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


#: most points a sweep may have (each is a run folder); a larger grid is refused before it is expanded
MAX_POINTS = 10_000

#: grid keys that would break the sweep's layout: every point of a sweep lives under one output root
_FORBIDDEN_AXES = ("output", "sweep", "seed_spawn_key")


class SweepLocked(runs.RunLocked):
    """Another live process runs the same sweep (same grid, same points)."""


def parse_values(key: str, spec: str | list[Any]) -> list[Any]:
    """Values of one grid axis: a list, ``start:stop:num``, ``[v1, v2]`` or ``v1,v2,...`` (each parsed as YAML).

    Values go through the config reader's limits (:func:`bridgesim.config.loader.parse_value`).

    Raises
    ------
    ConfigError
        Naming ``sweep.grid.<key>``: an empty axis, a bad range, an axis key that may
        not be swept, or more than :data:`MAX_POINTS` values.
    """
    from bridgesim.config.loader import parse_value

    where = f"sweep.grid.{key}"
    if key.split(".")[0] in _FORBIDDEN_AXES:
        raise ConfigError([ConfigProblem(where, f"{key.split('.')[0]}.* cannot be swept: every point of a sweep is "
                                                "written under one output root (use --out) and is seeded by the sweep")])
    if isinstance(spec, list):
        if not spec:
            raise ConfigError([ConfigProblem(where, "empty list of values")])
        if len(spec) > MAX_POINTS:
            raise ConfigError([ConfigProblem(where, f"{len(spec)} values; a sweep has at most {MAX_POINTS} points")])
        return spec
    if not isinstance(spec, (str, int, float)) or isinstance(spec, bool):
        raise ConfigError([ConfigProblem(where, "give a list, start:stop:num or v1,v2,...")])
    text = str(spec).strip()
    if text.count(":") == 2 and "," not in text and not text.startswith(("[", "{")):
        try:
            a, b, n = text.split(":")
            num = int(n)
            lo, hi = float(a), float(b)
            if num < 1 or not np.isfinite(hi - lo):
                raise ValueError
        except ValueError:
            raise ConfigError([ConfigProblem(where, f"bad range {text!r}; use start:stop:num with finite bounds, "
                                                    "e.g. 0.25:0.40:31")]) from None
        if num > MAX_POINTS:
            raise ConfigError([ConfigProblem(where, f"{num} values; a sweep has at most {MAX_POINTS} points")])
        return [float(x) for x in np.linspace(lo, hi, num)]
    if text.startswith("["):
        vals = parse_value(text, key=where, source="--grid")
        if not isinstance(vals, list):
            raise ConfigError([ConfigProblem(where, f"malformed list {text!r}; use [v1, v2, ...] or v1,v2,...",
                                             source="--grid")])
        return parse_values(key, vals)
    vals = [parse_value(v, key=where, source="--grid") for v in text.split(",") if v.strip()]
    if not vals:
        raise ConfigError([ConfigProblem(where, "no values; use start:stop:num or v1,v2,...")])
    return parse_values(key, vals)


def parse_grid(items: Iterable[str]) -> dict[str, list[Any]]:
    """``--grid key=spec`` options to an ordered axis mapping."""
    grid: dict[str, list[Any]] = {}
    for item in items:
        if "=" not in item:
            raise ConfigError([ConfigProblem(item, "a --grid must look like key.path=0.1:0.5:5 or key.path=1,2,3",
                                             source="--grid")])
        key, spec = item.split("=", 1)
        key = key.strip()
        if not key or any(not part for part in key.split(".")):
            raise ConfigError([ConfigProblem(key, "empty key in --grid; use dotted keys such as load.speed=1,2",
                                             source="--grid")])
        grid[key] = parse_values(key, spec)
    return grid


@dataclass(frozen=True)
class Point:
    """One frozen sweep point."""

    index: int
    values: dict[str, Any]
    config: dict[str, Any]
    directory: str


def expand(base: dict[str, Any], grid: dict[str, list[Any]], *, out: str | None = None,
           lines: dict[str, int] | None = None, source: str | None = None) -> list[Point]:
    """Freeze the cartesian product of ``grid`` over ``base`` into validated points.

    Raises
    ------
    ConfigError
        If any point does not validate (naming the point's values).
    """
    from bridgesim.runner import resolved_config

    keys = list(grid)
    total = int(np.prod([len(grid[k]) for k in keys], dtype=object)) if keys else 1
    if total > MAX_POINTS:
        raise ConfigError([ConfigProblem("sweep.grid", f"the grid has {total} points; a sweep has at most "
                                                       f"{MAX_POINTS}: split it or use coarser axes", source=source)])
    points: list[Point] = []
    for index, combo in enumerate(itertools.product(*(grid[k] for k in keys))):
        data, _ = apply_overrides(base, None)
        data.pop("sweep", None)
        for k, v in zip(keys, combo):
            set_dotted(data, k, v)
        data["seed_spawn_key"] = [*data.get("seed_spawn_key", []), index]
        try:
            exp = validate(data, lines=lines, source=source, override_keys=set(keys))
        except ConfigError as exc:
            where = ", ".join(f"{k}={v}" for k, v in zip(keys, combo))
            raise ConfigError([ConfigProblem(p.key, f"{p.message.replace('[from --set]', '[from the grid]')} "
                                                    f"(sweep point {where})", p.line,
                                             "--grid" if p.source == "--set" else p.source)
                               for p in exc.problems]) from None
        cfg = resolved_config(exp)
        root = out or exp.output.dir
        d = runs.run_directory(root, exp.name, runs.config_hash(cfg))
        points.append(Point(index, dict(zip(keys, combo)), cfg, str(d)))
    return points


@dataclass(frozen=True)
class Plan:
    """A sweep ready to run: its frozen points, its axes and its folder."""

    points: list[Point]
    axes: dict[str, list[Any]]
    directory: Path


def _axes(grid: Mapping[str, Any] | Iterable[str] | None) -> dict[str, list[Any]]:
    """Axes from ``--grid key=spec`` items or from a mapping of key -> values or spec (the Python API's form)."""
    if grid is None:
        return {}
    if isinstance(grid, Mapping):
        out = {}
        for k, v in grid.items():
            if isinstance(v, (tuple, range, np.ndarray)):
                v = np.asarray(v).tolist() if isinstance(v, np.ndarray) else list(v)
            out[str(k)] = parse_values(str(k), v)
        return out
    if isinstance(grid, str):
        return parse_grid([grid])
    return parse_grid(grid)


def plan(data: dict[str, Any], grid: Mapping[str, Any] | Iterable[str] | None = None, *, lines: dict[str, int] | None = None,
         source: str | None = None, out: str | Path | None = None, physics: bool = True) -> Plan:
    """Freeze a sweep: the axes of ``data``'s ``sweep.grid`` block and of ``grid``, every point validated and checked.

    Shared by ``bridgesim sweep`` and :func:`bridgesim.sweep`, which report the same problems.

    Parameters
    ----------
    data : dict
        The config mapping, overrides applied.
    grid : mapping or iterable of str, optional
        ``--grid key=spec`` items, or a mapping of dotted key -> list of values or spec
        (``start:stop:num``, ``v1,v2``); it adds to (and replaces axes of) ``sweep.grid``.
    lines, source : optional
        The config's dotted-key -> line map and its name, for the messages.
    out : str or Path, optional
        Root of the run folders (``--out``); default each point's ``output.dir``.
    physics : bool
        Run the physics check (:func:`bridgesim.runner.physics_problems`) on every point.

    Raises
    ------
    ConfigError
        A malformed ``sweep.grid`` block or grid item, no axes, a point that does not validate,
        or the physics problems of every point (each naming the point's values).
    """
    block = data.get("sweep") or {}
    block_grid = block.get("grid") if isinstance(block, dict) else None
    if block_grid is not None and not isinstance(block_grid, dict):
        raise ConfigError([ConfigProblem("sweep.grid", "must be a mapping of dotted keys to values", source=source)])
    axes = {str(k): parse_values(str(k), v) for k, v in (block_grid or {}).items()}
    axes.update(_axes(grid))
    if not axes:
        raise ConfigError([ConfigProblem("sweep.grid", "no axes; give --grid key=values or a sweep.grid block",
                                         source=source)])
    points = expand(data, axes, out=str(out) if out else None, lines=lines, source=source)
    if physics:
        from bridgesim.runner import physics_problems

        problems = []
        for p in points:  # every point must be runnable before anything runs
            where = ", ".join(f"{k}={v}" for k, v in p.values.items())
            problems += [ConfigProblem(k, f"{m} (sweep point {where})", source=source)
                         for k, m in physics_problems(Experiment.model_validate(p.config))]
        if problems:
            raise ConfigError(problems)
    root = out or Path(points[0].config["output"]["dir"])
    return Plan(points, axes, sweep_directory(root, points[0].config["name"], points, axes))


def run_point(config: dict[str, Any], out: str, force: bool, argv: list[str]) -> dict[str, Any]:
    """Run one point (in a worker): plain data in, plain data out, no open handles."""
    from bridgesim.runner import execute, run_directory

    exp = Experiment.model_validate(config)
    global _IN_POINT
    _IN_POINT = True
    try:
        outcome = execute(exp, out=out, force=force, argv=argv)
    except runs.RunLocked as exc:  # another sweep or run is computing this point now
        return {"directory": str(run_directory(exp, out)), "status": "locked", "wall_time_s": 0.0, "error": str(exc)}
    except runs.OutputUnusable as exc:
        return {"directory": str(run_directory(exp, out)), "status": "failed", "wall_time_s": 0.0, "error": str(exc)}
    finally:
        _IN_POINT = False
    return {"directory": str(outcome.directory), "status": outcome.status, "wall_time_s": outcome.wall_time_s,
            "error": outcome.error, "messages": list(outcome.messages)}


#: True while a worker computes a point (its SIGTERM is then an interrupt that cleans up)
_IN_POINT = False
#: True once a worker's point was interrupted (see :func:`_worker_unraisable`)
_STOPPING = False


def _worker_sigterm(signum: int, frame: object) -> None:
    global _STOPPING
    if _IN_POINT:
        _STOPPING = True
        raise KeyboardInterrupt
    os._exit(130)


def _worker_unraisable(unraisable: Any) -> None:
    """A worker's hook for the exceptions Python cannot raise (in a C callback or a finaliser).

    The interrupt of :func:`_worker_sigterm` can land inside such a callback, numba's compiler
    hooks on a cold cache for one: Python would print its traceback and drop it.  It is sent
    again from a short timer instead, so that it is raised where it can stop the point.  Once the point is
    stopping, the other exceptions of such callbacks are the debris of the compile it cut short (llvmlite's
    "object compilation notification for unknown module"): they are not printed.
    """
    if _STOPPING and issubclass(unraisable.exc_type, KeyboardInterrupt):
        import signal
        import threading

        threading.Timer(0.05, os.kill, (os.getpid(), signal.SIGTERM)).start()
        return
    if _STOPPING:  # the debris of a compile the interrupt cut short (llvmlite: "notification for unknown module")
        return
    sys.__unraisablehook__(unraisable)


def _die_with_parent() -> None:
    """Make this process die when its parent does: ``prctl(PR_SET_PDEATHSIG)`` on Linux, else a watchdog thread."""
    import signal

    parent = os.getppid()
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        if libc.prctl(1, int(signal.SIGKILL), 0, 0, 0) == 0:  # PR_SET_PDEATHSIG = 1
            if os.getppid() != parent:  # the parent died before prctl took effect
                os._exit(1)
            return
    except (OSError, AttributeError):
        pass
    import threading

    def watch() -> None:
        while True:
            time.sleep(0.5)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, daemon=True, name="bridgesim-parent-watch").start()


def _worker_init(numba_threads: int) -> None:
    """Pool worker set-up: die with the sweep process; SIGINT is the parent's, SIGTERM stops the point cleanly.

    A forked worker inherits numba already imported, with the parent's thread count; it is
    lowered here to ``numba_threads`` (a spawned worker reads ``NUMBA_NUM_THREADS`` itself).
    """
    import signal

    _die_with_parent()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _worker_sigterm)
    if hasattr(signal, "SIGXFSZ"):
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    sys.unraisablehook = _worker_unraisable
    if "numba" in sys.modules:
        import numba
        from numba.core import config

        # numba re-reads NUMBA_NUM_THREADS at every compile and refuses a change once its threads run:
        # take the pinned value now, before set_num_threads launches them
        config.reload_config()
        numba.set_num_threads(max(1, min(numba_threads, config.NUMBA_NUM_THREADS)))


#: NUMBA_NUM_THREADS as the user set it (before any sweep of this process wrote its own)
_USER_NUMBA_THREADS = os.environ.get("NUMBA_NUM_THREADS")


def _usable_cores() -> int:
    """Cores this process may run on (its CPU affinity where the OS reports one)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


@contextlib.contextmanager
def _pinned_threads(workers: int) -> Iterator[int]:
    """Workers use one BLAS thread each and share the cores for numba: cores // workers each.

    A smaller ``NUMBA_NUM_THREADS`` set by the user is kept.  Yields the numba threads per worker;
    the variables are put back on exit: left at the workers' value, ``NUMBA_NUM_THREADS`` would make
    numba refuse this process's next compile (it re-reads the variable and cannot resize threads it
    already runs).
    """
    names = ("NUMBA_NUM_THREADS", *THREAD_VARS)
    saved = {k: os.environ.get(k) for k in names}
    for var in THREAD_VARS:
        os.environ[var] = "1"
    n = max(1, _usable_cores() // max(1, workers))
    with contextlib.suppress(ValueError):
        if _USER_NUMBA_THREADS is not None and 1 <= int(_USER_NUMBA_THREADS) < n:
            n = int(_USER_NUMBA_THREADS)
    os.environ["NUMBA_NUM_THREADS"] = str(n)
    try:
        yield n
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _start_method() -> str:
    """``fork`` on Linux while this process has started no numba thread pool, else ``spawn``.

    A forked worker inherits the modules the sweep's validation already imported (config schemas,
    the model's experiments module, numba), which a spawned one imports again: 0.5-0.7 s per worker
    on the project machine.  Forking is safe only before numba launches its threads (its
    ``workqueue`` layer is not fork-safe once running), and only where fork is the platform's
    own model, so anything else spawns.
    """
    if not sys.platform.startswith("linux"):
        return "spawn"
    par = sys.modules.get("numba.np.ufunc.parallel")
    if par is not None and getattr(par, "_is_initialized", True):
        return "spawn"
    return "fork"


@dataclass
class SweepSummary:
    """What a sweep did."""

    directory: Path
    total: int
    done: int
    reused: int
    failed: int
    wall_time_s: float

    @property
    def ok(self) -> bool:
        """True when every point is done or reused."""
        return self.failed == 0


def sweep_directory(root: str | Path, name: str, points: list[Point], grid: dict[str, list[Any]]) -> Path:
    """``<root>/<name>/sweep-<hash8>`` of the grid and its points."""
    digest = runs.config_hash({"grid": {k: [str(v) for v in vs] for k, vs in grid.items()},
                               "points": [p.directory for p in points]})
    return Path(root) / name / f"sweep-{digest}"


def run_sweep(points: list[Point], grid: dict[str, list[Any]], directory: Path, *, executor: str = "local",
              workers: int = 1, scheduler: str | None = None, force: bool = False, retry_failed: bool = True,
              fail_fast: bool = False, argv: list[str] | None = None,
              on_point: Callable[[Point, dict[str, Any]], None] | None = None) -> SweepSummary:
    """Run every point not yet complete, write ``manifest.jsonl`` and ``sweep.h5``.

    The sweep folder is locked for the duration: a second process running the same
    sweep gets :class:`SweepLocked`.  A point that another process is computing is
    recorded with status ``locked``.  On an interrupt (SIGINT, SIGTERM) nothing more
    is scheduled, queued points are cancelled, running workers are stopped (their
    partial files removed), the manifest and ``sweep.h5`` of what finished are
    written, and :class:`KeyboardInterrupt` is re-raised.

    Raises
    ------
    SweepLocked
        If another live process runs this sweep.
    KeyboardInterrupt
        After the manifest of the finished points is written.
    """
    try:
        with runs.locked(directory):
            return _run_sweep(points, grid, directory, executor=executor, workers=workers, scheduler=scheduler,
                              force=force, retry_failed=retry_failed, fail_fast=fail_fast, argv=argv or [],
                              on_point=on_point)
    except SweepLocked:
        raise
    except runs.RunLocked as exc:  # points catch their own locks (run_point): this is the sweep folder's
        raise SweepLocked(f"{exc} (another sweep of the same grid is running)") from None


def _run_sweep(points: list[Point], grid: dict[str, list[Any]], directory: Path, *, executor: str, workers: int,
               scheduler: str | None, force: bool, retry_failed: bool, fail_fast: bool, argv: list[str],
               on_point: Callable[[Point, dict[str, Any]], None] | None) -> SweepSummary:
    t0 = time.perf_counter()
    records: dict[int, dict[str, Any]] = {}
    todo: list[Point] = []
    for p in points:
        d = Path(p.directory)
        if not force and runs.is_complete(d):
            records[p.index] = {"directory": p.directory, "status": "reused", "wall_time_s": 0.0, "error": None}
        elif (d / runs.ERROR).is_file() and not retry_failed and not force:
            records[p.index] = {"directory": p.directory, "status": "failed", "wall_time_s": 0.0,
                                "error": (d / runs.ERROR).read_text(errors="replace").strip()
                                + " (earlier run; use --retry-failed)"}
        else:
            todo.append(p)
    for p in points:
        if p.index in records and on_point:
            on_point(p, records[p.index])
    out_root = str(Path(points[0].directory).parent.parent) if points else "runs"

    def record(p: Point, rec: dict[str, Any]) -> bool:
        records[p.index] = rec
        if on_point:
            on_point(p, rec)
        return rec["status"] == "failed" and fail_fast

    interrupted = False
    try:
        if todo and executor == "local" and workers <= 1:
            for p in todo:
                if record(p, run_point(p.config, out_root, force, argv)):
                    break
        elif todo and executor == "local":
            _run_pool(todo, out_root, force, argv, workers, record)
        elif todo and executor == "dask":
            _run_dask(todo, out_root, force, argv, workers, scheduler, record)
        elif todo:
            raise ValueError(f"unknown executor {executor!r}; use local or dask")
    except KeyboardInterrupt:
        interrupted = True
    with runs.deferred_interrupts() as pending:  # a second Ctrl-C must not lose the manifest
        summary = _finish(points, grid, records, directory, t0, "interrupted" if interrupted else "skipped")
    if interrupted or pending:
        raise KeyboardInterrupt
    return summary


def _finish(points: list[Point], grid: dict[str, list[Any]], records: dict[int, dict[str, Any]], directory: Path,
            t0: float, missing: str) -> SweepSummary:
    manifest = directory / "manifest.jsonl"
    lines = []
    why = "not run (interrupted)" if missing == "interrupted" else "not run (fail-fast)"
    for p in points:
        rec = records.get(p.index, {"directory": p.directory, "status": missing, "wall_time_s": 0.0, "error": why})
        lines.append(json.dumps({"index": p.index, "values": p.values, **rec}, default=str))
    runs.write_text_atomic(manifest, "\n".join(lines) + "\n")
    combine(points, grid, records, directory)
    counts = {s: sum(1 for r in records.values() if r["status"] == s) for s in ("done", "reused")}
    not_ok = len(points) - counts["done"] - counts["reused"]
    return SweepSummary(directory, len(points), counts["done"], counts["reused"], not_ok, time.perf_counter() - t0)


def _clear_after(pids: set[int], todo: list[Point]) -> None:
    """Remove the locks and partial files that killed workers ``pids`` left in the folders of ``todo``."""
    for p in todo:
        d = Path(p.directory)
        try:
            owner = json.loads((d / runs.LOCK).read_text())
        except (OSError, ValueError):
            continue
        if isinstance(owner, dict) and owner.get("pid") in pids:
            (d / runs.PARTIAL).unlink(missing_ok=True)
            (d / runs.LOCK).unlink(missing_ok=True)


def _run_pool(todo: list[Point], out_root: str, force: bool, argv: list[str], workers: int,
              record: Callable[[Point, dict[str, Any]], bool]) -> None:
    """Run points in a process pool (:func:`_start_method`) whose workers die with this process; stop cleanly if interrupted."""
    import multiprocessing as mp
    import signal
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    with _pinned_threads(workers) as threads:
        # a SIGKILLed sweep leaves the resource tracker to clean up; its leak warning is noise, not a problem
        os.environ.setdefault("PYTHONWARNINGS", "ignore::UserWarning:multiprocessing.resource_tracker")
        pool = ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context(_start_method()),
                                   initializer=_worker_init, initargs=(threads,))
        futures = {}
        try:
            futures = {pool.submit(run_point, p.config, out_root, force, argv): p for p in todo}
            stop = False
            while futures and not stop:
                finished, _ = wait(futures, return_when=FIRST_COMPLETED)
                for f in finished:
                    p = futures.pop(f)
                    try:
                        rec = f.result()
                    except Exception as exc:  # noqa: BLE001 - a crashed worker is a failed point
                        rec = {"directory": p.directory, "status": "failed", "wall_time_s": 0.0,
                               "error": f"{type(exc).__name__}: {' '.join(str(exc).split())[:300]}"}
                    stop = record(p, rec) or stop
        except BaseException:
            procs = list((getattr(pool, "_processes", None) or {}).values())
            pool.shutdown(wait=False, cancel_futures=True)
            for proc in procs:  # a running point removes its partial file and lock on SIGTERM
                with contextlib.suppress(OSError, ValueError):
                    os.kill(proc.pid, signal.SIGTERM)
            deadline = time.monotonic() + 3.0  # a worker inside a compiled kernel serves the signal only after it
            killed = set()
            for proc in procs:
                proc.join(max(0.0, deadline - time.monotonic()))
                if proc.is_alive():  # inside a long compiled kernel: it cannot clean up, so clean up after it
                    proc.kill()
                    proc.join(5.0)
                    killed.add(proc.pid)
            if killed:
                _clear_after(killed, todo)
            raise
        pool.shutdown(wait=True, cancel_futures=True)


def _run_dask(todo: list[Point], out_root: str, force: bool, argv: list[str], workers: int, scheduler: str | None,
              record: Callable[[Point, dict[str, Any]], bool]) -> None:
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:  # pragma: no cover - depends on the install
        raise RuntimeError("the dask executor needs the dask extra: pip install 'bridgesim[dask]'") from None
    with contextlib.ExitStack() as stack:  # closed in reverse: the client, the cluster, the pinned thread variables
        if scheduler:
            client = Client(scheduler)
        else:
            stack.enter_context(_pinned_threads(workers))
            cluster = LocalCluster(n_workers=max(1, workers), threads_per_worker=1, processes=True, dashboard_address=None)
            stack.callback(cluster.close)
            client = Client(cluster)
        stack.callback(client.close)
        futures = client.map(run_point, [p.config for p in todo], out=out_root, force=force, argv=argv, pure=False)
        index = {f.key: p for f, p in zip(futures, todo)}
        for f in as_completed(futures):
            p = index[f.key]
            try:
                rec = f.result()
            except Exception as exc:  # noqa: BLE001
                rec = {"directory": p.directory, "status": "failed", "wall_time_s": 0.0, "error": repr(exc)}
            if record(p, rec):
                for g in futures:
                    g.cancel()
                break


def combine(points: list[Point], grid: dict[str, list[Any]], records: dict[int, dict[str, Any]], directory: Path) -> None:
    """Write ``sweep.h5``: each run variable stacked over the swept dimensions (NaN where a point failed)."""
    from bridgesim.io.hdf5 import read_result, write_result
    from bridgesim.result import Result, Variable, coord

    keys = list(grid)
    shape = tuple(len(grid[k]) for k in keys)
    dims = tuple(k.replace(".", "_") for k in keys)
    coords: dict[str, Variable] = {}
    for k, d in zip(keys, dims):
        vals = grid[k]
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
            coords[d] = coord(d, np.asarray(vals), "1", f"swept {k}")
        else:
            coords[d] = coord(d, np.arange(len(vals)), "1", f"swept {k} (index)", labels=", ".join(map(str, vals)))
    from bridgesim.io.hdf5 import StoredRunError

    stored = {}
    for p in points:
        rec = records.get(p.index)
        if rec and rec["status"] in ("done", "reused") and runs.is_complete(Path(p.directory)):
            try:
                stored[p.index] = read_result(Path(p.directory) / runs.RESULT)
            except StoredRunError as exc:  # changed under our feet: the point counts as failed
                rec.update(status="failed", error=str(exc))
    variables: dict[str, Variable] = {}
    status = np.zeros(shape, dtype=np.int8)
    for p in points:
        status[np.unravel_index(p.index, shape)] = 1 if p.index in stored else 0
    variables["point_ok"] = Variable(dims, status, "1", "sweep point completed",
                                     {"flag_values": np.array([0, 1], dtype=np.int8), "flag_meanings": "failed ok"})
    if stored:
        first = next(iter(stored.values()))
        for name, v in first.variables.items():
            if any(d in dims for d in v.dims) or v.data.dtype.kind not in "biuf":
                continue
            if any(name not in s.variables or s.variables[name].data.shape != v.data.shape for s in stored.values()):
                continue
            data = np.full(shape + v.data.shape, np.nan)
            for i, s in stored.items():
                data[np.unravel_index(i, shape)] = s.variables[name].data
            for d in v.dims:
                if d not in coords:
                    coords[d] = first.coords[d]
            variables[name] = Variable(dims + v.dims, data, v.units, v.long_name, dict(v.attrs))
        attrs = {k: first.attrs[k] for k in ("model", "analysis", "solver", "name") if k in first.attrs}
    else:
        attrs = {}
    attrs.update({"sweep_keys": ", ".join(keys), "points": len(points), "kind": "sweep"})
    with runs.partial_file(directory, "sweep.h5") as tmp:
        runs.write_built(tmp, lambda buf: write_result(buf, Result(coords, variables), attrs))


class _CallableModule(types.ModuleType):
    """The module ``bridgesim.sweep``, callable as ``bridgesim.sweep(config, grid, ...)`` (:func:`bridgesim.api.sweep`).

    ``bridgesim.sweep`` is both this module (imported by the command line and the workers) and the
    API's function: importing the module makes it an attribute of ``bridgesim``, so the module
    itself answers the call.
    """

    def __call__(self, config, grid=None, *, workers: int = 1, executor: str = "local", **kwargs):
        """Run a sweep and return its combined dataset: see :func:`bridgesim.api.sweep`."""
        from bridgesim.api import sweep

        return sweep(config, grid, workers=workers, executor=executor, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
