"""The Python API: the runs of ``bridgesim run`` as xarray datasets, for notebooks and scripts.

::

    import bridgesim

    ds = bridgesim.run("configs/railway_hslm.yaml", overrides={"load.trains": ["HSLM-A3"]})
    fig = bridgesim.plot(ds)                        # the figure of ``bridgesim plot``
    ds = bridgesim.open_run(ds.attrs["run_dir"])    # any complete run or sweep folder, lazily

Every call goes through the command line's own code paths: the config reader and
validation (:mod:`bridgesim.config.loader`), the physics check
(:func:`bridgesim.runner.physics_problems`), the run folder, lock, reuse and provenance
of :func:`bridgesim.runner.execute`, the sweep plan and executors of
:mod:`bridgesim.sweep`, and the plotters of :mod:`bridgesim.plot`.  The same config and
overrides give the same run folder as ``bridgesim run``.  Bad input raises
:class:`ConfigError` (the problems the CLI prints, as ``(dotted key, message)`` pairs);
a run that fails raises :class:`RunError` (with its log).  Nothing heavy is imported with
this module: numba loads when a model runs, matplotlib when a figure is drawn.
"""

from __future__ import annotations

import os
import sys
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple, Union

if TYPE_CHECKING:
    import matplotlib.figure
    import xarray

    from bridgesim.config import Experiment
    from bridgesim.config.loader import ConfigProblem
    from bridgesim.experiments import Parameter
    from bridgesim.io.hdf5 import StoredRun

#: a config: a YAML file (path), YAML text, or a mapping of sections
Config = Union[str, os.PathLike, Mapping[str, Any]]
#: overrides: a mapping of dotted keys to values, or ``key.path=value`` strings as given to ``--set``
Overrides = Union[Mapping[str, Any], Sequence[str], None]


class _DefaultOut(str):
    """The default ``out``: ``"runs"``, the schema default of ``output.dir``, which a config's ``output.dir`` overrides."""

    __slots__ = ()


#: default of ``out``: the config's ``output.dir`` (itself ``"runs"`` by default), as ``bridgesim run`` without --out
RUNS = _DefaultOut("runs")


class Problem(NamedTuple):
    """One problem of a config: the dotted key (empty for the document as a whole) and the message."""

    key: str
    message: str


class ConfigError(ValueError):
    """Bad input: the config, its overrides or the grid cannot run; nothing was computed.

    Attributes
    ----------
    problems : list of Problem
        ``(dotted key, message)`` pairs, one per problem, as ``bridgesim run`` prints them.
    details : list of bridgesim.config.ConfigProblem
        The same with the source (file name, ``--set``) and the YAML line where known.

    The message is the CLI's lines (``source:line: key: message``), one per problem.
    """

    def __init__(self, details: Sequence[ConfigProblem]):
        self.details = list(details)
        self.problems = [Problem(p.key, p.message) for p in self.details]
        super().__init__("\n".join(str(p) for p in self.details))


class RunError(RuntimeError):
    """A run (or sweep points) failed, or another process holds its folder.

    Attributes
    ----------
    log : Path
        The run's ``log.txt`` (with the traceback); for a sweep, the log of its first failed
        point, else its ``manifest.jsonl``.
    run_dir : Path
        The run folder (a sweep's folder for a sweep, whose ``sweep.h5`` holds the points that finished).
    error : str
        The one-line cause.
    """

    def __init__(self, message: str, *, log: str | Path, run_dir: str | Path, error: str | None = None):
        self.log = Path(log)
        self.run_dir = Path(run_dir)
        self.error = error or message
        super().__init__(message)


def _plain(value: Any) -> Any:
    """Plain data of a Python config: numpy scalars and arrays to numbers and lists, tuples to lists, paths to str."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if type(value).__module__ == "numpy":
        return _plain(value.tolist())  # an ndarray to lists, a scalar to its Python number
    return value


def _is_yaml_text(text: str) -> bool:
    """A ``str`` config is YAML text when it has a line break or opens a flow mapping; otherwise a file name."""
    return "\n" in text or text.lstrip().startswith("{")


def _read(config: Config) -> tuple[dict[str, Any], dict[str, int], str | None]:
    """The config mapping, its dotted-key -> line map and its source name for the messages."""
    from bridgesim.config import loader

    try:
        if isinstance(config, Mapping):
            return _plain(config), {}, None
        if isinstance(config, str) and _is_yaml_text(config):
            data, lines = loader.read_yaml_text(config, source="<string>")
            return data, lines, "<string>"
        if isinstance(config, (str, os.PathLike)):
            data, lines = loader.read_yaml(config)
            return data, lines, str(config)
    except loader.ConfigError as exc:
        raise ConfigError(exc.problems) from None
    raise TypeError(f"config must be a path, a YAML string or a dict of sections, not {type(config).__name__}")


def _overrides(overrides: Overrides) -> Mapping[str, Any] | list[str] | None:
    if overrides is None:
        return None
    if isinstance(overrides, Mapping):
        return {str(k): _plain(v) for k, v in overrides.items()}
    if isinstance(overrides, str):
        return [overrides]
    return [str(item) for item in overrides]


def _experiment(config: Config, overrides: Overrides, *, physics: bool = True
                ) -> tuple[Experiment, dict[str, Any], str | None]:
    """The validated experiment (and its mapping and source), as ``bridgesim run`` loads it."""
    from bridgesim.config import loader

    data, lines, source = _read(config)
    try:
        data, keys = loader.apply_overrides(data, _overrides(overrides))
        exp = loader.validate(data, lines=lines, source=source, override_keys=keys)
    except loader.ConfigError as exc:
        raise ConfigError(exc.problems) from None
    if physics:
        _check_physics(exp, source)
    return exp, data, source


def _check_physics(exp: Experiment, source: str | None) -> None:
    from bridgesim.config.loader import ConfigProblem
    from bridgesim.runner import physics_problems

    problems = physics_problems(exp)
    if problems:
        raise ConfigError([ConfigProblem(k, m, source=source) for k, m in problems])


def _root(out: str | os.PathLike | None) -> str | Path | None:
    """``--out`` of the command line: None (each config's ``output.dir``) for the default."""
    if out is None or out is RUNS:
        return None
    return Path(out)


def _unusable(exc: OSError, root: str | Path | None) -> ConfigError:
    from bridgesim.config.loader import ConfigProblem

    return ConfigError([ConfigProblem("output.dir" if root is None else "out", str(exc))])


def run(config: Config, *, overrides: Overrides = None, out: str | os.PathLike | None = RUNS, force: bool = False,
        progress: bool | Callable = True) -> xarray.Dataset:
    """Run one experiment as ``bridgesim run`` does and return its result.

    Same validation, physics check, run folder (``<out>/<name>/<hash8>/``), lock, reuse of a
    complete run with the same hash, provenance and ``log.txt``: the same config and
    overrides give the folder ``bridgesim run`` prints, and a second call computes nothing.

    Parameters
    ----------
    config : str, path or dict
        A YAML file, YAML text (a ``str`` with a line break, or a flow mapping ``{...}``), or a
        mapping of sections as a YAML file holds them (numpy values are accepted).
    overrides : dict, optional
        Dotted keys to values, as ``--set`` (``{"load.speed": 30.0, "load.lanes.0.speed_noise": 5}``);
        a ``str`` value is read as YAML, as on the command line (``"[HSLM-A3]"`` is a list).
        A list of ``"key=value"`` strings is taken too.
    out : str or path, default "runs"
        Root of the run folders, as ``--out``.  Left at its default, the config's
        ``output.dir`` decides (itself ``"runs"`` when the config does not set it), as
        ``bridgesim run`` without ``--out`` does; relative paths are relative to the current folder.
    force : bool
        Recompute even if a complete run with the same hash exists.
    progress : bool or callable
        True: a rich bar on a terminal, an HTML bar in Jupyter (nothing when stderr is not a terminal);
        False: nothing; or a factory of a context manager yielding ``update(done, total, what)``.

    Returns
    -------
    xarray.Dataset
        The stored ``run.h5``, opened lazily (:func:`open_run`); ``attrs["run_dir"]`` is the run
        folder (the line ``bridgesim run`` prints), ``attrs["run_status"]`` ``"done"`` or
        ``"reused"``; the run's notes (the CLI's ``note:`` lines) are in ``attrs["messages"]``.

    Raises
    ------
    ConfigError
        Bad input (unknown key, wrong type, a physics problem, an unusable output root).
    RunError
        The run failed (``log`` is its ``log.txt``), or another process is writing its folder.
    """
    exp, _, source = _experiment(config, overrides, physics=False)
    from bridgesim.io import runs
    from bridgesim.progress import choose
    from bridgesim.runner import execute, run_directory

    root = _root(out)
    directory = run_directory(exp, root)
    status = "reused"
    if force or not runs.is_complete(directory):  # a complete run was checked before: no model is imported
        _check_physics(exp, source)
        try:
            with choose(progress) as update:
                outcome = execute(exp, out=root, force=force, argv=list(sys.argv), progress=update, checked=True)
        except runs.OutputUnusable as exc:
            raise _unusable(exc, root) from None
        except runs.RunLocked as exc:
            raise RunError(str(exc), log=directory / runs.LOG, run_dir=directory) from None
        if outcome.status == "failed":
            log = outcome.directory / runs.LOG
            raise RunError(f"the run failed: {outcome.error} (details in {log})", log=log,
                           run_dir=outcome.directory, error=outcome.error)
        directory, status = outcome.directory, outcome.status
    ds = open_run(directory)
    ds.attrs["run_status"] = status
    return ds


def _result_file(path: str | os.PathLike) -> Path:
    """The ``run.h5`` or ``sweep.h5`` of a run folder, a sweep folder or a file, as ``bridgesim show`` finds it."""
    p = Path(path)
    if p.is_dir():
        p = next((c for c in (p / "run.h5", p / "sweep.h5") if c.is_file()), p / "run.h5")
    if not p.is_file():
        raise FileNotFoundError(f"{path}: no run.h5 or sweep.h5 here; give a run directory, a sweep directory "
                                "or an .h5 file")
    return p


def _warn_if_unverified(file: Path) -> None:
    """The CLI's warning for a ``run.h5`` that fails its checksum or holds another run."""
    from bridgesim.io import runs

    if file.name == runs.RESULT and file.with_name(file.name + ".sha256").is_file():
        why = runs.problem(file.parent)
        if why is not None:
            warnings.warn(f"{file}: {why}", stacklevel=3)


def open_run(path: str | os.PathLike) -> xarray.Dataset:
    """Open a stored run (or sweep) lazily, as ``xarray.open_dataset(..., engine="h5netcdf")`` does.

    Parameters
    ----------
    path : str or path
        A run folder (``run.h5``), a sweep folder (``sweep.h5``) or one of those files.

    Returns
    -------
    xarray.Dataset
        Variables with their dimension names and CF attributes (``units`` as UDUNITS strings,
        ``long_name``; times are not decoded), values read on access; the root attributes hold
        the provenance, ``config_yaml`` and ``messages``; ``attrs["run_dir"]`` is the folder.
        A ``run.h5`` that fails its checksum gives a warning, as ``bridgesim show`` does.  The file
        stays open for reading while the dataset is used: ``ds.load()`` reads it all, ``ds.close()``
        (or ``with bridgesim.open_run(path) as ds:``) releases it.

    Raises
    ------
    FileNotFoundError
        No ``run.h5`` or ``sweep.h5`` at ``path``.
    bridgesim.io.hdf5.StoredRunError
        (a ``ValueError``) The file is not a readable bridgesim result.
    """
    import xarray as xr

    from bridgesim.io.hdf5 import _MARKERS, StoredRunError

    file = _result_file(path)
    _warn_if_unverified(file)
    try:
        ds = xr.open_dataset(file, engine="h5netcdf", decode_times=False, decode_timedelta=False)
    except Exception as exc:  # noqa: BLE001 - h5py/h5netcdf raise many types on damaged files
        reason = " ".join(str(exc).split())[:200] or type(exc).__name__
        raise StoredRunError(file, f"not a readable bridgesim result ({type(exc).__name__}: {reason}); "
                                   "the file is truncated, damaged or of another format") from None
    if not _MARKERS & set(ds.attrs):
        ds.close()
        raise StoredRunError(file, f"not a bridgesim result (none of the attributes {', '.join(sorted(_MARKERS))})")
    ds.attrs["run_dir"] = str(file.parent)
    return ds


@dataclass(frozen=True)
class Validation:
    """What ``bridgesim validate`` prints: the resolved config, the derived parameters, the run folder.

    Attributes
    ----------
    config : dict
        The resolved config (defaults filled in; an ignored ``solver`` left out), as ``config.yaml`` stores it.
    parameters : dict of str to Parameter
        Every derived parameter: ``value``, ``units`` (UDUNITS) and ``long_name``.
    run_dir : Path
        The folder a run of this config would use.
    notes : tuple of str
        Notes ``validate`` prints (an ignored ``solver:`` section).
    yaml : str
        The resolved config as YAML text.
    experiment : Experiment
        The validated pydantic model.
    """

    config: dict[str, Any]
    parameters: dict[str, Parameter]
    run_dir: Path
    notes: tuple[str, ...] = ()
    yaml: str = field(default="", repr=False)
    experiment: Experiment | None = field(default=None, repr=False)


def validate(config: Config, overrides: Overrides = None, *, out: str | os.PathLike | None = RUNS) -> Validation:
    """Validate a config as ``bridgesim validate`` does: resolved config, derived parameters, run folder.

    Nothing runs and nothing is written.

    Parameters
    ----------
    config, overrides, out
        As for :func:`run`.

    Returns
    -------
    Validation

    Raises
    ------
    ConfigError
        The problems ``bridgesim validate`` prints (physics problems included).
    """
    from bridgesim.config import to_yaml
    from bridgesim.experiments import derived_parameters
    from bridgesim.runner import ignored_solver_note, resolved_config, run_directory

    exp, data, _ = _experiment(config, overrides)
    note = ignored_solver_note(exp, data)
    return Validation(config=resolved_config(exp), parameters=dict(derived_parameters(exp)),
                      run_dir=run_directory(exp, _root(out)), notes=(note,) if note else (), yaml=to_yaml(exp),
                      experiment=exp)


def sweep(config: Config, grid: Mapping[str, Any] | Sequence[str] | None = None, *, workers: int = 1,
          executor: str = "local", overrides: Overrides = None, out: str | os.PathLike | None = RUNS,
          scheduler: str | None = None, force: bool = False, retry_failed: bool = True, fail_fast: bool = False,
          progress: bool | Callable = True) -> xarray.Dataset:
    """Run a sweep as ``bridgesim sweep`` does and return the combined dataset (``sweep.h5``).

    Every point is an ordinary run folder: complete points are reused, so a second call (or
    one after an interrupt) computes only what is missing; failed points are retried unless
    ``retry_failed=False``.  Every point is validated and checked before anything runs.

    Parameters
    ----------
    config, overrides, out
        As for :func:`run`; the config's ``sweep.grid`` block is used too.
    grid : dict or list of str, optional
        Axes: dotted key -> list of values (or a numpy array, or a spec ``"start:stop:num"`` /
        ``"v1,v2"``), or ``"key=spec"`` strings as given to ``--grid``.
    workers : int
        Parallel workers (processes).  Workers are forked on Linux while no numba thread pool runs in
        this process, spawned otherwise: a spawned worker imports the calling script again, so a script
        calls this under ``if __name__ == "__main__":`` (notebooks need nothing).
    executor : {"local", "dask"}
        A local process pool, or dask (``scheduler``: the address of an existing scheduler).
    scheduler : str, optional
        Address of a dask scheduler.
    force, retry_failed, fail_fast : bool
        As ``--force``, ``--retry-failed/--skip-failed`` and ``--fail-fast``.
    progress : bool or callable
        As for :func:`run`; counts points.

    Returns
    -------
    xarray.Dataset
        ``sweep.h5``, lazily: each run variable over the swept dimensions (dotted keys with ``_``),
        ``point_ok``; ``attrs["run_dir"]`` is the sweep folder, whose ``manifest.jsonl`` lists the points.

    Raises
    ------
    ConfigError
        Bad input (any point), an unknown executor, dask missing.
    RunError
        A point failed or was not run; the points that finished are in the sweep folder's ``sweep.h5``.
    """
    import importlib.util

    from bridgesim.config import loader
    from bridgesim.config.loader import ConfigProblem
    from bridgesim.io import runs
    from bridgesim.progress import choose
    from bridgesim.sweep import SweepLocked, plan, run_sweep

    if executor not in ("local", "dask"):
        raise ConfigError([ConfigProblem("executor", f"unknown executor {executor!r}; use local or dask")])
    if executor == "dask" and importlib.util.find_spec("distributed") is None:
        raise ConfigError([ConfigProblem("executor", "dask is not installed; install it with pip install "
                                                     "'bridgesim[dask]' or use executor='local'")])
    data, lines, source = _read(config)
    root = _root(out)
    try:
        data, _ = loader.apply_overrides(data, _overrides(overrides))
        axes = _plain(grid) if isinstance(grid, Mapping) else ([grid] if isinstance(grid, str) else list(grid or []))
        swept = plan(data, axes, lines=lines, source=source, out=root)
    except loader.ConfigError as exc:
        raise ConfigError(exc.problems) from None
    failures: list[tuple[Any, dict[str, Any]]] = []
    with choose(progress) as update:
        seen = 0

        def on_point(p, rec: dict[str, Any]) -> None:
            nonlocal seen
            seen += 1
            if rec["status"] not in ("done", "reused"):
                failures.append((p, rec))
            update(seen, len(swept.points), f"{rec['status']} " + ", ".join(f"{k}={v}" for k, v in p.values.items()))

        try:
            summary = run_sweep(swept.points, swept.axes, swept.directory, executor=executor, workers=workers,
                                scheduler=scheduler, force=force, retry_failed=retry_failed, fail_fast=fail_fast,
                                argv=list(sys.argv), on_point=on_point)
        except SweepLocked as exc:
            raise RunError(str(exc), log=swept.directory / "manifest.jsonl", run_dir=swept.directory) from None
        except runs.OutputUnusable as exc:
            raise _unusable(exc, root) from None
    if not summary.ok:
        msg = (f"sweep: {summary.total} points, {summary.done} computed, {summary.reused} reused, {summary.failed} "
               f"failed; the others are in {summary.directory / 'sweep.h5'}")
        log = summary.directory / "manifest.jsonl"
        error = None
        if failures:
            p, rec = failures[0]
            error = rec.get("error") or rec["status"]
            if (Path(rec["directory"]) / runs.LOG).is_file():  # a crashed worker may have left none
                log = Path(rec["directory"]) / runs.LOG
            msg += f"; first: {', '.join(f'{k}={v}' for k, v in p.values.items())}: {error} (details in {log})"
        raise RunError(msg, log=log, run_dir=summary.directory, error=error)
    return open_run(summary.directory)


def _stored(item: Any) -> StoredRun:
    """A run to draw: a dataset (converted, values loaded), a :class:`StoredRun`, or a folder or file (read)."""
    from bridgesim.io.hdf5 import StoredRun, from_dataset, read_result

    if isinstance(item, StoredRun):
        return item
    if hasattr(item, "variables") and hasattr(item, "attrs") and not isinstance(item, (str, os.PathLike)):
        return from_dataset(item)
    file = _result_file(item)
    _warn_if_unverified(file)
    return read_result(file, foreign_ok=False)


def plot(ds_or_path: Any, ax: Any = None, *, title: str | None = None) -> matplotlib.figure.Figure:
    """The figure ``bridgesim plot`` draws of a run, returned (a notebook shows it inline).

    Parameters
    ----------
    ds_or_path : xarray.Dataset, str or path, or a list of them
        A run or sweep as :func:`run` / :func:`open_run` return it, or a run folder, sweep folder or
        ``.h5`` file (read as ``bridgesim plot`` reads it); several runs of one layout are overlaid.
    ax : matplotlib.axes.Axes, optional
        Draw into this Axes (a layout of several panels fills its area) instead of a new figure.
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Made with pyplot in the current backend (with the Jupyter inline backend it is closed in
        pyplot, so that the notebook shows it once, as the cell's value); save it with
        ``fig.savefig(path, **bridgesim.plot.SAVE_OPTIONS)`` for the file ``bridgesim plot`` writes.

    Raises
    ------
    bridgesim.plot.PlotError
        (a ``ValueError``) Runs of different layouts, or a run without a variable its plot needs.
    FileNotFoundError
        A path without a ``run.h5`` or ``sweep.h5``.
    """
    from bridgesim.plot import figure

    items = list(ds_or_path) if isinstance(ds_or_path, (list, tuple)) else [ds_or_path]
    fig = figure([_stored(x) for x in items], title=title, ax=ax)
    if ax is None:
        import matplotlib

        if "inline" in str(matplotlib.get_backend()).lower():
            import matplotlib.pyplot as plt

            plt.close(fig)
    return fig
