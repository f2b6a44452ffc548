r"""Vehicle-bridge interaction (VBI): bridge modes and vehicle coordinates integrated together.

Equations (upward positive; x = 0 at the left end of the deck, length :math:`L`)
------------------------------------------------------------------------------
Deck :math:`u(x, t) = \sum_n \phi_n(x) q_n(t)` with mass-normalised modes (``BeamModes``)

.. math:: \ddot q_n + 2\zeta_n\omega_n\dot q_n + \omega_n^2 q_n = -\sum_a F_a\,\phi_n(x_a), \tag{V1}

vehicle (:mod:`bridgesim.loads.vehicles`, coordinates from the static equilibrium)

.. math:: M_v\ddot z + C_v\dot z + K_v z = \sum_a e_{d(a)} f_a, \tag{V2}

contact at wheel :math:`a`, at :math:`x_a(t) = -\ell_{app} + v t - o_a` (approach length
:math:`\ell_{app}`, axle offset :math:`o_a`), a point on the deflected deck plus the profile
:math:`r`:

.. math:: c_a = u(x_a, t) + r(x_a), \qquad
          \dot c_a = \sum_n \bigl(\phi_n(x_a)\dot q_n + v\,\phi_n'(x_a) q_n\bigr) + v\,r'(x_a), \tag{V3}

.. math:: f_a = k_{t,a}(c_a - z_{d(a)}) + c_{t,a}(\dot c_a - \dot z_{d(a)}), \qquad F_a = W_a + f_a. \tag{V4}

:math:`F_a` is the tyre (contact) force, compression positive; a loss of contact is :math:`F_a < 0`.
With ``contact="bilateral"`` (VBI-2D's convention) the tyre may pull and every loss is counted and
reported; with ``"unilateral"`` the force is clipped, :math:`F_a = \max(F_a, 0)`, so the wheel
flies.  A moving force has :math:`F_a = W_a`.  A moving mass :math:`m_a` follows the deck,
:math:`F_a = m_a(g + \ddot c_a)` with
:math:`\ddot c_a = \sum_n(\phi_n\ddot q_n + 2v\phi_n'\dot q_n + v^2\phi_n'' q_n) + v^2 r''`, which
moves :math:`m_a\phi\phi^T` to the left of (V1) (solved by Gaussian elimination at every stage).
Off the deck :math:`\phi_n = 0`.  The beam is at rest until the first axle arrives.

Scheme
------
Classical RK4 (fixed step :math:`h`) on the first-order system :math:`y = (q, \dot q, z, \dot z)`.
Why: the coupled system is time-varying (the contact points move) and mildly stiff only through the
highest kept mode; an explicit fourth-order scheme needs no linear solve (a Newmark scheme would
factorise the coupled matrix at every step), is exactly reproducible, and runs thousands of
passages in parallel numba kernels (called over blocks of roads, see :func:`run_batch`).  The mode
shapes (and slopes) at every wheel are tabulated at each stage time :math:`t_k + \{0, h/2, h\}`
from ``BeamModes.shape`` (exact, not interpolated).  The approach (vehicle only, deck at rest) uses
the largest step :math:`\le` ``approach_dt`` that ends exactly when the first axle reaches the deck.
Stability needs :math:`h\,\omega_{max} < 2\sqrt2` (:data:`bridgesim.solvers.stability.RK4_IMAGINARY_LIMIT`).
The order (4) is tested in ``tests/models/test_vbi.py``.

Glossary
--------
q, z     modal and vehicle coordinates [m (mass-normalised: kg^1/2 m), m or rad]
W_a      static axle load [N];  F_a contact force [N];  f_a its dynamic part
v        speed [m/s];  h step [s]
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal, Protocol

import numpy as np
from numba import njit, prange
from numpy.typing import NDArray

from bridgesim.loads.roughness import ProfileGrid
from bridgesim.loads.vehicles import STANDARD_GRAVITY, Vehicle

__all__ = [
    "Modes",
    "VbiSystem",
    "PassageTables",
    "passage_tables",
    "static_response",
    "initial_vehicle_state",
    "run_batch",
    "run_history",
]

#: |h omega| below which classical RK4 is stable for an undamped oscillator (2 sqrt 2)


class Modes(Protocol):
    """The ``BeamModes`` interface (bridgesim.models.beam)."""

    omega: np.ndarray
    zeta: np.ndarray

    def shape(self, x: np.ndarray) -> np.ndarray:
        """Mass-normalised mode shapes at x [m], shape (n_modes, len(x))."""


@dataclass(frozen=True)
class VbiSystem:
    """A bridge and the vehicle (or convoy) crossing it.

    Attributes
    ----------
    modes : Modes
        Mass-normalised modes, ``shape(x)`` of shape (n_modes, len(x)).
    length : float
        Deck length L [m] (sum of the spans).
    vehicle : Vehicle
    gravity : float
        g [m s-2].
    contact : {"bilateral", "unilateral"}
    """

    modes: Any
    length: float
    vehicle: Vehicle
    gravity: float = STANDARD_GRAVITY
    contact: Literal["bilateral", "unilateral"] = "bilateral"

    @property
    def static_loads(self) -> NDArray[np.float64]:
        """W_a [N], shape (n_axles,)."""
        return self.vehicle.static_axle_loads(self.gravity)

    def shapes(self, x: NDArray[np.float64], derivative: int = 0) -> NDArray[np.float64]:
        """phi_n^(derivative)(x), shape (n_modes, len(x)), zero off the deck.

        Slopes and curvatures come from ``modes.slope`` / ``modes.curvature`` when provided, else
        from central differences of ``shape`` with step 1e-5 L (error ~1e-10 relative).
        """
        x = np.asarray(x, dtype=float)
        on = (x >= 0.0) & (x <= self.length)
        xc = np.clip(x, 0.0, self.length)
        name = {0: "shape", 1: "slope", 2: "curvature"}[derivative]
        fn = getattr(self.modes, name, None)
        if fn is not None:
            vals = np.asarray(fn(xc), dtype=float)
        else:
            d = 1e-5 * self.length
            f = self.modes.shape
            if derivative == 1:
                vals = (np.asarray(f(xc + d)) - np.asarray(f(xc - d))) / (2 * d)
            else:
                vals = (np.asarray(f(xc + d)) - 2 * np.asarray(f(xc)) + np.asarray(f(xc - d))) / d**2
        return np.where(on[None, :], vals.reshape(len(self.modes.omega), -1), 0.0)


@dataclass(frozen=True)
class PassageTables:
    """Time grids and mode-shape tables of each speed.

    Attributes
    ----------
    speeds : ndarray, shape (n_speeds,) [m/s]
    dt : float
        Step on the deck [s].
    approach : float
        Approach length [m].
    t_on : ndarray (n_speeds,)
        Time the first axle reaches the deck [s] (= approach / v).
    n_approach : ndarray of int (n_speeds,)
        Approach steps, of length ``t_on / n_approach``.
    n_steps : ndarray of int (n_speeds,)
        Steps on the deck, until the last axle has left plus the free-vibration time.
    phi, dphi, ddphi : ndarray, shape (n_speeds, 2 max(n_steps) + 1, n_axles, n_modes)
        phi_n(x_a), phi_n'(x_a), phi_n''(x_a) at t_on + j h/2 (ddphi: shape (1, 1, 1, 1) unless a
        moving mass needs it).
    """

    speeds: NDArray[np.float64]
    dt: float
    approach: float
    t_on: NDArray[np.float64]
    n_approach: NDArray[np.int64]
    n_steps: NDArray[np.int64]
    phi: NDArray[np.float64]
    dphi: NDArray[np.float64]
    ddphi: NDArray[np.float64]

    def times(self, s: int) -> NDArray[np.float64]:
        """Node times on the deck for speed index s [s], shape (n_steps[s] + 1,)."""
        return self.t_on[s] + self.dt * np.arange(self.n_steps[s] + 1)

    def positions(self, s: int, offsets: NDArray[np.float64]) -> NDArray[np.float64]:
        """Axle positions [m] at the nodes, shape (n_steps[s] + 1, n_axles)."""
        return -self.approach + self.speeds[s] * self.times(s)[:, None] - offsets[None, :]


def passage_tables(system: VbiSystem, speeds: NDArray[np.float64], dt: float, approach: float,
                   free_time: float = 0.0, approach_dt: float | NDArray[np.float64] | None = None) -> PassageTables:
    """Tabulate the mode shapes at every wheel and stage time, Eq. (V1), (V3).

    Parameters
    ----------
    speeds : (n_speeds,) [m/s]
    dt : step on the deck [s]
    approach : approach length [m] travelled by the front axle before the deck
    free_time : time after the last axle left [s]
    approach_dt : largest step of the vehicle-only approach [s], one value or one per speed (default dt)
    """
    speeds = np.asarray(speeds, dtype=float)
    veh = system.vehicle
    reach = veh.length + system.length
    t_on = approach / speeds
    ha = np.full(speeds.shape, dt) if approach_dt is None else np.maximum(dt, np.broadcast_to(approach_dt, speeds.shape))
    n_app = np.where(t_on > 0, np.ceil(t_on / ha - 1e-9), 0).astype(np.int64)
    n_steps = np.ceil((reach / speeds + free_time) / dt - 1e-9).astype(np.int64)
    rows = 2 * int(n_steps.max()) + 1
    na, nm = veh.n_axles, len(system.modes.omega)
    phi = np.zeros((speeds.size, rows, na, nm))
    dphi = np.zeros_like(phi)
    need_dd = bool(np.any(veh.rigid_mass > 0))
    ddphi = np.zeros_like(phi) if need_dd else np.zeros((1, 1, 1, 1))
    for s, v in enumerate(speeds):
        r = 2 * int(n_steps[s]) + 1
        x = (v * 0.5 * dt * np.arange(r))[:, None] - veh.axle_offset[None, :]
        phi[s, :r] = system.shapes(x.ravel(), 0).T.reshape(r, na, nm)
        dphi[s, :r] = system.shapes(x.ravel(), 1).T.reshape(r, na, nm)
        if need_dd:
            ddphi[s, :r] = system.shapes(x.ravel(), 2).T.reshape(r, na, nm)
    return PassageTables(speeds, float(dt), float(approach), t_on, n_app, n_steps, phi, dphi, ddphi)


def static_response(system: VbiSystem, tables: PassageTables, s: int, points: NDArray[np.float64]) -> NDArray[np.float64]:
    r"""Quasi-static deck displacement (upward) [m] at ``points``.

    Under the static axle loads moving at
    speed index s: :math:`u_{st}(x_p, t) = -\sum_n \phi_n(x_p) \sum_a W_a \phi_n(x_a)/\omega_n^2`,
    shape (n_steps[s] + 1, n_points), with the same modes as the dynamic solution.
    """
    w = system.static_loads
    phi_p = system.shapes(np.asarray(points, float))  # (nm, np)
    rows = tables.phi[s, : 2 * tables.n_steps[s] + 1 : 2]  # (nodes, na, nm)
    modal = np.einsum("kan,a->kn", rows, w) / system.modes.omega**2
    return -modal @ phi_p


def initial_vehicle_state(system: VbiSystem, grid: ProfileGrid, approach: float) -> NDArray[np.float64]:
    r"""Static equilibrium of the vehicle on the profile at its start [m].

    Shape (n_realisations, n_dof):
    :math:`(K_v + \sum k_t e e^T) z_0 = \sum_a k_{t,a} e_a r(x_a(0))`, velocities zero.
    """
    veh = system.vehicle
    nr = grid.z.shape[0]
    if not veh.n_dof:
        return np.zeros((nr, 0))
    r = grid(-approach - veh.axle_offset, None)[0]  # (nr, na)
    rhs = np.zeros((nr, veh.n_dof))
    for a in np.flatnonzero(veh.axle_dof >= 0):
        rhs[:, veh.axle_dof[a]] += veh.tyre_stiffness[a] * r[:, a]
    return np.linalg.solve(veh.total_stiffness(), rhs.T).T


# --------------------------------------------------------------------------------------------
# numba kernel
# --------------------------------------------------------------------------------------------


@njit(cache=True, error_model="numpy")
def _hermite(z, zp, x0, dx, x):  # pragma: no cover - compiled
    """Cubic Hermite (r, r', r'') of one profile row at x (never extrapolated: clamped to the grid's ends)."""
    s = (x - x0) / dx
    n = z.shape[0]
    i = int(math.floor(s))
    if i < 0:
        i = 0
    elif i > n - 2:
        i = n - 2
    u = min(max(s - i, 0.0), 1.0)
    z0 = z[i]
    z1 = z[i + 1]
    m0 = zp[i] * dx
    m1 = zp[i + 1] * dx
    u2 = u * u
    u3 = u2 * u
    r = (2 * u3 - 3 * u2 + 1) * z0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * z1 + (u3 - u2) * m1
    rp = ((6 * u2 - 6 * u) * z0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * z1 + (3 * u2 - 2 * u) * m1) / dx
    rpp = ((12 * u - 6) * z0 + (6 * u - 4) * m0 + (-12 * u + 6) * z1 + (6 * u - 2) * m1) / (dx * dx)
    return r, rp, rpp


@njit(cache=True, error_model="numpy")
def _solve(a, b):  # pragma: no cover - compiled
    """Solve a x = b in place (Gaussian elimination, partial pivoting); b becomes x."""
    n = b.shape[0]
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(a[i, k]) > abs(a[p, k]):
                p = i
        if p != k:
            for j in range(n):
                a[k, j], a[p, j] = a[p, j], a[k, j]
            b[k], b[p] = b[p], b[k]
        for i in range(k + 1, n):
            m = a[i, k] / a[k, k]
            for j in range(k, n):
                a[i, j] -= m * a[k, j]
            b[i] -= m * b[k]
    for k in range(n - 1, -1, -1):
        s = b[k]
        for j in range(k + 1, n):
            s -= a[k, j] * b[j]
        b[k] = s / a[k, k]


@njit(cache=True, error_model="numpy")
def _passage(s, r, speeds, dt, approach, t_on, n_app, n_steps, phi, dphi, ddphi, pz, pzp, x0, dx, z0, omega2, cmod,
             ak, ac, minv, dof, kt, ct, w_static, mr, offset, rigid, unilateral, g, phi_pts, body,
             record, h_y, h_dy, h_f, stats):  # pragma: no cover - compiled
    """One passage (speed index s, realisation r): approach, then the deck.

    Statistics in ``stats``:
    [max deflection at each point..., max F/W, min F/W, loss events, rms body acceleration].
    """
    nm = omega2.shape[0]
    nv = ak.shape[0]
    na = dof.shape[0]
    npt = phi_pts.shape[1]
    n = 2 * nm + 2 * nv
    iz = 2 * nm
    izd = 2 * nm + nv
    v = speeds[s]
    y = np.zeros(n)
    yt = np.empty(n)
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    force = np.empty(na)
    fdyn = np.empty(na)
    amat = np.empty((nm, nm))
    bvec = np.empty(nm)
    prz = pz[r]
    przp = pzp[r]
    dd = ddphi.shape[1] > 1
    sd = s if dd else 0

    def rates(t, yy, on, row, out):
        # (V1)-(V4) at one stage; contact forces into force[]
        for a in range(na):
            r_, rp, rpp = _hermite(prz, przp, x0, dx, -approach + v * t - offset[a])
            w = 0.0
            wd = 0.0
            if on:
                for m in range(nm):
                    w += phi[s, row, a, m] * yy[m]
                    wd += phi[s, row, a, m] * yy[nm + m] + v * dphi[s, row, a, m] * yy[m]
            d = dof[a]
            f = 0.0
            if d >= 0:
                f = kt[a] * (w + r_ - yy[iz + d]) + ct[a] * (wd + v * rp - yy[izd + d])
                if unilateral and w_static[a] + f < 0.0:
                    f = -w_static[a]
            elif mr[a] > 0.0:
                # convective part of the contact acceleration; phi . qdd is added after the solve
                e = v * v * rpp
                if on:
                    for m in range(nm):
                        e += 2.0 * v * dphi[s, row, a, m] * yy[nm + m] + v * v * ddphi[sd, row if dd else 0, a, m] * yy[m]
                f = mr[a] * e
            fdyn[a] = f
            force[a] = w_static[a] + f
        for i in range(nv):
            acc = 0.0
            for j in range(nv):
                acc -= ak[i, j] * yy[iz + j] + ac[i, j] * yy[izd + j]
            for a in range(na):
                if dof[a] >= 0:
                    acc += minv[i, dof[a]] * fdyn[a]
            out[iz + i] = yy[izd + i]
            out[izd + i] = acc
        for m in range(nm):
            out[m] = yy[nm + m]
        if not on:
            for m in range(nm):
                out[nm + m] = 0.0
            return
        for m in range(nm):
            b = -cmod[m] * yy[nm + m] - omega2[m] * yy[m]
            for a in range(na):
                b -= force[a] * phi[s, row, a, m]
            bvec[m] = b
        if rigid:
            for i in range(nm):
                for j in range(nm):
                    amat[i, j] = 1.0 if i == j else 0.0
            for a in range(na):
                if mr[a] > 0.0:
                    for i in range(nm):
                        for j in range(nm):
                            amat[i, j] += mr[a] * phi[s, row, a, i] * phi[s, row, a, j]
            _solve(amat, bvec)
            for a in range(na):
                if mr[a] > 0.0:
                    acc = 0.0
                    for m in range(nm):
                        acc += phi[s, row, a, m] * bvec[m]
                    fdyn[a] += mr[a] * acc
                    force[a] = w_static[a] + fdyn[a]
        for m in range(nm):
            out[nm + m] = bvec[m]

    for i in range(nv):
        y[iz + i] = z0[r, i]
    # approach: vehicle only (the deck is at rest and unloaded)
    na_steps = n_app[s]
    if na_steps > 0:
        ha = t_on[s] / na_steps
        for j in range(na_steps):
            t = j * ha
            rates(t, y, False, 0, k1)
            for i in range(n):
                yt[i] = y[i] + 0.5 * ha * k1[i]
            rates(t + 0.5 * ha, yt, False, 0, k2)
            for i in range(n):
                yt[i] = y[i] + 0.5 * ha * k2[i]
            rates(t + 0.5 * ha, yt, False, 0, k3)
            for i in range(n):
                yt[i] = y[i] + ha * k3[i]
            rates(t + ha, yt, False, 0, k4)
            for i in range(n):
                y[i] += ha / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    for p in range(npt):
        stats[p] = -np.inf
    fmax = -np.inf
    fmin = np.inf
    losses = 0.0
    acc2 = 0.0
    in_contact = np.ones(na, dtype=np.bool_)
    nk = n_steps[s]
    for k in range(nk + 1):
        t = t_on[s] + k * dt
        j0 = 2 * k
        rates(t, y, True, j0, k1)
        for p in range(npt):
            u = 0.0
            for m in range(nm):
                u += phi_pts[m, p] * y[m]
            if -u > stats[p]:
                stats[p] = -u
        for a in range(na):
            if w_static[a] > 0.0:
                ratio = force[a] / w_static[a]
                fmax = max(fmax, ratio)
                fmin = min(fmin, ratio)
            # <= : a unilateral tyre's clipped force is exactly 0 while the wheel flies
            lost = force[a] <= 0.0
            if lost and in_contact[a]:
                losses += 1.0
            in_contact[a] = not lost
        if body >= 0:
            acc2 += k1[izd + body] ** 2
        if record:
            for i in range(n):
                h_y[k, i] = y[i]
                h_dy[k, i] = k1[i]
            for a in range(na):
                h_f[k, a] = force[a]
        if k == nk:
            break
        for i in range(n):
            yt[i] = y[i] + 0.5 * dt * k1[i]
        rates(t + 0.5 * dt, yt, True, j0 + 1, k2)
        for i in range(n):
            yt[i] = y[i] + 0.5 * dt * k2[i]
        rates(t + 0.5 * dt, yt, True, j0 + 1, k3)
        for i in range(n):
            yt[i] = y[i] + dt * k3[i]
        rates(t + dt, yt, True, j0 + 2, k4)
        for i in range(n):
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    stats[npt] = fmax
    stats[npt + 1] = fmin
    stats[npt + 2] = losses
    stats[npt + 3] = math.sqrt(acc2 / (nk + 1))


@njit(cache=True, parallel=True, error_model="numpy")
def _batch(n_real, speeds, dt, approach, t_on, n_app, n_steps, phi, dphi, ddphi, pz, pzp, x0, dx, z0, omega2, cmod, ak,
           ac, minv, dof, kt, ct, w_static, mr, offset, rigid, unilateral, g, phi_pts, body, stats):  # pragma: no cover
    """Every (speed, realisation) passage, prange over passages (speed-major)."""
    total = speeds.shape[0] * n_real
    dummy2 = np.zeros((1, 1))
    for p in prange(total):
        s = p // n_real
        r = p % n_real
        _passage(s, r, speeds, dt, approach, t_on, n_app, n_steps, phi, dphi, ddphi, pz, pzp, x0, dx, z0, omega2, cmod,
                 ak, ac, minv, dof, kt, ct, w_static, mr, offset, rigid, unilateral, g, phi_pts, body, False,
                 dummy2, dummy2, dummy2, stats[p])


def _kernel_args(system: VbiSystem, tables: PassageTables, grid: ProfileGrid, z0: NDArray, points: NDArray):
    veh = system.vehicle
    m = system.modes
    omega = np.asarray(m.omega, dtype=float)
    zeta = np.asarray(m.zeta, dtype=float) * np.ones_like(omega)
    if veh.n_dof:
        minv = np.linalg.inv(veh.mass)
        ak, ac = minv @ veh.stiffness, minv @ veh.damping
    else:
        minv = ak = ac = np.zeros((0, 0))
    c = np.ascontiguousarray
    return dict(
        speeds=c(tables.speeds), dt=float(tables.dt), approach=float(tables.approach), t_on=c(tables.t_on),
        n_app=c(tables.n_approach), n_steps=c(tables.n_steps), phi=tables.phi, dphi=tables.dphi, ddphi=tables.ddphi,
        pz=grid.z, pzp=grid.slope, x0=float(grid.x0), dx=float(grid.dx), z0=c(z0, dtype=float),
        omega2=c(omega**2), cmod=c(2 * zeta * omega), ak=c(ak), ac=c(ac), minv=c(minv),
        dof=c(veh.axle_dof, dtype=np.int64), kt=c(veh.tyre_stiffness, dtype=float), ct=c(veh.tyre_damping, dtype=float),
        w_static=c(system.static_loads), mr=c(veh.rigid_mass, dtype=float), offset=c(veh.axle_offset, dtype=float),
        rigid=bool(np.any(veh.rigid_mass > 0)), unilateral=system.contact == "unilateral", g=float(system.gravity),
        phi_pts=c(system.shapes(np.asarray(points, float))), body=int(veh.body_dof),
    )


#: deck and approach steps (summed over the passages) of one kernel call of :func:`run_batch`: about 0.3 s on
#: two threads, so that an interrupt (SIGTERM, Ctrl-C) is served that soon rather than when the whole batch ends
STEPS_PER_CALL = 1_000_000


def run_batch(system: VbiSystem, tables: PassageTables, grid: ProfileGrid, z0: NDArray, points: NDArray,
              steps_per_call: int = STEPS_PER_CALL,
              after_call: Callable[[int, int], None] | None = None) -> dict[str, NDArray]:
    """All passages over speeds x realisations, in parallel kernel calls over blocks of realisations.

    Each call runs every speed for a block of realisations, with about ``steps_per_call`` RK4 steps in all;
    Python runs between the calls, so a signal handler (the CLI's SIGTERM) acts within one call.  Every
    passage depends only on its speed and its profile row, so the results are bit-identical for any block size.

    Parameters
    ----------
    grid : ProfileGrid with n_realisations rows (realisation r is the same road at every speed)
    z0 : (n_realisations, n_dof) initial vehicle state, see :func:`initial_vehicle_state`
    points : (n_points,) deck points [m] whose maximum deflection is tracked
    steps_per_call : int
        Target number of steps of one kernel call (at least one realisation per call).
    after_call : callable, optional
        ``after_call(realisations_done, n_realisations)`` after each call.

    Returns
    -------
    dict of arrays, shape (n_speeds, n_realisations[, n_points]): ``max_deflection`` [m, downward],
    ``force_ratio_max``, ``force_ratio_min`` (max/min over time and axles of F_a/W_a),
    ``contact_losses`` (events F_a < 0, counted per axle at each new loss), ``body_acceleration_rms``
    [m s-2] (on the deck).
    """
    kw = _kernel_args(system, tables, grid, z0, points)
    nr = grid.z.shape[0]
    ns = tables.speeds.size
    npt = kw["phi_pts"].shape[1]
    per_road = int(np.sum(tables.n_steps) + np.sum(tables.n_approach)) + ns
    block = int(min(nr, max(1, steps_per_call // max(per_road, 1))))
    stats = np.zeros((ns, nr, npt + 4))
    pz, pzp, z0s = kw.pop("pz"), kw.pop("pzp"), kw.pop("z0")
    for lo in range(0, nr, block):
        hi = min(nr, lo + block)
        part = np.zeros((ns * (hi - lo), npt + 4))
        _batch(hi - lo, pz=pz[lo:hi], pzp=pzp[lo:hi], z0=z0s[lo:hi], stats=part, **kw)
        stats[:, lo:hi] = part.reshape(ns, hi - lo, npt + 4)
        if after_call is not None:
            after_call(hi, nr)
    return {
        "max_deflection": stats[:, :, :npt],
        "force_ratio_max": stats[:, :, npt],
        "force_ratio_min": stats[:, :, npt + 1],
        "contact_losses": stats[:, :, npt + 2].astype(np.int64),
        "body_acceleration_rms": stats[:, :, npt + 3],
    }


@dataclass(frozen=True)
class PassageHistory:
    """One passage on the deck (nodes t_on + k dt).

    Attributes
    ----------
    time : (n_nodes,) [s];  state : (n_nodes, 2 nm + 2 nv) y = (q, qd, z, zd);
    rate : (n_nodes, 2 nm + 2 nv) dy/dt;  force : (n_nodes, n_axles) F_a [N];
    stats : (n_points + 4,) as in :func:`run_batch`.
    """

    time: NDArray[np.float64]
    state: NDArray[np.float64]
    rate: NDArray[np.float64]
    force: NDArray[np.float64]
    stats: NDArray[np.float64]


def run_history(system: VbiSystem, tables: PassageTables, grid: ProfileGrid, z0: NDArray, points: NDArray,
                speed_index: int = 0, realisation: int = 0) -> PassageHistory:
    """One passage with its full time history (the same kernel as :func:`run_batch`)."""
    kw = _kernel_args(system, tables, grid, z0, points)
    s = speed_index
    nodes = int(tables.n_steps[s]) + 1
    n = 2 * len(system.modes.omega) + 2 * system.vehicle.n_dof
    h_y = np.zeros((nodes, n))
    h_dy = np.zeros((nodes, n))
    h_f = np.zeros((nodes, system.vehicle.n_axles))
    stats = np.zeros(kw["phi_pts"].shape[1] + 4)
    _passage(s, realisation, **kw, record=True, h_y=h_y, h_dy=h_dy, h_f=h_f, stats=stats)
    return PassageHistory(tables.times(s), h_y, h_dy, h_f, stats)
