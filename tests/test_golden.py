"""Golden-file guardrail of issue 10: today's results are reproduced to 1e-12 relative.

Each case of ``tests/golden/cases.yaml`` (one per ``configs/thesis/*.yaml``, shrunk through
``--set`` overrides) is run through ``config.load`` -> ``runner.execute`` -> ``io.hdf5.read_result``
and compared with ``tests/golden/data/<case>.{npz,json}``: floats to rtol 1e-12 (plus an atol
of 1e-12 times the variable's max |value|, for exact zeros), identical NaN/inf positions,
integers and flags exactly, and the same variables, dims, units, long_name, variable
attributes and numeric root attributes. The default run checks the ``default: true``
subset (every (model, analysis) pair); ``-m slow`` checks every case.

A meant change of results is re-recorded in its own commit:
``python tests/golden/record.py CASE ...`` (see that file).
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

_RECORD = Path(__file__).resolve().parent / "golden" / "record.py"


def _load_record():
    # by path: works from any cwd and under --import-mode=importlib (tests/golden is no package)
    name = "bridgesim_golden_record"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, _RECORD)
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        spec.loader.exec_module(mod)
    return sys.modules[name]


golden = _load_record()
CASES = golden.load_cases()


def _params():
    for name, case in CASES.items():
        marks = () if case["default"] else (pytest.mark.slow,)
        yield pytest.param(name, id=name, marks=marks)


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    return tmp_path_factory.mktemp("golden-runs")


@pytest.mark.parametrize("name", list(_params()))
def test_thesis_config_reproduces_golden_result(name: str, workdir: Path) -> None:
    case = CASES[name]
    stored = golden.load_golden(name)
    assert stored[1]["config"] == case["config"] and stored[1]["set"] == case["set"], (
        f"{name}: cases.yaml differs from what data/{name}.json was recorded with; "
        f"re-record: python tests/golden/record.py {name}")
    new = golden.snapshot(golden.run_case(case, workdir))
    problems = golden.compare(name, stored, new, case["rtol"])
    assert not problems, "golden result not reproduced (re-record only for a meant change):\n" + "\n".join(problems)


def test_every_thesis_config_has_a_golden_case() -> None:
    configs = {f"configs/thesis/{p.name}" for p in (golden.ROOT / "configs" / "thesis").glob("*.yaml")}
    covered = {c["config"] for c in CASES.values()}
    assert configs <= covered, f"add a case to tests/golden/cases.yaml for: {sorted(configs - covered)}"
    missing = [n for n in CASES if not (golden.DATA / f"{n}.npz").is_file()]
    assert not missing, f"record them: python tests/golden/record.py {' '.join(missing)}"


def _pair(case) -> tuple[str, str]:
    """(model.kind, analysis.kind) of a case; its overrides may replace the analysis section."""
    import yaml

    data = yaml.safe_load((golden.ROOT / case["config"]).read_text())
    for item in case["set"]:
        key, _, value = item.partition("=")
        if key == "analysis" and isinstance(yaml.safe_load(value), dict):
            data["analysis"] = yaml.safe_load(value)
    return data["model"]["kind"], data["analysis"]["kind"]


def test_default_subset_covers_every_model_analysis_pair() -> None:
    every = {_pair(c) for c in CASES.values()}
    default = {_pair(c) for c in CASES.values() if c["default"]}
    assert every == default, f"mark a case default: true for {sorted(every - default)}"


def test_every_registry_row_has_a_golden_case() -> None:
    """Issue 19: a (model, analysis) row without a golden case can change its results unseen."""
    from bridgesim import registry

    covered = {_pair(c) for c in CASES.values()}
    missing = sorted({(r.model, r.analysis) for r in registry.ROWS} - covered)
    assert not missing, f"add a case to tests/golden/cases.yaml for: {missing}"


def test_comparison_catches_a_changed_value_nan_and_flag() -> None:
    # the guardrail must be able to fail: perturb a stored case in each way it compares
    import numpy as np

    arrays, meta = golden.load_golden("fig08")
    assert not golden.compare("fig08", (arrays, meta), (arrays, meta))
    amp = arrays["amplitude"].copy()
    i = np.flatnonzero(np.isfinite(amp))[0]
    amp.flat[i] *= 1 + 1e-13
    assert not golden.compare("fig08", (arrays, meta), ({**arrays, "amplitude": amp}, meta))
    amp.flat[i] *= 1 + 1e-10
    assert any("max relative error" in p for p in golden.compare("fig08", (arrays, meta), ({**arrays, "amplitude": amp}, meta)))
    amp = arrays["amplitude"].copy()
    amp.flat[i] = np.nan
    assert any("NaN" in p for p in golden.compare("fig08", (arrays, meta), ({**arrays, "amplitude": amp}, meta)))
    stable = arrays["stable"].copy()
    stable.flat[0] = 1 - stable.flat[0]
    assert any("exact" in p for p in golden.compare("fig08", (arrays, meta), ({**arrays, "stable": stable}, meta)))
    renamed = {**meta, "variables": {**meta["variables"], "amplitude": {**meta["variables"]["amplitude"], "units": "m"}}}
    assert any("units" in p for p in golden.compare("fig08", (arrays, meta), (arrays, renamed)))
