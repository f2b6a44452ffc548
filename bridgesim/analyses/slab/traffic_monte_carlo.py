"""Direct Monte Carlo of Poisson traffic on the slab (beyond the thesis).

Simulates every vehicle of Eqs. (121)-(127): Poisson arrivals t_ij, weights A_ij,
paths dx = eps u_0 ds + sigma_v dW started at the entry edge, and integrates the
modal equations (132),

    chi'' + mu chi' + omega_nm^2 chi = A Gamma_m sin(n pi x(s)),

for every vehicle of every realisation (the plate is linear, so vehicles
superpose).  Each step uses the exact propagator of the damped oscillator for a
forcing linear over the step (first-order hold), so the stiff high modes impose no
step limit.  Exit (first passage through the far edge) is detected with the
Brownian-bridge crossing probability.  The vehicles run in one compiled kernel,
parallel over realisations (:mod:`bridgesim.analyses.slab.traffic_kernel`), which
continues each realisation's numpy streams itself: the numbers are those the
numpy implementation drew (kept as ``tests/oracles.py::slab_traffic_samples``).

after_exit = "drop" counts a vehicle's response only while it is on the plate, the
bookkeeping of the thesis's Eqs. (142)-(143) and of `moments`; "free" is the
physical model: the force leaves with the vehicle and the plate keeps vibrating.

Glossary: see bridgesim.models.slab and bridgesim.loads.poisson_traffic.
All quantities are dimensionless (t = omega_0 T, w = W/h).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import expm

from bridgesim.loads.poisson_traffic import TrafficLane, realisation_rng, sample_lane_arrivals
from bridgesim.models.slab import SlabPlate

if TYPE_CHECKING:
    from collections.abc import Callable


def as_times(times: ArrayLike) -> NDArray[np.float64]:
    """The output times as a float array, shape (K,); raises ValueError unless 1-D, non-empty and >= 0."""
    t = np.asarray(times, dtype=np.float64)
    if t.ndim != 1 or t.size == 0 or np.any(t < 0.0):
        raise ValueError("times must be a non-empty 1-D array of values >= 0")
    return t

__all__ = [
    "AfterExit",
    "TrafficMCResult",
    "first_order_hold_propagator",
    "kernel_constants",
    "simulate_vehicles",
    "traffic_monte_carlo",
    "PooledMoments",
    "pooled_monte_carlo",
]

AfterExit = Literal["drop", "free"]


def first_order_hold_propagator(
    omega: NDArray[np.float64], mu: float, step: float
) -> NDArray[np.float64]:
    """Exact one-step map of q'' + mu q' + omega^2 q = f with f linear over the step.

    (q, q')(h) = P[:, 0:2] @ (q, q')(0) + P[:, 2] f(0) + P[:, 3] f(h).
    Obtained from expm of the augmented generator of (q, q', f, f') with f'' = 0.

    Parameters
    ----------
    omega : ndarray, shape (N,)
        Natural frequencies.
    mu : float
        Damping.
    step : float
        h > 0.

    Returns
    -------
    ndarray, shape (N, 2, 4)
    """
    out = np.empty((omega.size, 2, 4))
    for i, w in enumerate(omega):
        M = np.array([[0.0, 1.0, 0.0, 0.0], [-w * w, -mu, 1.0, 0.0],
                      [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0]])
        E = expm(M * step)
        out[i, :, 0:2] = E[0:2, 0:2]
        out[i, :, 2] = E[0:2, 2] - E[0:2, 3] / step
        out[i, :, 3] = E[0:2, 3] / step
    return out


def kernel_constants(plate: SlabPlate, lanes: Sequence[TrafficLane], point: tuple[float, float],
                     step: float) -> dict[str, NDArray[np.float64]]:
    """The plate, lane and step constants of the kernel (:func:`bridgesim.analyses.slab.traffic_kernel.run_kernel`).

    Parameters
    ----------
    plate, lanes, point
        Plate, lanes and observation point (x, y).
    step : float
        h (dimensionless time).

    Returns
    -------
    dict of ndarray
        Per lane, shape (L,): ``eu`` = eps u_0, ``sig`` = sigma_v, ``var_h`` = max(sigma_v^2 h, tiny),
        ``x_entry``, ``x_exit``, ``eps``; ``gam`` (L, N), Gamma_m(y_0j) of Eq. (133); per mode, shape (N,):
        ``ns`` = n pi and ``shape`` = sin(n pi x) sin(m pi y) at the point; ``prop`` (N, 2, 4), the
        first-order-hold propagator of the step.
    """
    eps = np.array([ln.direction for ln in lanes], dtype=np.float64)
    u = np.array([ln.mean_speed for ln in lanes], dtype=np.float64)
    sig = np.array([ln.speed_noise for ln in lanes], dtype=np.float64)
    return {
        "eu": eps * u,
        "sig": sig,
        "var_h": np.maximum(sig**2 * step, np.finfo(float).tiny),
        "x_entry": np.array([ln.entry_position for ln in lanes], dtype=np.float64),
        "x_exit": np.array([ln.exit_position for ln in lanes], dtype=np.float64),
        "eps": eps,
        "gam": np.stack([plate.modal_load_factors(ln.lane_position) for ln in lanes]).reshape(len(lanes), -1),
        "ns": plate.mode_array[:, 0].astype(np.float64) * np.pi,
        "shape": np.asarray(plate.mode_shapes(point[0], point[1]), dtype=np.float64).reshape(-1),
        "prop": first_order_hold_propagator(plate.natural_frequencies(), plate.mu, step),
    }


def simulate_vehicles(
    plate: SlabPlate,
    lanes: Sequence[TrafficLane],
    point: tuple[float, float],
    step: float,
    n_steps: int,
    counts: NDArray[np.int64],
    streams: NDArray[np.uint64],
    start: NDArray[np.int64],
    lead: NDArray[np.float64],
    weight: NDArray[np.float64],
    *,
    after_exit: AfterExit = "drop",
    constants: dict[str, NDArray[np.float64]] | None = None,
) -> NDArray[np.float64]:
    """Deflection w(x, y, t_k) of superposed vehicles on the grid t_k = k h, Eqs. (131)-(132), (141).

    One compiled kernel (:mod:`bridgesim.analyses.slab.traffic_kernel`), parallel over realisations.

    Parameters
    ----------
    plate, lanes, point
        Plate, lanes and observation point (x, y).
    step, n_steps : float, int
        Grid step h and number of steps K.
    counts : ndarray (R, L), int
        Vehicles of realisation r on lane j.
    streams : ndarray (R, L, 4), uint64
        PCG64 state of (r, j) after its arrivals and weights (:func:`bridgesim.solvers.pcg64.stream_words`),
        from which the normals ``(k, K + 1)`` (column 0 moves the vehicle over its lead interval, column
        k + 1 over step k -> k + 1) and then the uniforms ``(k, K)`` of the Brownian-bridge exit test are drawn.
    start : ndarray (V,), int
        Index of the first grid point at or after each arrival; vehicles ordered by realisation, lane, arrival.
    lead : ndarray (V,)
        start * h - arrival time, in [0, h).
    weight : ndarray (V,)
        A_ij (multiplied by Gamma_m, which holds kappa).
    after_exit : {"drop", "free"}
        See the module docstring.
    constants : dict, optional
        :func:`kernel_constants` of (plate, lanes, point, step), if already computed.

    Returns
    -------
    ndarray, shape (R, K + 1)
    """
    from bridgesim.analyses.slab.traffic_kernel import run_kernel

    if constants is None:
        constants = kernel_constants(plate, lanes, point, step)
    return run_kernel(n_steps, step, after_exit == "drop", counts, streams, start, lead, weight, constants)


def _samples(plate: SlabPlate, lanes: Sequence[TrafficLane], point: tuple[float, float], t: NDArray[np.float64],
             realisations: int, seed: int, path_offset: int, step: float, after_exit: AfterExit, chunk: int,
             progress: "Callable[[int, int], None] | None" = None) -> NDArray[np.float64]:
    """w at the times ``t`` (K,) of realisations path_offset .. path_offset + R - 1, shape (R, K), one kernel call per chunk."""
    from bridgesim.solvers.pcg64 import stream_words

    t_end = float(t.max())
    n_steps = max(1, int(np.ceil(t_end / step)))
    h = t_end / n_steps if t_end > 0.0 else step
    grid = np.arange(n_steps + 1) * h
    constants = kernel_constants(plate, lanes, point, h)
    samples = np.empty((realisations, t.size))
    n_lanes = len(lanes)
    for c0 in range(0, realisations, chunk):
        rc = min(chunk, realisations - c0)
        counts = np.zeros((rc, n_lanes), dtype=np.int64)
        streams = np.zeros((rc, n_lanes, 4), dtype=np.uint64)
        starts, leads, weights = [], [], []
        for r in range(rc):
            for j, lane in enumerate(lanes):
                rng = realisation_rng(seed, path_offset + c0 + r, j)
                arr = sample_lane_arrivals(lane, t_end, rng)
                k = arr.times.size
                counts[r, j] = k
                if k == 0:
                    continue
                st = np.ceil(arr.times / h).astype(np.int64)
                starts.append(st)
                leads.append(st * h - arr.times)
                weights.append(arr.weights)
                streams[r, j] = stream_words(rng)  # the normals and uniforms continue this stream in the kernel
        if starts:
            w = simulate_vehicles(plate, lanes, point, h, n_steps, counts, streams, np.concatenate(starts),
                                  np.concatenate(leads), np.concatenate(weights), after_exit=after_exit,
                                  constants=constants)
        else:
            w = np.zeros((rc, n_steps + 1))
        for i in range(rc):
            samples[c0 + i] = np.interp(t, grid, w[i])
        if progress is not None:
            progress(c0 + rc, realisations)
    return samples


@dataclass(frozen=True)
class TrafficMCResult:
    """Monte Carlo estimate of E[w] and Var[w] at one point.

    Attributes
    ----------
    times : ndarray, shape (K,)
    mean, var : ndarray, shape (K,)
        Sample mean and (unbiased) sample variance of w(x, y, t).
    mean_stderr, var_stderr : ndarray, shape (K,)
        Standard errors: s / sqrt(R) and sqrt((m_4 - s^4) / R) with m_4 the 4th central moment.
    realisations : int
    samples : ndarray, shape (R, K)
        w of every realisation at `times` (for pooling runs).
    """

    times: NDArray[np.float64]
    mean: NDArray[np.float64]
    var: NDArray[np.float64]
    mean_stderr: NDArray[np.float64]
    var_stderr: NDArray[np.float64]
    realisations: int
    samples: NDArray[np.float64]


def traffic_monte_carlo(
    plate: SlabPlate,
    lanes: Sequence[TrafficLane],
    point: tuple[float, float],
    times: ArrayLike,
    *,
    realisations: int,
    seed: int,
    path_offset: int = 0,
    step: float = 1e-3,
    after_exit: AfterExit = "drop",
    chunk: int = 256,
) -> TrafficMCResult:
    """E[w] and Var[w] by direct simulation of the Poisson traffic, Eqs. (121)-(132), (141).

    Realisation r (global index path_offset + r) draws its arrivals, weights and paths
    lane by lane from SeedSequence(seed, spawn_key=(r, j)), so results do not depend
    on `chunk` and offset runs can be pooled.  Traffic starts at t = 0 on a resting plate.

    Parameters
    ----------
    plate : SlabPlate
    lanes : sequence of TrafficLane
    point : (float, float)
        (x, y) in [0, 1]^2.
    times : array_like, shape (K,)
        Observation times in [0, t_end] (linearly interpolated from the step grid).
    realisations : int
        R >= 2.
    seed : int
        Entropy of the SeedSequence.
    path_offset : int
        Global index of the first realisation.
    step : float
        Time step h (rounded so that max(times) is a grid point).
    after_exit : {"drop", "free"}
        "drop" reproduces the bookkeeping of `moments`; "free" keeps the plate's free
        vibration after a vehicle has left (physical).
    chunk : int
        Realisations per kernel call; memory 8 bytes x (steps + 1) per realisation of a chunk.

    Returns
    -------
    TrafficMCResult
    """
    t = as_times(times)
    if realisations < 2:
        raise ValueError("realisations must be >= 2")
    if after_exit not in ("drop", "free"):
        raise ValueError(f"unknown after_exit {after_exit!r}")
    samples = _samples(plate, lanes, point, t, realisations, seed, path_offset, step, after_exit, max(1, int(chunk)))
    mean = samples.mean(axis=0)
    var = samples.var(axis=0, ddof=1)
    m4 = np.mean((samples - mean) ** 4, axis=0)
    return TrafficMCResult(
        times=t,
        mean=mean,
        var=var,
        mean_stderr=np.sqrt(var / realisations),
        var_stderr=np.sqrt(np.maximum(m4 - var**2, 0.0) / realisations),
        realisations=realisations,
        samples=samples,
    )


@dataclass(frozen=True)
class PooledMoments:
    """Moments of a pooled traffic Monte Carlo (see :func:`pooled_monte_carlo`), each of shape (K,)."""

    mean: NDArray[np.float64]
    var: NDArray[np.float64]
    mean_stderr: NDArray[np.float64]
    var_stderr: NDArray[np.float64]


def pooled_monte_carlo(plate: SlabPlate, lanes: Sequence[TrafficLane], point: tuple[float, float], times: ArrayLike,
                       *, realisations: int, seed: int, step: float, after_exit: AfterExit,
                       memory: float = 2.0e8, work: float = 3.0e7,
                       progress: "Callable[[int, int], None] | None" = None) -> PooledMoments:
    """E[w] and Var[w] as :func:`traffic_monte_carlo`, in blocks of realisations, reporting progress after each.

    Every realisation draws its own streams (global index r), so the result does not
    depend on the blocking; the moments are those of the pooled samples: sample mean,
    unbiased variance, standard errors s/sqrt(R) and sqrt((m_4 - s^4)/R).  A block is one
    kernel call, and an interrupt (KeyboardInterrupt, SIGTERM) or a progress report waits for it: at most
    256 realisations, ``memory`` bytes of deflection histories and about ``work`` vehicle-steps (about
    0.1 s on one core).

    Parameters
    ----------
    plate, lanes, point, times : as :func:`traffic_monte_carlo` (times (K,), dimensionless).
    realisations : R >= 2. seed : integer seed. step : time step. after_exit : ``"drop"`` or ``"free"``.
    memory : bytes of the histories w(t_k) (8 per realisation and step) one block may hold.
    work : expected vehicles x steps of one block.
    progress : ``progress(done_realisations, R)``.
    """
    t = np.asarray(times, dtype=float)
    t_end = float(t.max())
    n_steps = max(1, int(np.ceil(t_end / step)))
    per_real = max(1.0, sum(ln.arrival_rate for ln in lanes) * t_end)
    chunk = int(max(1, min(256, memory / (8.0 * (n_steps + 1)), work / (per_real * (n_steps + 1)))))
    if realisations < 2:
        raise ValueError("realisations must be >= 2")
    if after_exit not in ("drop", "free"):
        raise ValueError(f"unknown after_exit {after_exit!r}")
    samples = _samples(plate, lanes, point, as_times(t), realisations, seed, 0, step, after_exit, chunk, progress)
    mean = samples.mean(axis=0)
    var = samples.var(axis=0, ddof=1)
    m4 = np.mean((samples - mean) ** 4, axis=0)
    return PooledMoments(mean, var, np.sqrt(var / realisations), np.sqrt(np.maximum(m4 - var**2, 0.0) / realisations))
