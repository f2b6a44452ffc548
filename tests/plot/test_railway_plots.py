"""The railway plotters draw stored runs: the envelope says what the bridge is, the passage draws the limit."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import yaml  # noqa: E402

from bridgesim.config import validate  # noqa: E402
from bridgesim.io.hdf5 import read_result  # noqa: E402
from bridgesim.plot import envelope, passage, render  # noqa: E402
from bridgesim.runner import execute  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def _run(tmp_path, analysis, load=None):
    cfg = yaml.safe_load((ROOT / "configs" / "railway_hslm.yaml").read_text())
    cfg["model"]["modes"] = 3
    cfg["analysis"] = {"points": [10.0], "tail": 0.2, **analysis}
    cfg["load"] = load or {"kind": "train", "trains": ["HSLM-A1", "HSLM-A3"]}
    out = execute(validate(cfg), out=tmp_path / "runs")
    assert out.status == "done", out.error
    return read_result(out.result_path)


def _texts(fig) -> str:
    return "\n".join([t.get_text() for t in fig.texts] + [ax.get_title() for ax in fig.axes])


def test_envelope_figure_says_the_bridge_the_governing_case_and_the_trains_at_the_top_speed(tmp_path):
    run = _run(tmp_path, {"kind": "speed_sweep", "speeds": {"start": 80.0, "stop": 100.0, "num": 11},
                          "line_speed": 300 / 3.6})
    fig = envelope.draw(plt, [run])
    text = _texts(fig)
    f1 = float(run.variables["natural_frequency"].data[0])
    assert f"span 20 m, f1 = {f1:.3g} Hz, zeta = 1 %, line speed V = 300 km/h" in text
    assert f"governs: {run.attrs['governing_train']} at" in text
    assert "HSLM-A3" in text.split("peak at the top speed")[1].splitlines()[0]  # f1 D = 100 m/s is the top speed
    ax1 = fig.axes[0]
    units = run.variables["acceleration_limit"].units
    assert units in ax1.get_ylabel()
    assert all(units in t.get_text() for t in ax1.get_legend().get_texts() if "limit" in t.get_text())
    plt.close(fig)
    assert render([run], tmp_path / "env.png").stat().st_size > 10_000


def test_a_one_speed_envelope_is_drawn_as_markers_and_says_so(tmp_path):
    run = _run(tmp_path, {"kind": "speed_sweep", "line_speed": 30.0})
    fig = envelope.draw(plt, [run])
    assert "one speed only" in _texts(fig)
    lines = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("HSLM")]
    assert lines and all(ln.get_marker() == "o" for ln in lines)
    plt.close(fig)


def test_passage_figure_draws_the_acceleration_limit_and_the_verdict(tmp_path):
    run = _run(tmp_path, {"kind": "train_passage"}, {"kind": "train", "trains": ["HSLM-A3"], "speed": 100.0})
    fig = passage.draw(plt, [run])
    ys = sorted(float(ln.get_ydata()[0]) for ln in fig.axes[1].get_lines() if ln.get_linestyle() == "--")
    assert ys == pytest.approx([-3.5, 3.5])
    peak = float(np.abs(run.variables["acceleration"].data).max())
    assert f"peak {peak:.3g} m s-2 against ±3.5, {'OK' if peak <= 3.5 else 'EXCEEDED'}" in _texts(fig)
    plt.close(fig)
