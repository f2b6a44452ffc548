"""Cable-stayed bridge (thesis III-2-2): cables from geometry -> reduced equation (109).

The deck is a simply supported Rayleigh beam of length ``L`` with geometric
nonlinearity, compressed by the horizontal cable thrust ``T_h`` and propped by the
stay cables acting as point springs, Eq. (102). A one-mode Galerkin projection on
``sin(pi x / L)`` gives the catastrophic Duffing oscillator (105)/(109):

    theta'' + lam theta' + (1 + alpha) theta + beta theta^3
        = Gamma * sum_i eps_i sin(z_i),    dz_i = Omega dtau + gamma dW_i.

Glossary (thesis notation; SI units for physical quantities)
-----------------------------------------------------------
L       deck length [m]                      E, I, S  deck Young modulus [Pa], inertia [m^4], area [m^2]
M_b     deck mass per length [kg/m]          c        viscous damping [N s/m^2]
R_a     rotary inertia M_b r^2 [kg m]        r        radius of gyration sqrt(I/S) [m]
T_h     horizontal compressive thrust [N]    T_hcr    Euler load EI pi^2/L^2 [N]
E_k, A_k, L_k, alpha_k   cable modulus [Pa], area [m^2], length [m], angle to deck [rad]
K_k     cable vertical stiffness E_k A_k sin^2(alpha_k)/L_k [N/m], Eq. (103)
x_k     deck anchor position from the left support [m]
l_r     reference length (thesis: L/2) [m]   omega0   first natural circular frequency [rad/s], Eq. (107)
chi     2 L^3/(EI pi^4) [m/N]                sigma    chi * sum_k K_k sin^2(pi x_k/L) [1], Eq. (109)
alpha   sigma - T_h/T_hcr [1] (total cable contribution: stiffness is 1 + alpha)
lam, beta, Gamma, Omega, gamma   dimensionless damping, cubic stiffness, load, driving
        frequency and phase-noise intensity, Eq. (106)
theta   dimensionless modal amplitude q/l_r; tau = omega0 t dimensionless time.

The numba right-hand side :func:`rhs` follows the ensemble-engine contract:
``rhs(t, y, p, out)`` with ``y, out`` of shape ``(n_state, B)`` and ``p`` of shape
``(n_params, B)``; the state is ``(theta, theta_dot, z_1, ..., z_Nv)`` and the engine
adds the additive noise ``gamma dW_i`` on every ``z_i`` (``rhs`` returns the drift
``Omega``). Parameter rows are named by :data:`PARAMS`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal, Sequence

import numpy as np
from numba import njit

from bridgesim.fastmath import fast_sin
from bridgesim.thesis_tables import TableIII

__all__ = [
    "PARAMS",
    "TableIII",
    "table_iii",
    "CableLayout",
    "cable_stiffness",
    "explicit_layout",
    "harp_layout",
    "semi_harp_layout",
    "fan_layout",
    "layout",
    "modal_cable_stiffness",
    "ReducedCoefficients",
    "reduced_coefficients",
    "sigma_vs_cable_count",
    "saturation_count",
    "CableStayedSystem",
    "rhs",
]

#: Row order of the parameter array ``p`` of :func:`rhs`. ``window`` = 0 gives the
#: stationary bounded-noise load of Eq. (109) (eps_i = 1 always); ``window`` = 1
#: switches load i on only while it is on the deck, 0 <= z_i <= pi (eps_i of (105)).
PARAMS: tuple[str, ...] = ("lam", "beta", "Gamma", "alpha", "Omega", "window")
#: Row indices of :data:`PARAMS` in ``p`` (module constants: numba folds them into the kernel).
LAM, BETA, GAMMA, ALPHA, OMEGA, WINDOW = range(len(PARAMS))

Formula = Literal["thesis", "corrected"]


def table_iii() -> TableIII:
    """Return the default cable-stayed bridge data of thesis Table III (SI units).

    Returns
    -------
    TableIII
        Frozen dataclass; see its docstring for the unit repairs.
    """
    return TableIII()


def cable_stiffness(E_k: np.ndarray | float, A_k: np.ndarray | float,
                    L_k: np.ndarray | float, alpha_k: np.ndarray | float) -> np.ndarray:
    """Vertical stiffness of a taut stay cable, Eq. (103).

    ``K_k = E_k A_k sin^2(alpha_k) / L_k``: axial stiffness ``E A / L`` projected twice
    on the vertical (the vertical deck displacement stretches the cable by
    ``w sin(alpha)``, and the axial force has vertical component ``sin(alpha)``).

    Parameters
    ----------
    E_k : Young modulus [Pa]; A_k : area [m^2]; L_k : length [m]; alpha_k : angle to deck [rad].
        Broadcastable arrays or scalars.

    Returns
    -------
    ndarray
        Stiffness K_k [N/m], broadcast shape.
    """
    return np.asarray(E_k, float) * np.asarray(A_k, float) * np.sin(alpha_k) ** 2 / np.asarray(L_k, float)


@dataclass(frozen=True)
class CableLayout:
    """Cable geometry; all arrays of shape (n_cables,), sorted by deck anchor position.

    Attributes
    ----------
    x : deck anchor positions from the left support [m].
    horizontal : horizontal projection (deck anchor to pylon axis) [m].
    height : pylon anchor height above the deck [m].
    E, A : cable Young modulus [Pa] and area [m^2].
    """

    x: np.ndarray
    horizontal: np.ndarray
    height: np.ndarray
    E: np.ndarray
    A: np.ndarray

    @property
    def n_cables(self) -> int:
        """Number of cables N_c."""
        return int(self.x.size)

    @property
    def length(self) -> np.ndarray:
        """Cable lengths L_k [m], shape (n_cables,)."""
        return np.hypot(self.horizontal, self.height)

    @property
    def angle(self) -> np.ndarray:
        """Angles alpha_k between cable and deck [rad]; cos(alpha_k) = (l_c/2)/L_k."""
        return np.arctan2(self.height, self.horizontal)

    @property
    def stiffness(self) -> np.ndarray:
        """Vertical cable stiffnesses K_k [N/m], Eq. (103), shape (n_cables,)."""
        return cable_stiffness(self.E, self.A, self.length, self.angle)


def explicit_layout(x: Sequence[float], pylon_x: Sequence[float] | float,
                    height: Sequence[float], E: Sequence[float] | float,
                    A: Sequence[float] | float) -> CableLayout:
    """Layout from an explicit list of cables.

    Parameters
    ----------
    x : (n,) deck anchor positions [m].
    pylon_x : (n,) or scalar, position of the pylon each cable hangs from [m].
    height : (n,) pylon anchor heights above the deck [m].
    E, A : (n,) or scalar, cable modulus [Pa] and area [m^2].

    Returns
    -------
    CableLayout
        Sorted by deck position.
    """
    x = np.asarray(x, float)
    n = x.size
    px = np.broadcast_to(np.asarray(pylon_x, float), (n,))
    h = np.broadcast_to(np.asarray(height, float), (n,))
    E_ = np.broadcast_to(np.asarray(E, float), (n,))
    A_ = np.broadcast_to(np.asarray(A, float), (n,))
    if np.any(h <= 0):
        raise ValueError("pylon anchor heights must be positive")
    order = np.argsort(x, kind="stable")
    return CableLayout(x=x[order].copy(), horizontal=np.abs(x - px)[order].copy(),
                       height=h[order].copy(), E=E_[order].copy(), A=A_[order].copy())


def _symmetric(deck_length: float, n_cables: int, reach: float,
               pylon_x: float | None) -> tuple[np.ndarray, np.ndarray, float]:
    """Deck anchors of a single pylon with n/2 equally spaced cables per side."""
    if n_cables < 2 or n_cables % 2:
        raise ValueError("n_cables must be an even number >= 2 (symmetric pylon)")
    m = n_cables // 2
    px = deck_length / 2 if pylon_x is None else float(pylon_x)
    d = reach * np.arange(1, m + 1) / m
    if px - reach < 0 or px + reach > deck_length:
        raise ValueError("cables reach beyond the deck supports")
    x = np.concatenate([px - d[::-1], px + d])
    return x, np.concatenate([d[::-1], d]), px


def harp_layout(data: TableIII, n_cables: int, *, pylon_x: float | None = None) -> CableLayout:
    """Harp layout: all cables parallel, thesis III-2-2 ("Thales' theorem").

    The longest cable (length ``L0``) runs from the pylon top (height ``H``) to the
    outermost deck anchor at horizontal distance ``d0 = sqrt(L0^2 - H^2)``; parallel
    cables at equally spaced deck anchors ``d_k = d0 k/m`` cut the pylon at
    ``h_k = H k/m``, so by the intercept (Thales) theorem ``L_k = L0 k/m`` and all
    ``alpha_k = arccos(d0/L0)``.

    Parameters
    ----------
    data : deck length L, pylon height H, longest cable L0 (> H), cable modulus E_k [Pa] and area A_k [m^2].
    n_cables : even N_c (N_c/2 per side). pylon_x : pylon position [m] (default L/2).

    Returns
    -------
    CableLayout
    """
    d0 = np.sqrt(data.L0**2 - data.H**2)
    x, d, px = _symmetric(data.L, n_cables, d0, pylon_x)
    return explicit_layout(x, px, data.H * d / d0, data.E_k, data.A_k)


def semi_harp_layout(data: TableIII, n_cables: int, *, anchor_zone: float | None = None,
                     pylon_x: float | None = None) -> CableLayout:
    """Semi-harp layout: pylon anchors equally spaced over the top ``anchor_zone`` of the pylon.

    Deck anchors as in :func:`harp_layout`; the pylon anchor of the k-th cable (k = 1
    innermost .. m outermost) is ``h_k = H - a + a k/m`` with ``a`` the anchor zone.
    Because both anchor rows are equally spaced, the lines through consecutive
    anchors satisfy the intercept proportions ``(h_k - h_1)/(H - h_1) = (d_k - d_1)/(d0 - d_1)``;
    ``a = H`` recovers the harp, ``a = 0`` the fan; default ``a = H/2``.

    Parameters
    ----------
    data, n_cables, pylon_x : as :func:`harp_layout`.
    anchor_zone : a [m], 0 <= a <= H; default H/2.

    Returns
    -------
    CableLayout
    """
    H = float(data.H)
    a = H / 2 if anchor_zone is None else float(anchor_zone)
    if not 0.0 <= a <= H:
        raise ValueError("anchor_zone must lie in [0, H]")
    d0 = np.sqrt(data.L0**2 - H**2)
    x, d, px = _symmetric(data.L, n_cables, d0, pylon_x)
    h = H - a + a * (d / d0)
    return explicit_layout(x, px, h, data.E_k, data.A_k)


def fan_layout(data: TableIII, n_cables: int, *, pylon_x: float | None = None) -> CableLayout:
    """Fan layout: every cable hangs from the pylon top; deck anchors as in :func:`harp_layout`.

    Parameters
    ----------
    data, n_cables, pylon_x : as :func:`harp_layout`.

    Returns
    -------
    CableLayout
    """
    d0 = np.sqrt(data.L0**2 - data.H**2)
    x, _, px = _symmetric(data.L, n_cables, d0, pylon_x)
    return explicit_layout(x, px, data.H, data.E_k, data.A_k)


def layout(kind: Literal["harp", "semi_harp", "fan"], n_cables: int,
           data: TableIII | None = None, **kwargs: float) -> CableLayout:
    """Build a named layout from Table III data (longest cable L0, pylon height H, E_k, A_k).

    Parameters
    ----------
    kind : "harp" | "semi_harp" | "fan".
    n_cables : even N_c.
    data : physical data (default :func:`table_iii`).
    **kwargs : extra keywords of the layout function (``anchor_zone``, ``pylon_x``).

    Returns
    -------
    CableLayout
    """
    d = table_iii() if data is None else data
    f = {"harp": harp_layout, "semi_harp": semi_harp_layout, "fan": fan_layout}[kind]
    return f(d, n_cables, **kwargs)


def modal_cable_stiffness(lay: CableLayout, deck_length: float, *,
                          formula: Formula = "corrected") -> float:
    """Sum S = sum_k K_k sin^2(pi x_k / L) of Eq. (105) [N/m].

    Galerkin projection of point springs on the first mode: with
    ``w = q sin(pi x/L)`` the spring energy ``1/2 sum K_k w(x_k)^2`` equals
    ``1/2 q^2 sum K_k sin^2(pi x_k/L)``; dividing the projected equation by
    ``int_0^L sin^2 = L/2`` gives the modal stiffness ``(2/L) S``, and the
    normalisation by ``EI pi^4/L^4`` turns it into ``chi S`` with ``chi = 2L^3/(EI pi^4)``.

    Parameters
    ----------
    lay : cable layout.
    deck_length : L [m].
    formula : "corrected" weighs each cable by its true anchor position x_k;
        "thesis" uses the thesis's positions x_k = k L/N_c, k = 0..N_c (Eq. 105), i.e.
        cables spread over the whole deck with the two end terms at the supports
        (weight 0): cable j (sorted by x, j = 0..N_c-1) is put at k = j.

    Returns
    -------
    float
        S [N/m].
    """
    K = lay.stiffness
    if formula == "corrected":
        return float(np.sum(K * np.sin(np.pi * lay.x / deck_length) ** 2))
    if formula == "thesis":
        n = lay.n_cables
        k = np.arange(n)
        return float(np.sum(K * np.sin(np.pi * k / n) ** 2))
    raise ValueError(f"unknown formula {formula!r}")


@dataclass(frozen=True)
class ReducedCoefficients:
    """Dimensionless groups of Eqs. (105)-(109) (all dimensionless unless stated).

    omega0 [rad/s], chi [m/N], T_hcr [N], sigma, alpha, lam, beta, Gamma, Omega, gamma,
    l_r [m]. ``Gamma``/``Omega``/``gamma`` are NaN when P / v0 / sigma_v were not given.
    """

    omega0: float
    chi: float
    T_hcr: float
    sigma: float
    alpha: float
    lam: float
    beta: float
    Gamma: float
    Omega: float
    gamma: float
    l_r: float

    def params(self, window: bool = False) -> np.ndarray:
        """Parameter vector in :data:`PARAMS` order, shape (len(PARAMS),)."""
        return np.array([self.lam, self.beta, self.Gamma, self.alpha, self.Omega, float(window)])


def reduced_coefficients(data: TableIII | None = None, lay: CableLayout | None = None, *,
                         P: float | None = None, v0: float | None = None,
                         sigma_v: float | None = None, l_r: float | None = None,
                         formula: Formula = "corrected") -> ReducedCoefficients:
    """Physical bridge -> dimensionless coefficients of Eqs. (105)-(109).

    ``omega0 = (pi^2/L) sqrt(EI/(L^2 M_b + R_a pi^2))`` (107),
    ``lam = c L^3 / (pi^2 sqrt(EI (L^2 M_b + R_a pi^2)))``, ``Gamma = 2 P L^3/(l_r EI pi^4)``,
    ``Omega = pi v0/(L omega0)`` (106), ``beta = -(3/8)(pi l_r/L)^2``, ``chi = 2L^3/(EI pi^4)``,
    ``T_hcr = EI pi^2/L^2``, ``sigma = chi S`` and ``alpha = sigma - T_h/T_hcr`` (109).

    Parameters
    ----------
    data : physical data (default Table III).
    lay : cable layout (default: the thesis's construction, parallel cables by Thales'
        theorem, i.e. :func:`harp_layout` with ``data.n_cables`` cables).
    P : load weight [N]. v0 : mean load speed [m/s].
    sigma_v : position diffusion coefficient of the load [m/sqrt(s)]: x = v0 t + sigma_v W(t).
        The phase pi x/L then has noise intensity ``gamma = pi sigma_v/(L sqrt(omega0))``
        in the time tau ("corrected"); the thesis writes ``gamma = pi sigma_v`` ("thesis"),
        which presumes sigma_v already measured in units of ``L sqrt(omega0)``.
    l_r : reference length [m] (thesis: L/2).
    formula : applies to ``sigma`` (see :func:`modal_cable_stiffness`) and ``gamma``.

    Returns
    -------
    ReducedCoefficients
    """
    d = table_iii() if data is None else data
    lay = layout("harp", d.n_cables, d) if lay is None else lay
    lr = d.L / 2 if l_r is None else float(l_r)
    EI = d.E * d.I
    R_a = d.M_b * d.I / d.S
    mass = d.L**2 * d.M_b + R_a * np.pi**2
    omega0 = np.pi**2 / d.L * np.sqrt(EI / mass)
    chi = 2 * d.L**3 / (EI * np.pi**4)
    T_hcr = EI * np.pi**2 / d.L**2
    sigma = chi * modal_cable_stiffness(lay, d.L, formula=formula)
    nan = float("nan")
    gamma = nan
    if sigma_v is not None:
        gamma = np.pi * sigma_v if formula == "thesis" else np.pi * sigma_v / (d.L * np.sqrt(omega0))
    return ReducedCoefficients(
        omega0=float(omega0), chi=float(chi), T_hcr=float(T_hcr), sigma=float(sigma),
        alpha=float(sigma - d.T_h / T_hcr),
        lam=float(d.c * d.L**3 / (np.pi**2 * np.sqrt(EI * mass))),
        beta=float(-3.0 / 8.0 * (np.pi * lr / d.L) ** 2),
        Gamma=nan if P is None else float(2 * P * d.L**3 / (lr * EI * np.pi**4)),
        Omega=nan if v0 is None else float(np.pi * v0 / (d.L * omega0)),
        gamma=float(gamma), l_r=float(lr))


def sigma_vs_cable_count(n_cables: Sequence[int], data: TableIII | None = None, *,
                         kind: Literal["harp", "semi_harp", "fan"] = "harp",
                         packing: Literal["fixed_reach", "fixed_spacing"] = "fixed_reach",
                         formula: Formula = "corrected") -> np.ndarray:
    """Cable contribution sigma(N_c) of Eq. (109) for a range of cable counts (Fig. 15).

    Parameters
    ----------
    n_cables : even cable counts N_c.
    data : physical data (default Table III; its ``n_cables`` fixes the reference design).
    kind : layout type.
    packing : "fixed_reach" keeps the longest cable L0 (cables packed denser as N_c
        grows); "fixed_spacing" keeps the anchor spacing of the reference design
        (``data.n_cables`` cables), so added cables are longer and sit closer to the
        supports, where sin^2(pi x/L) is small; the reach grows as ``d0 N_c/N_ref``
        (capped at the deck end). For "harp" the pylon grows with the reach so that the
        cable angle, and hence every reference cable, is unchanged; for "fan" and
        "semi_harp" the pylon height H is kept.
    formula : see :func:`modal_cable_stiffness`.

    Returns
    -------
    ndarray
        sigma, shape (len(n_cables),), dimensionless.
    """
    d = table_iii() if data is None else data
    EI = d.E * d.I
    chi = 2 * d.L**3 / (EI * np.pi**4)
    d0 = np.sqrt(d.L0**2 - d.H**2)
    out = np.empty(len(n_cables))
    for i, n in enumerate(n_cables):
        L0, H = d.L0, d.H
        if packing == "fixed_spacing":
            reach = min(d0 * n / d.n_cables, d.L / 2 * (1 - 1e-9))
            if kind == "harp":
                # keep the harp angle: the pylon grows, the reference cables stay as they are
                H = d.H * reach / d0
            L0 = float(np.hypot(reach, H))
        elif packing != "fixed_reach":
            raise ValueError(f"unknown packing {packing!r}")
        f = {"harp": harp_layout, "semi_harp": semi_harp_layout, "fan": fan_layout}[kind]
        lay = f(replace(d, H=H, L0=L0), int(n))
        out[i] = chi * modal_cable_stiffness(lay, d.L, formula=formula)
    return out


def saturation_count(n_cables: np.ndarray, sigma: np.ndarray, fraction: float = 0.95) -> float:
    """The smallest cable count at which sigma(N_c) reaches ``fraction`` of its value at the largest count.

    Parameters
    ----------
    n_cables : (n,) cable counts N_c (any order). sigma : (n,) cable contribution sigma(N_c), Eq. (109).
    fraction : the level, e.g. 0.95.

    Returns
    -------
    float
        N_c of the first count (ascending) with sigma >= fraction * sigma(max N_c).
    """
    idx = np.argsort(n_cables)
    n, sig = np.asarray(n_cables, float)[idx], np.asarray(sigma, float)[idx]
    return float(n[np.argmax(sig >= fraction * sig[-1])])


@dataclass(frozen=True)
class CableStayedSystem:
    """Equation (109) with every parameter resolved (dimensionless unless stated).

    Attributes
    ----------
    lam, beta, Gamma, alpha : coefficients of Eq. (109) (Gamma NaN when no load is given).
    sigma : cable stiffening chi sum_k K_k sin^2(pi x_k/L) of the layout.
    thrust_ratio : T_h / T_hcr.
    speed, Omega, gamma : load speed v, Omega = pi v, phase-noise intensity.
    count, spacing, window : number of loads N_v, spacing d/L, windows eps_i on/off.
    coefficients : the physical reduction (omega0, chi, T_hcr, l_r ...).
    data : the physical data; layout : the cables.
    """

    lam: float
    beta: float
    Gamma: float
    alpha: float
    sigma: float
    thrust_ratio: float
    speed: float
    Omega: float
    gamma: float
    count: int
    spacing: float
    window: bool
    coefficients: ReducedCoefficients
    data: TableIII
    layout: CableLayout | None

    @property
    def has_saddles(self) -> bool:
        """True for the catastrophic (softening) case 1 + alpha > 0 > beta of Eq. (112)."""
        return self.beta < 0 and 1.0 + self.alpha > 0

    def params(self) -> np.ndarray:
        """Parameter vector in :data:`PARAMS` order, shape (6,)."""
        return np.array([self.lam, self.beta, self.Gamma, self.alpha, self.Omega, float(self.window)])

    def initial_phases(self) -> np.ndarray:
        """z_i(0) = -Omega tau_i = -pi (i - 1) d/L (load i enters the deck at tau_i), shape (count,)."""
        return -math.pi * self.spacing * np.arange(self.count)

    def tau(self) -> np.ndarray:
        """Arrival times tau_i = pi (i - 1) d/(L Omega) of the N_v loads, shape (count,)."""
        return math.pi * self.spacing * np.arange(self.count) / self.Omega



@njit(cache=True, error_model="numpy")
def rhs(t: float, y: np.ndarray, p: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover - compiled
    """Drift of Eq. (105)/(109) with N_v bounded-noise loads (numba, engine contract).

    ``theta' = theta_dot``;
    ``theta_dot' = -lam theta_dot - (1+alpha) theta - beta theta^3 + Gamma sum_i eps_i sin z_i``;
    ``z_i' = Omega`` (the engine adds ``gamma dW_i``). The phase of load i is
    ``z_i = pi x_i/L``, i.e. ``Omega (tau - tau_i) + gamma W_i(tau - tau_i)``: start
    ``z_i(0) = -Omega tau_i`` for a delayed arrival. ``eps_i = 1`` if ``window == 0``,
    else ``eps_i = 1`` only while ``0 <= z_i <= pi`` (load on the deck). The sine is the
    polynomial :func:`bridgesim.fastmath.fast_sin` (libm blocks SIMD over the lanes), and
    the common single-load case has its own loop without the inner load loop (~2.5x faster).

    Parameters
    ----------
    t : dimensionless time tau (unused: autonomous in the extended state).
    y : (2 + N_v, B) state (theta, theta_dot, z_1..z_Nv), dimensionless.
    p : (len(PARAMS), B) parameters, rows :data:`LAM` .. :data:`WINDOW` (:data:`PARAMS` order).
    out : (2 + N_v, B) drift, written in place.
    """
    n_state, nb = y.shape
    n_loads = n_state - 2
    if n_loads == 1:
        for b in range(nb):
            th = y[0, b]
            z = y[2, b]
            inside = 1.0 if (z >= 0.0 and z <= np.pi) else 0.0
            eps = 1.0 - p[WINDOW, b] * (1.0 - inside)
            out[0, b] = y[1, b]
            out[1, b] = (-p[LAM, b] * y[1, b] - (1.0 + p[ALPHA, b]) * th - p[BETA, b] * th * th * th
                         + p[GAMMA, b] * eps * fast_sin(z))
            out[2, b] = p[OMEGA, b]
        return
    for b in range(nb):
        th = y[0, b]
        f = 0.0
        for i in range(n_loads):
            z = y[2 + i, b]
            inside = 1.0 if (z >= 0.0 and z <= np.pi) else 0.0
            f += (1.0 - p[WINDOW, b] * (1.0 - inside)) * fast_sin(z)
            out[2 + i, b] = p[OMEGA, b]
        out[0, b] = y[1, b]
        out[1, b] = (-p[LAM, b] * y[1, b] - (1.0 + p[ALPHA, b]) * th - p[BETA, b] * th * th * th + p[GAMMA, b] * f)
