"""Melnikov thresholds of horseshoe chaos for the cable-stayed deck, Eqs. (114)-(119).

Perturbed system (110): ``theta' = y``, ``y' = -k theta - beta theta^3 + mu(-lam y + eta)``
with ``k = 1 + alpha``, ``b = -beta > 0``. Melnikov function along the heteroclinic
orbit (113) (Eq. 19 with f = 1, dH/dy = y):

    M(tau0) = -lam int y0^2 dtau + int y0(tau) eta(tau + tau0) dtau = I + Z(tau0).

Results derived in docs/derivations/cable_stayed.md:

* ``D = int y0^2 = 2 sqrt(2) k^(3/2) / (3 b)``, ``I = -lam D`` (Eq. 114, thesis correct).
* kernel ``h(tau) = y0(tau) = (k / sqrt(2 b)) sech^2(a tau)``, ``a = sqrt(k/2)`` (Eq. 22);
  the thesis's (115) ``h = theta0 y0`` is wrong.
* ``H(w) = int h e^{-i w tau} dtau = (sqrt(2) pi w / sqrt(b)) csch(pi w / sqrt(2 k))``
  (the thesis's (116) is the misprinted transform of its wrong kernel).
* harmonic forcing ``eta = Gamma sin(Omega tau)``:
  ``(lam/Gamma)_cr = H(Omega)/D = 3 pi Omega sqrt(b) csch(pi Omega/sqrt(2k)) / (2 k^(3/2))``.
* bounded noise (78): ``sigma_Z^2 = int |H|^2 S_eta dw = (Gamma^2/2pi) int_{-pi/2}^{pi/2}
  |H(Omega + (gamma^2/2) tan phi)|^2 dphi`` and ``(lam/Gamma)_cr = sigma_Z/(Gamma D)``;
  as gamma -> 0 this tends to ``(lam/Gamma)_cr,det / sqrt(2)``.

Glossary (all dimensionless)
----------------------------
alpha, beta, k, b   stiffness coefficients (k = 1 + alpha, b = -beta)
lam, Gamma          damping and load amplitude; lam/Gamma the control ratio
Omega, gamma        mean frequency and phase-noise intensity of the bounded noise (78)
w                   angular frequency (dimensionless); S_eta two-sided PSD (83),
                    normalised so that C(s) = int S(w) e^{i w s} dw
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

import numpy as np

from bridgesim.analyses.cable_stayed.potential import heteroclinic_orbit

if TYPE_CHECKING:
    from bridgesim.models.cable_stayed import CableStayedSystem
    from bridgesim.result import Result

__all__ = [
    "threshold_map",
    "threshold_context",
    "melnikov_damping_integral",
    "melnikov_function",
    "melnikov_kernel",
    "melnikov_frequency_response",
    "bounded_noise_psd",
    "melnikov_variance",
    "threshold_deterministic",
    "threshold_stochastic",
]

Formula = Literal["thesis", "corrected"]


def _kb(alpha: np.ndarray | float, beta: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
    k = 1.0 + np.asarray(alpha, float)
    b = -np.asarray(beta, float)
    if np.any(k <= 0) or np.any(b <= 0):
        raise ValueError("Melnikov analysis needs 1 + alpha > 0 and beta < 0")
    return k, b


def _x_over_sinh(x: np.ndarray) -> np.ndarray:
    """x / sinh(x), finite for all x (1 at 0, no overflow for large |x|)."""
    ax = np.abs(np.asarray(x, float))
    small = ax < 1e-4
    safe = np.where(small, 1.0, ax)
    big = 2.0 * safe * np.exp(-safe) / (-np.expm1(-2.0 * safe))
    return np.where(small, 1.0 - ax * ax / 6.0, big)


def melnikov_damping_integral(alpha: np.ndarray | float, beta: np.ndarray | float) -> np.ndarray:
    """D = int y0(tau)^2 dtau = 2 sqrt(2) (1+alpha)^(3/2) / (3 (-beta)); I = -lam D (Eq. 114).

    Parameters
    ----------
    alpha, beta : broadcastable, dimensionless, 1 + alpha > 0 > beta.

    Returns
    -------
    ndarray
        D > 0, dimensionless. The thesis's ``I = lam sqrt(8 (1+alpha)^3)/(3 beta)`` equals ``-lam D``.
    """
    k, b = _kb(alpha, beta)
    return 2.0 * np.sqrt(2.0) * k**1.5 / (3.0 * b)


def melnikov_kernel(t: np.ndarray | float, alpha: float, beta: float, *,
                    formula: Formula = "corrected") -> np.ndarray:
    """Impulse response h(tau) of the random Melnikov process, Eqs. (22), (115).

    Parameters
    ----------
    t : array, any shape, dimensionless time.
    alpha, beta : 1 + alpha > 0 > beta.
    formula : "corrected" ``h = y0 = (k/sqrt(2b)) sech^2(a t)`` (Eq. 22 with f = 1);
        "thesis" ``h = theta0 y0 = sqrt(k^3/(2 beta^2)) tanh(a t) sech^2(a t)`` (Eq. 115).

    Returns
    -------
    ndarray
        h, shape of ``t``.
    """
    th, y = heteroclinic_orbit(t, alpha, beta)
    if formula == "corrected":
        return y
    if formula == "thesis":
        return th * y
    raise ValueError(f"unknown formula {formula!r}")


def melnikov_frequency_response(w: np.ndarray | float, alpha: float, beta: float, *,
                                formula: Formula = "corrected") -> np.ndarray:
    """Frequency response H(w) = int h(tau) e^{-i w tau} dtau, Eq. (116).

    Parameters
    ----------
    w : array, any shape, dimensionless angular frequency.
    alpha, beta : 1 + alpha > 0 > beta.
    formula : "corrected" ``H = (sqrt(2) pi w/sqrt(b)) csch(pi w/sqrt(2k))`` (real, even);
        "thesis" Eq. (116) as printed,
        ``H = -i pi w^2 csch(pi w/(2 sqrt(k))) / (2 sqrt(2 beta^2))``.

    Returns
    -------
    ndarray
        complex H, shape of ``w``.
    """
    k, b = _kb(alpha, beta)
    w = np.asarray(w, float)
    if formula == "corrected":
        c = np.pi / np.sqrt(2.0 * k)
        return (np.sqrt(2.0) * np.pi / (np.sqrt(b) * c) * _x_over_sinh(c * w)).astype(complex)
    if formula == "thesis":
        c = np.pi / (2.0 * np.sqrt(k))
        return -1j * np.pi * w / (2.0 * np.sqrt(2.0) * b * c) * _x_over_sinh(c * w)
    raise ValueError(f"unknown formula {formula!r}")


def bounded_noise_psd(w: np.ndarray | float, Gamma: float, Omega: float,
                      gamma: float) -> np.ndarray:
    """Two-sided PSD of eta = Gamma sin(Omega tau + gamma W(tau)), Eq. (83).

    ``S(w) = (Gamma gamma)^2/(2 pi) [1/(4(w-Omega)^2 + gamma^4) + 1/(4(w+Omega)^2 + gamma^4)]``,
    the transform of the covariance (78) with ``C(s) = int S(w) e^{i w s} dw``.

    Parameters
    ----------
    w : array, any shape. Gamma, Omega, gamma > 0 : dimensionless.

    Returns
    -------
    ndarray
        S, shape of ``w``.
    """
    w = np.asarray(w, float)
    g4 = gamma**4
    return (Gamma * gamma) ** 2 / (2 * np.pi) * (1 / (4 * (w - Omega) ** 2 + g4)
                                                 + 1 / (4 * (w + Omega) ** 2 + g4))


def melnikov_function(tau0: np.ndarray | float, lam: float, Gamma: float, Omega: float, *,
                      alpha: float, beta: float) -> np.ndarray:
    """Deterministic Melnikov function for eta = Gamma sin(Omega tau), Eq. (114).

    ``M(tau0) = -lam D + Gamma H(Omega) sin(Omega tau0)`` (upper orbit; y0 even).

    Parameters
    ----------
    tau0 : array, any shape. lam, Gamma, Omega, alpha, beta : dimensionless.

    Returns
    -------
    ndarray
        M, shape of ``tau0``.
    """
    H = melnikov_frequency_response(Omega, alpha, beta).real
    return -lam * melnikov_damping_integral(alpha, beta) + Gamma * H * np.sin(Omega * np.asarray(tau0, float))


def threshold_deterministic(Omega: np.ndarray | float, alpha: np.ndarray | float,
                            beta: np.ndarray | float, *,
                            formula: Formula = "corrected") -> np.ndarray:
    """Critical lam/Gamma for homoclinic tangency under harmonic forcing (Eq. 114, gamma = 0).

    Chaos (transverse intersection) for ``lam/Gamma < (lam/Gamma)_cr = |H(Omega)|/D``.

    Parameters
    ----------
    Omega, alpha, beta : broadcastable, dimensionless.
    formula : "corrected" ``3 pi Omega sqrt(-beta) csch(pi Omega/sqrt(2k)) / (2 k^(3/2))``;
        "thesis" the value implied by the thesis's kernel (115)-(116),
        ``3 pi Omega^2 csch(pi Omega/(2 sqrt k)) / (8 k^(3/2))`` (sqrt(2) times the gamma -> 0
        limit of (119)).

    Returns
    -------
    ndarray
        (lam/Gamma)_cr, broadcast shape.
    """
    Om = np.asarray(Omega, float)
    H = np.abs(melnikov_frequency_response(Om, alpha, beta, formula=formula))
    return H / melnikov_damping_integral(alpha, beta)


# Composite Gauss-Legendre rule on phi in (-pi/2, pi/2): after w = Omega + (gamma^2/2) tan(phi)
# the Lorentzian of (83) becomes a constant, so the rule is uniform in gamma.
_PANELS = 64
_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)
_EDGES = np.linspace(-np.pi / 2, np.pi / 2, _PANELS + 1)
_HALF = 0.5 * np.diff(_EDGES)
_PHI = ((_EDGES[:-1] + _EDGES[1:])[:, None] / 2 + _HALF[:, None] * _GL_X[None, :]).ravel()
_WPHI = (_HALF[:, None] * _GL_W[None, :]).ravel()


def _phi_integral(Omega: np.ndarray, gamma: np.ndarray, f) -> np.ndarray:
    """int_{-pi/2}^{pi/2} f(Omega + (gamma^2/2) tan phi) dphi, vectorised over broadcast inputs."""
    w = Omega[..., None] + 0.5 * gamma[..., None] ** 2 * np.tan(_PHI)
    return np.sum(f(w) * _WPHI, axis=-1)


def melnikov_variance(Omega: np.ndarray | float, gamma: np.ndarray | float,
                      alpha: float, beta: float, *, Gamma: float = 1.0,
                      formula: Formula = "corrected") -> np.ndarray:
    """Variance sigma_Z^2 = int |H(w)|^2 S_eta(w) dw of the random Melnikov term, Eqs. (23), (117).

    Both Lorentzians of (83) give the same contribution (|H|^2 is even), and
    ``w = Omega + (gamma^2/2) tan(phi)`` maps ``dw/(4(w-Omega)^2 + gamma^4)`` to
    ``dphi/(2 gamma^2)``: ``sigma_Z^2 = (Gamma^2/2pi) int_{-pi/2}^{pi/2} |H(w(phi))|^2 dphi``.

    Parameters
    ----------
    Omega, gamma : broadcastable, gamma >= 0 (gamma = 0: harmonic load with random phase).
    alpha, beta : scalars, 1 + alpha > 0 > beta.
    Gamma : load amplitude. formula : kernel of :func:`melnikov_frequency_response`.

    Returns
    -------
    ndarray
        sigma_Z^2, broadcast shape of (Omega, gamma).
    """
    Om, g = np.broadcast_arrays(np.asarray(Omega, float), np.asarray(gamma, float))

    def h2(w: np.ndarray) -> np.ndarray:
        return np.abs(melnikov_frequency_response(w, alpha, beta, formula=formula)) ** 2

    return Gamma**2 / (2 * np.pi) * _phi_integral(Om, g, h2)


def threshold_stochastic(Omega: np.ndarray | float, gamma: np.ndarray | float,
                         alpha: float, beta: float, *,
                         formula: Formula = "corrected") -> np.ndarray:
    """Critical lam/Gamma in the mean-square sense for bounded noise (78), Eqs. (24), (117)-(119).

    Criterion (24): ``sigma_Z^2 = I^2``, i.e. ``(lam/Gamma)_cr = sigma_Z(Gamma=1) / D``.

    Parameters
    ----------
    Omega, gamma : broadcastable, dimensionless (gamma >= 0).
    alpha, beta : scalars, 1 + alpha > 0 > beta.
    formula : "corrected" uses the kernel h = y0; "thesis" evaluates Eq. (119) as printed,
        ``(3 gamma/16) sqrt(pi J/(1+alpha)^3)`` with
        ``J = int w^4 csch^2(pi w/(2 sqrt k)) (w^2+Omega^2+gamma^4/4)/((w^2-Omega^2+gamma^4/4)^2
        + Omega^2 gamma^4) dw``; the braces equal ``2 [1/(4(w-Omega)^2+gamma^4) + 1/(4(w+Omega)^2+gamma^4)]``,
        so ``J = (2/gamma^2) int_{-pi/2}^{pi/2} w^4 csch^2(...) dphi`` (finite at gamma = 0).

    Returns
    -------
    ndarray
        (lam/Gamma)_cr, broadcast shape of (Omega, gamma).
    """
    k, b = _kb(alpha, beta)
    Om, g = np.broadcast_arrays(np.asarray(Omega, float), np.asarray(gamma, float))
    if formula == "corrected":
        var = melnikov_variance(Om, g, alpha, beta, formula="corrected")
        return np.sqrt(var) / melnikov_damping_integral(alpha, beta)
    if formula == "thesis":
        c = np.pi / (2.0 * np.sqrt(k))

        def f(w: np.ndarray) -> np.ndarray:
            return (w * _x_over_sinh(c * w) / c) ** 2

        Q = _phi_integral(Om, g, f)
        # (3 gamma/16) sqrt(pi J / k^3) with J = 2 Q / gamma^2.
        return 3.0 / 16.0 * np.sqrt(2.0 * np.pi * Q / k**3)
    raise ValueError(f"unknown formula {formula!r}")


def _other(formula: str) -> str:
    return "thesis" if formula == "corrected" else "corrected"


def _thresholds(Om: np.ndarray, g: np.ndarray, alpha: float, beta: float, noise: str, formula: str) -> np.ndarray:
    """(lam/Gamma)_cr on the (Omega, gamma) grid: mean-square (bounded noise) or harmonic (noise none)."""
    if noise == "bounded":
        return threshold_stochastic(Om[:, None], g[None, :], alpha, beta, formula=formula)
    det = threshold_deterministic(Om, alpha, beta, formula=formula)
    return np.broadcast_to(det[:, None], (Om.size, g.size)).copy()


def threshold_map(Omega: np.ndarray, gamma: np.ndarray, alpha: float, beta: float, *, noise: str,
                  formula: Literal["thesis", "corrected"], alphas: np.ndarray | None = None,
                  lam_over_Gamma: float | None = None) -> "Result":
    """The ``threshold`` layout: (lam/Gamma)_cr over (Omega, gamma) [and alpha], Eqs. (114)-(119) (Figs 13-14).

    Parameters
    ----------
    Omega : (n,) mean driving frequencies. gamma : (m,) noise intensities.
    alpha, beta : coefficients of Eq. (110). noise : ``"bounded"`` (Eq. (119)) or ``"none"`` (harmonic, Eq. (114)).
    formula : ``"corrected"`` or ``"thesis"`` (printed Eqs. (115)-(119)); the other is stored as the alternative.
    alphas : (k,) a family of cable contributions (adds an ``alpha`` axis); None for ``alpha`` alone.
    lam_over_Gamma : control ratio of the run, stored when given.

    Returns
    -------
    Result
        ``threshold``, ``threshold_alternative`` over (alpha,) Omega, gamma; ``threshold_deterministic``.
    """
    from bridgesim.result import Result, Variable, coord

    Om, g = np.asarray(Omega, float), np.asarray(gamma, float)
    coords = {"Omega": coord("Omega", Om, "1", "mean driving frequency Omega"),
              "gamma": coord("gamma", g, "1", "noise intensity gamma")}
    what = "mean-square threshold (lambda/Gamma)_cr, Eq. (119)" if noise == "bounded" else \
        "threshold (lambda/Gamma)_cr, harmonic load, Eq. (114)"
    alt = _other(formula)
    if alphas is None:
        dims, al = ("Omega", "gamma"), [alpha]
    else:
        al = list(np.asarray(alphas, float))
        coords["alpha"] = coord("alpha", np.asarray(al), "1", "cable contribution alpha")
        dims = ("alpha", "Omega", "gamma")
    thr = np.stack([_thresholds(Om, g, x, beta, noise, formula) for x in al])
    thr_alt = np.stack([_thresholds(Om, g, x, beta, noise, alt) for x in al])
    det = np.stack([threshold_deterministic(Om, x, beta, formula=formula) for x in al])
    if alphas is None:
        thr, thr_alt, det = thr[0], thr_alt[0], det[0]
    variables = {
        "threshold": Variable(dims, thr, "1", f"{what}, {formula}", {"formula": formula, "noise": noise}),
        "threshold_alternative": Variable(dims, thr_alt, "1", f"{what}, {alt}", {"formula": alt, "noise": noise}),
        "threshold_deterministic": Variable(dims[:-1], det, "1", f"threshold (lambda/Gamma)_cr, harmonic load, {formula}",
                                            {"formula": formula}),
    }
    messages = []
    if lam_over_Gamma is not None:
        variables["lam_over_Gamma"] = Variable((), np.array(lam_over_Gamma), "1", "control ratio lambda/Gamma of the run")
    if formula == "thesis":
        messages.append("formula: thesis evaluates Eqs. (115)-(119) as printed (wrong kernel theta0*y0); "
                        "threshold_alternative holds the corrected curve")
    return Result(coords, variables, {"formula": formula, "noise": noise, "alpha": alpha, "beta": beta},
                  tuple(messages))


def threshold_context(s: "CableStayedSystem", noisy: bool) -> "tuple[dict, dict, str]":
    """Melnikov threshold curve (lam/Gamma)_cr(gamma) at a run's Omega and alpha, and where the run lies.

    Parameters
    ----------
    s : the run's resolved Eq. (109) (lam, Gamma, Omega, gamma, alpha, beta).
    noisy : compare with the mean-square threshold at ``gamma`` (bounded noise) instead of the harmonic one.

    Returns
    -------
    (coords, variables, message)
        The ``gamma`` coordinate (61 points up to max(3, 1.25 gamma)), both threshold curves, the harmonic
        thresholds and the run's lambda/Gamma; the message says "regular" above the corrected
        threshold (no transverse heteroclinic intersection) and "chaotic" below it.
    """
    import math

    from bridgesim.result import Variable, coord

    lam, Gamma, Omega, gamma, alpha, beta = s.lam, s.Gamma, s.Omega, s.gamma, s.alpha, s.beta
    g = np.linspace(0.0, max(3.0, 1.25 * gamma), 61)
    Om = np.array([Omega])
    corr = threshold_stochastic(Om[:, None], g[None, :], alpha, beta, formula="corrected")[0]
    thes = threshold_stochastic(Om[:, None], g[None, :], alpha, beta, formula="thesis")[0]
    det = float(threshold_deterministic(Omega, alpha, beta))
    det_t = float(threshold_deterministic(Omega, alpha, beta, formula="thesis"))
    ratio = lam / Gamma if Gamma > 0 else math.inf
    crit = float(np.interp(gamma, g, corr)) if noisy else det
    side = "above" if ratio > crit else "below"
    regime = "regular (no horseshoe)" if ratio > crit else "chaotic (horseshoe, fractal boundary expected)"
    coords = {"gamma": coord("gamma", g, "1", "noise intensity gamma")}
    variables = {
        "threshold": Variable(("gamma",), corr, "1", "mean-square threshold (lambda/Gamma)_cr, corrected",
                              {"formula": "corrected", "noise": "bounded", "Omega": Omega, "alpha": alpha}),
        "threshold_thesis": Variable(("gamma",), thes, "1", "mean-square threshold (lambda/Gamma)_cr, thesis Eq. (119)",
                                     {"formula": "thesis", "noise": "bounded", "Omega": Omega, "alpha": alpha}),
        "threshold_deterministic": Variable((), np.array(det), "1", "threshold (lambda/Gamma)_cr, harmonic load, corrected",
                                            {"formula": "corrected"}),
        "threshold_deterministic_thesis": Variable((), np.array(det_t), "1", "threshold (lambda/Gamma)_cr, harmonic load, thesis",
                                                   {"formula": "thesis"}),
        "lam_over_Gamma": Variable((), np.array(ratio), "1", "control ratio lambda/Gamma of the run"),
        "speed_noise": Variable((), np.array(gamma if noisy else 0.0), "1", "noise intensity gamma of the run"),
    }
    msg = (f"lambda/Gamma = {ratio:.4g} lies {side} the corrected {'mean-square' if noisy else 'harmonic'} threshold "
           f"{crit:.4g} (Omega = {Omega:.4g}, alpha = {alpha:.4g}): {regime}")
    return coords, variables, msg
