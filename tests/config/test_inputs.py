"""Input files belong to the run: the run hash follows a CSV's content, and a stored config refuses a changed file
(a run on an edited train or road CSV was reused from the old file's folder)."""

from __future__ import annotations

from pathlib import Path

import yaml
from typer.testing import CliRunner

from bridgesim.cli import app

ROOT = Path(__file__).resolve().parents[2]
SETS = ["load.trains=null", "analysis.line_speed=null", "analysis.speeds={start: 60.0, stop: 61.0, num: 2}",
        "model.modes=2", "analysis.tail=0.05"]


def _run(cfg: Path, csv: Path, out: Path, *more: str):
    args = ["run", str(cfg), "--out", str(out), "--set", f"load.csv={csv}"]
    for s in (*SETS, *more):
        args += ["--set", s]
    return CliRunner().invoke(app, args)


def test_editing_a_train_csv_gives_another_run_folder_and_a_stored_config_refuses_the_edited_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    csv = tmp_path / "train.csv"
    csv.write_text("x_m,P_N\n0,170000\n3,170000\n")
    cfg = ROOT / "configs" / "railway_hslm.yaml"
    first = _run(cfg, csv, tmp_path / "runs")
    assert first.exit_code == 0, first.output
    dir1 = Path(first.output.strip().splitlines()[-1])
    stored = yaml.safe_load((dir1 / "config.yaml").read_text())
    assert len(stored["inputs"]["load.csv"]) == 64

    again = _run(cfg, csv, tmp_path / "runs")  # same file: the same folder, reused
    assert Path(again.output.strip().splitlines()[-1]) == dir1

    csv.write_text("x_m,P_N\n0,170000\n3,150000\n")
    second = _run(cfg, csv, tmp_path / "runs")
    assert second.exit_code == 0, second.output
    assert Path(second.output.strip().splitlines()[-1]) != dir1

    rerun = CliRunner().invoke(app, ["run", str(dir1 / "config.yaml"), "--out", str(tmp_path / "runs")])
    assert rerun.exit_code == 2
    assert "inputs: the file named by load.csv has changed" in rerun.output
    assert "Traceback" not in rerun.output


def test_a_config_without_input_files_keeps_its_run_folder(tmp_path):
    """No inputs section is added where no file is named, so existing run folders keep their names."""
    from bridgesim.config import load, to_yaml

    exp = load(ROOT / "configs" / "railway_hslm.yaml")
    assert exp.inputs is None and "inputs" not in yaml.safe_load(to_yaml(exp))
