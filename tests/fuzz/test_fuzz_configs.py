"""Fuzzing the config path: mutated example configs give exit 0 or 2, one line per problem naming a key, never a
traceback, and finish in bounded time.

Mutations of the five example configs (``configs/*.yaml``): values replaced by non-finite, extreme, wrongly typed
or structured values; keys removed, misspelt or added; sections replaced; and text-level damage: other encodings,
NUL bytes, truncation, duplicate keys, anchors and aliases, tags, deep nesting, huge integers.  The commands run
in-process through typer's CliRunner (fast); ``test_fuzz_through_real_processes`` runs a few through the real
console entry point.  The default suite runs about 50 cases, ``-m slow`` 600.
"""

from __future__ import annotations

import copy
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from fuzz._mutate import WEIRD, _expected, _parent, _paths
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from bridgesim.cli import app

CONFIGS = sorted((Path(__file__).resolve().parents[2] / "configs").glob("*.yaml"))
BASES = {p.name: yaml.safe_load(p.read_text()) for p in CONFIGS}
#: a hang detector, not a speed measurement: a mutated config must not take the loader anywhere near this
HANG_S = 30.0


@st.composite
def structural(draw) -> tuple[str, int | None, bytes]:
    """A config with one or two structural or value mutations, dumped as YAML, and the exit code it must give.

    The oracle is partial: a non-finite number anywhere, an unknown key in a section, or a missing required
    section must give exit 2; other mutations may be valid (exit 0) or not (exit 2).
    """
    name = draw(st.sampled_from(sorted(BASES)))
    data = copy.deepcopy(BASES[name])
    unknown: list[tuple] = []  # paths of keys the schema does not have (valid only if they survive to the end)
    for _ in range(draw(st.integers(1, 2))):
        paths = _paths(data)
        path = draw(st.sampled_from(paths))
        parent = _parent(data, path)
        op = draw(st.sampled_from(["value", "value", "nonfinite", "nonfinite", "delete", "typo", "extra", "section"]))
        floats = [q for q in paths if isinstance(_parent(data, q)[q[-1]], float)]
        if op == "nonfinite" and floats:  # a float field given NaN or +-inf
            path = draw(st.sampled_from(floats))
            _parent(data, path)[path[-1]] = draw(st.sampled_from([float("nan"), float("inf"), float("-inf")]))
        elif op == "value":
            parent[path[-1]] = draw(WEIRD)
        elif op == "delete":
            del parent[path[-1]]
        elif op == "typo" and isinstance(parent, dict):
            typo = str(path[-1]) + draw(st.sampled_from(["_", "s", "x"]))
            if typo not in parent:
                parent[typo] = parent.pop(path[-1])
                unknown.append((*path[:-1], typo))
        elif op == "extra" and isinstance(parent, dict):
            key = draw(st.sampled_from(["extra", "Kind", "speeed", "1"]))
            if key not in parent:
                unknown.append((*path[:-1], key))
            parent[key] = draw(WEIRD)
        elif op == "section":
            parent[path[-1]] = draw(st.sampled_from([[], "model", 3, [{"kind": "girder"}], {"kind": "nope"}]))
        if not isinstance(data, dict) or not data:
            break
    text = yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
    return name, _expected(data, unknown), text.encode("utf-8")


def _alias_bomb(depth: int) -> str:
    lines = ['a0: &a0 ["x", "x", "x", "x", "x", "x", "x", "x", "x", "x"]']
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, depth)]
    return "\n".join(lines) + "\n"


@st.composite
def textual(draw) -> tuple[str, int | None, bytes]:
    """An example config damaged at the text or YAML-feature level, and the exit code it must give.

    Every damage must give exit 2, except a UTF-8 byte-order mark (valid: exit 0) and a truncation (either).
    """
    name = draw(st.sampled_from(sorted(BASES)))
    text = (Path(CONFIGS[0]).parent / name).read_text()
    op = draw(st.sampled_from(["latin1", "utf16", "bom", "nul", "truncate", "duplicate", "alias", "bomb", "self",
                               "deep", "bigint", "badfloat", "tag", "merge", "tab", "binary", "empty", "scalar"]))
    if op == "latin1":
        return name, 2, ("# caf\u00e9\n" + text).encode("latin-1", errors="replace")
    if op == "utf16":
        return name, _EXPECT.get("utf16", 2), text.encode("utf-16")
    if op == "bom":
        return name, _EXPECT.get("bom", 2), b"\xef\xbb\xbf" + text.encode()
    if op == "nul":
        i = draw(st.integers(0, len(text)))
        return name, 2, (text[:i] + "\x00" + text[i:]).encode()
    if op == "truncate":
        return name, _EXPECT.get("truncate", 2), text.encode()[: draw(st.integers(0, len(text.encode())))]
    if op == "duplicate":
        first = next(ln for ln in text.splitlines() if ln and not ln.startswith((" ", "#")))
        return name, 2, (text + "\n" + first + "\n").encode()
    if op == "alias":
        return name, _EXPECT.get("alias", 2), (text + "\nextra_anchor: &e {a: 1}\nother: *e\n").encode()
    if op == "bomb":
        return name, _EXPECT.get("bomb", 2), _alias_bomb(draw(st.integers(6, 9))).encode()
    if op == "self":
        return name, _EXPECT.get("self", 2), (text + "\nloop: &a [*a]\n").encode()
    if op == "deep":
        n = draw(st.integers(70, 3000))
        return name, 2, (text + "\ndeep: " + "[" * n + "]" * n + "\n").encode()
    if op == "bigint":
        big = "9" * draw(st.integers(4301, 6000))
        text = text.replace("seed:", f"seed: {big} #", 1) if "\nseed:" in text else text + f"\nseed: {big}\n"
        return name, 2, text.encode()
    if op == "badfloat":
        return name, _EXPECT.get("badfloat", 2), (text + "\nanalysis_x: !!float abc\n").encode()
    if op == "tag":
        return name, _EXPECT.get("tag", 2), (text + "\nevil: !!python/object/apply:os.system ['true']\n").encode()
    if op == "merge":
        return name, _EXPECT.get("merge", 2), (text + "\nbase: &b {x: 1}\nderived: {<<: *b, y: 2}\n").encode()
    if op == "tab":
        return name, _EXPECT.get("tab", 2), text.replace("\n  ", "\n\t", 1).encode()
    if op == "binary":
        return name, _EXPECT.get("binary", 2), draw(st.binary(min_size=1, max_size=200))
    if op == "empty":
        return name, _EXPECT.get("empty", 2), b""
    return name, 2, draw(st.sampled_from([b"42", b"- a\n- b\n", b"'just text'", b"null"]))


_EXPECT: dict[str, int | None] = {"bom": 0, "truncate": None}


def _check(tmp_path: Path, name: str, expect: int | None, raw: bytes) -> None:
    cfg = tmp_path / f"fuzz-{name}"
    cfg.write_bytes(raw)
    t0 = time.monotonic()
    res = CliRunner().invoke(app, ["validate", str(cfg), "--set", f"output.dir={tmp_path / 'runs'}"])
    elapsed = time.monotonic() - t0
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    assert res.exit_code in ((0, 2) if expect is None else (expect,)), (res.exit_code, res.stderr)
    assert "Traceback" not in res.stderr and "Traceback" not in res.stdout
    if res.exit_code == 2:
        lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
        assert lines, "exit 2 without a message"
        for ln in lines:  # one line per problem: "error: <file or --set>[:line]: <key>: <message>"
            assert ln.startswith("error: ") and (str(cfg) in ln or "--set" in ln), ln
            assert ln.count(": ") >= 2, ln
    assert elapsed < HANG_S, f"took {elapsed:.1f} s"


_SETTINGS = dict(deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
                 derandomize=True)


@settings(max_examples=35, **_SETTINGS)
@given(case=structural())
def test_mutated_configs_exit_0_or_2_with_keyed_lines(tmp_path, case):
    _check(tmp_path, *case)


@settings(max_examples=20, **_SETTINGS)
@given(case=textual())
def test_damaged_config_files_exit_2_naming_the_file(tmp_path, case):
    _check(tmp_path, *case)


@pytest.mark.slow
@settings(max_examples=400, **{**_SETTINGS, "derandomize": False})
@given(case=structural())
def test_mutated_configs_many(tmp_path, case):
    _check(tmp_path, *case)


@pytest.mark.slow
@settings(max_examples=200, **{**_SETTINGS, "derandomize": False})
@given(case=textual())
def test_damaged_config_files_many(tmp_path, case):
    _check(tmp_path, *case)


@pytest.mark.parametrize("raw", [b"name: caf\xe9\n", _alias_bomb(8).encode(), b"x: &a [*a]\n",
                                 b"a: " + b"[" * 2000 + b"]" * 2000 + b"\n", b"seed: " + b"1" * 5000 + b"\n"])
def test_fuzz_through_real_processes(tmp_path, raw):
    cfg = tmp_path / "c.yaml"
    cfg.write_bytes(raw)
    r = subprocess.run([sys.executable, "-m", "bridgesim", "validate", str(cfg)], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 2 and "Traceback" not in r.stderr and str(cfg) in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
