"""HDF5 layout: round trip, netCDF validity (xarray opens real dimension names), attribute types."""

from __future__ import annotations

import numpy as np
import pytest

from bridgesim.io.hdf5 import read_result, write_result
from bridgesim.result import Result, Variable, coord


def _result() -> Result:
    speed = coord("speed", np.linspace(0.2, 0.4, 5), "1", "dimensionless load speed v")
    branch = coord("branch", np.arange(3), "1", "branch")
    amp = np.arange(15.0).reshape(5, 3)
    amp[0, 2] = np.nan
    return Result(
        {"speed": speed, "branch": branch},
        {
            "amplitude": Variable(("speed", "branch"), amp, "1", "steady amplitude", {"method": "averaging"}),
            "stable": Variable(("speed", "branch"), np.ones((5, 3), np.int8), "1", "stable",
                               {"flag_values": np.array([-1, 0, 1], np.int8), "flag_meanings": "absent unstable stable"}),
            "total": Variable((), np.array(2.5), "m", "a scalar"),
        },
        {"method": "averaging", "flag": True},
    )


def test_round_trip_keeps_values_dims_units_and_names(tmp_path):
    p = tmp_path / "r.h5"
    write_result(p, _result(), {"config_yaml": "a: 1\n", "seed_entropy": 7, "wall_time_s": 0.5})
    r = read_result(p)
    assert r.attrs["config_yaml"] == "a: 1\n" and r.attrs["seed_entropy"] == 7 and r.attrs["flag"] == 1
    a = r.variables["amplitude"]
    assert a.dims == ("speed", "branch") and a.units == "1" and a.long_name == "steady amplitude"
    np.testing.assert_array_equal(a.data, _result().variables["amplitude"].data)
    assert r.variables["total"].data.item() == 2.5 and r.variables["total"].units == "m"
    assert r.coords["speed"].data.shape == (5,)


def test_xarray_opens_real_dimension_names(tmp_path):
    xr = pytest.importorskip("xarray")
    p = tmp_path / "r.h5"
    write_result(p, _result(), {"model": "girder"})
    with xr.open_dataset(p, engine="h5netcdf") as ds:
        assert ds["amplitude"].dims == ("speed", "branch")
        assert not any(d.startswith("phony_dim") for d in ds.dims)
        assert ds["amplitude"].attrs["units"] == "1" and ds["amplitude"].attrs["long_name"] == "steady amplitude"
        assert float(ds["speed"][1]) == pytest.approx(0.25)
        assert ds.attrs["model"] == "girder"


def test_a_result_with_a_dimension_but_no_coordinate_is_refused():
    with pytest.raises(ValueError, match="without a coordinate"):
        Result({}, {"x": Variable(("time",), np.zeros(3), "1", "x")})
