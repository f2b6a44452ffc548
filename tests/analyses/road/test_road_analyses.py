"""Road analyses: the batch statistics equal those of the single-passage histories, and the default steps."""

from __future__ import annotations

import numpy as np
import pytest

from bridgesim.analyses.road import VbiStudy, step_sizes, vbi_monte_carlo, vehicle_passage
from bridgesim.loads.roughness import Iso8608
from bridgesim.loads.vehicles import truck_2axle
from bridgesim.models.beam import BeamParameters, beam_modes
from bridgesim.models.vbi import VbiSystem
from bridgesim.solvers.stability import RK4_IMAGINARY_LIMIT


def _study(**kw) -> VbiStudy:
    modes = beam_modes(BeamParameters(spans=(25.0,), bending_stiffness=3.0e10, mass_per_length=12_000.0, damping=0.02,
                                      modes=5))
    system = VbiSystem(modes, float(modes.length), truck_2axle())
    return VbiStudy(system, Iso8608("B"), 20.0, 0.02, np.random.SeedSequence(9), **kw)


def test_monte_carlo_daf_equals_the_passage_histories_of_the_same_road_and_speed():
    study = _study()
    speeds = np.array([12.0, 24.0])
    mc = vbi_monte_carlo(study, speeds, 3, 12.5)
    dt, _ = study.steps(float(speeds.max()))  # the deck step is the fastest speed's; the approach step each speed's
    assert dt == mc.attrs["dt"]
    for s, v in enumerate(speeds):
        for r in range(3):
            p = vehicle_passage(_study(dt=dt), v, np.array([12.5]), r)
            assert mc.variables["daf"].data[s, r] == pytest.approx(float(p.variables["daf"].data[0]), rel=1e-12)
            f = p.variables["contact_force"].data / p.variables["static_axle_load"].data
            assert mc.variables["contact_force_ratio_max"].data[s, r] == pytest.approx(f.max(), rel=1e-12)
            body = p.variables["vehicle_acceleration"].data[:, 0]
            assert mc.variables["body_acceleration_rms"].data[s, r] == pytest.approx(np.sqrt(np.mean(body**2)), rel=1e-10)


def test_default_steps_stay_inside_the_rk4_stability_limit_and_resolve_the_road():
    study = _study()
    dt, adt = step_sizes(study.system, 30.0, 2.83)
    assert dt * np.max(study.system.modes.omega) <= 1.0 < RK4_IMAGINARY_LIMIT
    assert dt <= 1.0 / (10 * 30.0 * 2.83) + 1e-15 and adt <= 1.0 / (10 * 30.0 * 2.83) + 1e-15
