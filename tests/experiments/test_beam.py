"""Railway experiments end to end: the contract's variables and units, EN quantities, and bad input naming its key."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from bad_input import assert_validate_with

from bridgesim.config import ConfigError, apply_overrides, validate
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
    ("model.bending_stiffness=[1e10,2e10]", "model.bending_stiffness"),
    ("analysis.speeds.start=-1", "analysis.speeds.start"),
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


def _shipped(**analysis):
    cfg = yaml.safe_load((ROOT / "configs" / "railway_hslm.yaml").read_text())
    cfg["analysis"].update(analysis)
    return cfg


@pytest.mark.parametrize(("setting", "key"), [
    ("model.bending_stiffness=-1", "model.bending_stiffness"),
    ("model.bending_stiffness=.nan", "model.bending_stiffness"),  # was two lines (float and list branches)
    ("model.bending_stiffness=[4.0e10, -1.0]", "model.bending_stiffness"),
    ("model.bending_stiffness=1" + "0" * 400, "model.bending_stiffness"),  # an int beyond any float
    ("model.mass_per_length=-25000.0", "model.mass_per_length"),
    ("model.mass_per_length=[25000.0, 25000.0]", "model.mass_per_length"),  # two values for one span
    ("model.spans=[20.0, -1.0]", "model.spans"),
    ("analysis.speeds.start=-1", "analysis.speeds.start"),
    ("analysis.speeds.stop=0", "analysis.speeds.stop"),
    ("load.trains=[]", "load.trains"),  # failed in the run (ValueError, exit 1)
    ("load.trains=[hslm-b1]", "load.trains"),
    ("load.axles=[[0.0, -1.0e5], [3.0, 1.0e5]]", "load.axles"),
    ("load.axles=[[0.0, 0.0], [3.0, 0.0]]", "load.axles"),
    ("load.axles=[[0.0, .nan], [3.0, 1.0e5]]", "load.axles"),
    ("load.name=hslm-a1", "load.name"),
])
def test_bad_railway_value_is_one_problem_naming_its_dotted_key(setting, key):
    cfg = _shipped(speeds={"start": 60.0, "stop": 61.0, "num": 2})
    if setting.startswith("load.name"):
        cfg["load"]["trains"] = ["HSLM-A1"]
    data, keys = apply_overrides(cfg, [setting])
    with pytest.raises(ConfigError) as exc:
        validate(data, override_keys=keys)
    assert len(exc.value.problems) == 1, exc.value.problems
    assert exc.value.problems[0].key.startswith(key), exc.value.problems[0]


def test_train_names_are_accepted_in_any_case_and_stored_canonically():
    data, _ = apply_overrides(_shipped(), ["load.trains=[hslm-a1, Hslm-A3]"])
    assert validate(data).load.trains == ["HSLM-A1", "HSLM-A3"]
    data, _ = apply_overrides(_shipped(), ["load.trains=[hslm-a]"])
    assert len(validate(data).load.trains) == 10


def test_a_sweep_of_more_than_5000_default_speeds_is_refused_naming_the_step():
    from bridgesim.config.railway import MAX_DEFAULT_SPEEDS

    assert MAX_DEFAULT_SPEEDS == 5000
    for step in (1e-6, 0.0039):  # 50 m/s: (60 - 40) / 0.0039 + 1 = 5130 speeds
        data, _ = apply_overrides(_shipped(), ["analysis.line_speed=50.0", f"analysis.speed_step={step}"])
        with pytest.raises(ConfigError) as exc:
            validate(data)
        (p,) = exc.value.problems
        assert p.key == "analysis.speed_step" and "5000" in p.message
        fit = float(p.message.rsplit("at least ", 1)[1].split()[0])
        data, _ = apply_overrides(_shipped(), ["analysis.line_speed=50.0", f"analysis.speed_step={fit}"])
        validate(data)  # the step it proposes fits
    data, _ = apply_overrides(_shipped(), ["analysis.line_speed=1.0e300"])
    with pytest.raises(ConfigError) as exc:
        validate(data)
    assert exc.value.problems[0].key == "analysis.line_speed"


@pytest.mark.parametrize("step", [0.01, 0.5])
def test_a_sweep_with_line_speed_stores_speeds_no_further_apart_than_the_step(step):
    """It ran the one speed 1.2 V and said OK at 0.01 m/s, and left a gap of 0.549 m/s at 0.5 m/s."""
    exp = _exp({"kind": "speed_sweep", "line_speed": 50.0, "speed_step": step, "points": [10.0], "tail": 0.1,
                "time_step": 5e-3}, load={"kind": "train", "trains": ["HSLM-A1"]},
               model={**MODEL, "modes": 2})
    r = run_analysis(exp)
    v = r.coords["speed"].data
    assert v[0] == pytest.approx(40.0) and v[-1] == pytest.approx(60.0)
    assert np.diff(v).max() <= step * (1 + 1e-9)
    assert not any(m.startswith("one speed only") for m in r.messages)


def test_a_one_speed_sweep_says_so():
    exp = _exp({"kind": "speed_sweep", "line_speed": 30.0, "points": [10.0]}, load={"kind": "train", "trains": ["HSLM-A1"]})
    r = run_analysis(exp)
    assert r.coords["speed"].data.tolist() == [pytest.approx(36.0)]
    assert any(m.startswith("one speed only") and "40 m/s" in m for m in r.messages)
    assert not any("lies at the top speed" in m for m in r.messages)  # with one speed every peak is at the top


def test_the_figure_6_10_window_follows_the_span_not_an_overridden_determinant_length():
    """A 20 m span with L_Phi = 5 m was checked against [16, 28.4] Hz (the window of 5 m) and declared 'required'."""
    exp = _exp({"kind": "speed_sweep", "speeds": {"start": 40.0, "stop": 41.0, "num": 2}, "line_speed": 150 / 3.6,
                "determinant_length": 5.0, "points": [10.0]}, load={"kind": "train", "trains": ["HSLM-A1"]})
    r = run_analysis(exp)
    assert r.attrs["determinant_length"] == 5.0
    # 80 / 20 = 4.00 Hz and 94.76 x 20^-0.748 = 10.08 Hz; f1 = 5.0 Hz lies inside: the chart goes on to torsion
    (line,) = [m for m in r.messages if m.startswith("dynamic analysis")]
    assert "[4.00, 10.08] Hz for L = 20 m" in line and line.startswith("dynamic analysis not assessed")
    assert r.attrs["dynamic_analysis_verdict"] == "not assessed" and r.attrs["dynamic_analysis_required"] == -1


def test_a_continuous_beam_is_not_assessed_against_figure_6_10():
    exp = _exp({"kind": "speed_sweep", "speeds": {"start": 40.0, "stop": 41.0, "num": 2}, "line_speed": 150 / 3.6},
               load={"kind": "train", "trains": ["HSLM-A1"]}, model={**MODEL, "spans": [20.0, 20.0], "modes": 4})
    r = run_analysis(exp)
    assert r.attrs["dynamic_analysis_verdict"] == "not assessed"
    assert any("simply supported" in m for m in r.messages if m.startswith("dynamic analysis"))


def test_without_line_speed_the_log_says_v_is_the_top_speed_over_1p2():
    exp = _exp({"kind": "speed_sweep", "speeds": {"start": 40.0, "stop": 60.0, "num": 3}, "points": [10.0]},
               load={"kind": "train", "trains": ["HSLM-A1"]})
    r = run_analysis(exp)
    (line,) = [m for m in r.messages if m.startswith("dynamic analysis")]
    assert "V = top speed / 1.2 = 180.0 km/h" in line and "analysis.line_speed is not given" in line
    assert r.attrs["line_speed"] == pytest.approx(50.0) and r.attrs["line_speed_source"] == "top speed / 1.2"


def test_vbi_damping_on_a_span_of_30_m_or_more_says_it_adds_nothing():
    model = {**MODEL, "spans": [36.0], "vbi_damping": True}
    exp = _exp({"kind": "speed_sweep", "speeds": {"start": 60.0, "stop": 61.0, "num": 2}}, model=model,
               load={"kind": "train", "trains": ["HSLM-A1"]})
    r = run_analysis(exp)
    assert any(m.startswith("model.vbi_damping adds nothing") and "30 m" in m for m in r.messages)
    assert float(r.variables["damping_ratio"].data[0]) == pytest.approx(0.01)
    exp = _exp({"kind": "speed_sweep", "speeds": {"start": 60.0, "stop": 61.0, "num": 2}},
               model={**MODEL, "vbi_damping": True}, load={"kind": "train", "trains": ["HSLM-A1"]})
    assert not any("vbi_damping" in m for m in run_analysis(exp).messages)  # 20 m: Delta zeta > 0 is added


def test_max_frequency_below_f1_is_refused_naming_the_key_and_f1():
    exp = _exp({"kind": "speed_sweep", "line_speed": 80.0}, model={**MODEL, "max_frequency": 2.0})
    (problem,) = check(exp)
    # f1 = (pi / 20)^2 sqrt(4.053e10 / 25000) / (2 pi) = 5.0001 Hz
    f1 = (np.pi / 20) ** 2 * np.sqrt(4.053e10 / 25000) / (2 * np.pi)
    assert problem[0] == "model.max_frequency" and f"f1 = {f1:.6g} Hz" in problem[1]
    assert check(_exp({"kind": "speed_sweep", "line_speed": 80.0}, model={**MODEL, "max_frequency": 5.1})) == []


def test_a_csv_train_with_a_nan_load_is_refused_naming_load_csv(tmp_path):
    p = tmp_path / "t.csv"
    p.write_text("x_m,P_N\n0,170000\n3,nan\n")
    (problem,) = check(_exp({"kind": "speed_sweep", "line_speed": 80.0}, load={"kind": "train", "csv": str(p)}))
    assert problem[0] == "load.csv" and "row 3, column 2 (P_N): nan is not a finite number" in problem[1]


def test_a_point_on_a_support_says_phi_dyn_is_undefined_not_a_silent_nan():
    exp = _exp({"kind": "speed_sweep", "speeds": {"start": 60.0, "stop": 61.0, "num": 2}, "points": [0.0]},
               load={"kind": "train", "trains": ["HSLM-A1"]})
    r = run_analysis(exp)
    assert np.isnan(r.variables["phi_dyn"].data).all()
    assert any("phi'_dyn is undefined and stored as NaN at x = 0 m" in m and "every output point is on a support" in m
               for m in r.messages)


def test_train_passage_gives_a_verdict_and_stores_the_limit_and_the_train():
    exp = _exp({"kind": "train_passage", "points": [10.0], "tail": 0.2}, load={"kind": "train", "trains": ["HSLM-A3"],
                                                                                "speed": 100.0})
    r = run_analysis(exp)
    peak = float(np.abs(r.variables["acceleration"].data).max())
    assert float(r.variables["peak_acceleration"].data) == pytest.approx(peak)
    assert float(r.variables["acceleration_limit"].data) == 3.5
    assert float(r.variables["acceleration_margin"].data) == pytest.approx(3.5 - peak)
    (line,) = [m for m in r.messages if m.startswith("HSLM-A3 at 360.0 km/h")]
    assert ("EXCEEDED" if peak > 3.5 else "OK") in line and "limit 3.5 m/s^2" in line
    # HSLM-A3: N = 16, D = 20 m: 2 N + 14 = 46 axles, (N + 2) D + 37.525 = 397.525 m
    assert int(r.variables["axle_count"].data) == 46
    assert float(r.variables["train_length"].data) == pytest.approx(397.525)
    assert r.variables["train_length"].units == "m" and r.variables["axle_count"].units == "1"


def test_the_envelope_stores_train_length_and_axle_count_per_train():
    exp = _exp({"kind": "speed_sweep", "speeds": {"start": 60.0, "stop": 61.0, "num": 2}, "points": [10.0]})
    r = run_analysis(exp)
    assert r.variables["axle_count"].dims == ("train",)
    np.testing.assert_array_equal(r.variables["axle_count"].data, [2 * 18 + 14, 2 * 16 + 14])
    np.testing.assert_allclose(r.variables["train_length"].data, [(18 + 2) * 18.0 + 37.525, (16 + 2) * 20.0 + 37.525])
    np.testing.assert_allclose(r.attrs["spans"], [20.0])


def test_cli_refuses_a_bad_key_in_one_line_and_leaves_no_run_folder(tmp_path):
    cfg = _shipped(speeds={"start": 60.0, "stop": 61.0, "num": 2})
    cfg["output"] = {"dir": str(tmp_path / "runs")}
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(cfg))
    for setting, key in [("model.bending_stiffness=.nan", "model.bending_stiffness"),
                         ("model.max_frequency=1.0", "model.max_frequency")]:
        r = subprocess.run([sys.executable, "-m", "bridgesim", "run", str(p), "--set", setting],
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 2, r.stderr
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and key in lines[0] and "Traceback" not in r.stderr, r.stderr
        assert not (tmp_path / "runs").exists() or not any((tmp_path / "runs").rglob("*"))


def test_modes_that_cannot_be_found_name_model_spans_in_one_line_without_numpy_warnings(monkeypatch, recwarn):
    import bridgesim.models.beam as beam

    def fails(L, EI, m, n):
        np.array([1.0]) / np.array([0.0])  # what the determinant of a degenerate layout does on the way
        raise RuntimeError("continuous beam: mode 1 could not be bracketed near beta = 0 1/m")

    import bridgesim.experiments.beam as glue

    monkeypatch.setattr(beam, "_continuous_wavenumbers", fails)
    glue._modes_cached.cache_clear()  # a layout solved by an earlier test must be sought again
    # spans inside the engineering range (bridgesim.experiments.work), so that the modes are sought
    exp = _exp({"kind": "speed_sweep", "line_speed": 80.0}, model={**MODEL, "spans": [0.5, 100.0], "modes": 7})
    (problem,) = check(exp)
    assert problem[0] == "model.spans" and "could not be bracketed" in problem[1]
    assert not [w for w in recwarn if issubclass(w.category, RuntimeWarning)]


def test_spans_too_disparate_for_the_modal_solution_are_refused_naming_model_spans():
    from bridgesim.models.beam import BeamModesError, BeamParameters, beam_modes

    exp = _exp({"kind": "speed_sweep", "line_speed": 80.0}, model={**MODEL, "spans": [0.01, 100.0], "modes": 4})
    (problem,) = check(exp)  # a 1 cm span is out of the engineering range, refused before the modes are sought
    assert problem[0] == "model.spans" and "engineering range" in problem[1]
    with pytest.raises(BeamModesError, match="too disparate") as info:  # the modal solution names the key too
        beam_modes(BeamParameters(spans=(0.01, 100.0), bending_stiffness=4.053e10, mass_per_length=25000.0, modes=4))
    assert info.value.key == "model.spans"


def test_two_equal_spans_with_twelve_modes_validate():
    """The failing config of issue 26 (the antisymmetric mode j pi of equal spans was missed on AVX2)."""
    exp = _exp({"kind": "speed_sweep", "line_speed": 80.0}, model={**MODEL, "spans": [20.0, 20.0], "modes": 12})
    assert check(exp) == []


@pytest.mark.parametrize(("rows", "says"), [
    ("0,170000\n3,nan\n", "nan is not a finite number"),
    ("0,170000\n3,-170000\n", "below the minimum 0"),
    (None, "more than 10000 data rows"),
])
def test_a_bad_train_csv_exits_2_naming_load_csv_and_leaves_no_run(tmp_path, rows, says):
    import subprocess
    import sys
    import time

    csv = tmp_path / "train.csv"
    csv.write_text("x_m,P_N\n" + (rows if rows is not None else "".join(f"{i},1e5\n" for i in range(1_000_000))))
    cfg = yaml.safe_load((ROOT / "configs" / "railway_hslm.yaml").read_text())
    cfg["load"] = {"kind": "train", "csv": str(csv)}
    cfg["analysis"]["speeds"] = {"start": 60.0, "stop": 61.0, "num": 2}
    cfg["output"] = {"dir": str(tmp_path / "runs")}
    cp = tmp_path / "c.yaml"
    cp.write_text(yaml.safe_dump(cfg))
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "bridgesim", "run", str(cp)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert "load.csv" in r.stderr and says in r.stderr and str(csv) in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "runs").exists() or not any((tmp_path / "runs").rglob("*"))
    assert time.perf_counter() - t0 < 10.0


def test_the_train_source_reaches_the_run_attributes():
    """Presets cite their published source (issue 19): HSLM-A is EN 1991-2 Annex E, Table E.1."""
    exp = _exp({"kind": "speed_sweep", "speeds": {"start": 60.0, "stop": 61.0, "num": 2}},
               load={"kind": "train", "trains": ["HSLM-A1"]})
    assert run_analysis(exp).attrs["train_source"] == "EN 1991-2 Annex E, Table E.1 (HSLM-A)"
