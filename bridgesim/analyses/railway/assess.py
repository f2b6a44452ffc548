r"""The EN 1991-2 procedure on a speed sweep, in one place: limits, verdicts, dynamic factors and 6.4.4.

:func:`assess` turns the envelopes of :func:`bridgesim.analyses.railway.envelope.speed_sweep` into every code
quantity the run stores and says: the peak deck acceleration of each train against :math:`\gamma_{bt}` or
:math:`\gamma_{df}` (EN 1990 A2.4.4.2.1(4)), the governing case, :math:`\Phi_2, \Phi_3` (EN 1991-2 6.4.5.2),
the Annex C factors per speed, the maximum line speed the checks used and the 6.4.4 verdict (Figures 6.9 and
6.10).  The stored layout only arranges what this returns.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from bridgesim.analyses.railway import en1991
from bridgesim.analyses.railway.envelope import SweepResult, annex_c_factors, verdicts


@dataclass(frozen=True)
class Assessment:
    r"""The EN 1991-2 quantities of one speed sweep.

    Attributes
    ----------
    track : str
        ``ballasted`` or ``direct_fastening``.
    limit : float
        Peak deck acceleration limit [m s-2], EN 1990 A2.4.4.2.1(4).
    governing : dict
        Train, speed [m/s], point [m], acceleration and margin [m s-2] of the largest deck acceleration.
    L_phi, n0 : float
        Determinant length [m] (EN 1991-2 Table 6.2) and first natural frequency [Hz].
    Phi_2, Phi_3 : float
        Dynamic factors, EN 1991-2 Eq. (6.4), (6.5) [1].
    maintenance : str
        ``careful`` or ``standard`` (EN 1991-2 6.4.5.2, Annex C).
    maintenance_factor : float
        r of :math:`1 + \varphi' + r\varphi''`: 1/2 for careful maintenance, 1 for standard (Annex C) [1].
    phi_prime, phi_double_prime, dynamic_factor : ndarray, shape (n_speeds,)
        Annex C :math:`\varphi'`, :math:`\varphi''` and :math:`1 + \varphi' + r\varphi''` [1].
    line_speed : float
        Maximum line speed V of the checks [m/s]; ``line_speed_given`` False when it is top speed / 1.2.
    verdict, reason : str
        EN 1991-2 6.4.4: :data:`~bridgesim.analyses.railway.en1991.REQUIRED` or ``NOT_ASSESSED``, and why.
    messages : list of str
        One line per train, the governing case, the 6.4.4 verdict and the warnings (top-speed peaks, phi'_dyn
        undefined on a support).
    """

    track: str
    limit: float
    governing: dict[str, Any]
    L_phi: float
    n0: float
    Phi_2: float
    Phi_3: float
    maintenance: str
    maintenance_factor: float
    phi_prime: np.ndarray
    phi_double_prime: np.ndarray
    dynamic_factor: np.ndarray
    line_speed: float
    line_speed_given: bool
    verdict: str
    reason: str
    messages: list[str] = field(default_factory=list)

    @property
    def verdict_code(self) -> int:
        """The 6.4.4 verdict as a number: 1 required, 0 not required, -1 not assessed."""
        return {en1991.REQUIRED: 1, en1991.NOT_REQUIRED: 0}.get(self.verdict, -1)


def assess(r: SweepResult, *, spans: Sequence[float], n0: float, L_phi: float, track: str, maintenance: str,
           line_speed: float | None) -> Assessment:
    """The EN 1991-2 procedure on the envelopes ``r`` (EN 1990 A2.4.4.2.1(4), EN 1991-2 6.4.4, 6.4.5.2, Annex C).

    Parameters
    ----------
    r
        Envelopes over (train, speed, point).
    spans
        Span lengths [m], for the Figure 6.10 window (simply supported span) and the continuity test.
    n0
        First natural bending frequency [Hz].
    L_phi
        Determinant length [m], EN 1991-2 Table 6.2 (or as given).
    track
        ``ballasted`` (3.5 m s-2) or ``direct_fastening`` (5 m s-2).
    maintenance
        ``careful`` or ``standard``.
    line_speed
        Maximum line speed V [m/s]; ``None``: top speed / 1.2 (EN 1991-2 6.4.6.2 sweeps to 1.2 V), said so.

    Returns
    -------
    Assessment
    """
    limit = en1991.acceleration_limit(track)  # type: ignore[arg-type]
    lines, governing = verdicts(r, limit, track)
    p1, p2 = annex_c_factors(r.speeds, L_phi, n0)
    if line_speed is not None:
        V, v_source = float(line_speed), f"analysis.line_speed = {line_speed * 3.6:.1f} km/h"
    else:
        V = float(np.max(r.speeds)) / 1.2
        v_source = (f"V = top speed / 1.2 = {V * 3.6:.1f} km/h, assumed because analysis.line_speed is not given "
                    "(give it for the EN 1991-2 checks of the line)")
    verdict, why = en1991.dynamic_analysis_required(V, max(spans), n0, continuous=len(spans) > 1)
    messages = [*lines, f"dynamic analysis {verdict} (EN 1991-2 6.4.4): {why}; {v_source}"]
    edge = r.peaks_at_top_speed()
    if edge and r.speeds.size > 1:
        messages.append(f"the peak acceleration of {', '.join(edge)} lies at the top speed {r.speeds[-1] * 3.6:.1f} km/h: "
                        "a resonance may sit just above the swept range")
    phi = r.phi_dyn
    if np.any(np.isnan(phi)):
        where = sorted({float(x) for x in r.points[np.isnan(phi).any(axis=0)]})
        messages.append(f"phi'_dyn is undefined and stored as NaN at x = {', '.join(f'{x:g}' for x in where)} m: the "
                        "static deflection there is 0 (a support); move analysis.points off the supports"
                        + ("; every output point is on a support, where the deck does not move, so the verdicts above "
                           "say nothing about the spans" if np.all(np.isnan(phi)) else ""))
    rf = 0.5 if maintenance == "careful" else 1.0
    return Assessment(track=track, limit=limit, governing=governing, L_phi=L_phi, n0=n0, Phi_2=en1991.phi_2(L_phi),
                      Phi_3=en1991.phi_3(L_phi), maintenance=maintenance, maintenance_factor=rf, phi_prime=p1,
                      phi_double_prime=p2,
                      dynamic_factor=1.0 + p1 + rf * p2, line_speed=V, line_speed_given=line_speed is not None,
                      verdict=verdict, reason=why, messages=messages)
