"""Record the golden results of ``tests/golden/cases.yaml`` (issue 10: "results do not change").

Usage (from any directory)::

    python tests/golden/record.py                 # re-record every case
    python tests/golden/record.py fig16a fig29b   # re-record only these cases
    python tests/golden/record.py --list          # list the cases (* = default subset)
    python tests/golden/record.py --check [CASE ...]  # compare with the stored files, write nothing

Each case is one ``configs/thesis/*.yaml`` shrunk by ``--set``-style overrides. It is run
in-process through the stable API (``bridgesim.config.load`` -> ``bridgesim.runner.execute``
-> ``bridgesim.io.hdf5.read_result``) and stored as ``data/<case>.npz`` (every coordinate
and variable) plus ``data/<case>.json`` (dims, units, long_name, variable attributes, the
numeric root attributes, and the overrides it was recorded with). ``tests/test_golden.py``
re-runs the cases and compares with :func:`compare`.

Re-record on purpose only (a meant change, e.g. unified basin labels), in its own commit.

Reproducible to 1e-12 on one machine, with 1 or 2 numba threads, warm or cold numba cache
(checked when recorded). Not guaranteed across CPUs or library versions: ``solvers.fractional._dot``
is compiled with ``fastmath`` (its reduction order follows the host's SIMD width), and the basin
and Monte Carlo cases amplify any last-bit change. A refactor must therefore keep the order of
floating-point operations, not only the formulas.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
CASES = HERE / "cases.yaml"
DATA = HERE / "data"

#: relative and absolute (times the variable's max |value|) tolerance of float comparisons
RTOL = 1e-12
#: root attributes that change from run to run or machine to machine (timing, working-tree state, threads): not results
VOLATILE_ATTRS = frozenset({"wall_time_s", "git_dirty", "numba_threads"})


def load_cases() -> dict[str, dict[str, Any]]:
    """The cases of ``cases.yaml``: name -> {config, set, default}."""
    cases = yaml.safe_load(CASES.read_text(encoding="utf-8"))["cases"]
    for name, c in cases.items():
        c.setdefault("set", [])
        c.setdefault("default", False)
        c.setdefault("rtol", RTOL)
    return cases


def run_case(case: dict[str, Any], workdir: str | Path):
    """Run one case into ``workdir``; return the stored run (``bridgesim.io.hdf5.StoredRun``)."""
    from bridgesim.config import load
    from bridgesim.io.hdf5 import read_result
    from bridgesim.runner import execute

    exp = load(ROOT / case["config"], list(case["set"]))
    outcome = execute(exp, out=workdir, force=True)
    if outcome.status != "done":
        raise RuntimeError(f"{case['config']} with {case['set']}: run {outcome.status}: {outcome.error}")
    return read_result(outcome.result_path)


def _jsonable(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return {"array": value.tolist(), "dtype": value.dtype.str}
    if isinstance(value, np.generic):
        return value.item()
    return value


def snapshot(stored) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """(arrays, metadata) of a stored run: every coordinate and variable, and the numeric root attributes."""
    arrays: dict[str, np.ndarray] = {}
    variables: dict[str, Any] = {}
    for group, items in (("coord", stored.coords), ("var", stored.variables)):
        for name, v in items.items():
            arrays[name] = np.asarray(v.data)
            variables[name] = {
                "group": group, "dims": list(v.dims), "dtype": arrays[name].dtype.str,
                "units": v.units, "long_name": v.long_name,
                "attrs": {k: _jsonable(a) for k, a in sorted(v.attrs.items())
                          if isinstance(a, (str, int, float, np.ndarray, np.generic))},
            }
    attrs = {k: _jsonable(a) for k, a in sorted(stored.attrs.items())
             if k not in VOLATILE_ATTRS and isinstance(a, (int, float, np.integer, np.floating)) and not isinstance(a, bool)}
    return arrays, {"variables": variables, "attrs": attrs}


def save(name: str, case: dict[str, Any], arrays: dict[str, np.ndarray], meta: dict[str, Any]) -> None:
    """Write ``data/<name>.npz`` and ``data/<name>.json``."""
    DATA.mkdir(exist_ok=True)
    np.savez_compressed(DATA / f"{name}.npz", **arrays)
    meta = {"case": name, "config": case["config"], "set": list(case["set"]), **meta}
    (DATA / f"{name}.json").write_text(json.dumps(meta, indent=1, sort_keys=False) + "\n", encoding="utf-8")


def load_golden(name: str) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """The stored (arrays, metadata) of a case."""
    meta = json.loads((DATA / f"{name}.json").read_text(encoding="utf-8"))
    with np.load(DATA / f"{name}.npz", allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    return arrays, meta


def _compare_array(what: str, ref: np.ndarray, new: np.ndarray, rtol: float) -> str | None:
    """None if ``new`` reproduces ``ref``; else one line saying how it differs."""
    if ref.shape != new.shape:
        return f"{what}: shape {new.shape}, golden {ref.shape}"
    if ref.dtype.kind in "fc" or new.dtype.kind in "fc":
        if ref.dtype.kind not in "biufc" or new.dtype.kind not in "biufc":
            return f"{what}: dtype {new.dtype}, golden {ref.dtype}"
        r, n = ref.astype(float), new.astype(float)
        rn, nn = ~np.isfinite(r), ~np.isfinite(n)
        if not np.array_equal(rn, nn) or not np.array_equal(r[rn], n[nn], equal_nan=True):
            where = np.flatnonzero((np.isnan(r) != np.isnan(n)) | (np.isinf(r) != np.isinf(n)))
            return (f"{what}: NaN/inf pattern differs ({np.isnan(n).sum()} NaN now, {np.isnan(r).sum()} golden; "
                    f"first differing flat index {where[:5].tolist()})")
        f = ~rn
        if not f.any():
            return None
        scale = float(np.max(np.abs(r[f])))
        err = np.abs(n[f] - r[f])
        tol = rtol * np.abs(r[f]) + rtol * scale
        if np.all(err <= tol):
            return None
        with np.errstate(divide="ignore", invalid="ignore"):
            rel = err / np.maximum(np.abs(r[f]), rtol * scale if scale > 0 else 1.0)
        k = int(np.argmax(rel))
        return (f"{what}: max relative error {rel[k]:.3g} > {rtol:g} at flat index {int(np.flatnonzero(f)[k])} "
                f"(now {n[f][k]!r}, golden {r[f][k]!r}); {int(np.sum(err > tol))} of {f.sum()} values differ")
    if ref.dtype.kind != new.dtype.kind:
        return f"{what}: dtype {new.dtype}, golden {ref.dtype}"
    if not np.array_equal(ref, new):
        diff = np.flatnonzero(ref.ravel() != new.ravel())
        return f"{what}: {diff.size} of {ref.size} values differ (exact), first at flat index {diff[:5].tolist()}"
    return None


def _as_array(value: Any) -> np.ndarray:
    if isinstance(value, dict) and "array" in value:
        return np.asarray(value["array"], dtype=np.dtype(value["dtype"]))
    return np.asarray(value)


def _compare_value(what: str, ref: Any, new: Any, rtol: float) -> str | None:
    if isinstance(ref, str) or isinstance(new, str):
        return None if ref == new else f"{what}: {new!r}, golden {ref!r}"
    return _compare_array(what, _as_array(ref), _as_array(new), rtol)


def compare(name: str, golden: tuple[dict[str, np.ndarray], dict[str, Any]],
            new: tuple[dict[str, np.ndarray], dict[str, Any]], rtol: float = RTOL) -> list[str]:
    """Every way ``new`` differs from ``golden`` (empty: reproduced), each line naming the case and variable."""
    (ga, gm), (na, nm) = golden, new
    out: list[str] = []
    gv, nv = gm["variables"], nm["variables"]
    if set(gv) != set(nv):
        out.append(f"{name}: variable set differs: missing {sorted(set(gv) - set(nv))}, new {sorted(set(nv) - set(gv))}")
    for v in sorted(set(gv) & set(nv)):
        g, n = gv[v], nv[v]
        for key in ("group", "dims", "units", "long_name"):
            if g[key] != n[key]:
                out.append(f"{name}: {v}.{key} is {n[key]!r}, golden {g[key]!r}")
        if set(g["attrs"]) != set(n["attrs"]):
            out.append(f"{name}: {v} attribute set differs: missing {sorted(set(g['attrs']) - set(n['attrs']))}, "
                       f"new {sorted(set(n['attrs']) - set(g['attrs']))}")
        for k in sorted(set(g["attrs"]) & set(n["attrs"])):
            p = _compare_value(f"{name}: {v}.attrs[{k!r}]", g["attrs"][k], n["attrs"][k], rtol)
            if p:
                out.append(p)
        p = _compare_array(f"{name}: variable {v!r}", ga[v], na[v], rtol)
        if p:
            out.append(p)
    if set(gm["attrs"]) != set(nm["attrs"]):
        out.append(f"{name}: numeric root attributes differ: missing {sorted(set(gm['attrs']) - set(nm['attrs']))}, "
                   f"new {sorted(set(nm['attrs']) - set(gm['attrs']))}")
    for k in sorted(set(gm["attrs"]) & set(nm["attrs"])):
        p = _compare_value(f"{name}: root attribute {k!r}", gm["attrs"][k], nm["attrs"][k], rtol)
        if p:
            out.append(p)
    return out


def _summary(arrays: dict[str, np.ndarray]) -> str:
    parts = []
    for k, a in arrays.items():
        if a.dtype.kind == "f":
            nan = int(np.isnan(a).sum())
            fin = a[np.isfinite(a)]
            rng = f"[{fin.min():.3g}, {fin.max():.3g}]" if fin.size else "[]"
            parts.append(f"{k}{list(a.shape)}{rng}" + (f" nan={nan}" if nan else ""))
        else:
            parts.append(f"{k}{list(a.shape)}{{{','.join(str(u) for u in np.unique(a)[:6])}}}")
    return "; ".join(parts)


def main(argv: list[str] | None = None) -> int:
    """Record (or with ``--check`` compare) the named cases, or all of them."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cases", nargs="*", help="case names (default: all)")
    ap.add_argument("--list", action="store_true", help="list the cases and exit")
    ap.add_argument("--check", action="store_true", help="compare with the stored golden files instead of writing them")
    ap.add_argument("--verbose", "-v", action="store_true", help="print a summary of every stored array")
    args = ap.parse_args(argv)
    cases = load_cases()
    if args.list:
        for name, c in cases.items():
            print(f"{'*' if c['default'] else ' '} {name:24s} {c['config']}  {' '.join(c['set'])}")
        return 0
    unknown = [n for n in args.cases if n not in cases]
    if unknown:
        print(f"unknown case(s): {', '.join(unknown)}; see --list", file=sys.stderr)
        return 2
    failed = 0
    with tempfile.TemporaryDirectory(prefix="bridgesim-golden-") as tmp:
        for name in args.cases or list(cases):
            case = cases[name]
            t0 = time.perf_counter()
            arrays, meta = snapshot(run_case(case, tmp))
            dt = time.perf_counter() - t0
            if args.check:
                problems = compare(name, load_golden(name), (arrays, meta), case["rtol"])
                failed += bool(problems)
                print(f"{'FAIL' if problems else 'ok  '} {name:24s} {dt:6.2f} s")
                for p in problems:
                    print("     " + p)
            else:
                save(name, case, arrays, meta)
                print(f"recorded {name:24s} {dt:6.2f} s")
            if args.verbose:
                print("     " + _summary(arrays))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
