"""Typed results of analyses: named, dimensioned variables with units and long names (neutral: below analyses and io).

An analysis returns a :class:`Result`; the ``io`` layer writes it to a
netCDF4-valid HDF5 file and reads it back, and ``plot`` draws from what it reads.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Variable:
    """A labelled array.

    Attributes
    ----------
    dims
        Dimension names, one per axis of ``data`` (``()`` for a scalar).
    data
        The values.
    units
        UDUNITS string (``"1"`` for dimensionless).
    long_name
        Human-readable name, used to label plots.
    attrs
        Further attributes (str, int, float or numeric arrays only).
    """

    dims: tuple[str, ...]
    data: np.ndarray
    units: str
    long_name: str
    attrs: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        arr = np.asarray(self.data)
        object.__setattr__(self, "data", arr)
        if arr.ndim != len(self.dims):
            raise ValueError(f"variable with dims {self.dims} has data of shape {arr.shape}")


@dataclass(frozen=True)
class Result:
    """What an analysis produced.

    Attributes
    ----------
    coords
        Coordinate variables, keyed by their dimension name (1-D, dims ``(name,)``).
    variables
        Data variables over those dimensions.
    attrs
        Scalar metadata of the analysis (method, formula, counts...).
    messages
        Status messages for the user: what happened and what to do about it.
    """

    coords: dict[str, Variable]
    variables: dict[str, Variable]
    attrs: dict[str, Any] = field(default_factory=dict)
    messages: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        for name, c in self.coords.items():
            if c.dims != (name,):
                raise ValueError(f"coordinate {name!r} must have dims ({name!r},), has {c.dims}")
        for name, v in self.variables.items():
            for d, n in zip(v.dims, v.data.shape):
                if d not in self.coords:
                    raise ValueError(f"variable {name!r} uses dimension {d!r} without a coordinate")
                if self.coords[d].data.shape[0] != n:
                    raise ValueError(f"variable {name!r}: dimension {d!r} has length {n}, "
                                     f"coordinate {self.coords[d].data.shape[0]}")


def coord(name: str, values: np.ndarray, units: str, long_name: str, **attrs: Any) -> Variable:
    """A 1-D coordinate variable for dimension ``name``."""
    return Variable((name,), np.asarray(values), units, long_name, dict(attrs))


def stability_flags() -> dict[str, Any]:
    """CF flag attributes of an int8 branch-stability variable: -1 absent, 0 unstable, 1 stable."""
    return {"flag_values": np.array([-1, 0, 1], dtype=np.int8), "flag_meanings": "absent unstable stable"}


def escape_flags() -> dict[str, Any]:
    """CF flag attributes of an int8 escape variable: 0 bounded, 1 escaped beyond the saddle."""
    return {"flag_values": np.array([0, 1], dtype=np.int8), "flag_meanings": "bounded escaped"}
