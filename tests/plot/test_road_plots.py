"""The road plotters draw stored runs: the DAF band over speed and one passage's histories."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from bridgesim.config import validate
from bridgesim.io.hdf5 import read_result
from bridgesim.plot import render
from bridgesim.runner import execute

ROOT = Path(__file__).resolve().parents[2]


def _run(tmp_path, analysis, load_extra=None):
    cfg = yaml.safe_load((ROOT / "configs" / "yang_yau_1997.yaml").read_text())
    cfg["model"]["modes"] = 3
    cfg["analysis"] = analysis
    cfg["load"].update(load_extra or {})
    out = execute(validate(cfg), out=tmp_path / "runs")
    assert out.status == "done", out.error
    return read_result(out.result_path)


def test_daf_statistics_and_passage_plots_are_written(tmp_path):
    mc = _run(tmp_path, {"kind": "vbi_monte_carlo", "speeds": {"start": 10.0, "stop": 30.0, "num": 3}, "realisations": 3},
              {"roughness": {"kind": "iso8608", "class": "A"}, "approach": 5.0})
    png = render([mc], tmp_path / "mc.png")
    assert png.stat().st_size > 10_000
    ps = _run(tmp_path, {"kind": "vehicle_passage", "points": [6.25, 12.5]})
    png = render([ps], tmp_path / "ps.png")
    assert png.stat().st_size > 10_000


def _figure(module, run):
    import importlib

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = importlib.import_module(f"bridgesim.plot.{module}").draw(plt, [run])
    fig.canvas.draw()
    return plt, fig


def _texts(fig):
    return [t.get_text() for t in fig.texts] + ([fig._suptitle.get_text()] if fig._suptitle else [])


def _overlap(a, b):
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


BUMPY = {"vehicle": {"kind": "quarter_car", "body_mass": 400.0, "suspension_stiffness": 3e4, "suspension_damping": 2e3,
                     "axle_mass": 50.0, "tyre_stiffness": 2e5},
         "speed": 30.0, "roughness": {"kind": "bump", "height": 0.1, "length": 1.0, "position": 10.0}, "approach": 5.0}


def test_the_passage_figure_draws_pitch_on_its_own_axis_labels_static_loads_and_keeps_the_title_clear(tmp_path):
    ps = _run(tmp_path, {"kind": "vehicle_passage", "points": [12.5]},
              {"vehicle": {"kind": "truck_2axle"}, "roughness": {"kind": "iso8608", "class": "A"}, "approach": 5.0})
    plt, fig = _figure("vehicle_passage", ps)
    axes = fig.axes
    by_label = {a.get_ylabel().replace("\n", " "): a for a in axes}
    pitch = by_label["vehicle pitch (nose up) [mrad]"]
    z = ps.variables["vehicle_displacement"].data
    (line,) = pitch.get_lines()
    assert line.get_label() == "body_pitch"
    np.testing.assert_allclose(line.get_ydata(), z[:, 1] * 1e3)  # rad -> mrad, and only the pitch there
    mm = by_label["vehicle bounce and axles (upwards from static) [mm]"]
    assert [ln.get_label() for ln in mm.get_lines()] == ["body_bounce", "axle1", "axle2"]
    tyre = by_label["tyre contact force [kN]"]
    labels = tyre.get_legend_handles_labels()[1]
    assert "static axle load (dotted)" in labels
    w = ps.variables["static_axle_load"].data / 1e3
    dotted = [ln.get_ydata()[0] for ln in tyre.get_lines() if ln.get_linestyle() == ":"]
    np.testing.assert_allclose(dotted, w)
    renderer = fig.canvas.get_renderer()
    title = fig._suptitle.get_window_extent(renderer)
    for a in axes:
        assert not _overlap(title, a.get_tightbbox(renderer)), a.get_ylabel()
    assert not any("NOT PHYSICAL" in t for t in _texts(fig))
    plt.close(fig)


def test_a_passage_that_loses_contact_is_marked_not_physical_on_its_figure(tmp_path):
    ps = _run(tmp_path, {"kind": "vehicle_passage"}, BUMPY)
    assert "not physical" in ps.attrs["messages"]
    plt, fig = _figure("vehicle_passage", ps)
    (warning,) = [t for t in _texts(fig) if t.startswith("NOT PHYSICAL")]
    assert "loss of contact" in warning and "lowest tyre force" in warning.replace("\n", " ")
    renderer = fig.canvas.get_renderer()
    box = fig.texts[0].get_window_extent(renderer)
    assert not _overlap(box, fig._suptitle.get_window_extent(renderer))
    plt.close(fig)


def test_the_daf_figure_names_its_deck_point_gives_every_band_a_legend_entry_and_fits_its_labels(tmp_path):
    mc = _run(tmp_path, {"kind": "vbi_monte_carlo", "speeds": {"start": 10.0, "stop": 30.0, "num": 3},
                         "realisations": 3, "point": 10.0},
              {"roughness": {"kind": "iso8608", "class": "A"}, "approach": 5.0})
    plt, fig = _figure("daf_statistics", mc)
    ax = fig.axes[0]
    assert "x = 10 m" in ax.get_title() and "x = 10 m" in ax.get_ylabel()
    for a in fig.axes:
        handles, labels = a.get_legend_handles_labels()
        assert any(lb.startswith("min-max") for lb in labels), a.get_ylabel()
    renderer = fig.canvas.get_renderer()
    for a in fig.axes:
        box = a.yaxis.label.get_window_extent(renderer)
        assert box.y0 >= 0 and box.y1 <= fig.bbox.height, a.get_ylabel()
    assert not any("NOT PHYSICAL" in t for t in _texts(fig))
    plt.close(fig)


def test_a_daf_study_with_losses_of_contact_marks_those_speeds_and_warns(tmp_path):
    mc = _run(tmp_path, {"kind": "vbi_monte_carlo", "speeds": {"start": 5.0, "stop": 30.0, "num": 2}, "realisations": 1},
              BUMPY)
    lost = mc.variables["contact_losses"].data.sum(axis=1) > 0
    assert lost.any()
    plt, fig = _figure("daf_statistics", mc)
    (marks,) = [ln for ln in fig.axes[0].get_lines() if ln.get_label() == "loss of contact at this speed"]
    np.testing.assert_array_equal(marks.get_xdata(), mc.coords["speed"].data[lost])
    (warning,) = [t for t in _texts(fig) if t.startswith("NOT PHYSICAL")]
    assert "passages with a loss of contact" in warning.replace("\n", " ")
    plt.close(fig)
