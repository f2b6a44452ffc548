"""Railway experiments end to end: the contract's variables and units, EN quantities, and bad input naming its key."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from bad_input import assert_validate_with

from bridgesim.config import validate
from bridgesim.experiments import check, run_analysis

ROOT = Path(__file__).resolve().parents[2]
MODEL = {"kind": "beam", "spans": [20.0], "bending_stiffness": 4.053e10, "mass_per_length": 25000.0,
         "bridge_type": "prestressed_concrete"}


def _exp(analysis, load=None, model=None):
    return validate({"model": model or MODEL, "load": load or {"kind": "train", "trains": ["HSLM-A1", "HSLM-A3"]},
                     "analysis": analysis})


def test_speed_sweep_writes_the_contract_variables_with_units_and_resonance_at_f1_d():
    exp = _exp({"kind": "speed_sweep", "speeds": {"start": 80.0, "stop": 100.0, "num": 41}, "points": [10.0]})
    assert exp.solver is None
    r = run_analysis(exp)
    assert r.variables["max_displacement"].dims == ("train", "speed", "point")
    assert r.variables["max_displacement"].units == "m"
    assert r.variables["max_acceleration"].units == "m s-2"
    assert r.coords["speed"].units == "m s-1" and r.coords["point"].units == "m"
    assert r.coords["train"].attrs["names"] == "HSLM-A1,HSLM-A3"
    # the first-mode resonance v = f1 D: 5 Hz x 18 m = 90 m/s for A1, x 20 m = 100 m/s for A3
    f1 = float(r.variables["natural_frequency"].data[0])
    v_peak = r.variables["speed_of_max_acceleration"].data[:, 0]
    assert v_peak[0] == pytest.approx(f1 * 18.0, rel=0.02)
    assert v_peak[1] == pytest.approx(100.0, abs=0.5)  # the top of the range, just below f1 D = 100 m/s
    assert any(m.startswith("governing: ") for m in r.messages)
    assert any("HSLM-A3 lies at the top speed" in m for m in r.messages)  # its resonance is at the range's end
    assert float(r.variables["Phi_2"].data) == pytest.approx(1.157068, abs=1e-6)
    assert r.attrs["governing_train"] in ("HSLM-A1", "HSLM-A3")
    peak = float(r.variables["peak_acceleration"].data)
    assert peak == pytest.approx(r.variables["max_acceleration"].data.max())
    assert float(r.variables["acceleration_margin"].data) == pytest.approx(3.5 - peak)


def test_default_speeds_and_damping_follow_en1991():
    exp = _exp({"kind": "speed_sweep", "line_speed": 200 / 3.6, "points": [10.0]}, load={"kind": "train", "trains": ["HSLM-A10"]})
    r = run_analysis(exp)
    v = r.coords["speed"].data
    assert v[0] == pytest.approx(40.0) and v[-1] == pytest.approx(1.2 * 200 / 3.6)
    assert np.all(r.variables["damping_ratio"].data == pytest.approx(0.01))  # prestressed, L >= 20 m: 1.0 %


def test_train_passage_of_a_custom_train_writes_time_histories():
    exp = _exp({"kind": "train_passage", "points": [5.0, 10.0], "tail": 0.5},
               load={"kind": "train", "axles": [[0.0, 1.5e5], [2.5, 1.5e5], [18.0, 1.5e5]], "speed": 60.0, "name": "real"})
    r = run_analysis(exp)
    assert r.variables["displacement"].dims == ("time", "point")
    assert r.variables["acceleration"].units == "m s-2"
    t = r.coords["time"].data
    assert t[-1] >= (18.0 + 20.0) / 60.0 + 0.5 - 1e-9
    assert r.attrs["train"] == "real"


@pytest.mark.parametrize(("analysis", "load", "key"), [
    ({"kind": "train_passage"}, {"kind": "train", "trains": ["HSLM-A1"]}, "load.speed"),
    ({"kind": "train_passage"}, {"kind": "train", "trains": ["HSLM-A1", "HSLM-A2"], "speed": 80.0}, "load.trains"),
    ({"kind": "speed_sweep", "line_speed": 80.0, "points": [25.0]}, None, "analysis.points"),
    ({"kind": "speed_sweep", "line_speed": 80.0}, {"kind": "train", "csv": "/nonexistent/train.csv"}, "load.csv"),
])
def test_runnable_problems_name_their_key(analysis, load, key):
    problems = check(_exp(analysis, load))
    assert problems and problems[0][0] == key


@pytest.mark.parametrize(("setting", "key"), [
    ("load.trains=[HSLM-B1]", "load.trains"),
    ("model.damping=null", None),  # bridge_type given: allowed
    ("model.bending_stiffness=[1e10,2e10]", "model"),
    ("analysis.speeds.start=-1", "analysis"),
])
def test_bad_railway_input_exits_2_naming_the_key(tmp_path, setting, key):
    cfg = yaml.safe_load((ROOT / "configs" / "railway_hslm.yaml").read_text())
    cfg["analysis"]["speeds"] = {"start": 60.0, "stop": 61.0, "num": 2}
    assert_validate_with(cfg, tmp_path, setting, key)


def test_the_shipped_railway_config_validates():
    exp = validate(yaml.safe_load((ROOT / "configs" / "railway_hslm.yaml").read_text()))
    assert exp.model.kind == "beam" and exp.analysis.kind == "speed_sweep"
    assert len(exp.load.trains) == 10
    assert check(exp) == []
