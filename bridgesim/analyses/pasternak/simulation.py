r"""Fractional integration of the Pasternak track, Eq. (157): ensembles, steady amplitudes, basin outcomes.

Every path of an ensemble has its own parameter row (:meth:`PasternakSystem.param_rows`),
so a whole frequency or load sweep, or a basin grid, is one call of the fractional solver
(:mod:`bridgesim.solvers.fractional`) per distinct order ``alpha``; the kernel that runs is
:func:`bridgesim.models.pasternak.rhs`.

Glossary: ``chi`` modal displacement, ``chi_s`` saddle distance ``sqrt(-Omega0^2/beta)``,
``A``, ``Phi`` amplitude and phase of the ansatz (89), ``tau`` dimensionless time.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from bridgesim.analyses import basin
from bridgesim.analyses.fractional import FractionalSettings
from bridgesim.analyses.pasternak import averaging as av
from bridgesim.models import pasternak as model

if TYPE_CHECKING:
    from bridgesim.result import Variable

__all__ = ["FractionalSettings", "Paths", "integrate", "steady_amplitude", "upper_start", "basin_map",
           "Sweep", "sweep", "force_folds", "folds_result", "start_coord", "two_starts"]


@dataclass(frozen=True)
class Paths:
    """Integrated paths.

    Attributes
    ----------
    t : ndarray, shape (n_out,)
        Output times.
    y : ndarray, shape (paths, n_out, 2)
        ``(chi, chi')`` (frozen after escape).
    m : ndarray, shape (paths, n_out)
        ``D^alpha chi``.
    final : ndarray, shape (paths, 2)
        Last state (or the state at escape).
    escaped : ndarray of bool, shape (paths,)
    escape_time : ndarray, shape (paths,)
        NaN where not escaped.
    memory_error : float or None
        Bound on the neglected memory (short memory only).
    """

    t: np.ndarray
    y: np.ndarray
    m: np.ndarray
    final: np.ndarray
    escaped: np.ndarray
    escape_time: np.ndarray
    memory_error: float | None


def integrate(s: model.PasternakSystem, params: np.ndarray, y0: np.ndarray, settings: FractionalSettings, *,
              output_every: int, progress: Callable[[int, int], None]) -> Paths:
    """Integrate Eq. (157) for every row of ``params`` (paths, 8) from ``y0`` (paths, 2).

    The Caputo order is shared by all paths of a solver call, so paths are grouped by
    their ``alpha`` column; ``progress(done, total)`` counts steps over all groups.
    """
    from bridgesim.solvers.fractional import FractionalTerm, integrate_fractional

    n_steps = settings.n_steps
    every = min(output_every, n_steps)
    n_out = n_steps // every + 1
    P = params.shape[0]
    y = np.empty((P, n_out, 2))
    m = np.empty((P, n_out))
    final = np.empty((P, 2))
    escaped = np.zeros(P, bool)
    esc_t = np.full(P, np.nan)
    mem_err: float | None = None
    # the catastrophic potential: beyond the saddle a path runs away; stop it well past chi_s
    thr = settings.escape_factor * s.saddle_distance
    alphas = np.unique(params[:, model.ALPHA])
    t = np.empty(n_out)
    for k, al in enumerate(alphas):
        idx = np.flatnonzero(params[:, model.ALPHA] == al)

        def prog(done: int, total: int, k: int = k) -> None:
            progress(k * total + done, len(alphas) * total)

        r = integrate_fractional(model.rhs, y0[idx], params[idx], [FractionalTerm(0, float(al))], dt=settings.dt,
                                 n_steps=n_steps, method=settings.method, memory=settings.memory,  # type: ignore[arg-type]
                                 memory_length=settings.memory_length, output_every=every, escape_component=0,
                                 escape_threshold=thr, progress=prog)
        t = r.t
        y[idx], m[idx], final[idx] = r.y, r.m[:, :, 0], r.final
        escaped[idx], esc_t[idx] = r.escaped, r.escape_time
        if r.memory_error is not None:
            mem_err = max(mem_err or 0.0, r.memory_error)
    return Paths(t, y, m, final, escaped, esc_t, mem_err)


def steady_amplitude(paths: Paths, transient: float) -> np.ndarray:
    """``(max - min) / 2`` of chi after ``transient``, shape (paths,); NaN for escaped paths."""
    late = paths.t >= transient
    chi = paths.y[:, late, 0]
    with np.errstate(invalid="ignore"):
        amp = (chi.max(axis=1) - chi.min(axis=1)) / 2.0
    return np.where(paths.escaped, np.nan, amp)


def upper_start(amplitude: np.ndarray, stable: np.ndarray, s: model.PasternakSystem, rows: np.ndarray) -> np.ndarray:
    """Initial states ``(A cos Phi, -Omega A sin Phi)`` on the largest stable averaged branch, shape (n, 2).

    From the ansatz (89) at ``tau = 0`` (``theta = phi``); ``Phi`` from the steady slow
    flow (164).  Where no branch is stable the largest one is used.

    Parameters
    ----------
    amplitude, stable : ndarray, shape (n, n_branches)
        Branches of Eq. (165) and their stability (168).
    s : PasternakSystem
        Supplies ``xi, Omega0_sq, beta``.
    rows : ndarray, shape (n, 8)
        Parameter rows of the paths (``Omega, lam, alpha, F0N, G0N`` per path).
    """
    a_st = np.where(stable, amplitude, np.nan)
    with np.errstate(invalid="ignore"):
        A = np.where(np.isfinite(a_st).any(axis=-1), np.nanmax(np.where(np.isfinite(a_st), a_st, -np.inf), axis=-1),
                     np.nanmax(np.where(np.isfinite(amplitude), amplitude, -np.inf), axis=-1))
    A = np.where(np.isfinite(A), A, 0.0)
    Om = rows[:, model.OMEGA]
    phi = av.steady_phase(A, Om, s.coefficients(rows[:, model.LAM], rows[:, model.ALPHA]),
                          rows[:, model.F0N], rows[:, model.G0N])
    return np.stack([A * np.cos(phi), -Om * A * np.sin(phi)], axis=-1)


def basin_map(s: model.PasternakSystem, rows: np.ndarray, theta0: np.ndarray, y0: np.ndarray,
              settings: FractionalSettings, *, perturbation: float, seed: np.random.SeedSequence, box: int,
              progress: Callable[[int, int], None]) -> tuple[np.ndarray, basin.BasinMetrics, Variable | None]:
    """Outcome labels of fractional paths from the grid ``theta0`` x ``y0`` and the basin metrics.

    A path is escaped once ``|chi|`` exceeds ``escape_factor * chi_s`` and labelled by the side it
    escapes to (:data:`~bridgesim.analyses.layouts.ESCAPED_NEGATIVE` / ``ESCAPED_POSITIVE``); every
    other path is :data:`~bridgesim.analyses.layouts.BOUNDED` (:func:`bridgesim.analyses.basin.classify`).
    With ``perturbation > 0`` the cells of :func:`bridgesim.analyses.basin.uncertainty_cells` (every
    cell of a map up to 4096 cells, else a random fifth) are re-integrated displaced by
    ``perturbation`` in a random direction drawn from ``seed``: the uncertain fraction f(eps), a
    binomial proportion, with its standard error.

    Parameters
    ----------
    rows : ndarray, shape (8,) or (1, 8)
        Parameter row shared by every path (:meth:`PasternakSystem.param_rows`).
    theta0, y0 : ndarray
        Initial displacements (columns) and velocities (rows) of the map.

    Returns
    -------
    labels : ndarray of int8, shape (len(y0), len(theta0))
    metrics : BasinMetrics
    uncertain_fraction_stderr : Variable or None
        Binomial standard error of ``metrics.uncertain_fraction`` with the cells it sampled
        (:func:`bridgesim.analyses.basin.uncertain_fraction_stderr`); None without perturbation.
    """
    pts = basin.grid(theta0, y0)
    P = pts.shape[0]
    runs = [pts]
    if perturbation > 0:
        rng = np.random.default_rng(seed)
        cells = basin.uncertainty_cells(P, rng)  # every cell (no draw) up to 4096 cells
        u = rng.standard_normal((cells.size, pts.shape[1]))
        runs.append(pts[cells] + perturbation * u / np.linalg.norm(u, axis=1, keepdims=True))
    allp = np.concatenate(runs)
    r = integrate(s, np.repeat(np.atleast_2d(rows), allp.shape[0], axis=0), allp, settings,
                  output_every=settings.n_steps, progress=progress)
    labels, _ = basin.classify(r.final, r.escaped)
    lab = labels[:P].reshape(y0.size, theta0.size)
    m = basin.metrics(lab, None, box)
    if perturbation <= 0:
        return lab, m, None
    unc, err = basin.uncertain_fraction_sampled(labels[cells], labels[P:])
    return lab, replace(m, uncertain_fraction=unc), basin.uncertain_fraction_stderr(err, cells.size, P)


@dataclass(frozen=True)
class Sweep:
    """Parameters of Eq. (157) on a response grid (points, family), each of shape (n_x, n_family).

    Attributes
    ----------
    Omega, lam, alpha, F0N, G0N : ndarray
        Forcing frequency, fractional damping and order, summed-load amplitudes (158) per point.
    count, spacing : ndarray
        Number of loads N and spacing d / L per point (for the load factor of the folds).
    """

    Omega: np.ndarray
    lam: np.ndarray
    alpha: np.ndarray
    F0N: np.ndarray
    G0N: np.ndarray
    count: np.ndarray
    spacing: np.ndarray

    @property
    def shape(self) -> tuple[int, ...]:
        """(n_x, n_family)."""
        return self.Omega.shape

    @property
    def F(self) -> np.ndarray:
        """Forcing amplitude ``sqrt(F0N^2 + G0N^2)``."""
        return np.hypot(self.F0N, self.G0N)

    def rows(self, s: model.PasternakSystem) -> np.ndarray:
        """Parameter rows of every point, shape (n_x * n_family, 8) (C order)."""
        return s.param_rows(self.Omega.size, lam=self.lam.ravel(), alpha=self.alpha.ravel(), F0N=self.F0N.ravel(),
                            G0N=self.G0N.ravel(), Omega=self.Omega.ravel())


def sweep(s: model.PasternakSystem, axis: str, values: np.ndarray, *, Omega: float | None, P0: float | None,
          family: str | None = None, members: np.ndarray | None = None) -> Sweep:
    """The grid of a force response against ``axis`` in {P0, Omega, eta, spacing}, one column per family member.

    Parameters
    ----------
    s : PasternakSystem
    axis : str
        Swept quantity; ``values`` its values, shape (n_x,) (``eta`` in s^alpha, via ``lam = eta omega0^alpha``).
    Omega, P0 : float or None
        Fixed forcing frequency and load where they are not the axis.
    family, members : str ("alpha" or "count") and ndarray, optional
        One curve per fractional order or number of loads.
    """
    nF = 1 if members is None else members.size
    shape = (values.size, nF)
    X = np.broadcast_to(values[:, None], shape)

    def column(name: str, default: float | None) -> np.ndarray:
        if family == name:
            return np.broadcast_to(members[None, :], shape).astype(float)  # type: ignore[index]
        if axis == name:
            return np.array(X, dtype=float)
        return np.full(shape, np.nan if default is None else default)

    alpha, count, spacing = column("alpha", s.alpha), column("count", s.count), column("spacing", s.spacing)
    P0s, Om = column("P0", P0), column("Omega", Omega)
    lam = s.lam_at(alpha, X if axis == "eta" else None) * np.ones(shape)
    F0N, G0N = model.forcing_sums(P0s, count, spacing)
    return Sweep(Om, lam, alpha, F0N, G0N, count, spacing)


def force_folds(s: model.PasternakSystem, sw: Sweep) -> np.ndarray:
    """Folds ``(P01, P02)`` of the force-response curve of each family member at its ``Omega``, shape (n_family, 2)."""
    return np.array([av.folds(float(sw.Omega[0, j]), s.coefficients(float(sw.lam[0, j]), float(sw.alpha[0, j])),
                              float(model.load_factor(sw.count[0, j], sw.spacing[0, j]))) for j in range(sw.shape[1])])


def folds_result(s: model.PasternakSystem, sw: Sweep, family: str | None) -> tuple[dict, dict, list[str]]:
    """Stored folds ``P01 < P02`` of a force response against P0 (bistable between them), one per family member.

    Returns the variables (``P01``, ``P02`` over the family dimension, scalars without family), the
    root attributes (the scalar folds without family) and the messages (no fold: single-valued curve).
    """
    from bridgesim.result import Variable

    fl = force_folds(s, sw)
    fdims = () if family is None else (family,)
    v1, v2 = (fl[0, 0], fl[0, 1]) if family is None else (fl[:, 0], fl[:, 1])
    variables = {"P01": Variable(fdims, np.asarray(v1), "1", "lower fold P01 of the force-response curve"),
                 "P02": Variable(fdims, np.asarray(v2), "1", "upper fold P02 of the force-response curve")}
    if family is not None:
        return variables, {}, []
    msgs = [] if np.isfinite(v1) else ["no fold at this Omega: the force-response curve is single-valued (folds need "
                                       "beta Theta1 > 0 and Theta1^2 > 3 Theta2^2, i.e. Omega below resonance)"]
    return variables, {"P01": float(v1), "P02": float(v2)}, msgs


def start_coord() -> "Variable":
    """The ``start`` coordinate of :func:`two_starts`: 0 rest, 1 largest stable averaged branch (CF flags)."""
    from bridgesim.result import coord

    return coord("start", np.arange(2, dtype=np.int8), "1", "initial state (0: rest, 1: largest stable averaged branch)",
                 flag_values=np.array([0, 1], dtype=np.int8), flag_meanings="rest upper_branch")


def two_starts(s: model.PasternakSystem, sw: Sweep, averaged: av.SteadyStates, settings: FractionalSettings,
               progress: Callable[[int, int], None]) -> tuple[np.ndarray, np.ndarray]:
    """Steady amplitudes from rest and from the largest stable averaged state, shape (n_x, n_family, 2) each.

    Returns the amplitudes (NaN for escaped paths) and the escape flags, start 0 rest, 1 upper branch.
    """
    n = sw.Omega.size
    rows = sw.rows(s)
    up = upper_start(averaged.amplitude.reshape(n, -1), averaged.stable.reshape(n, -1), s, rows)
    r = integrate(s, np.concatenate([rows, rows]), np.concatenate([np.zeros((n, 2)), up]), settings, output_every=1,
                  progress=progress)
    amp = steady_amplitude(r, settings.transient).reshape(2, *sw.shape).transpose(1, 2, 0)
    return amp, r.escaped.reshape(2, *sw.shape).transpose(1, 2, 0)
