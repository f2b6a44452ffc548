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
    for name in ("road_vbi.yaml", "road_passage.yaml", "yang_yau_1997.yaml"):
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


# --- measured (CSV) road profiles ---------------------------------------------------------------

RAMP = {"kind": "ramp", "height": 0.01, "length": 2.0, "position": 8.0}


def _ramp_csv(path, x0=-12.0, x1=40.0, dx=0.02):
    """The analytic ramp RAMP sampled every dx [m] on [x0, x1], written as a CSV profile."""
    from bridgesim.loads.roughness import Ramp

    x = x0 + dx * np.arange(int(round((x1 - x0) / dx)) + 1)
    z = Ramp(RAMP["height"], RAMP["length"], RAMP["position"]).sample(x, 1)[0][0]
    path.write_text("x_m,z_m\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(x.tolist(), z.tolist())))
    return path


def _yang_yau(roughness, **analysis):
    cfg = yaml.safe_load((ROOT / "configs" / "yang_yau_1997.yaml").read_text())
    cfg["load"].update(approach=10.0, roughness=roughness)
    cfg["analysis"].update(dt=2.0e-4, **analysis)
    return cfg


def _cli_run(tmp_path, cfg):
    import subprocess
    import sys

    from bridgesim.io.hdf5 import read_result

    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(cfg))
    r = subprocess.run([sys.executable, "-m", "bridgesim", "run", str(p), "-o", str(tmp_path / "runs")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return read_result(Path(r.stdout.strip().splitlines()[-1]) / "run.h5")


def test_a_csv_road_runs_end_to_end_and_gives_the_deck_response_of_the_same_ramp_given_analytically(tmp_path):
    """Sprung mass (Yang & Yau) over a 10 mm half-cosine ramp on the deck: CSV of the ramp every 20 mm vs the ramp.

    Same step (2e-4 s) in both runs, so the difference is the profile's: the spline through 20 mm samples of the
    ramp (C1, its curvature jumps at both ends) moves the deflection history by under 1e-6 of its peak and the
    tyre force by under 1e-4 of its peak, while the ramp itself changes the deflection by about 45 %.
    """
    csv = _ramp_csv(tmp_path / "ramp.csv")
    stored = _cli_run(tmp_path, _yang_yau({"kind": "csv", "path": str(csv)}))
    ref = run_analysis(validate(_yang_yau(RAMP)))
    flat = run_analysis(validate(_yang_yau({"kind": "none"})))
    d, d_ref = stored.variables["displacement"].data, ref.variables["displacement"].data
    peak = np.abs(d_ref).max()
    assert d.shape == d_ref.shape
    assert np.abs(d - d_ref).max() < 1e-6 * peak
    assert np.abs(d_ref - flat.variables["displacement"].data).max() > 0.3 * peak  # the ramp matters
    f, f_ref = stored.variables["contact_force"].data, ref.variables["contact_force"].data
    assert np.abs(f - f_ref).max() < 1e-4 * np.abs(f_ref).max()
    import hashlib

    assert stored.attrs["roughness_csv"] == str(csv)
    assert stored.attrs["roughness_csv_sha256"] == hashlib.sha256(csv.read_bytes()).hexdigest()


def test_a_csv_road_vbi_monte_carlo_runs_end_to_end_and_matches_the_ramp(tmp_path):
    csv = _ramp_csv(tmp_path / "ramp.csv")
    mc = {"kind": "vbi_monte_carlo", "speeds": {"start": 20.0, "stop": 30.0, "num": 2}, "realisations": 2}
    cfg = _yang_yau({"kind": "csv", "path": str(csv)})
    cfg["analysis"] = {**mc, "dt": 2.0e-4}
    stored = _cli_run(tmp_path, cfg)
    ref_cfg = _yang_yau(RAMP)
    ref_cfg["analysis"] = {**mc, "dt": 2.0e-4}
    ref = run_analysis(validate(ref_cfg))
    daf = stored.variables["daf"].data
    assert daf.shape == (2, 2) and np.all(daf[:, 0] == daf[:, 1])  # a measured road is one road
    np.testing.assert_allclose(daf, ref.variables["daf"].data, rtol=1e-6)
    assert any("deterministic" in m for m in stored.attrs["messages"].split("\n"))


def _csv_problem(tmp_path, text, **load):
    p = tmp_path / "p.csv"
    p.write_bytes(text if isinstance(text, bytes) else text.encode())
    cfg = _yang_yau({"kind": "csv", "path": str(p)})
    cfg["load"].update(load)
    problems = check(validate(cfg))
    assert len(problems) == 1, problems
    return problems[0]


@pytest.mark.parametrize(("text", "says"), [
    ("", "has no data rows"),
    (b"x_m,z_m\n-20,0\n0,0\n20\xe9,0\n40,0\n", "row 4: is not UTF-8"),
    ("-20,0\n0,0\n20,O.1\n40,0\n", "row 3, column 2 (z_m): 'O.1' is not a number"),
    ("-20,0\n20,0\n0,0\n40,0\n", "row 3, column 1 (x_m): 0 follows 20"),
    ("-20,0\n40,0\n", "has 2 data row(s)"),
    ("-20,0\n0,-inf\n20,0\n40,0\n", "row 2, column 2 (z_m): -inf is not a finite number"),
    ("0,0\n1,0\n2,0\n40,0\n", "covers x = 0 .. 40 m but the wheels travel over x = -10 .. 25 m"),
])
def test_each_bad_csv_road_is_refused_with_its_own_message(tmp_path, text, says):
    key, msg = _csv_problem(tmp_path, text)
    assert key == "load.roughness.path" and says in msg


def test_a_csv_road_clustered_too_finely_for_the_grid_limit_is_refused(tmp_path):
    rows = "-20,0\n" + "".join(f"{i * 1e-5:.5f},0\n" for i in range(150_000)) + "30,0\n"
    key, msg = _csv_problem(tmp_path, rows)
    assert key == "load.roughness.path" and "sampled every 1e-05 m (median row spacing)" in msg and "above the limit" in msg


def test_a_csv_road_finer_than_the_grid_is_sampled_at_its_own_interval(tmp_path):
    """A ramp CSV every 10 mm with load.profile_spacing 20 mm: the grid follows the file, as an analytic ramp on a
    10 mm grid."""
    from bridgesim.experiments import derived_parameters

    csv = _ramp_csv(tmp_path / "ramp.csv", dx=0.01)
    exp = validate(_yang_yau({"kind": "csv", "path": str(csv)}))
    assert exp.load.profile_spacing == 0.02 and check(exp) == []
    params = derived_parameters(exp)
    assert params["profile_grid_spacing"].value == pytest.approx(0.01)
    assert params["profile_csv_spacing"].value == pytest.approx(0.01)
    ref = _yang_yau(RAMP)
    ref["load"]["profile_spacing"] = 0.01
    d = run_analysis(exp).variables["displacement"].data
    d_ref = run_analysis(validate(ref)).variables["displacement"].data
    assert np.abs(d - d_ref).max() < 1e-6 * np.abs(d_ref).max()


def test_a_million_row_csv_road_is_refused_at_the_row_limit(tmp_path):
    key, msg = _csv_problem(tmp_path, "".join(f"{i * 1e-4 - 20:.4f},0\n" for i in range(1_000_000)))
    assert key == "load.roughness.path" and "more than 200000 data rows" in msg


def test_a_bad_csv_road_exits_2_naming_the_key_without_a_run_folder(tmp_path):
    import subprocess
    import sys

    p = tmp_path / "p.csv"
    p.write_text("x_m,z_m\n-20,0\n0,nan\n20,0\n40,0\n")
    cp = tmp_path / "c.yaml"
    cp.write_text(yaml.safe_dump(_yang_yau({"kind": "csv", "path": str(p)})))
    r = subprocess.run([sys.executable, "-m", "bridgesim", "run", str(cp), "-o", str(tmp_path / "runs")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip().count("\n") == 0 and "load.roughness.path" in r.stderr and "row 3, column 2" in r.stderr
    assert not (tmp_path / "runs").exists()


def test_an_iso_band_above_the_grid_nyquist_names_the_band():
    exp = _exp({"kind": "vehicle_passage"}, load={"kind": "vehicle", "vehicle": {"kind": "truck_2axle"}, "speed": 20.0,
                                                  "roughness": {"kind": "iso8608", "class": "A", "band": [0.011, 40.0]}})
    (key, msg), = check(exp)
    assert key == "load.roughness.band" and "above the Nyquist frequency 25 cycles/m" in msg
    exp = _exp({"kind": "vehicle_passage"}, load={"kind": "vehicle", "vehicle": {"kind": "truck_2axle"}, "speed": 20.0,
                                                  "roughness": {"kind": "iso8608", "class": "A", "band": [0.011, 10.0]}})
    assert [k for k, _ in check(exp)] == ["load.profile_spacing"]


@pytest.mark.parametrize(("setting", "says"), [
    ("load.vehicle.axles.1.position=2.5", "nothing resists the body's pitch"),
    ("load.vehicle.axles.1.position=1.0", "upward tyre force of -59.8 kN on axle 1"),
])
def test_a_half_car_that_cannot_stand_names_its_axles(tmp_path, setting, says):
    """Both axles at one position: no pitch stiffness.  Both ahead of the centre of mass: by the lever rule the
    front axle (2.5 m ahead) carries W_1 = -M g (1.0 / 1.5) + m_a g = -68.6 + 8.8 = -59.8 kN, an uplift."""
    import subprocess
    import sys

    cfg = yaml.safe_load((ROOT / "configs" / "road_vbi.yaml").read_text())
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(cfg))
    r = subprocess.run([sys.executable, "-m", "bridgesim", "validate", str(p), "--set", setting],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "Traceback" not in r.stderr and "LinAlgError" not in r.stderr
    assert "load.vehicle.axles" in r.stderr and says in r.stderr


def test_a_convoy_member_that_cannot_stand_names_its_own_key():
    bad = {"kind": "half_car", "body_mass": 1000.0, "pitch_inertia": 500.0,
           "axles": [{"position": p, "suspension_stiffness": 1e5, "axle_mass": 50.0, "tyre_stiffness": 1e6}
                     for p in (3.0, 1.0)]}
    load = {"kind": "vehicle", "vehicle": {"kind": "truck_2axle"}, "speed": 20.0,
            "convoy": [{"vehicle": {"kind": "sprung_mass", "mass": 2000.0, "stiffness": 2e5}, "spacing": 8.0},
                       {"vehicle": bad, "spacing": 5.0}]}
    (key, msg), = check(_exp({"kind": "vehicle_passage"}, load=load))
    assert key == "load.convoy.1.vehicle.axles" and "upward tyre force" in msg


def test_sigterm_during_a_vbi_monte_carlo_is_served_between_kernel_calls(tmp_path):
    """3000 roads x 13 speeds take about 30 s in one kernel call; SIGTERM mid-run ends it within a few seconds."""
    import signal
    import subprocess
    import sys
    import time

    proc = subprocess.Popen([sys.executable, "-m", "bridgesim", "run", str(ROOT / "configs" / "road_vbi.yaml"), "-o",
                             str(tmp_path / "runs"), "--set", "analysis.realisations=3000"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 120
        while not any("parameter approach_dt" in p.read_text() for p in (tmp_path / "runs").rglob("log.txt")):
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.2)
        time.sleep(4.0)  # into the profiles and the kernel calls
        assert proc.poll() is None
        t0 = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=60)
        waited = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130 and "interrupted" in err and "Traceback" not in err
    assert waited < 5.0
    assert not list((tmp_path / "runs").rglob("run.h5*"))


def test_a_loss_of_contact_message_says_how_far_the_tyre_force_went_below_zero():
    load = {"kind": "vehicle", "vehicle": {"kind": "quarter_car", "body_mass": 400.0, "suspension_stiffness": 3e4,
            "suspension_damping": 2e3, "axle_mass": 50.0, "tyre_stiffness": 2e5}, "speed": 30.0,
            "roughness": {"kind": "bump", "height": 0.1, "length": 1.0, "position": 10.0}, "approach": 5.0}
    r = run_analysis(_exp({"kind": "vehicle_passage"}, load=load))
    f = r.variables["contact_force"].data
    assert f.min() < 0
    (msg,) = [m for m in r.messages if "loss of contact" in m]
    assert f"lowest tyre force {f.min() / 1e3:.3g} kN, axle 1" in msg and "not physical" in msg
    mc = run_analysis(_exp({"kind": "vbi_monte_carlo", "speeds": {"start": 20.0, "stop": 30.0, "num": 2},
                            "realisations": 1}, load=load))
    ratio = mc.variables["contact_force_ratio_min"].data
    (msg,) = [m for m in mc.messages if m.startswith("loss of contact")]
    v = mc.coords["speed"].data[np.argmin(ratio.min(axis=1))]
    assert f"lowest tyre force {ratio.min():.3g} times the static axle load, at {v:g} m/s on road 0" in msg


def test_the_readme_road_configs_give_physical_results():
    """configs/road_passage.yaml and (20 of its 500 roads) configs/road_vbi.yaml: no tyre pulls, DAF about 1.1."""
    r = run_analysis(validate(yaml.safe_load((ROOT / "configs" / "road_passage.yaml").read_text())))
    assert int(r.variables["contact_losses"].data) == 0 and not any("not physical" in m for m in r.messages)
    assert r.variables["contact_force"].data.min() > 0.5 * r.variables["static_axle_load"].data.min()
    assert 1.0 < r.variables["daf"].data[0] < 1.4
    cfg = yaml.safe_load((ROOT / "configs" / "road_vbi.yaml").read_text())
    cfg["analysis"]["realisations"] = 20
    mc = run_analysis(validate(cfg))
    assert mc.variables["contact_losses"].data.sum() == 0 and not any("not physical" in m for m in mc.messages)
    assert np.all((mc.variables["daf_mean"].data > 1.0) & (mc.variables["daf_mean"].data < 1.25))


def test_spans_too_disparate_for_the_modal_solution_name_model_spans_on_the_road_rows_too():
    from bridgesim.config import apply_overrides, validate
    from bridgesim.experiments import check

    cfg = yaml.safe_load((ROOT / "configs" / "road_vbi.yaml").read_text())
    data, _ = apply_overrides(cfg, ["model.spans=[0.5, 500.0]", "model.modes=4"])  # in range, ratio 1:1000
    (problem,) = check(validate(data))
    assert problem[0] == "model.spans" and "too disparate" in problem[1]
