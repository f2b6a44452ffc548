"""Exact passage integration against independent references: Frýba's closed-form series for one moving force,
the cancellation speeds of the first mode, resonance build-up coach by coach, and a converged solve_ivp."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bridgesim.analyses.railway.passage import Sampling, train_passage
from bridgesim.loads.train import custom_train, hslm_a
from bridgesim.models.beam import BeamParameters, beam_modes
from bridgesim.models.beam_passage import event_positions, passage_history, sweep_maxima

EI, M, L = 4.0e10, 2.5e4, 20.0
P = 1.7e5


def _beam(spans=(L,), modes=4, damping=0.0):
    return beam_modes(BeamParameters(spans=spans, bending_stiffness=EI, mass_per_length=M, damping=damping, modes=modes))


def fryba_undamped(x: float, t: np.ndarray, v: float, n_modes: int) -> np.ndarray:
    """Frýba (1999) Eq. (1.29) in dimensional form: one force P at speed v on an undamped simply supported beam,
    w = (2P/(mL)) sum_n sin(n pi x/L) [sin(Omega_n t) - (Omega_n/omega_n) sin(omega_n t)] / (omega_n^2 - Omega_n^2)."""
    n = np.arange(1, n_modes + 1)[:, None]
    om = (n * math.pi / L) ** 2 * math.sqrt(EI / M)
    Om = n * math.pi * v / L
    terms = np.sin(n * math.pi * x / L) * (np.sin(Om * t) - Om / om * np.sin(om * t)) / (om**2 - Om**2)
    return 2 * P / (M * L) * terms.sum(axis=0)


@pytest.mark.parametrize("v", [30.0, 83.0, 140.0])
def test_single_moving_force_matches_frybas_closed_form_series(v):
    b = _beam(modes=6)
    t, w, _ = passage_history(b, custom_train("P", [[0.0, P]]), v, np.array([L / 2, 6.0]), 1e-3, 0.0)
    on = t <= L / v
    for ip, x in enumerate((L / 2, 6.0)):
        ref = fryba_undamped(x, t[on], v, 6)
        np.testing.assert_allclose(w[on, ip], ref, rtol=0, atol=1e-11 * np.abs(ref).max())


def _residual_amplitude(b, v: float) -> tuple[float, float]:
    """Free-vibration amplitude of the first mode after one force crossed, and the peak while on the span."""
    t, w, _ = passage_history(b, custom_train("P", [[0.0, P]]), v, np.array([L / 2]), 2e-4, 2.0 / b.frequencies[0])
    after = t > L / v + 1e-9
    return float(np.abs(w[after, 0]).max()), float(np.abs(w[~after, 0]).max())


@pytest.mark.parametrize("j", [2, 3, 4])
def test_free_vibration_vanishes_at_the_cancellation_speeds_of_the_first_mode(j):
    """Single mode, undamped: q(t_e) ~ sin(omega t_e), q'(t_e) ~ 1 + cos(omega t_e) with omega t_e = pi / alpha, so the
    residual vanishes for alpha = v / (2 f1 L) = 1 / (2j - 1), j >= 2; it is largest for alpha = 1 / (2j)."""
    b = _beam(modes=1)
    f1 = b.frequencies[0]
    cancel, peak = _residual_amplitude(b, 2 * f1 * L / (2 * j - 1))
    worst, _ = _residual_amplitude(b, 2 * f1 * L / (2 * j))
    assert cancel < 1e-9 * peak
    assert worst > 1e-2 * peak


def test_resonance_builds_up_coach_by_coach_at_v_equal_f1_times_d():
    """Forces spaced D at v = f1 D arrive one first-mode period T apart.  On an undamped single-mode span crossed in
    less than T (L < D), each force leaves the same free vibration in phase, so at t = kT the deflection is k times
    that of one force at t = T (superposition of the closed-form single-force response); with damping it still
    grows coach by coach, towards the geometric limit."""
    b = _beam(modes=1)
    T = 1.0 / b.frequencies[0]
    D = 25.0
    v = D / T
    n = 6
    dt = T / 1000
    train = custom_train("regular", [[k * D, P] for k in range(n)])
    _, w, _ = passage_history(b, train, v, np.array([L / 2]), dt, 0.0)
    _, w1, _ = passage_history(b, custom_train("P", [[0.0, P]]), v, np.array([L / 2]), dt, 2 * T)
    k = np.arange(1, n)
    np.testing.assert_allclose(w[1000 * k, 0], k * w1[1000, 0], rtol=1e-9)
    bd = _beam(modes=1, damping=0.02)
    _, wd, _ = passage_history(bd, train, v, np.array([L / 2]), dt, 0.0)
    peaks = [np.abs(wd[1000 * (j - 1):1000 * j + 1, 0]).max() for j in range(1, n + 1)]
    assert np.all(np.diff(peaks) > 0)


def _ivp_reference(b, train, v, pts, t):
    from scipy.integrate import solve_ivp

    n = b.n_modes

    def rhs(tt, y):
        f = b.shape(v * tt - train.positions) @ train.loads
        return np.concatenate([y[n:], f - 2 * b.zeta * b.omega * y[n:] - b.omega**2 * y[:n]])

    events = np.unique(event_positions(train.positions, b.edges) / v)
    bounds = np.unique(np.concatenate([[0.0], events[events < t[-1]], [t[-1]]]))
    y = np.zeros(2 * n)
    Y = np.zeros((t.size, 2 * n))
    for t0, t1 in zip(bounds[:-1], bounds[1:]):  # the force is smooth between events: integrate piece by piece
        sel = (t > t0) & (t <= t1)
        te = t[sel] if sel.any() and t[sel][-1] >= t1 else np.append(t[sel], t1)
        s = solve_ivp(rhs, (t0, t1), y, method="DOP853", rtol=1e-12, atol=1e-14, t_eval=te)
        Y[sel] = s.y[:, :sel.sum()].T
        y = s.y[:, -1]
    acc = np.array([rhs(tt, yy)[n:] for tt, yy in zip(t, Y)])
    return Y[:, :n] @ b.shape(pts), acc @ b.shape(pts)


@pytest.mark.parametrize("spans, ei, m", [((L,), EI, M), ((15.0, 15.0), EI, M), ((12.0, 18.0, 9.0), EI, M),
                                          ((12.0, 18.0, 9.0), (EI, 2 * EI, EI), (M, 1.2 * M, M))])
def test_exact_stepping_agrees_with_a_converged_solve_ivp_to_1e_minus_6(spans, ei, m):
    """Including spans of different EI and m (each with its own wavenumber: several rate groups in the kernel)."""
    b = beam_modes(BeamParameters(spans=spans, bending_stiffness=ei, mass_per_length=m, damping=0.02, modes=4))
    train = custom_train("T", [[0.0, 1.7e5], [3.0, 1.7e5], [14.0, 2.0e5], [17.0, 2.0e5], [31.5, 1.5e5]])
    pts = np.array([5.0, sum(spans) / 2])
    v = 77.0
    t, w, a = passage_history(b, train, v, pts, 2e-3, 0.3)
    wr, ar = _ivp_reference(b, train, v, pts, t)
    assert np.abs(w - wr).max() <= 1e-6 * np.abs(wr).max()
    assert np.abs(a - ar).max() <= 1e-6 * np.abs(ar).max()


def test_batch_sweep_equals_single_passages_and_the_time_step_only_samples():
    b = _beam(modes=3, damping=0.01)
    trains = [hslm_a("HSLM-A1"), hslm_a("HSLM-A7")]
    speeds = np.array([70.0, 90.0])
    mw, ma = sweep_maxima(b, trains, speeds, np.array([L / 2]), 1e-3, 0.5)
    for i, tr in enumerate(trains):
        for j, v in enumerate(speeds):
            _, w, a = passage_history(b, tr, v, np.array([L / 2]), 1e-3, 0.5)
            assert mw[i, j, 0] == pytest.approx(np.abs(w).max(), rel=1e-13)
            assert ma[i, j, 0] == pytest.approx(np.abs(a).max(), rel=1e-13)
    # a coarser output step reads the same exact response at every other sample
    _, w1, _ = passage_history(b, trains[0], 90.0, np.array([L / 2]), 1e-3, 0.5)
    _, w2, _ = passage_history(b, trains[0], 90.0, np.array([L / 2]), 2e-3, 0.5)
    np.testing.assert_allclose(w2[:, 0], w1[::2, 0][:w2.shape[0]], rtol=0, atol=1e-12 * np.abs(w1).max())


def test_train_passage_reports_the_exit_time():
    b = _beam(modes=2, damping=0.01)
    r = train_passage(b, hslm_a("HSLM-A1"), 80.0, np.array([L / 2]), Sampling(1e-3, 0.2))
    assert r.exit_time == pytest.approx((397.525 + L) / 80.0)
    assert r.time[-1] >= r.exit_time + 0.2 - 1e-3


def test_speed_blocks_change_no_bit_and_report_progress_between_them():
    """The sweep runs in blocks of speeds so that a signal is served between them (a fuzzed sweep ignored SIGTERM
    for minutes); every passage is independent, so any block size gives the same bits, and an interrupt raised
    in the progress callback stops the sweep after one block."""
    L = 20.0
    b = beam_modes(BeamParameters(spans=(L,), bending_stiffness=4.0e10, mass_per_length=2.5e4, damping=0.01, modes=3))
    trains = [hslm_a("HSLM-A1"), hslm_a("HSLM-A4")]
    speeds = np.linspace(60.0, 90.0, 7)
    pts = np.array([L / 2, L / 4])
    whole = sweep_maxima(b, trains, speeds, pts, 2e-3, 0.2, block=speeds.size)
    seen = []
    blocks = sweep_maxima(b, trains, speeds, pts, 2e-3, 0.2, progress=lambda d, t: seen.append((d, t)), block=3)
    for x, y in zip(whole, blocks):
        np.testing.assert_array_equal(x, y)
    assert seen == [(3, 7), (6, 7), (7, 7)]

    def stop(done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        sweep_maxima(b, trains, speeds, pts, 2e-3, 0.2, progress=stop, block=3)
