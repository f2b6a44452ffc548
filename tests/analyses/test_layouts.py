"""The shared result layouts: one meaning of basin labels, CF bin bounds, branch flags, stored and read back."""

from __future__ import annotations

import numpy as np
import pytest

from bridgesim.analyses import layouts
from bridgesim.io.hdf5 import read_result, write_result
from bridgesim.result import coord


def test_basin_labels_mean_the_same_for_every_model():
    one = layouts.basin_flags(1)
    assert one["flag_meanings"] == "escaped_negative escaped_positive bounded"
    np.testing.assert_array_equal(one["flag_values"], [0, 1, 2])
    three = layouts.basin_flags(3)
    assert three["flag_meanings"].split() == ["escaped_negative", "escaped_positive", "bounded_1", "bounded_2", "bounded_3"]
    assert (layouts.ESCAPED_NEGATIVE, layouts.ESCAPED_POSITIVE, layouts.BOUNDED) == (0, 1, 2)
    with pytest.raises(ValueError):
        layouts.basin_flags(0)


def test_binned_pdf_stores_cf_bounds_whose_edges_integrate_the_density_and_survive_the_file(tmp_path):
    edges = np.linspace(0.0, 2.0, 41)
    c = 0.5 * (edges[1:] + edges[:-1])
    pdf = c * np.exp(-c**2 / 2) / (1 - np.exp(-2.0))  # Rayleigh density truncated to [0, 2]: integrates to 1
    r = layouts.binned_pdf("amplitude", edges, layouts.Field(pdf, "1", "pdf"), long_name="amplitude a")
    write_result(tmp_path / "r.h5", r, {})
    back = read_result(tmp_path / "r.h5")
    a = back.coords["amplitude"]
    assert a.attrs["bounds"] == "amplitude_bounds" and a.long_name == "amplitude a (bin centres)"
    b = back.variables["amplitude_bounds"].data
    assert back.variables["amplitude_bounds"].dims == ("amplitude", "nv")
    np.testing.assert_array_equal(np.append(b[:, 0], b[-1, 1]), edges)
    np.testing.assert_allclose(a.data, b.mean(axis=1), rtol=0, atol=1e-15)
    # midpoint rule on 40 bins: O(h^2) = 1e-3 from the exact mass 1
    assert abs(np.sum(back.variables["pdf"].data * (b[:, 1] - b[:, 0])) - 1.0) < 2e-3


def test_branch_response_flags_absent_unstable_stable_and_stores_simulation_alone_as_one_branch():
    x = coord("Omega", np.array([0.5, 1.0]), "1", "Omega")
    amp = np.array([[0.1, np.nan, np.nan], [0.2, 0.5, 0.9]])
    r = layouts.branch_response([x], amplitude=layouts.Field(amp), stable=np.array([[True, True, True], [True, False, True]]))
    np.testing.assert_array_equal(r.variables["stable"].data, [[1, -1, -1], [1, 0, 1]])
    assert r.variables["stable"].attrs["flag_meanings"] == "absent unstable stable"
    sim = layouts.branch_response([x], simulated=layouts.Field(np.array([0.3, np.nan]), "1", "simulated"),
                                  escaped=np.array([False, True]))
    assert sim.variables["amplitude"].dims == ("Omega", "branch") and sim.coords["branch"].data.size == 1
    np.testing.assert_array_equal(sim.variables["stable"].data[:, 0], [1, -1])
    np.testing.assert_array_equal(sim.variables["escaped"].data, [0, 1])


def test_time_history_steady_amplitude_is_half_the_late_peak_to_peak():
    t = np.linspace(0.0, 100.0, 10001)
    x = np.exp(-t) + 0.3 * np.sin(2 * t)  # transient dies out; steady amplitude 0.3
    late = t >= 50.0
    assert layouts.steady_amplitude(x, late) == pytest.approx(0.3, abs=1e-6)
    assert np.isnan(layouts.steady_amplitude(x, t > 200.0))
    r = layouts.time_history(coord("time", t, "1", "tau"), layouts.Field(x), layouts.Field(np.gradient(x, t)),
                             steady_amplitude=layouts.steady_amplitude(x, late), escaped=False)
    assert set(r.variables) == {"displacement", "velocity", "steady_amplitude", "escaped"}
    assert r.variables["escaped"].attrs["flag_meanings"] == "bounded escaped"
