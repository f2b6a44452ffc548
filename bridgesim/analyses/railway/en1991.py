r"""EN 1991-2 (and EN 1990 Annex A2) formulas for the dynamic analysis of railway bridges, in textbook notation.

Each function cites its clause.  Lengths in m, frequencies in Hz, speeds in m/s.

Glossary
--------
L        span length                                                 m
L_Phi    determinant length (EN 1991-2 6.4.5.3, Table 6.2)           m
n_0      first natural bending frequency under permanent actions     Hz
v        train speed                                                 m/s
V        maximum line speed                                          m/s
"""

from __future__ import annotations

import math
from typing import Literal

from bridgesim.models.beam import en1991_damping, vbi_additional_damping

__all__ = [
    "NOT_ASSESSED", "NOT_REQUIRED", "REQUIRED", "acceleration_limit", "annex_c_phi_double_prime", "annex_c_phi_prime",
    "determinant_length", "dynamic_analysis_required", "en1991_damping", "n0_lower_limit", "n0_upper_limit", "phi_2",
    "phi_3", "phi_dyn", "vbi_additional_damping",
]

Track = Literal["ballasted", "direct_fastening"]


def acceleration_limit(track: Track) -> float:
    r"""Peak deck acceleration limit, EN 1990 A2.4.4.2.1(4)P.

    :math:`\gamma_{bt} = 3.5` m/s² for ballasted track, :math:`\gamma_{df} = 5` m/s² for direct fastening.

    Returns
    -------
    float
        [m/s^2].
    """
    return {"ballasted": 3.5, "direct_fastening": 5.0}[track]


def phi_2(L_phi: float) -> float:
    r"""Dynamic factor for carefully maintained track, EN 1991-2 6.4.5.2(2), Eq. (6.4).

    :math:`\Phi_2 = \frac{1.44}{\sqrt{L_\Phi} - 0.2} + 0.82`, with :math:`1.00 \le \Phi_2 \le 1.67`.
    """
    return min(max(1.44 / (math.sqrt(L_phi) - 0.2) + 0.82, 1.0), 1.67)


def phi_3(L_phi: float) -> float:
    r"""Dynamic factor for standard maintenance, EN 1991-2 6.4.5.2(2), Eq. (6.5).

    :math:`\Phi_3 = \frac{2.16}{\sqrt{L_\Phi} - 0.2} + 0.73`, with :math:`1.00 \le \Phi_3 \le 2.00`.
    """
    return min(max(2.16 / (math.sqrt(L_phi) - 0.2) + 0.73, 1.0), 2.0)


def annex_c_phi_prime(v: float, L_phi: float, n0: float) -> float:
    r"""Dynamic enhancement of a real train on a track without irregularities, EN 1991-2 Annex C, Eq. (C.2)-(C.3).

    .. math:: K = \frac{v}{2 L_\Phi n_0},\qquad
              \varphi' = \begin{cases} \frac{K}{1 - K + K^4} & K < 0.76 \\ 1.325 & K \ge 0.76 \end{cases}
    """
    K = v / (2.0 * L_phi * n0)
    return K / (1.0 - K + K**4) if K < 0.76 else 1.325


def annex_c_phi_double_prime(v: float, L_phi: float, n0: float) -> float:
    r"""Enhancement by track irregularities, EN 1991-2 Annex C, Eq. (C.4) (never negative).

    .. math:: \varphi'' = \frac{\alpha}{100}\Big[56\,e^{-(L_\Phi/10)^2}
              + 50\Big(\frac{L_\Phi n_0}{80} - 1\Big)e^{-(L_\Phi/20)^2}\Big],\qquad \alpha = \min(v/22, 1)
    """
    a = min(v / 22.0, 1.0)
    val = a / 100.0 * (56.0 * math.exp(-((L_phi / 10.0) ** 2))
                       + 50.0 * (L_phi * n0 / 80.0 - 1.0) * math.exp(-((L_phi / 20.0) ** 2)))
    return max(val, 0.0)


def n0_upper_limit(L: float) -> float:
    r"""Upper limit of the natural frequency, EN 1991-2 6.4.4, Figure 6.10, Eq. (6.1): :math:`n_0 = 94.76 L^{-0.748}` [Hz]."""
    return 94.76 * L**-0.748


def n0_lower_limit(L: float) -> float:
    r"""Lower limit of the natural frequency, EN 1991-2 6.4.4, Figure 6.10, Eq. (6.2)-(6.3).

    :math:`n_0 = 80/L` for :math:`4 \le L \le 20` m, :math:`23.58 L^{-0.592}` for :math:`20 < L \le 100` m [Hz].
    """
    return 80.0 / L if L <= 20.0 else 23.58 * L**-0.592


#: the verdicts of :func:`dynamic_analysis_required`
REQUIRED, NOT_ASSESSED, NOT_REQUIRED = "required", "not assessed", "not required"
_UNASSESSED = "Figure 6.9 torsion check n_T > 1.2 n0 / Annex F (v/n0)_lim route not implemented"


def dynamic_analysis_required(V: float, L: float, n0: float, continuous: bool = False) -> tuple[str, str]:
    """Whether EN 1991-2 asks for a dynamic analysis, as far as this code can tell (6.4.4, Figures 6.9 and 6.10).

    Only the branches of the Figure 6.9 flow chart that the beam's data decide are followed:

    * ``required`` when the maximum line speed exceeds 200 km/h, or when the first frequency of a simply
      supported span lies outside the limits of Figure 6.10 (every route of the chart then asks for one);
    * ``not assessed`` otherwise: within the limits the chart goes on to the torsion check (n_T > 1.2 n0) and
      the Annex F (v/n0)_lim tables, which need data the beam model does not have; Figure 6.10 is drawn for
      simply supported spans of 4 to 100 m, so a continuous beam or a span outside that range is not assessed
      either.

    ``not required`` is never returned: no branch that ends there is implemented, and a verdict that skipped a
    clause would err on the unsafe side.

    Parameters
    ----------
    V
        Maximum line speed [m/s].
    L
        Span length of the simply supported span [m] (Figure 6.10 is in the span, not in the determinant
        length L_Phi of Table 6.2).
    n0
        First natural bending frequency [Hz].
    continuous
        Whether the beam is continuous over several spans.

    Returns
    -------
    (str, str)
        The verdict (:data:`REQUIRED` or :data:`NOT_ASSESSED`) and its reason.
    """
    if V > 200.0 / 3.6 + 1e-9:
        return REQUIRED, f"V = {V * 3.6:.0f} km/h > 200 km/h (Figure 6.9)"
    if continuous:
        return NOT_ASSESSED, (f"continuous beam: the limits of Figure 6.10 are for simply supported spans, and the "
                              f"{_UNASSESSED}; V = {V * 3.6:.0f} km/h <= 200 km/h")
    if not 4.0 <= L <= 100.0:
        return NOT_ASSESSED, f"L = {L:.1f} m lies outside the 4..100 m of Figure 6.10; V = {V * 3.6:.0f} km/h <= 200 km/h"
    lo, hi = n0_lower_limit(L), n0_upper_limit(L)
    if not lo <= n0 <= hi:
        return REQUIRED, f"n0 = {n0:.2f} Hz lies outside [{lo:.2f}, {hi:.2f}] Hz for L = {L:g} m (Figure 6.10)"
    return NOT_ASSESSED, (f"{_UNASSESSED}; V = {V * 3.6:.0f} km/h <= 200 km/h and n0 = {n0:.2f} Hz within "
                          f"[{lo:.2f}, {hi:.2f}] Hz for L = {L:g} m (Figure 6.10)")


def phi_dyn(y_dyn: float, y_stat: float) -> float:
    r"""Dynamic enhancement of the same train, EN 1991-2 6.4.6.5(3), Eq. (6.14).

    :math:`\varphi'_{dyn} = \max|y_{dyn}/y_{stat}| - 1`.
    """
    return y_dyn / y_stat - 1.0


def determinant_length(spans: list[float] | tuple[float, ...]) -> float:
    r"""Determinant length :math:`L_\Phi`, EN 1991-2 6.4.5.3, Table 6.2.

    Case 1 (simply supported): the span; case 5.1 (continuous, n spans) :math:`L_\Phi = k L_m`, :math:`L_m =
    \frac1n\sum L_i`, k = 1.2, 1.3, 1.4, 1.5 for
    n = 2, 3, 4, >= 5, and at least :math:`\max L_i`.
    """
    n = len(spans)
    if n == 1:
        return float(spans[0])
    k = {2: 1.2, 3: 1.3, 4: 1.4}.get(n, 1.5)
    return max(k * sum(spans) / n, max(spans))
