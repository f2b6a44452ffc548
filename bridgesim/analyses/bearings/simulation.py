r"""Fractional (stochastic) integration of the girder on bearings, Eq. (182), and what is read off the paths.

The kernel that runs is :func:`bridgesim.models.bearings.rhs` with bearings of equal order grouped
into one Caputo term (:func:`~bridgesim.models.bearings.grouped_orders`).  The wind phases
``z_i`` of the bounded noise (191) start at independent ``theta_i ~ U[0, 2 pi)`` and diffuse by
``AdditiveNoise(gamma_i)``.  Slow variables follow the ansatz (184) with the mean offset (187);
histograms are compared with the densities (201) and (207) of :mod:`bridgesim.analyses.bearings.pdf`.

Glossary: ``chi, chi'`` displacement and velocity, ``a, psi`` amplitude and generalised phase,
``a0`` mean offset, ``w`` averaging frequency, ``Gamma0, Gamma1, Gamma2, Q`` coefficients of (201).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from bridgesim.analyses.bearings import pdf
from bridgesim.analyses.fractional import FractionalSettings
from bridgesim.models import bearings as model

if TYPE_CHECKING:
    from bridgesim.result import Variable

__all__ = ["Simulation", "simulate", "steady_amplitudes", "slow_variables", "stationary_cdf", "kolmogorov_distance",
           "grid_edges", "node_cells", "phase_histogram"]


@dataclass(frozen=True)
class Simulation:
    """Samples of the fractional integration.

    Attributes
    ----------
    t : ndarray, shape (n_out,)
        Output times.
    y : ndarray, shape (paths, n_out, 2 + m)
        ``(chi, chi', z_1..z_m)`` (frozen after escape).
    escaped : ndarray of bool, shape (paths,)
    noisy : bool
        Whether the turbulence diffused.
    """

    t: np.ndarray
    y: np.ndarray
    escaped: np.ndarray
    noisy: bool


def simulate(s: model.BearingsSystem, params: np.ndarray, settings: FractionalSettings, *, seed: np.random.SeedSequence,
             output_every: int, progress: Callable[[int, int], None], y0: tuple[float, float] = (0.0, 0.0)) -> Simulation:
    """Integrate (182) for ``params.shape[0]`` paths (rows of :func:`~bridgesim.models.bearings.param_rows`) from ``y0``.

    Path ``i`` draws from ``seed.spawn`` streams independent of the chunking: the initial wind
    phases from the first spawned child, the noise from ``SeedSequence(seed, spawn_key=(..., i))``.
    """
    from bridgesim.solvers.fractional import AdditiveNoise, FractionalTerm, integrate_fractional

    g = s.girder
    P = params.shape[0]
    orders, _ = model.grouped_orders(g)
    seed = np.random.SeedSequence(seed.entropy, spawn_key=seed.spawn_key)  # a fresh copy: spawn() below mutates
    rng = np.random.default_rng(seed.spawn(1)[0])
    yinit = np.zeros((P, 2 + g.wind.m))
    yinit[:, 0], yinit[:, 1] = y0
    yinit[:, 2:] = rng.uniform(0.0, 2.0 * np.pi, size=(P, g.wind.m))
    noise = AdditiveNoise(tuple(range(2, 2 + g.wind.m)), np.asarray(g.wind.gamma, dtype=float)) if s.noisy else None
    res = integrate_fractional(
        model.rhs, yinit, params, [FractionalTerm(0, float(a)) for a in orders], dt=settings.dt,
        n_steps=settings.n_steps, method=settings.method, memory=settings.memory,  # type: ignore[arg-type]
        memory_length=settings.memory_length, noise=noise, seed=seed, output_every=output_every, escape_component=0,
        escape_threshold=settings.escape_factor * s.saddle, progress=progress,
    )
    return Simulation(res.t, res.y, res.escaped, s.noisy)


def steady_amplitudes(sim: Simulation, transient: float) -> np.ndarray:
    """``(max - min)/2`` of chi after ``transient``, shape (paths,); NaN for escaped paths."""
    x = sim.y[:, sim.t >= transient, 0]
    with np.errstate(invalid="ignore"):
        amp = (np.max(x, axis=1) - np.min(x, axis=1)) / 2.0
    amp[sim.escaped] = np.nan
    return amp


def _mean_offset(a: np.ndarray, w: float, g: model.BearingGirder) -> np.ndarray:
    """Mean offset a0 of (187), corrected sign, without the (tiny) ``beta a0^3``.

    ``a0 = (vartheta_0 + vartheta_2 w^2 a^2/2)/(1 + K_b + 3 beta a^2/2)``, shape of ``a``.
    """
    return (g.theta_v0 + 0.5 * g.theta_v2 * w**2 * a**2) / (1.0 + g.K_b + 1.5 * g.beta * a**2)


def slow_variables(chi: np.ndarray, chi_dot: np.ndarray, w: float, g: model.BearingGirder) -> tuple[np.ndarray, np.ndarray]:
    """Amplitude and generalised phase of the ansatz (184): ``chi = a0 + a cos psi``, ``chi' = -w a sin psi``.

    ``a0`` depends on ``a`` through (187): one fixed-point pass from ``a0 = 0`` (``|a0| << a`` here).
    Shapes: those of ``chi`` (= ``chi_dot``); ``w`` the averaging frequency.
    """
    a = np.hypot(chi, chi_dot / w)
    a0 = _mean_offset(a, w, g)
    a = np.hypot(chi - a0, chi_dot / w)
    a0 = _mean_offset(a, w, g)
    return np.hypot(chi - a0, chi_dot / w), np.arctan2(-chi_dot / w, chi - a0)


def stationary_cdf(a: np.ndarray, c: pdf.WindCoefficients) -> np.ndarray:
    """CDF of (201): ``1 - (1 + Gamma_1 a^2/Gamma_0)^(-Q)`` (Rayleigh ``1 - exp(Gamma_2 a^2/Gamma_0)`` for theta_1 = 0)."""
    x = a**2 / c.Gamma0
    if c.Gamma1 > 0:
        return -np.expm1(-c.Q * np.log1p(c.Gamma1 * x))
    return -np.expm1(c.Gamma2 * x)


def kolmogorov_distance(samples: np.ndarray, c: pdf.WindCoefficients) -> float:
    """``sup |F_n - F|`` of the amplitude samples (any shape) against the CDF of (201)."""
    srt = np.sort(np.ravel(samples))
    n = srt.size
    cdf = stationary_cdf(srt, c)
    return float(max(np.max(np.arange(1, n + 1) / n - cdf), np.max(cdf - np.arange(n) / n)))


def grid_edges(c: np.ndarray) -> np.ndarray:
    """Cell edges around the grid nodes ``c`` (midpoints, ends mirrored), shape (len(c) + 1,)."""
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])


def node_cells(name: str, nodes: np.ndarray, units: str, long_name: str) -> tuple["Variable", "Variable"]:
    """Coordinate of grid ``nodes`` with the CF ``bounds`` of their cells (:func:`grid_edges`), and the bounds variable.

    Returns the ``name`` coordinate (``bounds = "<name>_bounds"``) and ``<name>_bounds``, shape (n, 2) over
    (``name``, ``nv``): the cells the simulated histogram counts in (CF 7.1, as the ``binned_pdf`` layout).
    """
    from bridgesim.result import Variable, coord

    e = grid_edges(nodes)
    return (coord(name, nodes, units, long_name, bounds=f"{name}_bounds"),
            Variable((name, "nv"), np.stack([e[:-1], e[1:]], axis=1), units, f"{long_name} cell bounds"))


def phase_histogram(amp: np.ndarray, psi: np.ndarray, t: np.ndarray, Omega: float, A: np.ndarray,
                    PH: np.ndarray) -> np.ndarray:
    """Density of ``(a, phi = psi - Omega t)`` on the nodes ``A`` x ``PH``, shape (len(A), len(PH)) [rad-1].

    ``amp, psi`` (paths, n_t) at the times ``t`` (n_t,).  On a full circle (``PH`` spanning 2 pi) the
    end nodes are one angle: samples wrap into the cell of the first node, copied to the last.
    Normalised by all samples, so mass outside the grid is not re-normalised into it.
    """
    periodic = abs(PH[-1] - PH[0] - 2 * np.pi) < 1e-9
    lo = PH[0] - (0.5 * (PH[1] - PH[0]) if periodic else 0.0)
    phi = lo + np.mod(psi - Omega * t[None, :] - lo, 2 * np.pi)
    H, _, _ = np.histogram2d(amp.ravel(), phi.ravel(), bins=[grid_edges(A), grid_edges(PH)])
    if periodic:
        H[:, -1] = H[:, 0]
    cell = np.diff(grid_edges(A))[:, None] * np.diff(grid_edges(PH))[None, :]
    return H / (amp.size * cell)
