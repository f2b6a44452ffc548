"""Linear Euler-Bernoulli beam: natural frequencies against published lambda values and converged FE,
mass normalisation, support and continuity conditions, EN 1991-2 damping at hand-computed points."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bridgesim.models.beam import (
    BeamParameters,
    _fe_frequencies,
    beam_modes,
    characteristic_matrix,
    en1991_damping,
    vbi_additional_damping,
)

EI, M = 2.0e10, 1.5e4  # a concrete deck: N m^2, kg/m


def _omega(lam: float, L: float) -> float:
    return lam**2 * math.sqrt(EI / (M * L**4))


def test_single_span_frequencies_are_the_closed_form_n2_pi2_sqrt_ei_over_m_l4():
    b = beam_modes(BeamParameters(spans=(20.0,), bending_stiffness=EI, mass_per_length=M, modes=5))
    n = np.arange(1, 6)
    np.testing.assert_allclose(b.omega, (n * math.pi) ** 2 * math.sqrt(EI / (M * 20.0**4)), rtol=1e-14)


def test_single_span_characteristic_determinant_vanishes_at_lambda_n_pi():
    """The transfer-method determinant of one span (independent of the closed form) has its roots at beta L = n pi."""
    L = np.array([20.0])
    e = np.array([EI])
    m = np.array([M])
    for n in (1, 2, 3):
        beta = n * math.pi / 20.0
        d0 = abs(np.linalg.det(characteristic_matrix(beta, L, e, m)))
        d_off = abs(np.linalg.det(characteristic_matrix(beta * 1.01, L, e, m)))
        assert d0 < 1e-12 * d_off


@pytest.mark.parametrize("spans, lambdas", [
    (2, [math.pi, 3.9266]),
    (3, [math.pi, 3.5564, 4.2975]),
])
def test_equal_continuous_spans_give_the_published_lambda_values(spans, lambdas):
    L = 15.0
    b = beam_modes(BeamParameters(spans=(L,) * spans, bending_stiffness=EI, mass_per_length=M, modes=len(lambdas)))
    lam = np.sqrt(b.omega / math.sqrt(EI / (M * L**4)))
    np.testing.assert_allclose(lam, lambdas, atol=6e-5)  # the published values carry 4 decimals
    np.testing.assert_allclose(b.omega[0], _omega(math.pi, L), rtol=1e-12)


def test_two_equal_spans_second_root_solves_tan_equals_tanh():
    """The symmetric mode of two equal spans is the clamped-pinned span: tan(lambda) = tanh(lambda), lambda = 3.92660231."""
    from scipy.optimize import brentq

    lam2 = brentq(lambda x: math.tan(x) - math.tanh(x), 3.8, 4.0, xtol=1e-15)
    b = beam_modes(BeamParameters(spans=(12.0, 12.0), bending_stiffness=EI, mass_per_length=M, modes=2))
    assert b.omega[1] == pytest.approx(_omega(lam2, 12.0), rel=1e-12)


def _three_moment_det(omega: float, L, e, m) -> float:
    """Dynamic three-moment (Clapeyron) equation of a continuous beam in the interior support moments:
    (L_i/EI_i)(b_i M_{i-1} + a_i M_i) + (L_{i+1}/EI_{i+1})(a_{i+1} M_i + b_{i+1} M_{i+1}) = 0, with the end rotations
    of a pinned span under an end moment a = (coth l - cot l)/(2l), b = (csc l - csch l)/(2l), l = beta L."""
    lam = L * (omega**2 * m / e) ** 0.25
    a = (1 / np.tanh(lam) - 1 / np.tan(lam)) / (2 * lam)
    b = (1 / np.sin(lam) - 1 / np.sinh(lam)) / (2 * lam)
    f = L / e
    n = L.size - 1
    T = np.zeros((n, n))
    for i in range(n):
        T[i, i] = f[i] * a[i] + f[i + 1] * a[i + 1]
        if i > 0:
            T[i, i - 1] = f[i] * b[i]
        if i + 1 < n:
            T[i, i + 1] = f[i + 1] * b[i + 1]
    return float(np.linalg.det(T / f.max()))


def test_unequal_spans_with_per_span_properties_solve_the_dynamic_three_moment_equation():
    """Independent formulation (Clapeyron, (S-1) interior moments) refined near each root to 1e-12; a coarse
    Hermite FE model checks that no root is missed (its frequencies are upper bounds within 1e-6)."""
    from scipy.optimize import brentq

    L = np.array([12.0, 18.0, 9.0])
    e = np.array([EI, 1.5 * EI, EI])
    m = np.array([M, 1.2 * M, 0.9 * M])
    b = beam_modes(BeamParameters(spans=tuple(L), bending_stiffness=tuple(e), mass_per_length=tuple(m), modes=6))
    for w in b.omega:
        ref = brentq(_three_moment_det, w * (1 - 1e-5), w * (1 + 1e-5), args=(L, e, m), xtol=1e-13)
        assert w == pytest.approx(ref, rel=1e-11)
    fe = _fe_frequencies(L, e, m, 6, np.array([40, 60, 30]))
    assert np.all(fe >= b.omega * (1 - 1e-12))
    np.testing.assert_allclose(b.omega, fe, rtol=1e-6)


def test_modes_are_mass_normalised_and_orthogonal_and_satisfy_the_energy_identity():
    """int m phi_i phi_j dx = delta_ij and int EI phi''^2 dx = omega^2 (Rayleigh quotient), by fine quadrature."""
    spans = (10.0, 14.0)
    e = (EI, 2 * EI)
    m = (M, 0.8 * M)
    b = beam_modes(BeamParameters(spans=spans, bending_stiffness=e, mass_per_length=m, modes=5))
    gram = np.zeros((5, 5))
    energy = np.zeros(5)
    for j, (x0, x1) in enumerate([(0.0, spans[0]), (spans[0], sum(spans))]):  # per span: EI and phi'' jump
        x = np.linspace(x0, x1, 200001)
        x[-1] -= 1e-12  # the support itself belongs to the next span
        ph = b.shape(x)
        gram += np.trapezoid(m[j] * ph[:, None] * ph[None], x)
        energy += np.trapezoid(e[j] * b.curvature(x) ** 2, x)
    np.testing.assert_allclose(gram, np.eye(5), atol=1e-8)
    np.testing.assert_allclose(energy, b.omega**2, rtol=1e-8)


def test_continuous_modes_meet_supports_and_continuity_of_slope_and_moment():
    spans = (10.0, 14.0, 8.0)
    e = (EI, 2 * EI, EI)
    b = beam_modes(BeamParameters(spans=spans, bending_stiffness=e, mass_per_length=M, modes=4))
    X = b.edges
    scale = np.abs(b.shape(np.linspace(0, X[-1], 1001))).max(axis=1)
    np.testing.assert_allclose(b.shape(X) / scale[:, None], 0.0, atol=1e-11)
    np.testing.assert_allclose(b.curvature(X[[0, -1]]), 0.0, atol=1e-11 * scale.max())
    h = 1e-9
    for i, k in enumerate(X[1:-1]):
        left, right = b.slope([k - h]), b.slope([k + h])
        np.testing.assert_allclose(left, right, rtol=1e-6)
        mom_l = e[i] * b.curvature([k - h])
        mom_r = e[i + 1] * b.curvature([k + h])
        np.testing.assert_allclose(mom_l, mom_r, rtol=1e-6, atol=1e-9 * np.abs(mom_l).max())


def test_shapes_vanish_off_the_beam():
    b = beam_modes(BeamParameters(spans=(20.0,), bending_stiffness=EI, mass_per_length=M, modes=3))
    assert np.all(b.shape(np.array([-1.0, 20.5])) == 0.0)


@pytest.mark.parametrize("f1, expected", [(1.0, 5), (3.0, 3), (4.0, 3), (12.0, 3)])
def test_default_modes_reach_max_of_30_hz_1p5_f1_and_f3(f1, expected):
    """EN 1990 A2.4.4.2.1(4): f_n = n^2 f1 <= max(30, 1.5 f1, f3)."""
    L = 20.0
    EI_ = (2 * math.pi * f1 / (math.pi / L) ** 2) ** 2 * M
    b = beam_modes(BeamParameters(spans=(L,), bending_stiffness=EI_, mass_per_length=M))
    assert b.n_modes == expected
    assert b.frequencies[0] == pytest.approx(f1, rel=1e-12)


def test_continuous_default_modes_stop_at_max_frequency():
    b = beam_modes(BeamParameters(spans=(15.0, 15.0), bending_stiffness=EI, mass_per_length=M, max_frequency=60.0))
    f_all = beam_modes(BeamParameters(spans=(15.0, 15.0), bending_stiffness=EI, mass_per_length=M, modes=12)).frequencies
    assert b.n_modes == int(np.sum(f_all <= 60.0))


def test_en1991_table_6_6_lower_bounds_at_hand_computed_points():
    assert en1991_damping("steel_composite", 10.0) == pytest.approx(0.0175)       # 0.5 + 0.125 * 10 = 1.75 %
    assert en1991_damping("prestressed_concrete", 15.0) == pytest.approx(0.0135)  # 1.0 + 0.07 * 5 = 1.35 %
    assert en1991_damping("reinforced_concrete", 12.0) == pytest.approx(0.0206)   # 1.5 + 0.07 * 8 = 2.06 %
    assert en1991_damping("reinforced_concrete", 25.0) == pytest.approx(0.015)
    assert en1991_damping("steel_composite", 40.0) == pytest.approx(0.005)


def test_en1991_vbi_damping_eq_6_13_at_hand_computed_points():
    # L = 10 m: (0.187 - 0.064) / (1 - 0.441 - 0.44 + 0.255) = 0.123 / 0.374 = 0.32888 %
    assert vbi_additional_damping(10.0) == pytest.approx(0.123 / 0.374 / 100, rel=1e-12)
    # L = 20 m: (0.374 - 0.256) / (1 - 0.882 - 1.76 + 2.04) = 0.118 / 0.398
    assert vbi_additional_damping(20.0) == pytest.approx(0.118 / 0.398 / 100, rel=1e-12)
    assert vbi_additional_damping(30.0) == 0.0


def test_damping_defaults_to_the_en_bound_plus_vbi_allowance():
    p = BeamParameters(spans=(10.0,), bending_stiffness=EI, mass_per_length=M, damping=None,
                       bridge_type="steel_composite", vbi_damping=True, modes=2)
    b = beam_modes(p)
    np.testing.assert_allclose(b.zeta, 0.0175 + 0.123 / 0.374 / 100)


def test_missing_damping_names_the_keys():
    with pytest.raises(ValueError, match="model.damping"):
        beam_modes(BeamParameters(spans=(10.0,), bending_stiffness=EI, mass_per_length=M, damping=None))


@pytest.mark.parametrize("n_spans", [2, 3, 4, 5])
def test_equal_spans_of_every_count_give_every_mode_up_to_30_against_the_dynamic_stiffness_roots(n_spans):
    """Two to five equal spans (the commonest continuous bridge, issue 26): the antisymmetric mode of each band is
    the simply supported span's, lambda = j pi; the FE estimate of it lies below the root by eigh's round-off, which
    a one-sided bracket missed on some machines.  Every count of modes up to 30 must solve, and agree with the
    dynamic-stiffness roots of bridgesim.report.references (independent of the transfer matrix)."""
    from bridgesim.report.references import equal_span_frequencies

    L = 15.0
    ref = np.sqrt(2 * math.pi * equal_span_frequencies(L, n_spans, EI, M, 30) / math.sqrt(EI / (M * L**4)))
    for modes in (1, 2, 3, 8, 12, 13, 20, 29, 30):
        b = beam_modes(BeamParameters(spans=(L,) * n_spans, bending_stiffness=EI, mass_per_length=M, modes=modes))
        lam = np.sqrt(b.omega / math.sqrt(EI / (M * L**4)))
        np.testing.assert_allclose(lam, ref[:modes], rtol=1e-10)
    np.testing.assert_allclose(ref[::n_spans][:5], math.pi * np.arange(1, 6), rtol=1e-12)  # the reference itself


def test_default_mode_selection_of_two_equal_20_m_spans_runs():
    """The failing config of issue 26: two equal 20 m spans, 12 modes, and the default selection."""
    for modes in (12, None):
        b = beam_modes(BeamParameters(spans=(20.0, 20.0), bending_stiffness=EI, mass_per_length=M, modes=modes))
        np.testing.assert_allclose(b.omega[0], _omega(math.pi, 20.0), rtol=1e-12)


def test_spans_too_disparate_for_the_modal_solution_name_model_spans():
    from bridgesim.models.beam import BeamModesError

    with pytest.raises(BeamModesError, match="too disparate") as e:
        beam_modes(BeamParameters(spans=(0.01, 100.0), bending_stiffness=EI, mass_per_length=M, modes=4))
    assert e.value.key == "model.spans"
