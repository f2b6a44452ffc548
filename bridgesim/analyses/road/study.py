"""The common set-up of the road analyses: system, profile, stepping and seeds."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from bridgesim.loads.roughness import Bump, CsvProfile, Iso8608, ProfileGrid, Ramp, profile_grid
from bridgesim.models.vbi import PassageTables, VbiSystem, passage_tables


@dataclass(frozen=True)
class VbiStudy:
    """Everything a road analysis needs besides its own options.

    Attributes
    ----------
    system : VbiSystem
    profile : Iso8608 | FlatProfile | Bump | Ramp | CsvProfile
    approach : float
        Approach length [m].
    profile_spacing : float
        Profile grid spacing [m] asked for (see :meth:`grid_spacing`).
    seed : numpy.random.SeedSequence
        Parent of the per-realisation seeds (realisation j: spawn key + (j,)).
    dt, approach_dt : float or None
        Steps [s] (None: :func:`step_sizes`).
    free_vibration : float
        Time after the last axle left the deck [s].
    """

    system: VbiSystem
    profile: Any
    approach: float
    profile_spacing: float
    seed: np.random.SeedSequence
    dt: float | None = None
    approach_dt: float | None = None
    free_vibration: float = 0.0

    def max_spatial_frequency(self) -> float:
        """Highest spatial frequency of the profile [cycles/m].

        The ISO band's n_max, 2/length for a bump or
        ramp, the file's own Nyquist frequency 1/(2 dx_f) for a CSV profile (dx_f its sampling interval,
        whatever ``profile_spacing`` is), 0 for a smooth road.
        """
        p = self.profile
        if isinstance(p, Iso8608):
            return p.band[1]
        if isinstance(p, (Bump, Ramp)):
            return 2.0 / p.length
        if isinstance(p, CsvProfile):
            return p.n_max
        return 0.0

    def grid_spacing(self) -> float:
        """Spacing of the sampled profile grid [m].

        ``profile_spacing``, or for a CSV profile the file's sampling interval when that is finer (the file
        is sampled at least as finely as it was measured).
        """
        if isinstance(self.profile, CsvProfile):
            return min(self.profile_spacing, self.profile.spacing)
        return self.profile_spacing

    def grid_points(self, v_max: float) -> int:
        """Number of points of one realisation's profile grid at the fastest speed ``v_max`` [m/s]."""
        x0, x1 = self._travel(v_max)
        return int(math.ceil((x1 - x0) / self.grid_spacing())) + 2

    def _travel(self, v_max: float) -> tuple[float, float]:
        veh = self.system.vehicle
        # the front axle travels until the last one has left the deck (plus the free vibration)
        return -self.approach - veh.length - 2.0, self.system.length + veh.length + v_max * self.free_vibration + 2.0

    def steps(self, v_max: float) -> tuple[float, float]:
        """(dt, approach_dt) [s]: given, or :func:`step_sizes`."""
        dt, adt = step_sizes(self.system, v_max, self.max_spatial_frequency())
        return (self.dt or dt), (self.approach_dt or adt)

    def tables(self, speeds: NDArray[np.float64]) -> PassageTables:
        """Mode-shape tables of every speed.

        Built by :func:`bridgesim.models.vbi.passage_tables`: one deck step (that
        of the fastest speed); the approach step of each speed its own (the road is crossed more slowly).
        """
        speeds = np.asarray(speeds, dtype=float)
        dt, _ = self.steps(float(np.max(speeds)))
        adt = self.approach_dt if self.approach_dt else np.array([self.steps(float(v))[1] for v in speeds])
        return passage_tables(self.system, speeds, dt, self.approach, self.free_vibration, adt)

    def grid(self, v_max: float, realisations: int, first: int = 0) -> ProfileGrid:
        """Profiles of realisations ``first ..`` over the whole travel [m]."""
        x0, x1 = self._travel(v_max)
        return profile_grid(self.profile, x0, x1, self.grid_spacing(), realisations, self.seed, first)


def step_sizes(system: VbiSystem, v_max: float, n_max: float) -> tuple[float, float]:
    r"""Default steps [s] of the RK4 scheme.

    On the deck :math:`h = \min(1/\omega_{max}, 0.25/\omega_{veh}, 1/(10 v n_{max}))`: the highest kept
    mode at :math:`h\omega = 1` (a third of the stability limit 2.83; it carries a negligible part of
    the deflection), the vehicle's highest frequency (on a rigid road) resolved with 25 steps per period,
    and the shortest road wavelength crossed in at least 10 steps.  On the approach the same without the
    deck term.
    """
    w_b = float(np.max(system.modes.omega))
    w_v = float(np.max(system.vehicle.natural_frequencies())) if system.vehicle.n_dof else 0.0
    limits = [0.25 / w_v if w_v > 0 else math.inf, 1.0 / (10.0 * v_max * n_max) if n_max > 0 else math.inf]
    approach = min(limits)
    dt = min(1.0 / w_b, approach)
    return dt, (approach if math.isfinite(approach) else 0.05)
