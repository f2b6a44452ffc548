"""The one CSV reader: each broken rule is refused with one line naming the file, the row and the column."""

from __future__ import annotations

import time

import numpy as np
import pytest

from bridgesim.io.tables import Column, TableError, TableSpec, read_table

SPEC = TableSpec("test profile", (Column("x", "m", "position", order="increasing"),
                                  Column("z", "m", "height", aliases=("r",))), min_rows=3, max_rows=1000)


def _write(tmp_path, text, name="t.csv"):
    p = tmp_path / name
    p.write_bytes(text if isinstance(text, bytes) else text.encode())
    return p


def _error(tmp_path, text, spec=SPEC):
    with pytest.raises(TableError) as info:
        read_table(_write(tmp_path, text), spec, "load.roughness.path")
    err = info.value
    assert err.key == "load.roughness.path" and "\n" not in err.detail and str(tmp_path) in err.detail
    return err.detail


@pytest.mark.parametrize("header", ["x_m,z_m", "x [m], z [m]", "X (m),R (m)", "x,z", "x/m,z/m", ""])
def test_a_header_naming_the_columns_and_units_or_none_is_read(tmp_path, header):
    body = "# measured 2026\n0,0.001\n\n1.5,0.002\n3.0,-0.001\n"
    t = read_table(_write(tmp_path, (header + "\n" if header else "") + body), SPEC, "k")
    np.testing.assert_array_equal(t["x"], [0.0, 1.5, 3.0])
    np.testing.assert_array_equal(t["z"], [0.001, 0.002, -0.001])
    assert len(t) == 3 and t.rows[-1] == (6 if header else 5)


def test_a_column_the_input_does_not_read_is_refused_not_ignored(tmp_path):
    """A third cell on one row is data the run would silently ignore (a damaged row, or a shifted column)."""
    text = "x_m,z_m\n0,0.001\n1.5,0.002,7\n3.0,-0.001\n"
    detail = _error(tmp_path, text)
    assert "row 3" in detail and "has 3 column(s), expected 2" in detail and "refused, not ignored" in detail
    import dataclasses

    t = read_table(_write(tmp_path, text), dataclasses.replace(SPEC, extra_columns=True), "k")
    np.testing.assert_array_equal(t["z"], [0.001, 0.002, -0.001])


def test_a_utf8_byte_order_mark_is_allowed(tmp_path):
    t = read_table(_write(tmp_path, "\ufeffx_m,z_m\n0,0\n1,0\n2,0\n".encode()), SPEC, "k")
    assert len(t) == 3


def test_a_header_with_other_units_is_refused_naming_the_column(tmp_path):
    msg = _error(tmp_path, "x_m,z_mm\n0,1\n1,2\n2,3\n")
    assert "row 1, column 2 (z_m)" in msg and "'z_mm'" in msg


def test_text_in_a_number_names_its_row_and_column(tmp_path):
    msg = _error(tmp_path, "x_m,z_m\n0,0\n1,abc\n2,0\n")
    assert "row 3, column 2 (z_m): 'abc' is not a number" in msg


@pytest.mark.parametrize("value", ["nan", "inf", "-Infinity"])
def test_non_finite_numbers_are_refused(tmp_path, value):
    msg = _error(tmp_path, f"0,0\n1,0\n2,{value}\n")
    assert "row 3, column 2 (z_m)" in msg and "not a finite number" in msg


def test_unsorted_rows_are_refused_where_the_order_breaks(tmp_path):
    msg = _error(tmp_path, "0,0\n2,0\n1,0\n3,0\n")
    assert "row 3, column 1 (x_m): 1 follows 2" in msg and "sort" in msg
    assert "row 2" in _error(tmp_path, "0,0\n0,0\n1,0\n")  # strictly increasing


def test_non_decreasing_allows_repeats_and_bounds_are_inclusive(tmp_path):
    spec = TableSpec("axles", (Column("x", "m", order="non-decreasing"), Column("P", "N", minimum=0.0)))
    t = read_table(_write(tmp_path, "0,0\n0,5\n"), spec, "load.csv")
    np.testing.assert_array_equal(t["P"], [0.0, 5.0])
    with pytest.raises(TableError, match=r"row 2, column 2 \(P_N\): -5 is below the minimum 0"):
        read_table(_write(tmp_path, "0,1\n1,-5\n"), spec, "load.csv")


def test_too_few_rows_and_an_empty_file_say_so(tmp_path):
    assert "has 2 data row(s)" in _error(tmp_path, "0,0\n1,0\n") and "at least 3" in _error(tmp_path, "0,0\n")
    assert "has no data rows" in _error(tmp_path, "")
    assert "has no data rows" in _error(tmp_path, "x_m,z_m\n# nothing\n")


def test_a_short_row_is_refused(tmp_path):
    assert "row 2: has 1 column(s), expected 2" in _error(tmp_path, "0,0\n1\n2,0\n")


def test_bytes_that_are_not_utf8_name_their_row(tmp_path):
    msg = _error(tmp_path, b"x_m,z_m\n0,0\n1,0\xe9\n2,0\n")
    assert "row 3" in msg and "not UTF-8" in msg


def test_a_missing_file_and_a_directory_are_refused(tmp_path):
    with pytest.raises(TableError, match="cannot be read"):
        read_table(tmp_path / "none.csv", SPEC, "k")
    with pytest.raises(TableError, match="is not a file"):
        read_table(tmp_path, SPEC, "k")


def test_a_file_above_the_size_limit_is_refused_before_it_is_read(tmp_path):
    spec = TableSpec("small", SPEC.columns, max_bytes=100)
    assert "above the 0.0001 MB limit" in _error(tmp_path, "0,0\n" * 60, spec)


def test_a_million_rows_are_refused_quickly_at_the_row_limit(tmp_path):
    p = _write(tmp_path, "".join(f"{i},0\n" for i in range(1_000_000)))
    t0 = time.perf_counter()
    with pytest.raises(TableError, match=r"row 1001: has more than 1000 data rows"):
        read_table(p, SPEC, "k")
    assert time.perf_counter() - t0 < 2.0


def test_a_required_header_must_be_there(tmp_path):
    spec = TableSpec("strict", SPEC.columns, header="required")
    assert "row 1: the first line must be the header x_m,z_m" in _error(tmp_path, "0,0\n1,0\n", spec)
