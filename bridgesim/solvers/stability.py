"""Linear stability limits of the explicit integrators: the largest step before a blow-up.

A step past the limit makes a bounded linear oscillator grow geometrically: its state
turns non-finite within a few hundred steps, which must be reported as a step problem,
not as a physical escape.  The limit is that of the classical fourth-order Runge-Kutta
method, whose amplification factor for ``y' = lambda y`` is the degree-4 Taylor
polynomial ``R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24`` with ``z = h lambda``
(Hairer and Wanner, *Solving ODEs II*, Sec. IV.2): the step is stable while
``|R(h lambda)| <= 1`` for every eigenvalue ``lambda``.
"""

from __future__ import annotations

import cmath
import math

#: |h lambda| at which RK4's stability boundary crosses the imaginary axis, 2 sqrt 2 = 2.8284 (Hairer and Wanner,
#: Sec. IV.2): the step limit of an undamped mode, h omega < 2 sqrt 2; the one constant of the explicit steppers
RK4_IMAGINARY_LIMIT: float = 2.0 * math.sqrt(2.0)


def rk4_amplification(z: complex) -> float:
    """``|R(z)|`` of the classical RK4 method, ``R(z) = sum_{k<=4} z^k / k!``.

    Parameters
    ----------
    z : complex
        ``h lambda``: the step times an eigenvalue of the linearised system.

    Returns
    -------
    float
        The factor by which one step multiplies that mode (stable when <= 1).
    """
    return abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)


def rk4_step_limit(eigenvalue: complex) -> float:
    """Largest step ``h`` with ``|R(h lambda)| <= 1`` along the ray of ``eigenvalue``.

    Parameters
    ----------
    eigenvalue : complex
        An eigenvalue ``lambda`` of the linearised system, ``Re(lambda) <= 0``.

    Returns
    -------
    float
        ``h_max`` (2 sqrt 2 / |lambda| on the imaginary axis, 2.7853 / |lambda| on the
        negative real axis); ``inf`` for ``lambda = 0``; 0 for a growing mode.
    """
    lam = complex(eigenvalue)
    if lam == 0:
        return math.inf
    if lam.real > 0:
        return 0.0
    unit = lam / abs(lam)
    # |R| <= 1 holds on [0, h*] along every ray of the left half-plane, and h* |lambda| < 3: bisect
    lo, hi = 0.0, 3.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if rk4_amplification(mid * unit) <= 1.0 + 1e-15:
            lo = mid
        else:
            hi = mid
    return lo / abs(lam)


def oscillator_rk4_step_limit(omega: float, damping: float) -> float:
    """Largest stable RK4 step for ``x'' + damping x' + omega^2 x = f(t)``.

    Parameters
    ----------
    omega : float
        Natural angular frequency (in the model's time unit), > 0.
    damping : float
        Coefficient of ``x'`` (``2 zeta omega``), >= 0.

    Returns
    -------
    float
        ``min`` over the two eigenvalues ``(-damping +- sqrt(damping^2 - 4 omega^2)) / 2``
        of :func:`rk4_step_limit`.
    """
    disc = cmath.sqrt(damping**2 - 4 * omega**2)
    return min(rk4_step_limit((-damping + disc) / 2), rk4_step_limit((-damping - disc) / 2))
