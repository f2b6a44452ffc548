"""Ensembles of the cable-stayed deck equation (109): integration and the basin map (Figs 16-17).

The kernel is :func:`bridgesim.models.cable_stayed.rhs`; the integrator
:func:`bridgesim.solvers.ensemble.integrate_ensemble` (classical RK4 for the
harmonic load, Kasdin's SRK4 for bounded noise).  Basin labels and metrics are
those of :mod:`bridgesim.analyses.basin`.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from bridgesim.analyses import basin as bas
from bridgesim.analyses import layouts
from bridgesim.analyses.cable_stayed import melnikov as mel
from bridgesim.analyses.cable_stayed import potential as pot
from bridgesim.analyses.integration import Integration
from bridgesim.models import cable_stayed as model
from bridgesim.result import Result, Variable, coord

__all__ = ["Integration", "integrate", "integrate_basin", "basin_map"]


def integrate(s: model.CableStayedSystem, y0: np.ndarray, integ: Integration, *, sample_every: int = 0,
              sample_start: int = 0, sample_components: tuple[int, ...] = (0,),
              progress: Callable[[int, int], None] | None = None, n_steps: int | None = None, t0: float = 0.0,
              moment_components: tuple[int, ...] | None = None, path_ids: np.ndarray | None = None):
    """One ensemble of Eq. (109) from the states ``y0``, shape (paths, 2 + N_v).

    ``rk4`` integrates the harmonic load; ``srk4`` with ``gamma > 0`` adds ``gamma dW_i``
    to each phase z_i (bounded noise). ``n_steps`` (default ``t_end/dt``) and ``t0`` let a
    deterministic run be continued in stages. Time averages are accumulated for
    ``moment_components`` only (default all); ``path_ids`` (default ``arange(paths)``) name
    the noise stream of each path.

    Returns
    -------
    bridgesim.solvers.ensemble.EnsembleResult
    """
    from bridgesim.solvers.ensemble import KASDIN_SRK4, RK4, integrate_ensemble

    n_steps = integ.n_steps if n_steps is None else int(n_steps)
    noisy = integ.kind == "srk4" and s.gamma > 0
    noise = noise_start = None
    if noisy:
        noise = np.zeros(y0.shape[1])
        noise[2:] = s.gamma
        if s.window:
            noise_start = np.zeros(y0.shape[1])
            noise_start[2:] = s.tau()  # W_i(tau - tau_i) starts when load i enters
    ts = pot.saddle_position(s.alpha, s.beta) if s.has_saddles else np.inf
    return integrate_ensemble(
        model.rhs, y0, s.params(), dt=integ.dt, n_steps=n_steps, t0=t0, tableau=KASDIN_SRK4 if noisy else RK4,
        noise=noise, noise_start=noise_start, seed=integ.seed,
        transient_steps=int(round(integ.transient_time / integ.dt)), sample_every=sample_every,
        sample_start=sample_start, sample_components=sample_components, moment_components=moment_components,
        path_ids=path_ids, escape_component=0, escape_threshold=integ.escape_factor * ts, progress=progress)


def integrate_basin(s: model.CableStayedSystem, y0: np.ndarray, integ: Integration, *, sample_every: int,
                    sample_start: int, progress: Callable[[int, int], None],
                    cells: np.ndarray | None = None) -> bas.Stage:
    """Basin ensemble: final states, escape flags and samples of theta (no time averages).

    Deterministic runs are integrated in stages (:func:`bridgesim.analyses.basin.integrate_staged`,
    escaped paths dropped early); noisy runs in one pass, so that each path keeps its own
    noise stream: path ``i`` draws that of cell ``cells[i]`` (default ``i``), the same in
    the perturbed re-run of a subset of cells.
    """
    if integ.kind == "srk4" and s.gamma > 0:
        r = integrate(s, y0, integ, sample_every=sample_every, sample_start=sample_start, progress=progress,
                      moment_components=(), path_ids=cells)
        return bas.Stage(r.final, r.escaped, r.samples)

    def run(y: np.ndarray, steps: int, k0: int, every: int, start: int) -> bas.Stage:
        r = integrate(s, y, integ, n_steps=steps, t0=k0 * integ.dt, sample_every=every, sample_start=start,
                      moment_components=())
        return bas.Stage(r.final, r.escaped, r.samples)

    return bas.integrate_staged(run, y0, integ.n_steps, sample_every=sample_every, sample_start=sample_start,
                                progress=progress)


def basin_map(s: model.CableStayedSystem, theta0: np.ndarray, y0: np.ndarray, integ: Integration, *,
              perturbation: float, box: int, perturbation_seed: np.random.SeedSequence,
              progress: Callable[[int, int], None]) -> Result:
    """The ``basin`` layout of Eq. (109) over (theta0, y0), with safe fraction, uncertainty and entropies.

    One path per initial condition (load phases z_i(0) = -Omega tau_i), labelled by
    :func:`bridgesim.analyses.basin.classify`; deterministic runs get one label per bounded
    attractor, told apart by the amplitude and mean of theta over the last two forcing
    periods (16 samples per period). The uncertain fraction re-integrates random cells
    (:func:`bridgesim.analyses.basin.uncertainty_cells`: all of a small map, else a fifth)
    with each initial condition moved by ``perturbation`` in a random direction (same noise
    stream per cell) and is stored with its binomial standard error. The Melnikov threshold
    curve at the run's Omega and alpha is stored alongside, with the run's lambda/Gamma.

    Parameters
    ----------
    s : the resolved system (1 + alpha > 0 > beta, finite Gamma, no windows).
    theta0 : (nx,) initial displacements. y0 : (ny,) initial velocities.
    integ : integration settings. perturbation : eps of f(eps) (0: not computed).
    box : entropy box side (cells). perturbation_seed : seed of the perturbation directions.
    progress : ``progress(done, total)``.
    """
    pts = bas.grid(theta0, y0)
    P = pts.shape[0]
    y_init = np.zeros((P, 2 + s.count))
    y_init[:, :2] = pts
    y_init[:, 2:] = s.initial_phases()[None, :]
    noisy = integ.kind == "srk4" and s.gamma > 0
    ts = pot.saddle_position(s.alpha, s.beta)
    passes = 2 if perturbation > 0 else 1

    def prog(k: int) -> Callable[[int, int], None]:
        return lambda done, total: progress(k * total + done, passes * total)

    per = 2 * math.pi / s.Omega / integ.dt
    every = max(1, int(round(per / 16)))
    start = max(0, integ.n_steps - int(round(2 * per)))
    # attractors are told apart only while the phase noise barely blurs two periods (gamma sqrt(2T) < 0.2 rad)
    split = not noisy or s.gamma * math.sqrt(2 * per * integ.dt) < 0.2
    shape = (np.size(y0), np.size(theta0))

    r = integrate_basin(s, y_init, integ, sample_every=every, sample_start=start, progress=prog(0))
    labels, centres = bas.classify(r.final, r.escaped, split_bounded=split, scale=ts, features=bas.features(r.samples))
    basin_map = labels.reshape(shape)
    n_bounded = centres.shape[0]
    m = bas.metrics(basin_map, None, box, n_bounded)
    unc = unc_err = math.nan
    if perturbation > 0:
        rng = np.random.default_rng(perturbation_seed)
        cells = bas.uncertainty_cells(P, rng)
        phi = rng.uniform(0, 2 * np.pi, cells.size)
        y_pert = y_init[cells]
        y_pert[:, 0] += perturbation * np.cos(phi)
        y_pert[:, 1] += perturbation * np.sin(phi)
        rp = integrate_basin(s, y_pert, integ, sample_every=every, sample_start=start, progress=prog(1), cells=cells)
        lp, _ = bas.classify(rp.final, rp.escaped, split_bounded=split, scale=ts, features=bas.features(rp.samples),
                             centres=centres)
        unc, unc_err = bas.uncertain_fraction_sampled(labels[cells], lp)
        n_sampled = int(cells.size)
    ent = m.entropy
    tc, tv, msg = mel.threshold_context(s, noisy)
    if perturbation > 0:
        tv["uncertain_fraction_stderr"] = bas.uncertain_fraction_stderr(unc_err, n_sampled, P)
    tv["fractal_boundary"] = Variable((), np.array(int(ent.fractal_boundary), np.int8), "1", "S_bb > ln 2 (fractal boundary)",
                                      {"flag_values": np.array([0, 1], np.int8), "flag_meanings": "not_shown fractal"})
    messages = [msg, f"safe fraction {m.safe_fraction:.3f}, S_bb = {ent.S_bb:.3f} "
                f"({'>' if ent.fractal_boundary else '<='} ln 2 = 0.693), S_b = {ent.S_b:.3f}"]
    if noisy:
        messages.append("each initial condition has its own noise realisation (independent phase noise per path)")
    attrs = {"forcing": "bounded_noise" if noisy else "harmonic", "Omega": s.Omega, "alpha": s.alpha,
             "n_bounded_attractors": n_bounded, "escape_threshold": integ.escape_factor * ts}
    return layouts.basin(
        coord("theta0", theta0, "1", "initial displacement theta(0)"),
        coord("y0", y0, "1", "initial velocity dtheta/dtau(0)"),
        basin_map, n_bounded=n_bounded, long_name="outcome of the initial condition", safe_fraction=m.safe_fraction,
        uncertain_fraction=unc, perturbation=perturbation, basin_entropy=ent.S_b,
        boundary_basin_entropy=ent.S_bb, box=ent.box, extra_coords=tc, extra_variables=tv, attrs=attrs,
        messages=messages)
