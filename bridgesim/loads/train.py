r"""Trains as axle lists of moving constant forces: the HSLM-A universal trains (EN 1991-2 Annex E) and real trains.

EN 1991-2 6.4.6.1.1 models the train for the dynamic analysis of a bridge as
constant point forces moving at the train speed (no vehicle-bridge interaction).
HSLM-A (EN 1991-2 E.1, Figure 6.12, Table E.1) builds each of its ten trains
from a power car (axles at 0, 3, 14 and 17 m), an end coach (bogie at
20.525 m and 20.525 m + d), N intermediate coaches of length D on shared bogies
of axle spacing d (bogie centres at D + 18.7625 m + kD, k = 0..N), and the
mirror image of the end coach and the power car.  Every axle carries P; there
are 2N + 14 axles and the first-to-last axle length is (N + 2) D + 37.525 m.

A real train is an axle list ``[[x_m, P_N], ...]`` (inline or a two-column CSV
file), x measured from the first axle.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bridgesim.io.tables import Column, TableSpec, read_table


@dataclass(frozen=True)
class Train:
    """A train of moving constant axle forces.

    Attributes
    ----------
    name
        Train name (e.g. ``"HSLM-A1"``).
    positions : ndarray, shape (n_axles,)
        Axle positions behind the first axle [m], non-decreasing, ``positions[0] == 0``.
    loads : ndarray, shape (n_axles,)
        Axle forces [N], positive downwards.
    coach_length
        Regular coach length D [m] (HSLM), or ``None`` for a real train; it sets the resonance speeds f D / i.
    source
        Where the axle list comes from (standard clause, or file).
    """

    name: str
    positions: np.ndarray
    loads: np.ndarray
    coach_length: float | None = None
    source: str = ""

    @property
    def n_axles(self) -> int:
        """Number of axles."""
        return int(self.positions.size)

    @property
    def length(self) -> float:
        """First-to-last axle length [m]."""
        return float(self.positions[-1] - self.positions[0])


#: EN 1991-2 Table E.1: name -> (N intermediate coaches, coach length D [m], bogie axle spacing d [m], axle load P [kN])
HSLM_A: dict[str, tuple[int, float, float, float]] = {
    "HSLM-A1": (18, 18.0, 2.0, 170.0),
    "HSLM-A2": (17, 19.0, 3.5, 200.0),
    "HSLM-A3": (16, 20.0, 2.0, 180.0),
    "HSLM-A4": (15, 21.0, 3.0, 190.0),
    "HSLM-A5": (14, 22.0, 2.0, 170.0),
    "HSLM-A6": (13, 23.0, 2.0, 180.0),
    "HSLM-A7": (13, 24.0, 2.0, 190.0),
    "HSLM-A8": (12, 25.0, 2.5, 190.0),
    "HSLM-A9": (11, 26.0, 2.0, 210.0),
    "HSLM-A10": (11, 27.0, 2.0, 210.0),
}
HSLM_NAMES: tuple[str, ...] = tuple(HSLM_A)


def hslm_a(name: str) -> Train:
    """One HSLM-A universal train, EN 1991-2 Annex E, Table E.1 and Figure 6.12.

    Parameters
    ----------
    name
        ``"HSLM-A1"`` .. ``"HSLM-A10"``.

    Returns
    -------
    Train
        2N + 14 axles of P each, first-to-last length (N + 2) D + 37.525 m.
    """
    N, D, d, P = HSLM_A[name]
    front = [0.0, 3.0, 14.0, 17.0, 20.525, 20.525 + d]
    centres = D + 18.7625 + D * np.arange(N + 1)
    shared = np.column_stack([centres - d / 2, centres + d / 2]).ravel()
    total = (N + 2) * D + 37.525
    x = np.concatenate([front, shared, total - np.array(front[::-1])])
    return Train(name, x, np.full(x.size, P * 1e3), coach_length=D, source="EN 1991-2 Annex E, Table E.1 (HSLM-A)")


def expand_names(names: list[str]) -> list[str]:
    """Canonical names of the built-in trains: ``"HSLM-A"`` expands to the ten; keep order, drop repeats.

    Names match whatever their case (``"hslm-a1"`` is ``"HSLM-A1"``, ``"hslm-a"`` the ten trains) and
    surrounding blanks; the canonical spelling of Table E.1 is returned.

    Raises
    ------
    KeyError
        With the unknown name.
    """
    canonical = {n.upper(): n for n in HSLM_NAMES}
    out: list[str] = []
    for n in names:
        key = str(n).strip().upper()
        if key == "HSLM-A":
            group = list(HSLM_NAMES)
        elif key in canonical:
            group = [canonical[key]]
        else:
            raise KeyError(n)
        for g in group:
            if g not in out:
                out.append(g)
    return out


def check_axle_loads(loads) -> None:
    """Refuse axle loads that are no train: each finite and >= 0 [N], and at least one positive.

    Uplift is not a train, and a train of zero loads has no static deflection, so no phi'_dyn.

    Raises
    ------
    ValueError
        Naming the first bad axle (1-based) and its value.
    """
    p = np.asarray(loads, dtype=float).ravel()
    for i, P in enumerate(p):
        if not np.isfinite(P):
            raise ValueError(f"axle {i + 1} of {p.size} has the load {P}: every axle load must be a finite number [N]")
        if P < 0:
            raise ValueError(f"axle {i + 1} of {p.size} has the load {P:g} N: axle loads act downwards and must be >= 0 "
                             "(uplift is not a train)")
    if p.size and not np.any(p > 0):
        raise ValueError(f"all {p.size} axle loads are 0 N: a train needs at least one positive axle load")


def custom_train(name: str, axles: list[tuple[float, float]] | np.ndarray, source: str = "inline axle list") -> Train:
    """A real train from its axle list.

    Parameters
    ----------
    name
        Train name.
    axles
        ``[[x_m, P_N], ...]``, shape ``(n_axles, 2)``: position behind the first axle [m] and axle force [N].
    source
        Provenance text.

    Raises
    ------
    ValueError
        If the list is empty, not (n, 2), positions are not finite or decrease, or the loads fail
        :func:`check_axle_loads` (not finite, negative, or all zero).
    """
    a = np.asarray(axles, dtype=float)
    if a.ndim != 2 or a.shape[1] != 2 or a.shape[0] < 1:
        raise ValueError("the axle list must be [[x_m, P_N], ...] with at least one axle")
    if not np.all(np.isfinite(a[:, 0])):
        i = int(np.flatnonzero(~np.isfinite(a[:, 0]))[0])
        raise ValueError(f"axle {i + 1} of {a.shape[0]} has the position {a[i, 0]}: positions must be finite numbers [m]")
    order = np.argsort(a[:, 0], kind="stable")
    if np.any(order != np.arange(a.shape[0])):
        raise ValueError("axle positions must be in non-decreasing order")
    try:
        check_axle_loads(a[:, 1])
    except ValueError as exc:
        raise ValueError(f"{source}: {exc}") from None
    x = a[:, 0] - a[0, 0]
    return Train(name, x, a[:, 1].copy(), None, source)


#: the columns of a train CSV (:func:`read_csv`): axle position [m] and axle load [N], at most 10 000 axles
TRAIN_CSV = TableSpec("train axle list", (
    Column("x", "m", "axle position", order="non-decreasing"),
    Column("P", "N", "axle load", minimum=0.0)), min_rows=1, max_rows=10_000)


def read_csv(path: str | Path, name: str, key: str = "load.csv") -> Train:
    """A real train from a CSV file of two columns ``x_m, P_N`` (:data:`TRAIN_CSV`, read by :mod:`bridgesim.io.tables`).

    The header line ``x_m,P_N`` is optional (``x [m], P [N]`` and the like are accepted, other units are
    refused); ``#`` lines are comments; further columns are ignored.  Positions must not decrease and
    are measured from any origin (the train is shifted to its first axle); loads are finite and >= 0 N;
    at most 10 000 axles.

    Raises
    ------
    bridgesim.io.tables.TableError
        A ``ValueError`` carrying ``key``, with one line naming the file, the row and the column.
    """
    t = read_table(path, TRAIN_CSV, key)
    return custom_train(name, np.column_stack([t["x"], t["P"]]), source=str(path))


def trains_from_section(section) -> list[Train]:
    """The trains of a ``load: {kind: train}`` section: the named HSLM trains, then the custom one.

    With neither names nor a custom train, all ten HSLM-A trains.
    """
    out: list[Train] = []
    names = section.trains
    custom = section.axles is not None or section.csv is not None
    if names is None and not custom:
        names = list(HSLM_NAMES)
    out += [hslm_a(n) for n in (names or [])]
    if section.axles is not None:
        out.append(custom_train(section.name, section.axles))
    elif section.csv is not None:
        out.append(read_csv(section.csv, section.name))
    return out
