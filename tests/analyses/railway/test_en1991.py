"""EN 1991-2 / EN 1990 A2 formulas at hand-computed points."""

from __future__ import annotations

import math

import pytest

from bridgesim.analyses.railway import en1991 as en


def test_acceleration_limits_of_en1990_a2():
    assert en.acceleration_limit("ballasted") == 3.5
    assert en.acceleration_limit("direct_fastening") == 5.0


def test_phi2_and_phi3_eq_6_4_and_6_5_with_their_bounds():
    # L = 20 m: sqrt(20) - 0.2 = 4.27214; 1.44 / 4.27214 + 0.82 = 1.15707; 2.16 / 4.27214 + 0.73 = 1.23561
    assert en.phi_2(20.0) == pytest.approx(1.44 / (math.sqrt(20) - 0.2) + 0.82)
    assert en.phi_2(20.0) == pytest.approx(1.15707, abs=1e-5)
    assert en.phi_3(20.0) == pytest.approx(1.23561, abs=1e-5)
    assert en.phi_2(1.0) == 1.67 and en.phi_3(1.0) == 2.0     # 2.62 and 3.43 before the caps
    assert en.phi_2(1e4) == 1.0 and en.phi_3(1e4) == 1.0      # below 1 before the floor


def test_annex_c_phi_prime():
    # v = 50 m/s, L = 20 m, n0 = 5 Hz: K = 0.25, phi' = 0.25 / (0.75 + 0.25^4) = 0.331606
    assert en.annex_c_phi_prime(50.0, 20.0, 5.0) == pytest.approx(0.25 / 0.75390625)
    assert en.annex_c_phi_prime(160.0, 20.0, 5.0) == 1.325  # K = 0.8 >= 0.76


def test_annex_c_phi_double_prime():
    # L = 10, n0 = 8: 56 e^-1 + 50 (1 - 1) e^-0.25 = 20.6013; alpha = 1 above 22 m/s, v/22 below
    assert en.annex_c_phi_double_prime(30.0, 10.0, 8.0) == pytest.approx(0.56 * math.exp(-1.0))
    assert en.annex_c_phi_double_prime(11.0, 10.0, 8.0) == pytest.approx(0.28 * math.exp(-1.0))
    # L = 40, n0 = 1: 56 e^-16 + 50 (0.5 - 1) e^-4 < 0 -> 0
    assert en.annex_c_phi_double_prime(50.0, 40.0, 1.0) == 0.0


def test_natural_frequency_limits_of_figure_6_10():
    assert en.n0_lower_limit(10.0) == pytest.approx(8.0)
    assert en.n0_lower_limit(50.0) == pytest.approx(23.58 * 50**-0.592)
    assert en.n0_lower_limit(50.0) == pytest.approx(2.3268, abs=1e-4)  # 50^0.592 = 10.134
    assert en.n0_upper_limit(10.0) == pytest.approx(16.93, abs=1e-2)


def test_dynamic_analysis_required_by_speed_or_frequency():
    assert en.dynamic_analysis_required(250 / 3.6, 20.0, 5.0)[0] == "required"   # V > 200 km/h
    assert en.dynamic_analysis_required(150 / 3.6, 20.0, 3.0)[0] == "required"   # below 80 / 20 = 4 Hz
    assert en.dynamic_analysis_required(150 / 3.6, 20.0, 12.0)[0] == "required"  # above 94.76 x 20^-0.748 = 10.08 Hz


def test_dynamic_analysis_within_figure_6_10_is_not_assessed_never_not_required():
    """Within the limits Figure 6.9 goes on to the torsion check and Annex F, which are not implemented."""
    verdict, why = en.dynamic_analysis_required(150 / 3.6, 20.0, 5.0)  # 4 <= 5 <= 10.08 Hz
    assert verdict == "not assessed" and "torsion" in why and "Annex F" in why
    assert "[4.00, 10.08] Hz" in why
    assert en.dynamic_analysis_required(150 / 3.6, 2.0, 50.0)[0] == "not assessed"   # Figure 6.10 starts at 4 m
    assert en.dynamic_analysis_required(150 / 3.6, 120.0, 1.0)[0] == "not assessed"  # and ends at 100 m
    # a continuous beam: Figure 6.10 is for simply supported spans
    verdict, why = en.dynamic_analysis_required(150 / 3.6, 20.0, 5.0, continuous=True)
    assert verdict == "not assessed" and "simply supported" in why
    assert en.dynamic_analysis_required(250 / 3.6, 20.0, 5.0, continuous=True)[0] == "required"
    for V in (10.0, 40.0, 55.0):
        for L in (2.0, 5.0, 20.0, 60.0, 150.0):
            for n0 in (0.5, 3.0, 8.0, 30.0):
                assert en.dynamic_analysis_required(V, L, n0)[0] != "not required"


def test_phi_dyn_eq_6_14():
    assert en.phi_dyn(1.3e-3, 1.0e-3) == pytest.approx(0.3)


def test_determinant_length_of_table_6_2():
    assert en.determinant_length([17.0]) == 17.0
    assert en.determinant_length([10.0, 10.0]) == pytest.approx(12.0)
    assert en.determinant_length([10.0, 20.0]) == 20.0           # 1.2 x 15 = 18 < max span
    assert en.determinant_length([10.0] * 6) == pytest.approx(15.0)
