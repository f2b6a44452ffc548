"""Train loads: HSLM-A axle counts and lengths (EN 1991-2 Annex E), custom axle lists and CSV files."""

from __future__ import annotations

import numpy as np
import pytest

from bridgesim.loads.train import HSLM_A, HSLM_NAMES, custom_train, expand_names, hslm_a, read_csv


@pytest.mark.parametrize("name", HSLM_NAMES)
def test_hslm_trains_have_2n_plus_14_axles_of_p_each(name):
    N, D, d, P = HSLM_A[name]
    t = hslm_a(name)
    assert t.n_axles == 2 * N + 14
    assert np.all(t.loads == P * 1e3)
    assert np.all(np.diff(t.positions) > 0)
    assert t.coach_length == D


def test_first_to_last_axle_lengths_of_a1_and_a10():
    assert hslm_a("HSLM-A1").length == pytest.approx(397.525, abs=1e-9)
    assert hslm_a("HSLM-A10").length == pytest.approx(388.525, abs=1e-9)


def test_hslm_a1_axles_follow_the_construction_of_annex_e():
    """Power car 0, 3, 14, 17 m; end-coach bogie 20.525 m + d; shared bogies D apart; mirror image at the rear."""
    x = hslm_a("HSLM-A1").positions
    np.testing.assert_allclose(x[:8], [0, 3, 14, 17, 20.525, 22.525, 35.7625, 37.7625])
    np.testing.assert_allclose(x[-1] - x[::-1], x - x[0], atol=1e-12)  # symmetric train
    np.testing.assert_allclose(np.diff(x[6:-6:2]), 18.0)


def test_hslm_group_name_expands_to_the_ten_trains():
    assert expand_names(["HSLM-A"]) == list(HSLM_NAMES)
    assert expand_names(["HSLM-A3", "HSLM-A3", "HSLM-A1"]) == ["HSLM-A3", "HSLM-A1"]
    with pytest.raises(KeyError):
        expand_names(["HSLM-B1"])


def test_custom_train_is_shifted_to_its_first_axle_and_rejects_disorder():
    t = custom_train("T", [[5.0, 1e5], [8.0, 2e5]])
    np.testing.assert_allclose(t.positions, [0.0, 3.0])
    with pytest.raises(ValueError, match="order"):
        custom_train("T", [[5.0, 1e5], [2.0, 2e5]])


def test_csv_train_with_header(tmp_path):
    p = tmp_path / "t.csv"
    p.write_text("x_m,P_N\n0,170000\n3,170000\n14.5,180000\n")
    t = read_csv(p, "real")
    np.testing.assert_allclose(t.positions, [0, 3, 14.5])
    np.testing.assert_allclose(t.loads, [1.7e5, 1.7e5, 1.8e5])


def test_train_names_match_in_any_case_and_are_stored_canonically():
    assert expand_names(["hslm-a1", " Hslm-A10 "]) == ["HSLM-A1", "HSLM-A10"]
    assert expand_names(["hslm-a"]) == list(HSLM_NAMES)
    assert expand_names(["hslm-a3", "HSLM-A3"]) == ["HSLM-A3"]


@pytest.mark.parametrize(("axles", "match"), [
    ([[0.0, -1.0e5], [3.0, 1.0e5]], "axle 1 of 2 .* must be >= 0"),
    ([[0.0, 0.0], [3.0, 0.0]], "all 2 axle loads are 0 N"),
    ([[0.0, 1.0e5], [3.0, float("nan")]], "axle 2 of 2 .* finite"),
    ([[0.0, 1.0e5], [3.0, float("inf")]], "axle 2 of 2 .* finite"),
    ([[0.0, 1.0e5], [float("nan"), 1.0e5]], "axle 2 of 2 has the position nan"),
])
def test_custom_train_refuses_uplift_zero_and_non_finite_loads(axles, match):
    with pytest.raises(ValueError, match=match):
        custom_train("T", axles)


def test_csv_train_with_a_nan_or_negative_load_is_refused_naming_the_file(tmp_path):
    for i, (bad, why) in enumerate([("nan", "not a finite number"), ("-170000", "")]):
        p = tmp_path / f"t{i}.csv"
        p.write_text(f"x_m,P_N\n0,170000\n3,{bad}\n")
        with pytest.raises(ValueError, match=rf"t{i}\.csv, row 3, column 2 \(P_N\).*{why}"):
            read_csv(p, "real")


def test_a_train_with_some_zero_axles_is_a_train():
    t = custom_train("T", [[0.0, 0.0], [3.0, 1.0e5]])
    np.testing.assert_allclose(t.loads, [0.0, 1.0e5])


def test_csv_train_without_header_and_with_comments(tmp_path):
    p = tmp_path / "t.csv"
    p.write_text("# a real train\n10,1.5e5\n13,1.5e5\n\n20,1e5\n")
    t = read_csv(p, "real")
    np.testing.assert_allclose(t.positions, [0, 3, 10])
    np.testing.assert_allclose(t.loads, [1.5e5, 1.5e5, 1e5])


@pytest.mark.parametrize(("text", "where"), [
    ("x_m,P_N\n0,170000\n3,nan\n", "row 3, column 2 (P_N): nan is not a finite number"),
    ("x_m,P_N\n0,170000\n3,-1e5\n", "row 3, column 2 (P_N): -100000 is below the minimum 0"),
    ("x_m,P_N\n0,170000\n3,17O000\n", "row 3, column 2 (P_N): '17O000' is not a number"),
    ("x_m,P_N\n3,170000\n0,170000\n", "row 3, column 1 (x_m): 0 follows 3"),
    ("x_m,P_kN\n0,170\n", "row 1, column 2 (P_N): the header names 'P_kN'"),
    ("x_m,P_N\n", "has no data rows"),
])
def test_a_bad_train_csv_names_the_row_the_column_and_the_key(tmp_path, text, where):
    from bridgesim.io.tables import TableError

    p = tmp_path / "t.csv"
    p.write_text(text)
    with pytest.raises(TableError) as info:
        read_csv(p, "real")
    assert info.value.key == "load.csv" and where in str(info.value) and str(p) in str(info.value)


def test_a_train_csv_of_a_million_rows_is_refused_at_the_axle_limit(tmp_path):
    import time

    from bridgesim.io.tables import TableError

    p = tmp_path / "t.csv"
    p.write_text("x_m,P_N\n" + "".join(f"{i},1e5\n" for i in range(1_000_000)))
    t0 = time.perf_counter()
    with pytest.raises(TableError, match="more than 10000 data rows"):
        read_csv(p, "long")
    assert time.perf_counter() - t0 < 1.0
