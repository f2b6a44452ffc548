"""The Python API (issue 27): the same runs, folders, problems and figures as the command line."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

import h5netcdf
import numpy as np
import pytest
import xarray as xr
import yaml
from typer.testing import CliRunner

import bridgesim
from bridgesim.cli import app

ROOT = Path(__file__).resolve().parent.parent
RAILWAY = ROOT / "configs" / "railway_hslm.yaml"
#: a small HSLM envelope: two trains, speeds to 1.2 x 50 m/s (a second of compute once numba's cache is warm)
RAILWAY_SMALL = {"load.trains": ["HSLM-A1", "HSLM-A3"], "analysis.line_speed": 50.0}


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "bridgesim", *args], capture_output=True, text=True, timeout=600)


def _sets(overrides: dict) -> list[str]:
    return [a for k, v in overrides.items() for a in ("--set", f"{k}={yaml.safe_dump(v, default_flow_style=True).strip().removesuffix('...').strip()}")]


def _same_as_file(ds: xr.Dataset, file: Path) -> None:
    """Every variable of ``file`` is in ``ds`` with the same dimensions, values, units and long_name."""
    with h5netcdf.File(file, "r") as f:
        assert set(ds.variables) == set(f.variables)
        for name, var in f.variables.items():
            got = ds[name]
            assert got.dims == tuple(var.dimensions), name
            np.testing.assert_array_equal(got.values, var[...], err_msg=name)
            assert got.attrs["units"] == var.attrs["units"] and got.attrs["long_name"] == var.attrs["long_name"], name


def test_import_bridgesim_loads_neither_numba_matplotlib_nor_scipy():
    code = ("import sys, bridgesim; heavy = lambda: sorted(m for m in ('numba', 'matplotlib', 'scipy', 'xarray') "
            "if m in sys.modules); a = heavy(); bridgesim.run, bridgesim.ConfigError, bridgesim.RunError, "
            "bridgesim.open_run, bridgesim.validate; print(a, heavy())")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[] []", r.stdout  # nor does reaching the API's names


def test_run_folder_is_the_one_bridgesim_run_prints(girder_config):
    cfg = girder_config()
    overrides = {"load.count": 2, "load.spacing": 0.3}
    ds = bridgesim.run(cfg, overrides=overrides, progress=False)
    assert isinstance(ds, xr.Dataset) and ds.attrs["run_status"] == "done"
    r = cli("run", str(cfg), "--set", "load.count=2", "--set", "load.spacing=0.3")
    assert r.returncode == 0, r.stderr
    assert ds.attrs["run_dir"] == r.stdout.strip().splitlines()[-1]
    assert "reusing it" in r.stderr  # the CLI found the API's run: one folder, one computation
    _same_as_file(ds, Path(ds.attrs["run_dir"]) / "run.h5")
    # the same config as a dict and as YAML text, the overrides as --set strings: the same folder, reused
    data = yaml.safe_load(cfg.read_text())
    for config, over in ((data, overrides), (cfg.read_text(), ["load.count=2", "load.spacing=0.3"])):
        again = bridgesim.run(config, overrides=over, progress=False)
        assert again.attrs["run_dir"] == ds.attrs["run_dir"] and again.attrs["run_status"] == "reused"


def test_run_of_the_railway_config_equals_its_run_h5_and_the_cli_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # output.dir is the default, runs/ relative to the current folder (no chdir inside)
    ds = bridgesim.run(RAILWAY, overrides=RAILWAY_SMALL, progress=False)
    assert ds.attrs["run_dir"].startswith("runs/railway_hslm/")
    r = cli("run", str(RAILWAY), *_sets(RAILWAY_SMALL))
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == ds.attrs["run_dir"]
    _same_as_file(ds, tmp_path / ds.attrs["run_dir"] / "run.h5")
    assert "HSLM-A3" in ds.attrs["messages"]  # the CLI's note: lines
    assert ds["max_acceleration"].dims == ("train", "speed", "point")
    assert ds["max_acceleration"].attrs["units"] == "m s-2"


def test_explicit_out_is_the_cli_out(girder_config, tmp_path):
    cfg = girder_config()
    ds = bridgesim.run(cfg, out=tmp_path / "elsewhere", progress=False)
    r = cli("run", str(cfg), "--out", str(tmp_path / "elsewhere"))
    assert r.stdout.strip().splitlines()[-1] == ds.attrs["run_dir"]
    assert Path(ds.attrs["run_dir"]).parent.parent == tmp_path / "elsewhere"


def test_config_error_names_the_dotted_key_as_the_cli_prints_it(girder_config):
    cfg = girder_config(model={"kind": "girder", "dimensionless": {"lam": 0.05, "beta": -0.3, "Gamma": 0.01}, "colour": 1})
    with pytest.raises(bridgesim.ConfigError) as err:
        bridgesim.run(cfg, overrides={"load.speedd": 0.3})
    keys = [k for k, _ in err.value.problems]
    assert set(keys) == {"model.colour", "load.speedd"}
    assert all(isinstance(p, tuple) and len(p) == 2 and "unknown key" in p[1] for p in err.value.problems)
    r = cli("run", str(cfg), "--set", "load.speedd=0.3")
    assert r.returncode == 2
    assert r.stderr.splitlines() == [f"error: {line}" for line in str(err.value).splitlines()]
    # a dict config names the same key; nothing was written
    data = yaml.safe_load(cfg.read_text())
    with pytest.raises(bridgesim.ConfigError) as err:
        bridgesim.run(data)
    assert err.value.problems[0].key == "model.colour"
    assert not (cfg.parent / "runs").exists()


def test_physics_problems_and_missing_files_are_config_errors(girder_config, tmp_path):
    cfg = girder_config()
    with pytest.raises(bridgesim.ConfigError) as err:
        bridgesim.run(cfg, overrides={"load.window": True})
    assert err.value.problems[0].key == "load.window"
    r = cli("run", str(cfg), "--set", "load.window=true")
    assert r.stderr.splitlines() == [f"error: {line}" for line in str(err.value).splitlines()]
    with pytest.raises(bridgesim.ConfigError) as err:
        bridgesim.validate(tmp_path / "missing.yaml")
    assert "config file not found" in err.value.problems[0].message
    with pytest.raises(bridgesim.ConfigError) as err:
        bridgesim.run("name: t\nmodel: {kind: girder, colour: 1}\n")  # YAML text, its line named
    assert ("model.colour" in [k for k, _ in err.value.problems]) and "<string>:2:" in str(err.value)


def test_a_failed_run_raises_run_error_with_its_log(girder_config, monkeypatch):
    import bridgesim.runner

    def boom(exp, progress=None, *, checked=False):
        raise RuntimeError("the analysis broke")

    monkeypatch.setattr(bridgesim.runner, "run_analysis", boom)
    with pytest.raises(bridgesim.RunError) as err:
        bridgesim.run(girder_config(), progress=False)
    assert err.value.log.name == "log.txt" and err.value.log.parent == err.value.run_dir
    assert "the analysis broke" in err.value.log.read_text() and "the analysis broke" in str(err.value)
    assert not (err.value.run_dir / "run.h5").exists()


def test_validate_returns_what_the_cli_prints(girder_config):
    cfg = girder_config()  # frequency_response by averaging: its solver section is ignored
    v = bridgesim.validate(cfg, {"load.count": 2})
    r = cli("validate", str(cfg), "--set", "load.count=2")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith(v.yaml.rstrip())
    assert yaml.safe_load(v.yaml) == v.config and v.config["load"]["count"] == 2
    printed = {line.split()[1]: float(line.split("=")[1].split()[0]) for line in r.stdout.splitlines()
               if line.startswith("#   ")}
    assert printed.keys() == v.parameters.keys()
    assert all(printed[k] == pytest.approx(p.value, rel=1e-5) for k, p in v.parameters.items())
    assert f"# run directory: {v.run_dir}" in r.stdout
    assert v.notes and all(f"# {n}" in r.stdout for n in v.notes)


def test_open_run_is_lazy_with_cf_attributes_and_plot_draws_the_cli_figure(tmp_path):
    import matplotlib.figure

    ds = bridgesim.run(RAILWAY, overrides=RAILWAY_SMALL, out=tmp_path / "runs", progress=False)
    run_dir = ds.attrs["run_dir"]
    opened = bridgesim.open_run(run_dir)
    assert not opened["max_acceleration"].variable._in_memory  # read on access
    for name, var in opened.variables.items():
        assert isinstance(var.attrs["units"], str) and var.attrs["long_name"], name
    assert opened.attrs["run_dir"] == run_dir and opened.attrs["layout"] == "envelope"
    assert bridgesim.open_run(Path(run_dir) / "run.h5").attrs["run_dir"] == run_dir

    png = tmp_path / "cli.png"
    res = CliRunner().invoke(app, ["plot", run_dir, "-o", str(png)])
    assert res.exit_code == 0, res.output
    for source in (run_dir, opened):
        fig = bridgesim.plot(source)
        assert isinstance(fig, matplotlib.figure.Figure)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", **bridgesim.plot.SAVE_OPTIONS)
        assert buf.getvalue() == png.read_bytes()  # the figure bridgesim plot writes, to the byte

    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    assert bridgesim.plot(run_dir, ax=ax) is fig
    assert len(fig.axes) == 2  # the envelope's two panels fill the area of ax
    plt.close("all")
    # the packages behind the names still work as packages
    from bridgesim.plot import render

    assert render([bridgesim.api._stored(run_dir)], tmp_path / "again.png").is_file()


def test_open_run_refuses_what_is_not_a_complete_run(tmp_path):
    with pytest.raises(FileNotFoundError, match="no run.h5 or sweep.h5"):
        bridgesim.open_run(tmp_path)
    bad = tmp_path / "run.h5"
    bad.write_bytes(b"not hdf5")
    with pytest.raises(ValueError, match="not a readable bridgesim result"):
        bridgesim.open_run(tmp_path)


def test_sweep_returns_the_combined_dataset_and_resumes_as_the_cli(girder_config):
    cfg = girder_config()
    ds = bridgesim.sweep(cfg, {"load.speed": [0.25, 0.3]}, progress=False)
    assert ds.attrs["kind"] == "sweep" and ds.sizes["load_speed"] == 2
    assert ds["point_ok"].values.tolist() == [1, 1]
    r = cli("sweep", str(cfg), "--grid", "load.speed=0.25,0.3")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == ds.attrs["run_dir"]
    assert "2 points, 0 computed, 2 reused, 0 failed" in r.stderr
    manifest = [json.loads(line) for line in (Path(ds.attrs["run_dir"]) / "manifest.jsonl").read_text().splitlines()]
    assert [m["status"] for m in manifest] == ["reused", "reused"]
    again = bridgesim.sweep(cfg, ["load.speed=0.25,0.3"], progress=False)  # --grid strings: the same sweep
    assert again.attrs["run_dir"] == ds.attrs["run_dir"]
    assert bridgesim.open_run(ds.attrs["run_dir"]).attrs["kind"] == "sweep"


def test_sweep_problems_are_the_cli_messages(girder_config):
    cfg = girder_config()
    with pytest.raises(bridgesim.ConfigError) as err:
        bridgesim.sweep(cfg, {"load.window": [False, True]})
    assert [k for k, _ in err.value.problems] == ["load.window"]
    assert "(sweep point load.window=True)" in err.value.problems[0].message
    r = cli("sweep", str(cfg), "--grid", "load.window=false,true")
    assert r.returncode == 2
    assert r.stderr.splitlines() == [f"error: {line}" for line in str(err.value).splitlines()]
    with pytest.raises(bridgesim.ConfigError) as err:
        bridgesim.sweep(cfg)  # no axes
    assert err.value.problems[0].key == "sweep.grid"
    r = cli("sweep", str(cfg))
    assert r.stderr.splitlines() == [f"error: {line}" for line in str(err.value).splitlines()]


def test_progress_is_chosen_by_where_the_code_runs(monkeypatch):
    from bridgesim import progress

    with progress.choose(False) as update:
        update(1, 2, "nothing shown")
    assert not progress.in_notebook()

    class Shell:
        kernel = object()

    class FakeIPython:
        @staticmethod
        def get_ipython():
            return Shell()

    monkeypatch.setitem(sys.modules, "IPython", FakeIPython)
    assert progress.in_notebook()
    shown = []

    class Handle:
        def update(self, obj):
            shown.append(obj)

    with progress.notebook(display=lambda obj, display_id: shown.append(obj) or Handle(), html_class=str,
                           every=0.0) as update:
        for i in range(3):
            update(i + 1, 3, "speeds <a&b>")
    assert shown[0].startswith("<div") and 'value="3" max="3"' in shown[-1] and "&lt;a&amp;b&gt;" in shown[-1]
    calls = []
    with progress.choose(lambda: progress.contextlib.nullcontext(lambda d, t, w: calls.append((d, t)))) as update:
        update(1, 1, "x")
    assert calls == [(1, 1)]


def test_the_readme_shows_the_first_three_calls():
    import re

    text = (ROOT / "README.md").read_text()
    section = text[text.index("## From Python"):]
    section = section[:section.index("\n## ", 4)]
    first = section[section.index("```python"):section.index("```\n", section.index("```python") + 9)]
    assert re.findall(r"bridgesim\.(\w+)\(", first) == ["run", "plot", "open_run"]
    for name in set(re.findall(r"bridgesim\.(\w+)\(", section)):
        assert callable(getattr(bridgesim, name)), name
