r"""The compiled traffic Monte Carlo of the slab: every vehicle of a block of realisations, one numba kernel.

It computes what the numpy implementation of 2026 did (kept as the oracle
``tests/oracles.py::slab_simulate_vehicles``), vehicle by vehicle instead of
step by step, with the same random numbers.

Model, Eqs. (127), (131)-(132), (141): vehicle ``v`` of lane ``j`` arrives at
:math:`t_v` with weight :math:`A_v`, moves as
:math:`x_{k+1} = x_k + \varepsilon_j u_{0j} h + \sigma_{vj}\sqrt{h}\,\xi_{k+1}` from the entry edge, and
forces each mode :math:`(n, m)`,

.. math::
    \chi'' + \mu\chi' + \omega_{nm}^2\chi = A_v \Gamma_m(y_{0j}) \sin(n\pi x_v(t)),

propagated exactly for a force linear over the step (first-order hold):
:math:`(\chi, \chi')_{k+1} = P_{:,0}\chi_k + P_{:,1}\chi'_k + P_{:,2} f_k + P_{:,3} f_{k+1}`
(``first_order_hold_propagator``).  The vehicle leaves at the first step whose
end point is past the far edge, or earlier with the Brownian-bridge crossing
probability :math:`\exp(-2 g_k g_{k+1} / (\sigma_v^2 h))` (:math:`g` the
distances to the edge before and after the step; it has left if a uniform
:math:`U_k` falls below it).  ``after_exit`` as in
:mod:`bridgesim.analyses.slab.traffic_monte_carlo`: "drop" counts
:math:`\sum_{nm}\phi_{nm}\chi` only while the vehicle is on the plate (its force
acts throughout, Eqs. (142)-(143)); "free" removes the force at the exit and
counts the free vibration after it.  The deflection of a realisation is the sum
over its vehicles, accumulated in vehicle order (lane by lane) while they are on
the plate; with "free", the vehicles that have left are summed into one modal
state (the plate is linear) that is propagated once per step for all of them.

Random numbers: realisation ``r``, lane ``j`` drew, after its arrivals and
weights, ``normals = rng.standard_normal((k, K + 1))`` (column 0 for the lead
interval, column ``k + 1`` for step ``k``) and then ``uniforms = rng.uniform(size=(k,
K))``.  The kernel takes the PCG64 state after the weights
(:func:`bridgesim.solvers.pcg64.stream_words`) and walks the same stream
(:mod:`bridgesim.solvers.pcg64`): a first pass steps over the normals, noting
where each vehicle's row and its first used column begin (normals cannot be
jumped, see there) and where the uniforms begin; the second pass draws, per
vehicle, only the normals and uniforms it uses (uniforms by jumping ahead).  A
vehicle on the plate for 2000 of 30 000 steps tests its 30 001 normals, computes
2000 of them and 2000 of its 30 000 uniforms, and jumps over the others.

Floating point: the positions and the exit tests repeat the numpy code's
operations in its order, without contraction into FMA (an exit decided
differently would change a result by far more than round-off); only ``sin``
(:func:`bridgesim.fastmath.fast_sin`, about 1 ulp), ``exp`` (libm, called only
where its argument exceeds -750; below, it is 0.0), the modal sum :math:`\sum \phi\chi`
(sequential here, BLAS there) and, with "free", the order in which the left
vehicles are summed may round differently, so results agree with the numpy code
to round-off (measured: 4e-15 of max |E[w]|).  Each ``prange``
iteration is one realisation with its own streams, so results are the same
for every thread count.

Glossary
--------
K : steps of the grid ``t_k = k h``; N : modes; L : lanes; R : realisations of the block
s_v : first grid index at or after the arrival (``start``); lead = s_v h - t_v in [0, h)
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from bridgesim.fastmath import fast_sin
from bridgesim.solvers.pcg64 import advance, next_double, skip_normals, standard_normal

__all__ = ["run_kernel"]

#: exp(z) is 0.0 in float64 below z = -745.2: the crossing test u < 0.0 is then false without calling exp
_EXP_UNDERFLOW = -750.0


def _make_kernel_py(dep_token: int):
    """Return the kernel's Python source closing over ``dep_token`` (a hash of the inlined helper modules).

    numba's disk cache keys a function on its own source file and closure variables, not on the
    helpers it inlines (``pcg64.py``, ``fastmath.py``); ``dep_token`` ties the cached kernel to them,
    as in :mod:`bridgesim.solvers.ensemble`.
    """

    def _kernel_py(n_steps, step, sqrt_h, drop, counts, streams, start, lead, weight, eu, sig, var_h, x_entry,
                   x_exit, eps, gam, n_pi, n_of, shape, prop, out):  # pragma: no cover - compiled by numba
        if dep_token == -1:  # never true; ties numba's cache key to the helper sources
            return
        R, L = counts.shape
        N = n_of.shape[0]
        D = n_pi.shape[0]
        n_veh_max = 0
        for r in range(R):
            for j in range(L):
                n_veh_max = max(n_veh_max, counts[r, j])
        p00, p01, p02, p03 = prop[:, 0, 0].copy(), prop[:, 0, 1].copy(), prop[:, 0, 2].copy(), prop[:, 0, 3].copy()
        p10, p11, p12, p13 = prop[:, 1, 0].copy(), prop[:, 1, 1].copy(), prop[:, 1, 2].copy(), prop[:, 1, 3].copy()
        # vehicle offsets of every (realisation, lane), vehicles ordered by realisation then lane
        off = np.zeros(R * L + 1, dtype=np.int64)
        for r in range(R):
            for j in range(L):
                off[r * L + j + 1] = off[r * L + j] + counts[r, j]
        for r in prange(R):
            w = out[r]
            rows = np.empty((max(n_veh_max, 1), 4), dtype=np.uint64)  # state at column 0 and at column s_v + 1
            load = np.empty(N)
            f_old = np.empty(N)
            f_new = np.empty(N)
            sn = np.empty(D)  # sin(n pi x) of each distinct n: modes (n, 1..M) share it
            q = np.empty(N)
            p = np.empty(N)
            n_r = off[r * L + L] - off[r * L]
            dk = np.empty(max(n_r, 1), dtype=np.int64)  # "free": step index and modal state of each vehicle at its exit
            dq = np.empty((max(n_r, 1), N))
            dp = np.empty((max(n_r, 1), N))
            nd = 0
            for j in range(L):
                k_rj = counts[r, j]
                if k_rj == 0:
                    continue
                o = off[r * L + j]
                c_hi = streams[r, j, 2]
                c_lo = streams[r, j, 3]
                # pass 1: walk the (k, K + 1) normals, noting each row's start and first used column
                s_hi = streams[r, j, 0]
                s_lo = streams[r, j, 1]
                for i in range(k_rj):
                    sv = start[o + i]
                    rows[i, 0] = s_hi
                    rows[i, 1] = s_lo
                    s_hi, s_lo = skip_normals(s_hi, s_lo, c_hi, c_lo, 1 + sv)
                    rows[i, 2] = s_hi
                    rows[i, 3] = s_lo
                    s_hi, s_lo = skip_normals(s_hi, s_lo, c_hi, c_lo, n_steps - sv)
                u_hi, u_lo = s_hi, s_lo  # the uniforms follow the normals
                ej = eps[j]
                dj = eu[j] * step
                bj = sig[j] * sqrt_h
                vj = var_h[j]
                xe = x_exit[j]
                # pass 2: each vehicle from its arrival
                for i in range(k_rj):
                    v = o + i
                    sv = start[v]
                    _s_hi, _s_lo, z0 = standard_normal(rows[i, 0], rows[i, 1], c_hi, c_lo)
                    x = (x_entry[j] + eu[j] * lead[v]) + (sig[j] * math.sqrt(lead[v])) * z0
                    alive = ej * (xe - x) > 0.0
                    if not alive:
                        continue  # never on the plate: no force (free) or never counted (drop)
                    s_hi, s_lo = rows[i, 2], rows[i, 3]
                    b_hi, b_lo = advance(u_hi, u_lo, c_hi, c_lo, i * n_steps + sv)
                    for d in range(D):
                        sn[d] = fast_sin(n_pi[d] * x)
                    for m in range(N):
                        load[m] = gam[j, m] * weight[v]
                        f_old[m] = sn[n_of[m]] * load[m]
                        q[m] = 0.0
                        p[m] = 0.0
                    k = sv
                    while k < n_steps:
                        s_hi, s_lo, z = standard_normal(s_hi, s_lo, c_hi, c_lo)
                        x_new = (x + dj) + bj * z
                        for d in range(D):
                            sn[d] = fast_sin(n_pi[d] * x_new)
                        for m in range(N):
                            f_new[m] = sn[n_of[m]] * load[m]
                        c = 0.0
                        for m in range(N):
                            qm = q[m]
                            pm = p[m]
                            q[m] = ((p00[m] * qm + p01[m] * pm) + p02[m] * f_old[m]) + p03[m] * f_new[m]
                            p[m] = ((p10[m] * qm + p11[m] * pm) + p12[m] * f_old[m]) + p13[m] * f_new[m]
                            c += q[m] * shape[m]
                        gap0 = max(ej * (xe - x), 0.0)
                        gap1 = max(ej * (xe - x_new), 0.0)
                        b_hi, b_lo, uk = next_double(b_hi, b_lo, c_hi, c_lo)
                        a = ((-2.0 * gap0) * gap1) / vj
                        crossed = a > _EXP_UNDERFLOW and uk < math.exp(a)
                        alive = gap1 > 0.0 and not crossed
                        k += 1
                        if alive or not drop:
                            w[k] += c
                        if not alive:
                            break
                        x = x_new
                        for m in range(N):
                            f_old[m] = f_new[m]
                    if drop or k == n_steps:
                        continue
                    # left at step k - 1: its free vibration joins the realisation's sum of left vehicles
                    dk[nd] = k
                    for m in range(N):
                        dq[nd, m] = q[m]
                        dp[nd, m] = p[m]
                    nd += 1
            if nd > 0:
                # free vibration of the vehicles that have left (the plate is linear: one sum, one propagation)
                order = np.argsort(dk[:nd], kind="mergesort")
                for m in range(N):
                    q[m] = 0.0
                    p[m] = 0.0
                ptr = 0
                k = dk[order[0]]
                while k < n_steps:
                    while ptr < nd and dk[order[ptr]] == k:
                        for m in range(N):
                            q[m] += dq[order[ptr], m]
                            p[m] += dp[order[ptr], m]
                        ptr += 1
                    c = 0.0
                    for m in range(N):
                        qm = q[m]
                        pm = p[m]
                        q[m] = p00[m] * qm + p01[m] * pm
                        p[m] = p10[m] * qm + p11[m] * pm
                        c += q[m] * shape[m]
                    k += 1
                    w[k] += c

    return _kernel_py


_KERNEL = None


def _get_kernel():
    """Compile (or load from numba's disk cache) the kernel on first use."""
    global _KERNEL
    if _KERNEL is None:
        import bridgesim.fastmath as _fastmath_mod
        import bridgesim.solvers.pcg64 as _pcg_mod
        from bridgesim.solvers.cache_token import source_token

        token = source_token(_pcg_mod, _fastmath_mod)
        _KERNEL = njit(parallel=True, cache=True, error_model="numpy", nogil=True)(_make_kernel_py(token))
    return _KERNEL


def run_kernel(n_steps: int, step: float, drop: bool, counts: np.ndarray, streams: np.ndarray, start: np.ndarray,
               lead: np.ndarray, weight: np.ndarray, constants: dict[str, np.ndarray]) -> np.ndarray:
    """Deflection histories of a block of realisations on the grid t_k = k h, Eqs. (131)-(132), (141).

    Parameters
    ----------
    n_steps, step : int, float
        K steps of h (dimensionless time).
    drop : bool
        True for after_exit "drop", False for "free".
    counts : ndarray of int64, shape (R, L)
        Vehicles of realisation r on lane j.
    streams : ndarray of uint64, shape (R, L, 4)
        PCG64 words of (r, j) after its arrivals and weights (:func:`bridgesim.solvers.pcg64.stream_words`).
    start, lead, weight : ndarray, shape (V,)
        s_v (int64), lead s_v h - t_v in [0, h) and A_v, vehicles ordered by realisation, then lane, then arrival.
    constants : dict of ndarray
        ``bridgesim.analyses.slab.traffic_monte_carlo.kernel_constants``: per lane (L,) ``eu`` = eps u_0,
        ``sig``, ``var_h``, ``x_entry``, ``x_exit``, ``eps``; ``gam`` (L, N), Gamma_m of Eq. (133); per mode (N,)
        ``ns`` = n pi and ``shape`` at the point; ``prop`` (N, 2, 4), the first-order-hold propagator.

    Returns
    -------
    ndarray, shape (R, K + 1)
        w(x, y, t_k), dimensionless.
    """
    R = counts.shape[0]
    out = np.zeros((R, n_steps + 1))
    c = np.ascontiguousarray
    k = {name: c(constants[name], dtype=np.float64) for name in
         ("eu", "sig", "var_h", "x_entry", "x_exit", "eps", "gam", "ns", "shape", "prop")}
    n_pi, n_of = np.unique(k["ns"], return_inverse=True)  # the distinct n pi: one sine each per step
    _get_kernel()(int(n_steps), float(step), math.sqrt(step), bool(drop), c(counts, dtype=np.int64),
                  c(streams, dtype=np.uint64), c(start, dtype=np.int64), c(lead, dtype=np.float64),
                  c(weight, dtype=np.float64), k["eu"], k["sig"], k["var_h"], k["x_entry"], k["x_exit"], k["eps"],
                  k["gam"], n_pi, n_of.astype(np.int64).reshape(-1), k["shape"], k["prop"], out)
    return out
