"""Ensembles of the girder equation (75): steady amplitudes, Monte Carlo mean square, amplitude histogram.

The kernel is :func:`bridgesim.models.girder.rhs`; the integrator
:func:`bridgesim.solvers.ensemble.integrate_ensemble` (classical RK4, or Kasdin's
SRK4 when the speed noise gamma > 0 is integrated).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from bridgesim.analyses import layouts
from bridgesim.analyses.integration import Integration
from bridgesim.models import girder as model
from bridgesim.result import Result, Variable, coord

__all__ = ["integrate", "steady_amplitudes", "noise_step_message", "monte_carlo", "amplitude_histogram",
           "frequency_sweep", "coordinate"]

Progress = Callable[[int, int], None]


def integrate(s: model.GirderSystem, Omega: np.ndarray, y0: np.ndarray, integ: Integration, *, sample_start: int,
              sample_every: int, sample_components: tuple[int, ...], progress: Progress,
              noisy: bool | None = None, moment_components: tuple[int, ...] | None = None):
    """Integrate Eq. (75) for the paths ``y0`` (one per row, shape (paths, 2 + N_v)) at frequencies ``Omega``.

    RK4, or Kasdin's SRK4 when ``noisy`` (default: ``srk4`` with gamma > 0): each phase z_i
    gets ``gamma dW_i``, starting when load i enters if windows are on. A path escapes
    once |chi| exceeds ``escape_factor`` times the saddle distance. Time averages are
    accumulated for ``moment_components`` only (default: every component).

    Returns
    -------
    bridgesim.solvers.ensemble.EnsembleResult
    """
    from bridgesim.solvers.ensemble import KASDIN_SRK4, RK4, integrate_ensemble

    n_steps = integ.n_steps
    if noisy is None:
        noisy = integ.kind == "srk4" and s.speed_noise > 0
    noise = noise_start = None
    if noisy:
        noise = np.zeros(y0.shape[1])
        noise[2:] = s.speed_noise
        noise_start = np.zeros(y0.shape[1])
        if s.window:
            noise_start[2:] = s.tau()  # W_i(tau - tau_i) starts when load i enters
    return integrate_ensemble(
        model.rhs, y0, s.params(Omega), dt=integ.dt, n_steps=n_steps,
        tableau=KASDIN_SRK4 if noisy else RK4, noise=noise, noise_start=noise_start, seed=integ.seed,
        transient_steps=min(int(round(integ.transient_time / integ.dt)), n_steps - 1),
        sample_every=sample_every, sample_start=sample_start, sample_components=sample_components,
        moment_components=moment_components, escape_component=0,
        escape_threshold=integ.escape_factor * model.saddle_distance(s.beta),
        progress=progress,
    )


def steady_amplitudes(samples: np.ndarray) -> np.ndarray:
    """(max - min) / 2 over the sampled window, samples (paths, n) -> (paths,); NaN for escaped paths."""
    with np.errstate(invalid="ignore"):
        return (np.max(samples, axis=1) - np.min(samples, axis=1)) / 2.0


def noise_step_message(dt: float, gamma: float) -> list[str]:
    """Warn when Kasdin's SRK4 resolves the phase diffusion coarsely (gamma^2 dt > 0.01).

    Measured: the mean square of Fig. 10 at gamma = 2 is 15 % low at dt = 0.02 and 7 % low at dt = 0.005.
    """
    g2dt = gamma**2 * dt
    if g2dt > 0.01:
        return [f"gamma^2 dt = {g2dt:.3g} > 0.01: the SRK4 phase noise is resolved coarsely and the moments are biased; "
                f"use solver.dt <= {0.01 / gamma**2:.3g}"]
    return []


def _mean_square_one(s: model.GirderSystem, integ: Integration, progress: Progress) -> tuple[float, float, float, int]:
    """Mean square of chi over the stationary window (or the passage of the loads).

    Returns the mean square, its standard error, the escaped fraction and the number of bounded paths.
    """
    Om = math.pi * s.speed
    if s.window:  # statistics over the passage of all loads
        run = replace(integ, t_end=((s.count - 1) * s.spacing + 1.0) / s.speed, transient_time=0.0)
    elif integ.periods is not None:
        t_end = integ.periods * 2 * math.pi / Om
        run = replace(integ, t_end=t_end, transient_time=(integ.transient_time / integ.t_end) * t_end)
    else:
        run = integ
    y0 = np.repeat(s.initial(np.array([Om])), integ.paths, axis=0)
    res = integrate(s, np.full(integ.paths, Om), y0, run, sample_start=0, sample_every=0, sample_components=(0,),
                    progress=progress, noisy=s.speed_noise > 0, moment_components=(0,))
    ms = res.mean_square[~res.escaped, 0]
    n = ms.size
    mean = float(ms.mean()) if n else math.nan
    err = float(ms.std(ddof=1) / math.sqrt(n)) if n > 1 else math.nan
    return mean, err, float(res.escaped.mean()), n


def monte_carlo(axis: Variable, systems: Sequence[model.GirderSystem], integ: Integration,
                progress: Callable[[int, int, str], None]) -> Result:
    """The ``mean_square`` layout by SRK4 Monte Carlo of Eq. (75): one ensemble per system along ``axis``.

    Parameters
    ----------
    axis : coordinate of the swept parameter (speed, speed_noise or Gamma), shape (n,).
    systems : (n,) resolved systems, one per axis value. integ : settings (``paths`` per ensemble).
    progress : ``progress(done, total, what)``.

    Returns
    -------
    Result
        ``mean_square`` <chi^2> with ``mean_square_stderr``, rms ``amplitude``, ``escaped_fraction``,
        ``paths_used`` over the axis (escaped paths are left out of the moments).
    """
    name = axis.dims[0]
    n_val = len(systems)
    out = np.full((n_val, 3), np.nan)
    n_ok = np.zeros(n_val, dtype=np.int64)
    for i, s in enumerate(systems):
        m, e, f, n = _mean_square_one(s, integ, lambda d, t, i=i: progress(i * t + d, n_val * t, f"{name} {i + 1}/{n_val}"))
        out[i], n_ok[i] = (m, e, f), n
    msgs = noise_step_message(integ.dt, max(s.speed_noise for s in systems))
    if np.nanmax(out[:, 2]) > 0:
        msgs.append(f"up to {np.nanmax(out[:, 2]):.1%} of the paths escaped (catastrophic potential); "
                    "they are left out of the moments")
    return layouts.mean_square_monte_carlo(axis, out[:, 0], out[:, 1], out[:, 2], n_ok,
                                           attrs={"paths": integ.paths, "axis": name}, messages=msgs)


def amplitude_histogram(s: model.GirderSystem, integ: Integration, edges: np.ndarray, sample_every: int,
                        nu: float, progress: Progress) -> tuple[np.ndarray, dict, float]:
    """Histogram density of the slow amplitude a of an SRK4 ensemble of Eq. (75) on the bins ``edges``.

    The amplitude of each sample is a = sqrt(chi^2 + (chi'/nu)^2) (Eq. (95), averaging frequency
    ``nu``), sampled every ``sample_every`` steps after the transient over the bounded paths.

    Returns
    -------
    density : (len(edges) - 1,) histogram density (NaN without samples).
    attrs : ``method``, ``samples`` and ``outside_bins`` of the histogram.
    escaped : fraction of paths escaped (left out).
    """
    from bridgesim.analyses.girder import stationary_pdf as sp

    Om = math.pi * s.speed
    start = int(round(integ.transient_time / integ.dt))
    y0 = np.repeat(s.initial(np.array([Om])), integ.paths, axis=0)
    res = integrate(s, np.full(integ.paths, Om), y0, integ, sample_start=start, sample_every=sample_every,
                    sample_components=(0, 1), progress=progress, noisy=True)
    ok = ~res.escaped
    amp = sp.amplitude_samples(res.samples[ok, :, 0], res.samples[ok, :, 1], nu).ravel()
    amp = amp[np.isfinite(amp)]
    hist, _ = np.histogram(amp, bins=edges)
    dens = hist / (amp.size * np.diff(edges)) if amp.size else np.full(edges.size - 1, np.nan)
    attrs = {"method": "simulation", "samples": int(amp.size), "outside_bins": int(np.sum((amp < edges[0]) | (amp > edges[-1])))}
    return dens, attrs, float(res.escaped.mean())


def frequency_sweep(s: model.GirderSystem, Omega: np.ndarray, integ: Integration,
                    progress: Progress) -> tuple[np.ndarray, np.ndarray]:
    """Steady amplitudes of Eq. (75) from rest at each frequency (after the transient), and escape flags, shape (n,)."""
    start = int(round(integ.transient_time / integ.dt))
    res = integrate(s, Omega, s.initial(Omega), integ, sample_start=start, sample_every=1, sample_components=(0,),
                    progress=progress)
    return steady_amplitudes(res.samples[:, :, 0]), res.escaped


def coordinate(name: str, values: np.ndarray) -> Variable:
    """Coordinate of a swept axis of the stochastic girder analyses (speed, speed_noise or Gamma)."""
    units, long_name = {"speed": ("1", "dimensionless load speed v"),
                        "speed_noise": ("1", "speed-noise intensity gamma"),
                        "Gamma": ("1", "load intensity Gamma")}[name]
    return coord(name, values, units, long_name)
