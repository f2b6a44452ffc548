"""Write and read results as netCDF4-valid HDF5 (through h5netcdf).

Layout of ``run.h5``: one coordinate variable per dimension, data variables over
named dimensions, each with ``units`` and ``long_name``; root attributes carry
the provenance, the resolved config (``config_yaml``) and the derived
parameters.  ``xarray.open_dataset(path, engine="h5netcdf")`` opens it with the
real dimension names.  Writers always go through :func:`atomic_path`-style
temporary files: see :mod:`bridgesim.io.runs`.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from bridgesim.result import Result, Variable


def _attr(value: Any) -> Any:
    """Coerce an attribute to a netCDF-valid type (str, int, float or numeric array)."""
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, (int, float, str, np.integer, np.floating)):
        return value
    if value is None:
        return ""
    if isinstance(value, (list, tuple, np.ndarray)):
        arr = np.asarray(value)
        if arr.dtype.kind in "biuf":
            return arr.astype(float) if arr.dtype.kind == "b" else arr
        return ", ".join(str(v) for v in value)
    return str(value)


def write_result(path: str | Path, result: Result, attrs: dict[str, Any]) -> None:
    """Write ``result`` with root ``attrs`` to ``path`` (overwrites ``path``).

    Callers write to a temporary path and rename it (see :mod:`bridgesim.io.runs`).
    """
    import h5netcdf

    with h5netcdf.File(path, "w") as f:
        f.dimensions = {name: c.data.shape[0] for name, c in result.coords.items()}
        for name, v in [*result.coords.items(), *result.variables.items()]:
            data = v.data
            if data.dtype.kind == "b":
                data = data.astype(np.int8)
            var = f.create_variable(name, v.dims, data.dtype, data=data)
            var.attrs["units"] = v.units
            var.attrs["long_name"] = v.long_name
            for k, a in v.attrs.items():
                var.attrs[k] = _attr(a)
        for k, a in {**attrs, **result.attrs}.items():
            f.attrs[k] = _attr(a)
        if result.messages:
            f.attrs["messages"] = "\n".join(result.messages)


@dataclass(frozen=True)
class StoredRun:
    """A run read back from disk: root attributes, coordinates and variables."""

    path: Path
    attrs: dict[str, Any]
    coords: dict[str, Variable] = field(default_factory=dict)
    variables: dict[str, Variable] = field(default_factory=dict)

    def __getitem__(self, name: str) -> Variable:
        return self.variables[name] if name in self.variables else self.coords[name]


def _text(value: str) -> str:
    """A printable str: undecodable bytes (surrogate escapes of a damaged attribute) become U+FFFD."""
    try:
        value.encode("utf-8")
        return value
    except UnicodeEncodeError:
        return value.encode("utf-8", "surrogatepass").decode("utf-8", "replace")


def _py(value: Any) -> Any:
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, str):
        return _text(value)
    if isinstance(value, np.ndarray) and value.ndim == 0:
        return value.item()
    if isinstance(value, np.generic):
        return value.item()
    return value


#: root attributes of which a bridgesim file has at least one
_MARKERS = frozenset({"analysis", "kind", "model", "config_yaml", "bridgesim_version"})


class StoredRunError(ValueError):
    """A file that is not a readable bridgesim result; ``reason`` says why, the message names the path too."""

    def __init__(self, path: Path, reason: str):
        self.path, self.reason = path, reason
        super().__init__(f"{path}: {reason}")


@contextlib.contextmanager
def _quiet_finalisers() -> Iterator[None]:
    """Silence finalisers of objects a damaged file left half-built.

    h5netcdf's ``File`` whose constructor fails on a bit-flipped header prints an
    "Exception ignored in ... close" traceback when collected; the error itself is
    reported by :func:`read_result`, which collects them inside this block.
    """
    import sys

    previous = sys.unraisablehook
    sys.unraisablehook = lambda unraisable: None
    try:
        yield
    finally:
        sys.unraisablehook = previous


def read_result(path: str | Path, *, foreign_ok: bool = True) -> StoredRun:
    """Read a file written by :func:`write_result` (or a sweep file), checking what its layout needs.

    Parameters
    ----------
    path : str or Path
        The file.
    foreign_ok : bool
        Accept a file without any bridgesim root attribute (``show``, ``plot`` and
        the reuse check pass False).

    Raises
    ------
    StoredRunError
        If the file does not open as HDF5, was not written by bridgesim (with ``foreign_ok=False``: no
        root attribute of :data:`_MARKERS`), has a dimension without a coordinate,
        or has unreadable metadata or data (a truncated or bit-flipped file).
    """
    import gc

    import h5netcdf

    p = Path(path)
    coords: dict[str, Variable] = {}
    variables: dict[str, Variable] = {}
    error: StoredRunError | None = None
    with _quiet_finalisers():  # the error is raised outside, once the half-built objects are collected
        try:
            with h5netcdf.File(p, "r") as f:
                attrs = {k: _py(v) for k, v in f.attrs.items()}
                if not foreign_ok and not _MARKERS & set(attrs):
                    raise StoredRunError(p, "not a bridgesim result (none of the attributes "
                                            f"{', '.join(sorted(_MARKERS))}); give a run.h5 or sweep.h5 written by "
                                            "bridgesim")
                dims = set(f.dimensions)
                for name, var in f.variables.items():
                    vattrs = {k: _py(a) for k, a in var.attrs.items() if k not in ("units", "long_name")}
                    v = Variable(tuple(var.dimensions), np.asarray(var[...]), str(_py(var.attrs.get("units", "1"))),
                                 str(_py(var.attrs.get("long_name", name))), vattrs)
                    (coords if v.dims == (name,) else variables)[name] = v
        except StoredRunError as exc:
            error = StoredRunError(exc.path, exc.reason)
        except Exception as exc:  # noqa: BLE001 - h5py/h5netcdf raise many types on damaged files
            reason = " ".join(str(exc).split())[:200] or type(exc).__name__
            error = StoredRunError(p, f"not a readable bridgesim result ({type(exc).__name__}: {reason}); "
                                      "the file is truncated, damaged or of another format")
        if error is not None:  # only a failed read leaves half-built objects (a collect per read cost 2x on sweeps)
            gc.collect()
    if error is not None:
        raise error
    missing = sorted(d for d in dims if d not in coords)
    if missing:
        raise StoredRunError(p, f"dimension(s) {', '.join(missing)} have no coordinate variable; the file is "
                                "incomplete or was not written by bridgesim")
    return StoredRun(p, attrs, coords, variables)


def from_dataset(ds: Any, path: str | Path | None = None) -> StoredRun:
    """A :class:`StoredRun` of an ``xarray.Dataset`` holding a run (as :func:`bridgesim.open_run` gives it).

    Variables whose only dimension is their own name are coordinates, as in :func:`read_result`;
    ``units`` and ``long_name`` come from each variable's attributes.  Values are loaded.

    Parameters
    ----------
    ds : xarray.Dataset
        The run (xarray is not imported here: any object with ``attrs`` and ``variables`` works).
    path : str or Path, optional
        The file it stands for (labels use its folder name); default ``<attrs["run_dir"]>/run.h5``
        (``sweep.h5`` for a sweep), else ``dataset/run.h5``.
    """
    attrs = {k: _py(v) for k, v in ds.attrs.items()}
    if path is None:
        name = "sweep.h5" if attrs.get("kind") == "sweep" else "run.h5"
        path = Path(str(attrs.get("run_dir") or "dataset")) / name
    coords: dict[str, Variable] = {}
    variables: dict[str, Variable] = {}
    for name, var in ds.variables.items():
        vattrs = {k: _py(a) for k, a in var.attrs.items() if k not in ("units", "long_name")}
        v = Variable(tuple(str(d) for d in var.dims), np.asarray(var.values), str(_py(var.attrs.get("units", "1"))),
                     str(_py(var.attrs.get("long_name", name))), vattrs)
        (coords if v.dims == (str(name),) else variables)[str(name)] = v
    return StoredRun(Path(path), attrs, coords, variables)
