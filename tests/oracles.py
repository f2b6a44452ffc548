"""Plain-numpy references of the model right-hand sides, the oracles of the compiled kernels.

The kernels that run live in ``bridgesim/models/<model>.py`` (numba, arrays (component, path)); these
references are written independently, array-wise and in the (path, component) orientation, so a test
compares kernel and oracle to round-off and the reference integrators of the tests stay readable.
Importable from any test (``tests/`` is on ``sys.path`` through ``tests/conftest.py``).
"""

from __future__ import annotations

import numpy as np

from bridgesim.models import bearings as bm


def pasternak_rhs(t: float, y: np.ndarray, m: np.ndarray, p: np.ndarray, out: np.ndarray) -> np.ndarray:
    """Eq. (157) as ``(chi, chi')' = f``: ``y, out`` (paths, 2), ``m`` (paths, 1), ``p`` (8,) ordered as ``PARAMS``."""
    xi, Om0sq, beta, lam, _alpha, F0N, G0N, Om = p
    chi = y[:, 0]
    v = y[:, 1]
    forcing = F0N * np.sin(Om * t) - G0N * np.cos(Om * t)
    out[:, 1] = forcing - 2.0 * xi * v - chi * (Om0sq + beta * chi * chi) - lam * m[:, 0]
    out[:, 0] = v
    return out


def bearings_rhs(t: float, y: np.ndarray, m: np.ndarray, p: np.ndarray, out: np.ndarray) -> np.ndarray:
    """Drift of Eq. (182): ``y, out`` (paths, 2 + m_wind), ``m`` (paths, n_orders), ``p`` (n_p,) or (paths, n_p).

    ``p`` laid out as :func:`bridgesim.models.bearings.param_slices` with ``N_p = m.shape[1]``.
    """
    n_p = m.shape[1]
    n_w = y.shape[1] - 2
    sl = bm.param_slices(n_p, n_w)
    P = np.asarray(p, dtype=float)
    # (paths, 1) columns for per-path p, scalars-as-(1,) for shared p: both broadcast
    g = (lambda name: P[..., sl[name]]) if P.ndim == 2 else (lambda name: P[sl[name]])
    chi = y[:, 0:1]
    v = y[:, 1:2]
    z = y[:, 2:]
    xi = np.sum(g("sigma") * np.cos(z), axis=1, keepdims=True) if n_w else 0.0
    frac = np.sum(g("c_eff") * m, axis=1, keepdims=True) if n_p else 0.0
    Om = g("Omega")
    acc = (
        -(2.0 * g("lam") - g("theta_v1")) * v
        - (1.0 + g("K_b")) * chi
        - g("beta") * chi**3
        - frac
        + g("theta_v2") * v**2
        + g("theta_v0")
        + (g("theta0") + g("theta1") * v) * xi
        + g("F0N") * np.sin(Om * t)
        - g("G0N") * np.cos(Om * t)
    )
    out[:, 0:1] = v
    out[:, 1:2] = acc
    if n_w:
        out[:, 2:] = g("omega")
    return out


def compiled(rhs, t: float, y: np.ndarray, m: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Call a compiled model kernel on (path, component) arrays; ``p`` (n_p,) or (paths, n_p). Returns (paths, n)."""
    P = np.broadcast_to(np.asarray(p, float), (y.shape[0], np.shape(p)[-1]))
    out = np.empty((y.shape[1], y.shape[0]))
    rhs(t, np.ascontiguousarray(y.T), np.ascontiguousarray(m.T), np.ascontiguousarray(P.T), out)
    return out.T


# --- slab traffic Monte Carlo: the numpy implementation the compiled kernel replaced (issue 25) ---------------


def slab_simulate_vehicles(plate, lanes, point, step, n_steps, start, lead, weight, lane_index, owner, n_owners,
                           normals, uniforms, *, after_exit="drop"):
    """Deflection w(x, y, t_k) of superposed vehicles on the grid t_k = k h, Eqs. (131)-(132), (141), in numpy.

    Step by step over every vehicle at once: the reference of
    ``bridgesim.analyses.slab.traffic_kernel`` (which walks the same random streams vehicle by vehicle).

    Parameters
    ----------
    plate, lanes, point
        ``SlabPlate``, sequence of ``TrafficLane`` and the observation point (x, y).
    step, n_steps : float, int
        Grid step h and number of steps K (dimensionless time).
    start : ndarray (V,), int
        Index of the first grid point at or after each arrival.
    lead : ndarray (V,)
        start * h - arrival time, in [0, h).
    weight : ndarray (V,)
        A_ij (multiplied by Gamma_m, which holds kappa).
    lane_index, owner : ndarray (V,), int
        Lane of each vehicle and the realisation (0..n_owners-1) it belongs to.
    n_owners : int
        Realisations R.
    normals : ndarray (V, K + 1)
        Standard normals: column 0 moves the vehicle over its lead interval, column k + 1 over step k -> k + 1.
    uniforms : ndarray (V, K)
        Uniforms for the Brownian-bridge exit test.
    after_exit : {"drop", "free"}
        See ``bridgesim.analyses.slab.traffic_monte_carlo``.

    Returns
    -------
    ndarray, shape (n_owners, K + 1)
    """
    from bridgesim.analyses.slab.traffic_monte_carlo import first_order_hold_propagator

    n_veh = start.size
    out = np.zeros((n_owners, n_steps + 1))
    if n_veh == 0:
        return out
    nm = plate.mode_array
    ns = nm[:, 0].astype(np.float64) * np.pi
    shape = plate.mode_shapes(point[0], point[1])
    prop = first_order_hold_propagator(plate.natural_frequencies(), plate.mu, step)
    eps = np.array([ln.direction for ln in lanes], dtype=np.float64)[lane_index]
    u = np.array([ln.mean_speed for ln in lanes])[lane_index]
    sig = np.array([ln.speed_noise for ln in lanes])[lane_index]
    x_exit = np.array([ln.exit_position for ln in lanes])[lane_index]
    x_entry = np.array([ln.entry_position for ln in lanes])[lane_index]
    gam = np.stack([plate.modal_load_factors(ln.lane_position) for ln in lanes])[lane_index]
    load = gam * weight[:, None]                       # (V, N)
    x = x_entry + eps * u * lead + sig * np.sqrt(lead) * normals[:, 0]
    q = np.zeros((n_veh, nm.shape[0]))
    p = np.zeros_like(q)
    alive = eps * (x_exit - x) > 0.0
    sqrt_h = np.sqrt(step)
    var_h = np.maximum(sig**2 * step, np.finfo(float).tiny)
    f_old = np.sin(ns * x[:, None]) * load
    for k in range(n_steps):
        started = start <= k
        x_new = np.where(started, x + eps * u * step + sig * sqrt_h * normals[:, k + 1], x)
        f_new = np.sin(ns * x_new[:, None]) * load
        on = started if after_exit == "drop" else started & alive
        f0 = np.where(on[:, None], f_old, 0.0)
        f1 = np.where(on[:, None], f_new, 0.0)
        q, p = (prop[:, 0, 0] * q + prop[:, 0, 1] * p + prop[:, 0, 2] * f0 + prop[:, 0, 3] * f1,
                prop[:, 1, 0] * q + prop[:, 1, 1] * p + prop[:, 1, 2] * f0 + prop[:, 1, 3] * f1)
        gap0 = np.maximum(eps * (x_exit - x), 0.0)
        gap1 = np.maximum(eps * (x_exit - x_new), 0.0)
        crossed = uniforms[:, k] < np.exp(-2.0 * gap0 * gap1 / var_h)
        alive = np.where(started, alive & (gap1 > 0.0) & ~crossed, alive)
        x = x_new
        f_old = f_new
        counted = (start <= k + 1) & alive if after_exit == "drop" else start <= k + 1
        contrib = np.where(counted, q @ shape, 0.0)
        out[:, k + 1] = np.bincount(owner, weights=contrib, minlength=n_owners)
    return out


def slab_traffic_samples(plate, lanes, point, times, *, realisations, seed, path_offset=0, step=1e-3,
                         after_exit="drop", chunk=256):
    """w at ``times`` of every realisation, shape (R, K), by :func:`slab_simulate_vehicles` (the numpy path of 2026).

    Realisation r (global index path_offset + r) draws, lane by lane from ``realisation_rng(seed, r, j)``, its
    arrivals and weights, then ``standard_normal((k, K + 1))`` and ``uniform(size=(k, K))``: the streams the
    compiled kernel reproduces.  ``chunk`` realisations are simulated together (16 bytes per vehicle and step).
    """
    from bridgesim.analyses.slab.traffic_monte_carlo import as_times
    from bridgesim.loads.poisson_traffic import realisation_rng, sample_lane_arrivals

    t = as_times(times)
    t_end = float(t.max())
    n_steps = max(1, int(np.ceil(t_end / step)))
    h = t_end / n_steps if t_end > 0.0 else step
    grid = np.arange(n_steps + 1) * h
    samples = np.empty((realisations, t.size))
    for c0 in range(0, realisations, chunk):
        rc = min(chunk, realisations - c0)
        starts, leads, weights, lane_idx, owners, normals, uniforms = [], [], [], [], [], [], []
        for r in range(rc):
            for j, lane in enumerate(lanes):
                rng = realisation_rng(seed, path_offset + c0 + r, j)
                arr = sample_lane_arrivals(lane, t_end, rng)
                k = arr.times.size
                if k == 0:
                    continue
                st = np.ceil(arr.times / h).astype(np.int64)
                starts.append(st)
                leads.append(st * h - arr.times)
                weights.append(arr.weights)
                lane_idx.append(np.full(k, j, dtype=np.int64))
                owners.append(np.full(k, r, dtype=np.int64))
                normals.append(rng.standard_normal((k, n_steps + 1)))
                uniforms.append(rng.uniform(size=(k, n_steps)))
        if starts:
            w = slab_simulate_vehicles(
                plate, lanes, point, h, n_steps,
                np.concatenate(starts), np.concatenate(leads), np.concatenate(weights),
                np.concatenate(lane_idx), np.concatenate(owners), rc,
                np.concatenate(normals), np.concatenate(uniforms), after_exit=after_exit,
            )
        else:
            w = np.zeros((rc, n_steps + 1))
        for i in range(rc):
            samples[c0 + i] = np.interp(t, grid, w[i])
    return samples


def coupled_rhs(system, speed: float, approach: float, grid, realisation: int = 0):
    """Plain-numpy twin of the coupled vehicle-bridge equations (V1)-(V4) of ``bridgesim.models.vbi``, for
    ``scipy.integrate.solve_ivp`` (moving forces and tyred axles; no moving masses), evaluating the mode shapes
    at the wheels at every call: the reference of the compiled passage kernel.  ``system`` is a
    ``bridgesim.models.vbi.VbiSystem``, ``grid`` a ``bridgesim.loads.roughness`` profile grid.

    Returns
    -------
    callable ``f(t, y) -> dy/dt`` with y = (q, qd, z, zd), t = 0 when the front axle is at -approach.
    """
    veh = system.vehicle
    if np.any(veh.rigid_mass > 0):
        raise ValueError("coupled_rhs does not handle moving masses")
    omega = np.asarray(system.modes.omega, float)
    zeta = np.asarray(system.modes.zeta, float) * np.ones_like(omega)
    nm, nv = omega.size, veh.n_dof
    minv = np.linalg.inv(veh.mass) if nv else np.zeros((0, 0))
    w_st = system.static_loads
    tyred = np.flatnonzero(veh.axle_dof >= 0)
    d = veh.axle_dof[tyred]
    sel = np.zeros((nv, veh.n_axles))
    sel[d, tyred] = 1.0
    unilateral = system.contact == "unilateral"

    def f(t: float, y: np.ndarray) -> np.ndarray:
        q, qd, z, zd = y[:nm], y[nm:2 * nm], y[2 * nm:2 * nm + nv], y[2 * nm + nv:]
        x = -approach + speed * t - veh.axle_offset
        phi = system.shapes(x, 0)
        dphi = system.shapes(x, 1)
        r, rp, _ = grid(x, realisation)
        c = phi.T @ q + r
        cd = phi.T @ qd + speed * (dphi.T @ q) + speed * rp
        fd = np.zeros(veh.n_axles)
        fd[tyred] = veh.tyre_stiffness[tyred] * (c[tyred] - z[d]) + veh.tyre_damping[tyred] * (cd[tyred] - zd[d])
        if unilateral:
            fd = np.maximum(fd, -w_st)
        force = w_st + fd
        qdd = -2 * zeta * omega * qd - omega**2 * q - phi @ force
        zdd = minv @ (sel @ fd - veh.stiffness @ z - veh.damping @ zd) if nv else np.zeros(0)
        return np.concatenate([qd, qdd, zd, zdd])

    return f
