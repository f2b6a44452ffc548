"""Direct traffic Monte Carlo versus the moment equations, thesis Eqs. (132), (141)-(143)."""

import numpy as np
import pytest

from bridgesim.analyses.slab.moments import exact_moments, mean_exact, moments, variance_exact
from bridgesim.analyses.slab.traffic_monte_carlo import simulate_vehicles, traffic_monte_carlo
from bridgesim.loads.poisson_traffic import LognormalWeights, TrafficLane, two_lane_traffic
from bridgesim.models.slab import PlatePhysical, SlabPlate, plate_from_physical
from bridgesim.solvers import pcg64


def duhamel_sine(omega, mu, gamma, big_omega, s):
    """Closed-form response of chi'' + mu chi' + omega^2 chi = gamma sin(Omega s) from rest."""
    dn = (omega**2 - big_omega**2) ** 2 + (mu * big_omega) ** 2
    xp = gamma * ((omega**2 - big_omega**2) * np.sin(big_omega * s) - mu * big_omega * np.cos(big_omega * s)) / dn
    wd = np.sqrt(omega**2 - mu**2 / 4)
    c1 = gamma * mu * big_omega / dn
    c2 = (mu / 2 * c1 - gamma * (omega**2 - big_omega**2) * big_omega / dn) / wd
    return xp + np.exp(-mu * s / 2) * (c1 * np.cos(wd * s) + c2 * np.sin(wd * s))

PLATE = SlabPlate.with_mode_counts(0.05, 3.0, 2, 3, load_scale=0.5)
POINT = (0.4, 0.5)
TIMES = np.linspace(0.0, 4.0, 9)


def _within(est, se, exact, k=4.0, floor=0.0):
    return np.all(np.abs(est - exact) <= k * se + floor)


@pytest.mark.parametrize("after_exit", ["drop", "free"])
def test_single_vehicle_without_speed_noise_equals_duhamel_closed_form(after_exit):
    ln = TrafficLane(1.0, 0.5, 0.0, 1, 0.25, LognormalWeights(1.0, 1.0))
    h, n_steps = 1e-3, 3000
    # sigma_v = 0: the stream's normals move nothing and no uniform lies below exp(-inf) = 0
    streams = pcg64.stream_words(np.random.default_rng(0))[None, None, :]
    w = simulate_vehicles(PLATE, [ln], POINT, h, n_steps, np.array([[1]]), streams, np.array([0]), np.array([0.0]),
                          np.array([1.3]), after_exit=after_exit)[0]
    s = np.arange(n_steps + 1) * h
    gam = PLATE.modal_load_factors(0.25)
    shape = PLATE.mode_shapes(*POINT)
    forced = sum(shape[p] * duhamel_sine(om, PLATE.mu, 1.3 * gam[p], n * np.pi * 0.5, s)
                 for p, ((n, m), om) in enumerate(zip(PLATE.modes, PLATE.natural_frequencies())))
    on = s < 2.0  # crossing time 1/u_0
    np.testing.assert_allclose(w[on], forced[on], atol=2e-6 * np.abs(forced).max())
    if after_exit == "drop":
        assert np.all(w[s > 2.0 + h] == 0.0)
    else:
        assert np.abs(w[s > 2.0 + h]).max() > 0.01 * np.abs(forced).max()  # free vibration remains


def test_moments_match_monte_carlo_for_deterministic_speeds():
    lanes = two_lane_traffic(0.3, 0.5, 0.0, LognormalWeights(1.0, 1.2))
    th = moments(PLATE, lanes, POINT, TIMES)
    mc = traffic_monte_carlo(PLATE, lanes, POINT, TIMES, realisations=2000, seed=1, step=2e-3)
    assert _within(mc.mean, mc.mean_stderr, th.mean)
    assert _within(mc.var, mc.var_stderr, th.var)


def test_moments_match_monte_carlo_for_small_speed_noise():
    lanes = two_lane_traffic(0.3, 0.5, 0.03, LognormalWeights(1.0, 1.2))
    th = moments(PLATE, lanes, POINT, TIMES)
    mc = traffic_monte_carlo(PLATE, lanes, POINT, TIMES, realisations=2000, seed=2, step=2e-3)
    assert _within(mc.mean, mc.mean_stderr, th.mean)
    assert _within(mc.var, mc.var_stderr, th.var)


@pytest.mark.parametrize("sigma", [0.0, 0.3])
def test_exact_mean_and_variance_match_free_vibration_monte_carlo(sigma):
    lanes = two_lane_traffic(0.3, 0.5, sigma, LognormalWeights(1.0, 1.2))
    ex = exact_moments(PLATE, lanes, POINT, TIMES, step=2e-3)
    mc = traffic_monte_carlo(PLATE, lanes, POINT, TIMES, realisations=2000, seed=3, step=2e-3,
                             after_exit="free")
    assert _within(mc.mean, mc.mean_stderr, ex.mean)
    assert _within(mc.var, mc.var_stderr, ex.var)


def test_presence_factorisation_of_eq_142_underestimates_the_mean_for_noisy_speeds():
    # E[H 1{T>s}] != E[H] S(s): late vehicles are the slow ones, still pushing down,
    # while E[H] also averages the negative force sin(n pi x) of vehicles beyond x = 1
    lanes = two_lane_traffic(0.3, 0.5, 0.3, LognormalWeights(1.0, 1.2))
    th = moments(PLATE, lanes, POINT, TIMES)
    mc = traffic_monte_carlo(PLATE, lanes, POINT, TIMES, realisations=2000, seed=4, step=2e-3)
    late = TIMES >= 3.0
    assert np.all(mc.mean[late] - th.mean[late] > 4 * mc.mean_stderr[late])


def test_monte_carlo_is_reproducible_independent_of_chunking_and_poolable_by_offset():
    lanes = two_lane_traffic(0.5, 0.5, 0.2, LognormalWeights(1.0, 1.2))
    t = np.linspace(0, 2, 5)
    kw = dict(seed=7, step=5e-3)
    full = traffic_monte_carlo(PLATE, lanes, POINT, t, realisations=20, chunk=1024, **kw)
    chunked = traffic_monte_carlo(PLATE, lanes, POINT, t, realisations=20, chunk=3, **kw)
    first = traffic_monte_carlo(PLATE, lanes, POINT, t, realisations=10, **kw)
    second = traffic_monte_carlo(PLATE, lanes, POINT, t, realisations=10, path_offset=10, **kw)
    np.testing.assert_allclose(full.samples, chunked.samples, rtol=1e-12, atol=1e-300)
    np.testing.assert_allclose(full.samples, np.vstack([first.samples, second.samples]), rtol=1e-12, atol=1e-300)


@pytest.mark.slow
def test_thesis_fig19_parameters_exact_moments_against_monte_carlo():
    # Table IV plate, modes (1,1)..(1,4), lambda = 0.15, sigma_v = 0.3, u_0 = 0.5, centre point
    plate = plate_from_physical(PlatePhysical(24, 8, 1, 50e9, 0.3, 2400, 0.91), n_modes_x=1, n_modes_y=4)
    lanes = two_lane_traffic(0.15, 0.5, 0.3, LognormalWeights(1e5, 1.2e10))
    t = np.linspace(0, 10, 21)
    mc_free = traffic_monte_carlo(plate, lanes, (0.5, 0.5), t, realisations=10000, seed=6, step=1e-3,
                                  after_exit="free")
    ex = mean_exact(plate, lanes, (0.5, 0.5), t)
    vx = variance_exact(plate, lanes, (0.5, 0.5), t)
    assert _within(mc_free.mean, mc_free.mean_stderr, ex)
    assert _within(mc_free.var, mc_free.var_stderr, vx)


@pytest.mark.slow
def test_thesis_fig19_parameters_factorised_moments_against_drop_monte_carlo():
    plate = plate_from_physical(PlatePhysical(24, 8, 1, 50e9, 0.3, 2400, 0.91), n_modes_x=1, n_modes_y=4)
    lanes = two_lane_traffic(0.15, 0.5, 0.3, LognormalWeights(1e5, 1.2e10))
    t = np.linspace(0, 10, 21)
    mc = traffic_monte_carlo(plate, lanes, (0.5, 0.5), t, realisations=10000, seed=5, step=1e-3)
    th = moments(plate, lanes, (0.5, 0.5), t)
    late = t >= 3
    # factorisation bias of Eq. (142): the mean is too low by many standard errors
    assert np.all(mc.mean[late] - th.mean[late] > 4 * mc.mean_stderr[late])
    # the factorised variance is within 15 % of the simulation (measured: 1 to 10 % low)
    assert np.all(np.abs(th.var[late] / mc.var[late] - 1) < 0.15)
