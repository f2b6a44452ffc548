"""examples/: the scripts run, and each notebook holds the cells of its script.

``python tests/test_examples.py`` rewrites the notebooks from the scripts.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SCRIPT = EXAMPLES / "railway_and_road.py"


def notebook_of(script: str) -> dict:
    """The notebook (nbformat 4) of a script's ``# %%`` cells; ``# %% [markdown]`` cells lose their ``# ``."""
    cells = []
    for block in script.split("\n# %%")[1:]:
        head, _, body = block.partition("\n")
        lines = body.strip("\n").splitlines()
        if head.strip() == "[markdown]":
            cell = {"cell_type": "markdown", "metadata": {}, "source": [ln.removeprefix("#").removeprefix(" ") for ln in lines]}
        else:
            cell = {"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [], "source": lines}
        cell["source"] = [ln + "\n" for ln in cell["source"][:-1]] + cell["source"][-1:]
        cells.append(cell)
    return {"cells": cells,
            "metadata": {"kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
                         "language_info": {"name": "python"}},
            "nbformat": 4, "nbformat_minor": 4}


def test_the_notebook_holds_the_cells_of_the_script():
    notebook = json.loads(SCRIPT.with_suffix(".ipynb").read_text())
    assert notebook == notebook_of(SCRIPT.read_text()), "regenerate: python tests/test_examples.py"


def test_the_railway_and_road_example_runs_and_draws_its_figures(tmp_path):
    env = {**os.environ, "MPLBACKEND": "Agg"}
    r = subprocess.run([sys.executable, str(SCRIPT)], cwd=tmp_path, capture_output=True, text=True, timeout=900, env=env)
    assert r.returncode == 0, r.stderr
    assert "runs/railway_hslm/" in r.stdout and "HSLM-A3" in r.stdout
    for png in ("railway_envelope.png", "road_daf.png"):
        assert (tmp_path / png).stat().st_size > 10_000
    assert len(list((tmp_path / "runs").glob("*/*/run.h5"))) == 2


if __name__ == "__main__":
    SCRIPT.with_suffix(".ipynb").write_text(json.dumps(notebook_of(SCRIPT.read_text()), indent=1) + "\n")
