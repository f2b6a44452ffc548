"""Config schemas, YAML loading, overrides and error reporting."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from bridgesim.config import ConfigError, Experiment, load, to_yaml, validate


def test_precedence_defaults_then_yaml_then_set(girder_config):
    path = girder_config(analysis={"kind": "time_history"})
    exp = load(path)
    assert exp.load.speed == 0.3  # YAML
    assert exp.load.spacing == 1.0  # default
    exp = load(path, ["load.speed=0.35", "load.spacing=0.5", "solver.transient=50"])
    assert (exp.load.speed, exp.load.spacing, exp.solver.transient) == (0.35, 0.5, 50.0)


def test_resolved_config_round_trips_through_yaml(girder_config):
    exp = load(girder_config())
    again = validate(yaml.safe_load(to_yaml(exp)))
    assert again == exp


@settings(max_examples=30, deadline=None)
@given(lam=st.floats(0, 10), beta=st.floats(-5, 5), gamma=st.floats(0, 3), count=st.integers(1, 50))
def test_any_physical_dimensionless_input_round_trips(lam, beta, gamma, count):
    data = {
        "model": {"kind": "girder", "dimensionless": {"lam": lam, "beta": beta, "Gamma": 0.01}},
        "load": {"kind": "moving_loads", "count": count, "speed_noise": gamma},
        "analysis": {"kind": "time_history"},
    }
    exp = validate(data)
    assert validate(exp.model_dump(mode="json")) == exp


def _problems(path: Path, overrides=None) -> list[str]:
    with pytest.raises(ConfigError) as info:
        load(path, overrides)
    return [str(p) for p in info.value.problems]


def test_unknown_key_is_named_by_dotted_path_and_line(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("model:\n  kind: girder\n  dimensionless:\n    lam: 0.1\n    beta: -0.5\n    lamda: 3\n"
                 "analysis: {kind: time_history}\n")
    (msg,) = _problems(p)
    assert "model.dimensionless.lamda" in msg and ":6:" in msg and "unknown key" in msg


@pytest.mark.parametrize(
    ("override", "key"),
    [
        ("model.dimensionless.lam=-1", "model.dimensionless.lam"),
        ("load.count=0", "load.count"),
        ("solver.dt=fast", "solver.dt"),
        ("analysis.kind=bogus", "analysis.kind"),
        ("load.spedd=1", "load.spedd"),
        ("nonexistent.key=1", "nonexistent"),
    ],
)
def test_bad_values_name_their_key(girder_config, override, key):
    msgs = _problems(girder_config(), [override])
    assert any(key in m and "--set" in m for m in msgs), msgs


def test_malformed_yaml_gives_its_line(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("model:\n  kind: girder\n  dimensionless: {lam: 0.1,\nanalysis: [\n")
    (msg,) = _problems(p)
    assert "malformed YAML" in msg and str(p) in msg


def test_missing_file_is_reported(tmp_path):
    (msg,) = _problems(tmp_path / "nope.yaml")
    assert "not found" in msg


def test_incompatible_solver_names_the_key_and_the_valid_kinds(girder_config):
    (msg,) = _problems(girder_config(), ["solver.kind=srk4", "analysis.method=simulation"])
    assert "solver.kind: 'srk4' does not fit analysis.kind 'frequency_response'" in msg and msg.endswith("use: rk4")


def test_incompatible_analysis_lists_the_analyses_of_the_model(girder_config):
    (msg,) = _problems(girder_config(analysis={"kind": "basin"}))
    assert "analysis.kind: 'basin' is not available for model.kind 'girder'" in msg
    assert "frequency_response, time_history, mean_square, monte_carlo, stationary_pdf, moving_force" in msg


def test_an_ignored_solver_of_a_wrong_kind_is_no_error(girder_config):
    exp = load(girder_config(), ["solver.kind=srk4"])  # method: averaging integrates nothing
    assert exp.solver is None


def test_schema_lists_every_section():
    schema = Experiment.model_json_schema()
    assert {"model", "load", "analysis", "solver", "output", "name", "seed"} <= set(schema["properties"])


def test_a_missing_field_named_like_its_union_tag_is_named_as_the_key(tmp_path):
    """load.kind: vehicle needs load.vehicle; its absence was reported as 'load: required key is missing'."""
    root = Path(__file__).resolve().parents[2]
    text = (root / "configs" / "road_passage.yaml").read_text().replace("\n  vehicle:\n", "\n  vehicles:\n")
    p = tmp_path / "c.yaml"
    p.write_text(text)
    with pytest.raises(ConfigError) as exc:
        load(p)
    keys = [q.key for q in exc.value.problems]
    assert "load.vehicle" in keys and "load.vehicles" in keys
