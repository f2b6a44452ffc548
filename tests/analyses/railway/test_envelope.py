"""Speed sweep: default speeds (EN 1991-2 6.4.6.2), exact static response, envelopes and verdicts."""

from __future__ import annotations

import numpy as np
import pytest

from bridgesim.analyses.railway.envelope import default_speeds, speed_sweep, static_maxima, verdicts
from bridgesim.analyses.railway.passage import Sampling, resonance_speeds, sampling
from bridgesim.loads.train import custom_train, hslm_a
from bridgesim.models.beam import BeamParameters, beam_modes

EI, M = 4.0e10, 2.5e4


def test_default_speeds_run_from_40_m_s_to_1p2_v_in_steps_of_at_most_10_km_h_with_resonances_refined():
    f = np.array([5.0])
    v = default_speeds(300 / 3.6, 10 / 3.6, f, [18.0], refine=True)
    assert v[0] == pytest.approx(40.0) and v[-1] == pytest.approx(1.2 * 300 / 3.6)
    assert np.diff(v).max() <= 10 / 3.6 + 1e-9
    assert np.any(np.isclose(v, 90.0)) and np.any(np.isclose(v, 90.0 * 1.005))  # f1 D = 90 m/s and its neighbours
    assert np.any(np.isclose(v, 45.0))  # i = 2
    assert default_speeds(300 / 3.6, 10 / 3.6, f, [18.0], refine=False).size < v.size


def test_resonance_speeds_are_f_d_over_i_in_range():
    np.testing.assert_allclose(resonance_speeds(np.array([5.0]), [20.0], 30.0, 120.0), [100 / 3, 50.0, 100.0])


def test_static_maximum_of_one_axle_is_pl3_over_48ei_and_on_two_spans_the_closed_form_peak():
    p = BeamParameters(spans=(20.0,), bending_stiffness=EI, mass_per_length=M)
    one = custom_train("P", [[0.0, 1e5]])
    assert static_maxima(p, [one], np.array([10.0]))[0, 0] == pytest.approx(1e5 * 20**3 / (48 * EI), rel=1e-9)
    # two equal spans l, deflection at x = l/2: by Maxwell, the largest value of the deflection curve under P at l/2,
    # which is the simply supported curve minus that of the support moment M_B = 3 P l / 32 (three-moment equation)
    l, P = 10.0, 1e5
    x = np.linspace(0, l, 200001)
    w_p = np.where(x <= l / 2, P * x * (3 * l**2 - 4 * x**2), P * (l - x) * (3 * l**2 - 4 * (l - x) ** 2)) / (48 * EI)
    w = w_p - 3 * P * l / 32 * x * (l**2 - x**2) / (6 * EI * l)
    assert w[100000] == pytest.approx(23 / 1536 * P * l**3 / EI, rel=1e-12)  # the textbook value under the load
    p2 = BeamParameters(spans=(l, l), bending_stiffness=EI, mass_per_length=M)
    assert static_maxima(p2, [one], np.array([l / 2]))[0, 0] == pytest.approx(w.max(), rel=1e-9)


def test_slow_passage_gives_phi_dyn_near_zero_and_verdicts_name_the_governing_train():
    p = BeamParameters(spans=(20.0,), bending_stiffness=EI, mass_per_length=M, damping=0.02, modes=8)
    b = beam_modes(p)
    trains = [hslm_a("HSLM-A1"), hslm_a("HSLM-A9")]
    r = speed_sweep(b, p, trains, np.array([1.0, 90.0]), np.array([10.0]), Sampling(1e-3, 0.3))
    # 1 m/s is quasi-static: y_dyn / y_stat - 1 -> 0 (8 modes: truncation of the midspan deflection < 1e-4)
    np.testing.assert_allclose(r.max_displacement[:, 0, 0] / r.static_displacement[:, 0], 1.0, atol=2e-3)
    lines, gov = verdicts(r, 3.5, "ballasted")
    assert len(lines) == 3 and lines[-1].startswith("governing: ")
    assert gov["train"] == r.trains[int(np.argmax(r.max_acceleration.max(axis=(1, 2))))]
    assert gov["margin"] == pytest.approx(3.5 - r.max_acceleration.max())


def test_default_sampling_resolves_the_highest_mode():
    b = beam_modes(BeamParameters(spans=(20.0,), bending_stiffness=EI, mass_per_length=M, damping=0.01))
    s = sampling(b)
    assert s.dt == pytest.approx(1 / (20 * b.frequencies.max()))
    assert s.tail == pytest.approx(2 / b.frequencies[0])


@pytest.mark.parametrize("step", [1e-3, 0.01, 0.02, 0.049, 0.05, 0.1, 0.5, 10 / 3.6])
def test_default_speeds_are_never_further_apart_than_the_step_whatever_the_step(step):
    """The regular grid is kept whole: merging the resonance speeds never opens a gap (it did: 0.549 m/s at 0.5)."""
    f = np.array([5.0, 7.81, 20.0, 25.3])
    lengths = [18.0, 19.0, 20.0, 21.0, 22.0, 23.0, 24.0, 25.0, 26.0, 27.0]
    v = default_speeds(50.0, step, f, lengths, refine=True)
    assert v[0] == pytest.approx(40.0) and v[-1] == pytest.approx(60.0)
    assert np.all(np.diff(v) > 0)
    assert np.diff(v).max() <= step * (1 + 1e-9)
    assert v.size >= (60.0 - 40.0) / step  # not collapsed to one speed (it was, for steps below 0.05 m/s)
    vr = resonance_speeds(f, lengths, 40.0, 60.0)
    near = np.abs(v[:, None] - vr[None]).min(axis=0)
    assert near.max() <= min(0.05, step / 2)  # every resonance speed has a sweep speed next to it


def test_default_speeds_below_the_40_m_s_start_are_the_one_speed_1p2_v():
    np.testing.assert_allclose(default_speeds(30.0, 1.0, np.array([5.0]), [18.0]), [36.0])


def test_trains_peaking_at_the_top_speed_are_named():
    p = BeamParameters(spans=(20.0,), bending_stiffness=EI, mass_per_length=M, damping=0.01, modes=3)
    b = beam_modes(p)
    f1 = float(b.frequencies[0])
    trains = [hslm_a("HSLM-A1"), hslm_a("HSLM-A3")]  # f1 D = 18 f1 lies inside the range, 20 f1 at its top
    r = speed_sweep(b, p, trains, np.linspace(16 * f1, 20 * f1, 9), np.array([10.0]), Sampling(2e-3, 0.2))
    assert r.peaks_at_top_speed() == ["HSLM-A3"]
