"""Potential, equilibria and heteroclinic orbit of the cable-stayed deck, Eqs. (110)-(113).

Unperturbed (mu = 0) system of Eq. (110): ``theta' = y``, ``y' = -(1+alpha) theta - beta theta^3``.

Glossary (all dimensionless)
----------------------------
theta   modal amplitude; y = theta_dot its tau-derivative
alpha   total cable contribution (linear stiffness 1 + alpha); k = 1 + alpha
beta    cubic stiffness (catastrophic, softening Duffing: beta < 0); b = -beta
H       Hamiltonian (111); V potential (112)
theta_s saddle position sqrt(-(1+alpha)/beta); E_s = V(theta_s) = k^2/(4b) separatrix energy
a       sqrt(k/2), the rate of the heteroclinic orbit (113)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from bridgesim.result import Result

__all__ = [
    "portrait",
    "potential",
    "hamiltonian",
    "Equilibria",
    "equilibria",
    "saddle_position",
    "separatrix_energy",
    "separatrix",
    "heteroclinic_orbit",
]


def _check(alpha: float, beta: float) -> tuple[float, float]:
    k = 1.0 + float(alpha)
    b = -float(beta)
    if not (k > 0 and b > 0):
        raise ValueError("the heteroclinic structure needs 1 + alpha > 0 and beta < 0")
    return k, b


def potential(theta: np.ndarray | float, alpha: float, beta: float) -> np.ndarray:
    """Potential V(theta) = (1+alpha) theta^2/2 + beta theta^4/4, Eq. (112).

    Parameters
    ----------
    theta : array, any shape, dimensionless. alpha, beta : dimensionless coefficients.

    Returns
    -------
    ndarray
        V, same shape as ``theta``, dimensionless.
    """
    th = np.asarray(theta, float)
    return 0.5 * (1.0 + alpha) * th**2 + 0.25 * beta * th**4


def hamiltonian(theta: np.ndarray | float, y: np.ndarray | float, alpha: float,
                beta: float) -> np.ndarray:
    """Hamiltonian H = y^2/2 + V(theta), Eq. (111).

    Parameters
    ----------
    theta, y : broadcastable arrays, dimensionless. alpha, beta : coefficients.

    Returns
    -------
    ndarray
        H, broadcast shape, dimensionless.
    """
    return 0.5 * np.asarray(y, float) ** 2 + potential(theta, alpha, beta)


@dataclass(frozen=True)
class Equilibria:
    """Equilibria (theta, 0) of Eq. (110) with mu = 0.

    Attributes
    ----------
    theta : (n,) positions, ascending. kind : (n,) "center" | "saddle".
    """

    theta: np.ndarray
    kind: tuple[str, ...]


def equilibria(alpha: float, beta: float) -> Equilibria:
    """Equilibria of the unperturbed system: V'(theta) = theta (k + beta theta^2) = 0.

    Linearisation: ``y' = -V''(theta) theta`` with ``V'' = k + 3 beta theta^2``; V'' > 0
    centre, V'' < 0 saddle. For ``k > 0 > beta`` (the thesis's case): centre at 0 and
    saddles at ``+-sqrt(-k/beta)`` (text below Eq. 112).

    Parameters
    ----------
    alpha, beta : dimensionless coefficients.

    Returns
    -------
    Equilibria
    """
    k = 1.0 + alpha
    pts = [0.0]
    if beta != 0 and -k / beta > 0:
        s = np.sqrt(-k / beta)
        pts = [-s, 0.0, s]
    th = np.array(pts)
    curv = k + 3 * beta * th**2
    kind = tuple("center" if c > 0 else ("saddle" if c < 0 else "degenerate") for c in curv)
    return Equilibria(theta=th, kind=kind)


def saddle_position(alpha: float, beta: float) -> float:
    """theta_s = sqrt(-(1+alpha)/beta), the right saddle (text below Eq. 112).

    Parameters
    ----------
    alpha, beta : coefficients with 1 + alpha > 0 > beta.

    Returns
    -------
    float
        theta_s > 0, dimensionless.
    """
    k, b = _check(alpha, beta)
    return float(np.sqrt(k / b))


def separatrix_energy(alpha: float, beta: float) -> float:
    """Energy barrier E_s = V(theta_s) = (1+alpha)^2 / (-4 beta) (Fig. 12a).

    Parameters
    ----------
    alpha, beta : coefficients with 1 + alpha > 0 > beta.

    Returns
    -------
    float
        E_s, dimensionless.
    """
    k, b = _check(alpha, beta)
    return k * k / (4.0 * b)


def separatrix(theta: np.ndarray | float, alpha: float, beta: float) -> np.ndarray:
    """Upper branch y >= 0 of the heteroclinic separatrix H(theta, y) = E_s (Fig. 12b).

    ``y^2 = 2 (E_s - V) = (b/2) (theta_s^2 - theta^2)^2``, so
    ``y = sqrt(b/2) (theta_s^2 - theta^2)`` for ``|theta| <= theta_s``; the lower branch
    is ``-y``. Outside ``|theta| <= theta_s`` the result is NaN.

    Parameters
    ----------
    theta : array, any shape. alpha, beta : coefficients with 1 + alpha > 0 > beta.

    Returns
    -------
    ndarray
        y, same shape as ``theta``.
    """
    k, b = _check(alpha, beta)
    th = np.asarray(theta, float)
    s2 = k / b
    y = np.sqrt(b / 2.0) * (s2 - th**2)
    return np.where(np.abs(th) <= np.sqrt(s2), y, np.nan)


def heteroclinic_orbit(tau: np.ndarray | float, alpha: float, beta: float,
                       sign: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Heteroclinic orbit joining the saddles, Eq. (113).

    ``theta_0 = +- theta_s tanh(a tau)``, ``y_0 = +- (1+alpha) sqrt(-1/(2 beta)) sech^2(a tau)``
    with ``a = sqrt((1+alpha)/2)``; ``sign = +1`` runs from -theta_s to +theta_s (upper
    branch), ``-1`` the reverse (lower branch).

    Parameters
    ----------
    tau : array, any shape, dimensionless time. alpha, beta : 1 + alpha > 0 > beta.
    sign : +1 or -1.

    Returns
    -------
    (theta_0, y_0) : tuple of ndarray, each the shape of ``tau``.
    """
    k, b = _check(alpha, beta)
    t = np.asarray(tau, float)
    a = np.sqrt(k / 2.0)
    x = a * t
    # sech^2 via exp(-2|x|) avoids cosh overflow for long times.
    e = np.exp(-2.0 * np.abs(x))
    sech2 = 4.0 * e / (1.0 + e) ** 2
    th = sign * np.sqrt(k / b) * np.tanh(x)
    y = sign * k / np.sqrt(2.0 * b) * sech2
    return th, y


def portrait(theta: np.ndarray, alpha: float, beta: float, orbit_time: np.ndarray,
             alphas: np.ndarray | None = None) -> "Result":
    """The ``potential`` layout: V(theta) (Eq. (112)), equilibria, separatrix, H(theta, y) (Eq. (111)), orbit (113).

    Parameters
    ----------
    theta : (n,) displacement grid. alpha, beta : coefficients of Eq. (110), 1 + alpha > 0 > beta.
    orbit_time : (m,) times tau along the heteroclinic orbit.
    alphas : (k,) further cable contributions: V, theta_s and E_s over ``alpha`` (Fig. 12a); None for one curve.

    Returns
    -------
    Result
        Dimensionless variables (Fig. 12); the phase portrait grid spans 1.6 times the separatrix velocity.
    """
    from bridgesim.result import Result, Variable, coord

    th = np.asarray(theta, float)
    coords = {"theta": coord("theta", th, "1", "displacement theta")}
    variables: dict[str, Variable] = {}
    if alphas is not None:
        al = np.asarray(alphas, float)
        coords["alpha"] = coord("alpha", al, "1", "cable contribution alpha")
        variables["potential"] = Variable(("alpha", "theta"), np.stack([potential(th, x, beta) for x in al]), "1",
                                          "potential V(theta), Eq. (112)")
        variables["saddle_position"] = Variable(("alpha",), np.array([saddle_position(x, beta) for x in al]), "1",
                                                "saddle position theta_s")
        variables["separatrix_energy"] = Variable(("alpha",), np.array([separatrix_energy(x, beta) for x in al]), "1",
                                                  "energy barrier E_s = V(theta_s)")
    else:
        variables["potential"] = Variable(("theta",), potential(th, alpha, beta), "1", "potential V(theta), Eq. (112)")
    eq = equilibria(alpha, beta)
    coords["equilibrium"] = coord("equilibrium", np.arange(eq.theta.size), "1", "equilibrium index (ascending theta)")
    variables["equilibrium_theta"] = Variable(("equilibrium",), eq.theta, "1", f"equilibrium displacement (alpha = {alpha:g})")
    variables["equilibrium_kind"] = Variable(("equilibrium",), np.array([1 if k == "saddle" else 0 for k in eq.kind], np.int8),
                                             "1", "type of equilibrium",
                                             {"flag_values": np.array([0, 1], np.int8), "flag_meanings": "center saddle"})
    ts, Es = saddle_position(alpha, beta), separatrix_energy(alpha, beta)
    variables["theta_s"] = Variable((), np.array(ts), "1", f"saddle position theta_s (alpha = {alpha:g})")
    variables["E_s"] = Variable((), np.array(Es), "1", f"energy barrier E_s (alpha = {alpha:g})")
    variables["separatrix_velocity"] = Variable(("theta",), separatrix(th, alpha, beta), "1",
                                                "separatrix velocity y (upper branch), H = E_s")
    # phase portrait (Fig. 12b): level sets of the Hamiltonian (111) on a velocity grid
    ymax = 1.6 * float(np.nanmax(separatrix(0.0, alpha, beta)))
    yv = np.linspace(-ymax, ymax, 201)
    coords["velocity"] = coord("velocity", yv, "1", "velocity y = dtheta/dtau")
    variables["hamiltonian"] = Variable(("velocity", "theta"), hamiltonian(th[None, :], yv[:, None], alpha, beta),
                                        "1", "Hamiltonian H(theta, y), Eq. (111)", {"separatrix_level": Es})
    t = np.asarray(orbit_time, float)
    coords["orbit_time"] = coord("orbit_time", t, "1", "time tau along the heteroclinic orbit")
    th0, y0 = heteroclinic_orbit(t, alpha, beta)
    variables["orbit_theta"] = Variable(("orbit_time",), th0, "1", "heteroclinic orbit theta_0(tau), Eq. (113)")
    variables["orbit_velocity"] = Variable(("orbit_time",), y0, "1", "heteroclinic orbit y_0(tau), Eq. (113)")
    return Result(coords, variables, {"alpha": alpha, "beta": beta})
