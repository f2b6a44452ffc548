"""Basins of attraction shared by every model: grid, outcome labels, staged integration, metrics.

The labels are those of :mod:`bridgesim.analyses.layouts` (one meaning for every
model): :data:`~bridgesim.analyses.layouts.ESCAPED_NEGATIVE` and
:data:`~bridgesim.analyses.layouts.ESCAPED_POSITIVE` for paths escaped to a negative
or positive displacement (the side of the saddle crossed), and
:data:`~bridgesim.analyses.layouts.BOUNDED` + k for the k-th bounded attractor.
Splitting escapes by side lets a fractal (Wada-like) boundary reach S_bb > ln 2
(Daza et al., Sci. Rep. 6, 31416, 2016), which two labels never can.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from bridgesim.analyses import basin_metrics
from bridgesim.analyses.layouts import BOUNDED, ESCAPED_NEGATIVE, ESCAPED_POSITIVE
from bridgesim.result import Variable

__all__ = ["MAX_BOUNDED_ATTRACTORS", "UNCERTAINTY_ALL_CELLS", "UNCERTAINTY_SHARE", "grid", "classify", "features", "Stage",
           "integrate_staged", "uncertainty_cells", "uncertain_fraction_sampled", "uncertain_fraction_stderr",
           "BasinMetrics", "metrics"]

#: At most this many distinct bounded attractors are told apart (labels BOUNDED, BOUNDED + 1, ...).
MAX_BOUNDED_ATTRACTORS = 4

#: The uncertainty test perturbs every cell of a map with at most this many cells ...
UNCERTAINTY_ALL_CELLS = 4096
#: ... and otherwise this share of the cells (at least UNCERTAINTY_ALL_CELLS), drawn at random.
UNCERTAINTY_SHARE = 0.2


def grid(theta0: np.ndarray, y0: np.ndarray) -> np.ndarray:
    """Initial conditions of a basin map, shape (len(y0) * len(theta0), 2): rows y0, columns theta0 (C order)."""
    TH, YV = np.meshgrid(theta0, y0)
    return np.stack([TH.ravel(), YV.ravel()], axis=1)


def classify(final: np.ndarray, escaped: np.ndarray, *, split_bounded: bool = False, scale: float = 1.0,
             features: np.ndarray | None = None,
             centres: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Outcome labels of basin paths: escaped negative/positive (sign of the final displacement) or bounded attractor.

    Escaped paths are frozen at the first state beyond the escape threshold, so the sign
    of their final displacement tells which saddle they crossed. Bounded paths are grouped
    by ``features`` (e.g. the amplitude and mean of the displacement over the last forcing
    periods, which a period-k orbit shares for all its k phases), so that coexisting
    attractors get different labels: a path within ``0.05 scale`` of a centre belongs to
    it; centres are taken greedily at the densest point among the unassigned paths while
    they hold at least 1 % of the bounded paths (at most :data:`MAX_BOUNDED_ATTRACTORS`);
    stragglers (still in their transient) go to the nearest centre.

    Parameters
    ----------
    final : (paths, n_state) final states (component 0 the displacement). escaped : (paths,) bool.
    split_bounded : tell bounded attractors apart; else one bounded label.
    scale : state scale (the saddle distance).
    features : (paths, m) attractor features of each path; default the final (displacement, velocity).
    centres : (k, m) attractor centres to reuse (perturbed re-run); None to find them.

    Returns
    -------
    labels : (paths,) int8 in {ESCAPED_NEGATIVE, ESCAPED_POSITIVE, BOUNDED, BOUNDED + 1, ...}.
    centres : (k, m) the attractor centres used (k = 1 without splitting).
    """
    lab = np.full(final.shape[0], BOUNDED, dtype=np.int8)
    lab[escaped & (final[:, 0] < 0)] = ESCAPED_NEGATIVE
    lab[escaped & ~(final[:, 0] < 0)] = ESCAPED_POSITIVE
    b = ~escaped
    if not split_bounded or not b.any():
        return lab, np.zeros((1, 2)) if centres is None else centres
    feats = final[:, :2] if features is None else features
    pts = np.nan_to_num(feats[b], nan=0.0)
    tol = 0.05 * scale
    if centres is None:
        found: list[np.ndarray] = []
        left = pts
        while left.shape[0] and len(found) < MAX_BOUNDED_ATTRACTORS:
            # densest point: the attractor holding most paths
            q = left[np.random.default_rng(0).choice(left.shape[0], min(left.shape[0], 400), replace=False)]
            dens = (np.linalg.norm(q[:, None, :] - q[None, :, :], axis=-1) < tol).sum(axis=1)
            c = q[np.argmax(dens)]
            near = np.linalg.norm(left - c, axis=1) < tol
            if near.sum() < 0.01 * pts.shape[0]:
                break
            found.append(left[near].mean(axis=0))
            left = left[~near]
        centres = np.array(found) if found else pts.mean(axis=0, keepdims=True)
    d = np.linalg.norm(pts[:, None, :] - centres[None, :, :], axis=-1)
    lab[b] = (BOUNDED + np.argmin(d, axis=1)).astype(np.int8)
    return lab, centres


def features(samples: np.ndarray) -> np.ndarray:
    """Attractor features of sampled paths: amplitude (max - min)/2 and mean of component 0, shape (paths, 2).

    Parameters
    ----------
    samples : (paths, n_samples, c) samples over the last forcing periods (NaN once escaped).
    """
    x = samples[:, :, 0]
    with np.errstate(invalid="ignore"):
        return np.stack([(np.max(x, axis=1) - np.min(x, axis=1)) / 2, np.mean(x, axis=1)], axis=1)


@dataclass(frozen=True)
class Stage:
    """What one integration stage returns: final states (paths, n_state), escaped (paths,), samples (paths, m, c)."""

    final: np.ndarray
    escaped: np.ndarray
    samples: np.ndarray


def integrate_staged(run: Callable[[np.ndarray, int, int, int, int], Stage], y0: np.ndarray, n_steps: int, *,
                     sample_every: int, sample_start: int, n_components: int = 1,
                     progress: Callable[[int, int], None]) -> Stage:
    """Integrate an autonomous deterministic ensemble in stages, dropping escaped paths early.

    The ensemble engine keeps integrating escaped lanes (frozen, but computed), and most
    initial conditions of a catastrophic basin escape within a few hundred time units; so
    the ensemble is integrated in stages ending at 500, 1000, 2000, ... steps (all before
    the sampling window), continuing only the bounded paths from their state at the stage
    end. For a system autonomous in its (extended) state and a one-step method (RK4) the
    staged result is the one-shot result.

    Parameters
    ----------
    run : ``run(y, n_steps, k0, sample_every, sample_start) -> Stage``: integrate the paths
        ``y`` for ``n_steps`` from step ``k0`` (time ``k0 dt``), sampling as asked.
    y0 : (paths, n_state) initial states. n_steps : total steps.
    sample_every, sample_start : sampling of the last stage (steps from the start).
    n_components : sampled components per sample.
    progress : ``progress(done_steps, n_steps)``.

    Returns
    -------
    Stage
        Final states, escape flags and samples (NaN for paths escaped before the sampling window).
    """
    bounds = [b for b in (500 * 2**j for j in range(40)) if b < min(n_steps, sample_start)] + [n_steps]
    P = y0.shape[0]
    n_samples = (n_steps - sample_start) // sample_every + 1 if sample_every > 0 and sample_start <= n_steps else 0
    final = np.array(y0, dtype=float, copy=True)
    escaped = np.zeros(P, dtype=bool)
    samples = np.full((P, n_samples, n_components), np.nan)
    alive = np.arange(P)
    k0 = 0
    for kb in bounds:
        last = kb == n_steps
        r = run(np.ascontiguousarray(final[alive]), kb - k0, k0, sample_every if last else 0,
                sample_start - k0 if last else 0)
        final[alive] = r.final
        escaped[alive] = r.escaped
        if last and n_samples:
            samples[alive] = r.samples
        alive = alive[~r.escaped]
        k0 = kb
        progress(kb, n_steps)
        if alive.size == 0:
            break
    progress(n_steps, n_steps)
    return Stage(final, escaped, samples)


def uncertainty_cells(n_cells: int, rng: np.random.Generator) -> np.ndarray:
    """Cells whose perturbed re-run estimates the uncertain fraction f(eps), sorted flat indices.

    As in the uncertainty-exponent method (Grebogi, McDonald, Ott and Yorke, Phys. Lett. A
    99, 415, 1983; McDonald et al., Physica D 17, 125, 1985), f(eps) is the probability
    that a random initial condition and its eps-perturbation reach different outcomes, a
    binomial proportion that random cells estimate without re-running the whole map:
    every cell up to :data:`UNCERTAINTY_ALL_CELLS` cells, else a share
    :data:`UNCERTAINTY_SHARE` of them (at least :data:`UNCERTAINTY_ALL_CELLS`), so that the
    test costs at most 20 % of the map. No random number is drawn when every cell is taken.

    Parameters
    ----------
    n_cells : cells of the map. rng : generator of the sample.

    Returns
    -------
    ndarray of int64, shape (m,)
        ``m = n_cells`` or ``max(UNCERTAINTY_ALL_CELLS, ceil(UNCERTAINTY_SHARE n_cells))``.
    """
    if n_cells <= UNCERTAINTY_ALL_CELLS:
        return np.arange(n_cells, dtype=np.int64)
    m = max(UNCERTAINTY_ALL_CELLS, int(np.ceil(UNCERTAINTY_SHARE * n_cells)))
    return np.sort(rng.choice(n_cells, size=m, replace=False)).astype(np.int64)


def uncertain_fraction_sampled(labels: np.ndarray, perturbed: np.ndarray) -> tuple[float, float]:
    """Uncertain fraction f(eps) over sampled cells and its binomial standard error.

    Parameters
    ----------
    labels : (m,) labels of the sampled cells. perturbed : (m,) labels of their perturbed re-run.

    Returns
    -------
    (float, float)
        ``f = mean(labels != perturbed)`` and ``sqrt(f (1 - f) / m)``.
    """
    differ = np.asarray(labels) != np.asarray(perturbed)
    m = differ.size
    f = float(differ.mean()) if m else float("nan")
    return f, float(np.sqrt(f * (1.0 - f) / m)) if m else float("nan")


def uncertain_fraction_stderr(stderr: float, cells_sampled: int, cells: int) -> Variable:
    """The stored ``uncertain_fraction_stderr`` scalar of a basin layout.

    Parameters
    ----------
    stderr : binomial standard error of f(eps) (:func:`uncertain_fraction_sampled`).
    cells_sampled, cells : cells re-run perturbed, and cells of the map.
    """
    return Variable((), np.array(stderr), "1", "standard error of the uncertain fraction (binomial, over the sampled cells)",
                    {"cells_sampled": int(cells_sampled), "cells": int(cells)})


@dataclass(frozen=True)
class BasinMetrics:
    """Safe fraction, uncertain fraction f(eps) (NaN without a perturbed run) and basin entropies of a map."""

    safe_fraction: float
    uncertain_fraction: float
    entropy: basin_metrics.BasinEntropy


def metrics(labels: np.ndarray, perturbed: np.ndarray | None, box: int, n_bounded: int = 1) -> BasinMetrics:
    """Metrics of a basin map (:mod:`bridgesim.analyses.basin_metrics`).

    Parameters
    ----------
    labels : (ny, nx) int labels. perturbed : (ny, nx) labels of the perturbed re-run, or None.
    box : entropy box side in cells (capped at the map size).
    n_bounded : bounded attractors (safe labels BOUNDED .. BOUNDED + n_bounded - 1).
    """
    ent = basin_metrics.basin_entropy(labels, box=min(box, *labels.shape))
    safe = basin_metrics.safe_basin_fraction(labels, range(BOUNDED, BOUNDED + n_bounded))
    unc = float("nan") if perturbed is None else basin_metrics.uncertain_fraction(labels, perturbed)
    return BasinMetrics(float(safe), float(unc), ent)
