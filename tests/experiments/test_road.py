"""Road experiments end to end: contract names and units, the Yang & Yau config, bad input naming its key."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from bad_input import assert_validate_with

from bridgesim.config import validate
from bridgesim.experiments import check, run_analysis

ROOT = Path(__file__).resolve().parents[2]
MODEL = {"kind": "beam", "spans": [25.0], "bending_stiffness": 3.0e10, "mass_per_length": 12000.0, "damping": 0.02,
         "modes": 4}


def _exp(analysis, load=None, **kw):
    load = load or {"kind": "vehicle", "vehicle": {"kind": "truck_2axle"}, "speed": 20.0,
                    "roughness": {"kind": "iso8608", "class": "A"}, "approach": 10.0}
    return validate({"model": MODEL, "load": load, "analysis": analysis, **kw})


def test_vehicle_passage_writes_the_contract_variables_with_units():
    exp = _exp({"kind": "vehicle_passage", "points": [6.25, 12.5]})
    assert exp.solver is None
    r = run_analysis(exp)
    assert r.variables["displacement"].dims == ("time", "point") and r.variables["displacement"].units == "m"
    assert r.variables["acceleration"].dims == ("time", "point") and r.variables["acceleration"].units == "m s-2"
    assert r.variables["contact_force"].dims == ("time", "axle") and r.variables["contact_force"].units == "N"
    assert r.variables["vehicle_displacement"].dims == ("time", "dof")
    assert r.coords["time"].units == "s" and r.coords["point"].units == "m"
    # the deck phase: from the first axle's arrival (10 m / 20 m/s) to the last one's exit ((10 + 25 + 5) / 20)
    t = r.coords["time"].data
    assert t[0] == pytest.approx(0.5) and t[-1] == pytest.approx(2.0, abs=r.attrs["dt"])
    # contact forces average to the static loads within the dynamic scatter of a class A road
    f = r.variables["contact_force"].data.mean(axis=0)
    assert f == pytest.approx(r.variables["static_axle_load"].data, rel=0.1)
    # the profile grid covers every axle position of the run (no extrapolated road)
    prof = r.variables["profile_height"].data
    assert np.max(np.abs(prof)) < 0.05


def test_vbi_monte_carlo_writes_the_contract_statistics():
    exp = _exp({"kind": "vbi_monte_carlo", "speeds": {"start": 10.0, "stop": 30.0, "num": 3}, "realisations": 8})
    r = run_analysis(exp)
    d = r.variables["daf"]
    assert d.dims == ("speed", "realisation") and d.data.shape == (3, 8)
    assert r.variables["daf_mean"].dims == ("speed",) and r.variables["daf_p95"].dims == ("speed",)
    assert r.variables["contact_force_ratio_max"].dims == ("speed", "realisation")
    assert r.coords["speed"].units == "m s-1"
    assert np.allclose(r.variables["daf_mean"].data, d.data.mean(axis=1))
    assert np.allclose(r.variables["daf_p95"].data, np.percentile(d.data, 95, axis=1))
    assert np.all(d.data > 0.8) and np.all(d.data < 2.0)
    assert np.all(r.variables["contact_force_ratio_max"].data >= 1.0)
    # realisation r is the same road at every speed and does not depend on how many are drawn
    r4 = run_analysis(_exp({"kind": "vbi_monte_carlo", "speeds": {"start": 10.0, "stop": 30.0, "num": 3},
                            "realisations": 4}))
    assert np.array_equal(r4.variables["daf"].data, d.data[:, :4])


def test_yang_yau_config_peak_midspan_deflection():
    """configs/yang_yau_1997.yaml: the sprung mass lies between the moving force (Fryba) and the moving mass."""
    cfg = yaml.safe_load((ROOT / "configs" / "yang_yau_1997.yaml").read_text())
    r = run_analysis(validate(cfg))
    peak = float(r.variables["max_deflection"].data[0])
    for kind, extra in (("moving_force", {"mass": 5750.0}), ("moving_mass", {"mass": 5750.0})):
        cfg2 = yaml.safe_load((ROOT / "configs" / "yang_yau_1997.yaml").read_text())
        cfg2["load"]["vehicle"] = {"kind": kind, **extra}
        other = float(run_analysis(validate(cfg2)).variables["max_deflection"].data[0])
        if kind == "moving_force":
            force_peak = other
        else:
            mass_peak = other
    assert force_peak < peak < mass_peak
    # static P L^3 / (48 EI) = 2.205 mm; the sprung mass amplifies it by about 9 %
    assert peak / (5750 * 9.80665 * 25.0**3 / (48 * 8.323e9)) == pytest.approx(1.09, abs=0.01)


def test_loss_of_contact_is_reported_in_the_messages():
    load = {"kind": "vehicle", "vehicle": {"kind": "quarter_car", "body_mass": 400.0, "suspension_stiffness": 3e4,
            "suspension_damping": 2e3, "axle_mass": 50.0, "tyre_stiffness": 2e5}, "speed": 30.0,
            "roughness": {"kind": "bump", "height": 0.1, "length": 1.0, "position": 10.0}, "approach": 5.0}
    r = run_analysis(_exp({"kind": "vehicle_passage"}, load=load))
    assert int(r.variables["contact_losses"].data) >= 1
    assert any("loss of contact" in m for m in r.messages)


@pytest.mark.parametrize("setting,key", [
    ("load.speed=-3", "load.speed"),
    ("load.roughness.class=Z", "load.roughness"),
    ("analysis.points=[40.0]", "analysis.points.0"),
    ("analysis.dt=0.01", "analysis.dt"),
    ("load.vehicle.kind=bus", "load.vehicle"),
    ("load.profile_spacing=0.2", "load.profile_spacing"),
    ("analysis.points=[12.5]", None),
])
def test_bad_road_input_exits_2_naming_the_key(tmp_path, setting, key):
    cfg = yaml.safe_load((ROOT / "configs" / "yang_yau_1997.yaml").read_text())
    cfg["load"]["roughness"] = {"kind": "iso8608", "class": "C"}
    assert_validate_with(cfg, tmp_path, setting, key)


def test_vehicle_passage_without_speed_is_a_physics_check():
    exp = _exp({"kind": "vehicle_passage"}, load={"kind": "vehicle", "vehicle": {"kind": "truck_5axle"}})
    assert ("load.speed", "vehicle_passage needs the speed [m/s], e.g. load.speed: 20") in check(exp)


def test_the_shipped_road_configs_validate():
    for name in ("road_vbi.yaml", "yang_yau_1997.yaml"):
        exp = validate(yaml.safe_load((ROOT / "configs" / name).read_text()))
        assert check(exp) == []


def test_a_convoy_of_three_vehicles_crosses_with_its_spacings():
    load = {"kind": "vehicle", "vehicle": {"kind": "truck_2axle"}, "speed": 15.0, "approach": 5.0,
            "convoy": [{"vehicle": {"kind": "sprung_mass", "mass": 2000.0, "stiffness": 2e5}, "spacing": 8.0},
                       {"vehicle": {"kind": "moving_force", "force": 5e4}, "spacing": 4.0}]}
    r = run_analysis(_exp({"kind": "vehicle_passage"}, load=load))
    assert r.coords["axle"].attrs["offset"] == pytest.approx([0.0, 5.0, 13.0, 17.0])
    w = r.variables["static_axle_load"].data
    assert w[2:] == pytest.approx([2000 * 9.80665, 5e4])
    # the deck phase lasts until the last vehicle (17 m behind the front axle) has left the 25 m span
    assert r.coords["time"].data[-1] == pytest.approx((5.0 + 25.0 + 17.0) / 15.0, abs=r.attrs["dt"])
    assert r.variables["vehicle_displacement"].data.shape[1] == 4 + 1
