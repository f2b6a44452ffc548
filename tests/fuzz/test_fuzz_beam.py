"""Fuzzing the railway and road kinds: ``model.kind: beam``, ``load.kind: train`` and ``vehicle``, every
roughness kind and the four beam analyses, validated *and run* (issue 26, "What to build" 4).

Each case starts from one of four small bases (``tests/fuzz/bases/*.yaml``: one 10 m span, 2-3 modes, a few
speeds, short tails, a few realisations; each runs in about a second), draws a *scenario* (another vehicle,
convoy, roughness kind, train source, span layout, speed grid ...: a valid config), then zero to two
*mutations* (odd, extreme, non-finite or wrongly typed values; keys removed, misspelt or added; kinds swapped;
lists emptied, reversed or grown), or instead a damaged CSV input (``load.csv`` of a train,
``load.roughness: {kind: csv, path}`` of a road) written to a temporary file.  About half of the cases are run
(``bridgesim run``), the others only validated.

The oracle (that of ``test_fuzz_configs.py``, applied to runs too):

* exit 0 with a complete run: ``run.h5`` present and verified, no ``run.h5.partial``, no ``.lock`` left;
* or exit 2 with one line per problem, ``error: <config>[:line]: <dotted key>: <message>``, and no run
  folder written;
* or exit 1 (run only) with ``error.txt`` in the run folder, no partial file and no lock; a
  ``MemoryError`` there is a failure (work too large must be refused at validation, exit 2);
* never a traceback, never a crash of the process, never a hang past ``HANG_S`` (a hang detector: the
  command is interrupted with SIGTERM and must then leave no lock or partial file behind).

It is partial: where the input is certainly valid (no mutation, or a valid CSV) the run must succeed;
where it is certainly bad (a non-finite number, an unknown key, a damaged CSV, an axle load below zero or
every load zero) the exit must be 2, naming the right key (``load.csv``, ``load.roughness.path``, the
mutated key); a ``speed_sweep`` from ``analysis.line_speed`` must store speeds no further apart than
``analysis.speed_step`` from 40 m/s to 1.2 V.

Every case runs, whatever the earlier ones gave, and the test fails at the end with a summary of every
failure and a reproduction (``bridgesim ... tests/fuzz/bases/<base>.yaml --set ...``).  The commands run in
one warm worker process (``_worker.py``, through typer's CliRunner, address space capped), so that a case
costs no interpreter start-up or numba compile, and a hang or a crash cannot take pytest with it.

The default suite runs 50 cases, derandomized (the same cases on every run); ``-m slow`` runs 560 with a
random seed (``BRIDGESIM_FUZZ_SEED`` fixes it).  ``BRIDGESIM_FUZZ_LOG=FILE`` appends one JSON line per case.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import os
import random
import re
import shlex
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
import yaml
from fuzz._harness import HANG_S, Answer, Worker
from fuzz._mutate import WEIRD, _expected, _parent, _paths
from hypothesis import HealthCheck, Phase, assume, given, seed, settings
from hypothesis import strategies as st

HERE = Path(__file__).resolve().parent
BASE_FILES = {p.stem: p for p in sorted((HERE / "bases").glob("*.yaml"))}
BASES = {k: yaml.safe_load(p.read_text()) for k, p in BASE_FILES.items()}
RAIL = ("rail_sweep", "rail_passage")
ROAD = ("road_passage", "road_mc")
#: placeholder for the case's folder in config values (CSV paths), replaced when the case is written
CASE = "@CASE@"

# --- scenarios: valid variations of the bases over the kinds ---------------------------------------------


def num(lo: float, hi: float, log: bool = False) -> st.SearchStrategy[float]:
    """A float in [lo, hi] with 4 significant digits (so that reproductions print short)."""
    if log:
        return st.floats(math.log10(lo), math.log10(hi)).map(lambda e: float(f"{10**e:.4g}"))
    return st.floats(lo, hi).map(lambda x: float(f"{x:.4g}"))


SPAN_LAYOUTS = [[10.0], [12.0], [8.0], [8.0, 10.0], [10.0, 10.0], [6.0, 9.0, 6.0]]


@st.composite
def beam_model(draw) -> dict:
    spans = draw(st.sampled_from(SPAN_LAYOUTS))
    model: dict[str, Any] = {"kind": "beam", "spans": list(spans)}
    per_span = len(spans) > 1 and draw(st.booleans())
    ei, m = draw(num(2e9, 2e10, log=True)), draw(num(5e3, 2e4, log=True))
    model["bending_stiffness"] = [ei] * len(spans) if per_span else ei
    model["mass_per_length"] = [m] * len(spans) if per_span else m
    if draw(st.booleans()):
        model["damping"] = draw(num(0.005, 0.04))
    else:
        model["bridge_type"] = draw(st.sampled_from(["steel_composite", "prestressed_concrete", "reinforced_concrete"]))
    if draw(st.integers(0, 3)) == 0:
        model["max_frequency"] = draw(num(60.0, 250.0))
    else:
        model["modes"] = draw(st.integers(2, 4))
    if draw(st.integers(0, 3)) == 0:
        model["vbi_damping"] = True
    return model


def _train_csv(draw) -> bytes:
    n = draw(st.integers(1, 6))
    x, rows = 0.0, []
    for i in range(n):
        if i:
            x += draw(num(1.5, 18.0))
        rows.append(f"{x:.3f},{draw(num(5e4, 2.5e5)):.1f}")
    header = ["x_m,P_N"] if draw(st.booleans()) else []
    return ("\n".join(header + rows) + "\n").encode()


@st.composite
def rail_scenario(draw, base: str) -> tuple[list[tuple], dict[str, bytes], str]:
    ops: list[tuple] = []
    files: dict[str, bytes] = {}
    label = []
    if draw(st.booleans()):
        model = draw(beam_model())
        ops.append(("set", ("model",), model))
        label.append(f"spans{len(model['spans'])}")
    length = sum(dict(BASES[base]["model"], **(ops[0][2] if ops else {}))["spans"])
    source = draw(st.sampled_from(["hslm", "axles", "csv"] if base == "rail_sweep" else ["axles", "csv", "hslm"]))
    load: dict[str, Any] = {"kind": "train"}
    if source == "hslm":
        load["trains"] = [draw(st.sampled_from(["HSLM-A1", "HSLM-A4", "HSLM-A10"]))]
    elif source == "axles":
        n = draw(st.integers(1, 6))
        xs = [0.0]
        for _ in range(n - 1):
            xs.append(float(f"{xs[-1] + draw(num(1.5, 18.0)):.4g}"))
        load["axles"] = [[x, draw(num(5e4, 2.5e5))] for x in xs]
    else:
        files["train.csv"] = _train_csv(draw)
        load["csv"] = f"{CASE}/train.csv"
    label.append(source)
    a: dict[str, Any] = copy.deepcopy(BASES[base]["analysis"])
    if base == "rail_passage":
        load["speed"] = draw(num(20.0, 100.0))
    else:
        if draw(st.booleans()):
            a.pop("speeds", None)
            a["line_speed"] = draw(num(34.0, 45.0))
            steps = [1.0, 2.777] if source == "hslm" else [0.01, 0.05, 0.3, 1.0, 2.777]
            a["speed_step"] = draw(st.sampled_from(steps))
            a["refine"] = draw(st.booleans())
            label.append("line_speed")
        else:
            start, n = draw(num(30.0, 60.0)), draw(st.integers(1, 4))
            stop = float(f"{start + draw(num(0.5, 40.0)):.4g}") if n > 1 else start
            a["speeds"] = {"start": start, "stop": stop, "num": n}
    a["tail"] = draw(num(0.0, 0.3))
    a["points"] = draw(st.sampled_from([[length / 2], [length / 3, length / 2], [0.25 * length]]))
    if draw(st.booleans()):
        a["track"] = draw(st.sampled_from(["ballasted", "direct_fastening"]))
        a["track_maintenance"] = draw(st.sampled_from(["careful", "standard"]))
    if draw(st.integers(0, 3)) == 0:
        a["determinant_length"] = draw(num(3.0, 30.0))
    if draw(st.integers(0, 3)) == 0:
        a["samples_per_period"] = draw(st.integers(4, 40))
    elif draw(st.integers(0, 3)) == 0:
        a["time_step"] = draw(num(5e-4, 5e-3))
    ops += [("set", ("load",), load), ("set", ("analysis",), a)]
    return ops, files, "+".join(label)


@st.composite
def vehicle(draw) -> dict:
    kind = draw(st.sampled_from(["moving_force", "moving_mass", "sprung_mass", "quarter_car", "half_car",
                                 "truck_2axle", "truck_5axle"]))
    v: dict[str, Any] = {"kind": kind}
    if kind == "moving_force":
        if draw(st.booleans()):
            v["mass"] = draw(num(1e3, 3e4, log=True))
        else:
            v["force"] = draw(num(1e4, 3e5, log=True))
    elif kind == "moving_mass":
        v["mass"] = draw(num(1e3, 2e4, log=True))
    elif kind == "sprung_mass":
        v.update(mass=draw(num(1e3, 2e4, log=True)), stiffness=draw(num(1e5, 1e6, log=True)),
                 damping=draw(num(0.0, 2e4)))
    elif kind == "quarter_car":
        v.update(body_mass=draw(num(2e3, 1e4)), suspension_stiffness=draw(num(1e5, 1e6, log=True)),
                 suspension_damping=draw(num(0.0, 2e4)), axle_mass=draw(num(200.0, 1000.0)),
                 tyre_stiffness=draw(num(1e6, 3e6)), tyre_damping=draw(num(0.0, 1e3)))
    elif kind == "half_car":
        axle = {"suspension_stiffness": draw(num(2e5, 1e6, log=True)), "suspension_damping": draw(num(0.0, 2e4)),
                "axle_mass": draw(num(300.0, 1000.0)), "tyre_stiffness": draw(num(1e6, 3e6))}
        v.update(body_mass=draw(num(5e3, 2e4)), pitch_inertia=draw(num(1e4, 1e5, log=True)),
                 axles=[{"position": draw(num(1.0, 4.0)), **axle}, {"position": -draw(num(1.0, 4.0)), **axle}])
    return v


def _road_csv(draw, x0: float, x1: float) -> tuple[list[float], list[float]]:
    dx = draw(st.sampled_from([0.05, 0.1, 0.2]))
    amp, wl = draw(num(1e-4, 3e-3)), draw(num(1.0, 10.0))
    n = int(math.ceil((x1 - x0) / dx)) + 1
    xs = [x0 + i * dx for i in range(n)]
    return xs, [amp * math.sin(2 * math.pi * x / wl) for x in xs]


def _rows(xs, zs, fmt: str = "{:.4f},{:.6g}") -> list[str]:
    return [fmt.format(x, z) for x, z in zip(xs, zs)]


@st.composite
def roughness(draw, length: float, approach: float) -> tuple[dict, dict[str, bytes]]:
    kind = draw(st.sampled_from(["none", "iso8608", "bump", "ramp", "csv"]))
    if kind == "none":
        return {"kind": "none"}, {}
    if kind == "iso8608":
        r: dict[str, Any] = {"kind": "iso8608", "class": draw(st.sampled_from("ABCDEFGH"))}
        if draw(st.booleans()):
            r["band"] = [draw(num(0.01, 0.1)), draw(num(1.0, 2.83))]
        return r, {}
    if kind in ("bump", "ramp"):
        return {"kind": kind, "height": draw(num(-0.03, 0.03)), "length": draw(num(0.5, 3.0)),
                "position": draw(num(0.0, length))}, {}
    # a valid file covers every wheel: from the approach start minus the longest vehicle (a convoy of a truck_5axle,
    # a 20 m gap and a lead vehicle: under 60 m) to the deck's end plus that length
    xs, zs = _road_csv(draw, -approach - 60.0, length + 60.0)
    return {"kind": "csv", "path": f"{CASE}/road.csv"}, {"road.csv": ("x,z\n" + "\n".join(_rows(xs, zs)) + "\n").encode()}


@st.composite
def road_scenario(draw, base: str) -> tuple[list[tuple], dict[str, bytes], str]:
    ops: list[tuple] = []
    files: dict[str, bytes] = {}
    label = []
    model = BASES[base]["model"]
    if draw(st.booleans()):
        model = draw(beam_model())
        ops.append(("set", ("model",), model))
        label.append(f"spans{len(model['spans'])}")
    length = sum(model["spans"])
    load = copy.deepcopy(BASES[base]["load"])
    load["vehicle"] = draw(vehicle())
    label.append(load["vehicle"]["kind"])
    if draw(st.integers(0, 3)) == 0:
        load["convoy"] = [{"vehicle": draw(vehicle()), "spacing": draw(num(2.0, 20.0))}]
        label.append("convoy")
    load["approach"] = draw(num(2.0, 10.0))
    load["roughness"], files = draw(roughness(length, load["approach"]))
    label.append(load["roughness"]["kind"])
    if draw(st.booleans()):
        load["contact"] = draw(st.sampled_from(["bilateral", "unilateral"]))
    if draw(st.integers(0, 3)) == 0:
        load["profile_spacing"] = draw(st.sampled_from([0.01, 0.02, 0.04]))
    a = copy.deepcopy(BASES[base]["analysis"])
    if base == "road_passage":
        load["speed"] = draw(num(10.0, 40.0))
        if draw(st.booleans()):
            a["points"] = draw(st.sampled_from([[length / 2], [length / 4, length / 2]]))
        a["realisation"] = draw(st.integers(0, 3))
        a["free_vibration"] = draw(num(0.0, 0.2))
    else:
        start, n = draw(num(10.0, 20.0)), draw(st.integers(1, 3))
        stop = float(f"{start + draw(num(0.5, 15.0)):.4g}") if n > 1 else start
        a["speeds"] = {"start": start, "stop": stop, "num": n}
        a["realisations"] = draw(st.integers(1, 4))
        if draw(st.booleans()):
            a["point"] = float(f"{draw(st.floats(0.2, 0.8)) * length:.4g}")
    ops += [("set", ("load",), load), ("set", ("analysis",), a)]
    return ops, files, "+".join(label)


# --- mutations -------------------------------------------------------------------------------------------

KINDS = ["beam", "girder", "slab", "train", "vehicle", "moving_loads", "speed_sweep", "train_passage",
         "vehicle_passage", "vbi_monte_carlo", "frequency_response", "iso8608", "none", "bump", "ramp", "csv",
         "half_car", "quarter_car", "sprung_mass", "moving_mass", "moving_force", "truck_2axle", "truck_5axle", "nope"]
SCALES = [0.0, -1.0, 1e-12, 1e-6, 1e-3, 1e3, 1e6, 1e9, 1e30]
INTS = [0, -1, 1, 200, 201, 10**6, 10**9, 2**63]


#: the issue's degenerate and huge inputs, by (section, key) and by the load kind they belong to: values that make
#: the work explode (modes, time samples, profile samples, paths) or the physics degenerate
PHYSICS: dict[tuple[str, str], tuple[str, list]] = {
    ("model", "spans"): ("any", [[1e-6], [1e9], [0.01, 100.0], [1e-3], [10.0] * 50, [1e-300]]),
    ("model", "mass_per_length"): ("any", [1e-12, 1e12, 5e-324]),
    ("model", "bending_stiffness"): ("any", [1e30, 1e-3, 1e300]),
    ("model", "max_frequency"): ("any", [1e9, 1e-3, 1e5]),
    ("model", "modes"): ("any", [200]),
    ("model", "damping"): ("any", [0.999999, 0.0]),
    ("load", "axles"): ("train", [[[0.0, 1e5], [1e9, 1e5]], [[0.0, 1e5]] * 2000, [[0.0, 1e300]], [[0.0, 5e-324]]]),
    ("load", "speed"): ("any", [1e-9, 1e9, 5e-324]),
    ("load", "approach"): ("vehicle", [1e7, 0.0, 1e4]),
    ("load", "profile_spacing"): ("vehicle", [1e-6, 1e-4]),
    ("load", "gravity"): ("vehicle", [1e-9, 1e9]),
    ("analysis", "tail"): ("train", [1e6, 1e3]),
    ("analysis", "time_step"): ("train", [1e-9, 1e3, 1e-6]),
    ("analysis", "samples_per_period"): ("train", [10_000]),
    ("analysis", "determinant_length"): ("train", [1e-9, 1e9]),
    ("analysis", "line_speed"): ("train", [1e-11, 1e6, 1e3]),
    ("analysis", "speed_step"): ("train", [1e-6, 1e-3]),
    ("analysis", "dt"): ("vehicle", [1e-9, 10.0, 1e-6]),
    ("analysis", "approach_dt"): ("vehicle", [1e-9, 10.0]),
    ("analysis", "free_vibration"): ("vehicle", [1e6, 1e3]),
    ("analysis", "realisations"): ("vehicle", [1_000_000, 10_000]),
    ("analysis", "realisation"): ("vehicle", [10**9]),
    ("analysis", "speeds"): ("any", [{"start": 1e-6, "stop": 1e-6, "num": 1}, {"start": 10.0, "stop": 50.0, "num": 10**6},
                                     {"start": 1e6, "stop": 1e6, "num": 1}]),
    ("analysis", "points"): ("any", [[0.0], [-1.0], [1e9], [5.0] * 1000]),
}


#: keys that may not be given together with the key (a physics mutation removes them)
_EXCLUDES = {"max_frequency": ("modes",), "modes": ("max_frequency",), "line_speed": ("speeds",)}


def _apply(data: dict, op: tuple) -> None:
    kind, path = op[0], op[1]
    parent = _parent(data, path)
    if kind == "set":
        parent[path[-1]] = copy.deepcopy(op[2])
    elif kind == "delete":
        del parent[path[-1]]
    elif kind == "rename":
        parent[op[2]] = parent.pop(path[-1])


@st.composite
def mutation(draw, data: dict) -> tuple:
    """One mutation of ``data``: (op, what, unknown key path or None[, the key it is about])."""
    paths = [p for p in _paths(data) if p[0] != "name"]
    path = draw(st.sampled_from(paths))
    value = _parent(data, path)[path[-1]]
    what = draw(st.sampled_from(["weird", "extreme", "extreme", "extreme", "nonfinite", "nonfinite", "delete",
                                 "typo", "extra", "kind", "list", "physics", "physics", "physics", "physics"]))
    if what == "physics" and isinstance(data.get("load"), dict):
        load_kind = data["load"].get("kind")
        keys = [k for k, (kind, _) in PHYSICS.items() if kind in ("any", load_kind) and isinstance(data.get(k[0]), dict)]
        if keys:  # the whole section is set, without the keys that exclude this one (modes / max_frequency)
            key = draw(st.sampled_from(keys))
            section = {k: v for k, v in data[key[0]].items() if k not in _EXCLUDES.get(key[1], ())}
            section[key[1]] = draw(st.sampled_from(PHYSICS[key][1]))
            return ("set", key[:1], section), "physics", None, _dotted(key)
    numeric = [p for p in paths if isinstance(_parent(data, p)[p[-1]], (int, float))
               and not isinstance(_parent(data, p)[p[-1]], bool)]
    if what == "extreme" and numeric:
        path = draw(st.sampled_from(numeric))
        value = _parent(data, path)[path[-1]]
        if isinstance(value, int):
            return ("set", path, draw(st.sampled_from(INTS))), "extreme", None
        new = value * draw(st.sampled_from(SCALES)) if value else draw(st.sampled_from(SCALES))
        return ("set", path, float(f"{new:.6g}")), "extreme", None
    if what == "nonfinite":
        floats = [p for p in numeric if isinstance(_parent(data, p)[p[-1]], float)]
        if floats:
            path = draw(st.sampled_from(floats))
            return ("set", path, draw(st.sampled_from([math.nan, math.inf, -math.inf]))), "nonfinite", None
    if what == "delete":
        return ("delete", path), "delete", None
    if what == "typo" and isinstance(_parent(data, path), dict):
        new = str(path[-1]) + draw(st.sampled_from(["_", "s", "x"]))
        if new not in _parent(data, path):
            return ("rename", path, new), "typo", (*path[:-1], new)
    if what == "extra":
        target = path if isinstance(value, dict) else path[:-1]
        node = _parent(data, (*target, None)) if target else data
        if isinstance(node, dict):
            key = draw(st.sampled_from(["extra", "Kind", "speeed", "1"]))
            if key not in node:
                return ("set", (*target, key), draw(WEIRD)), "extra", (*target, key)
    if what == "kind":
        kinds = [p for p in paths if p[-1] == "kind"]
        if kinds:
            return ("set", draw(st.sampled_from(kinds)), draw(st.sampled_from(KINDS))), "kind", None
    if what == "list":
        lists = [p for p in paths if isinstance(_parent(data, p)[p[-1]], list)]
        if lists:
            path = draw(st.sampled_from(lists))
            old = _parent(data, path)[path[-1]]
            how = draw(st.sampled_from(["empty", "reverse", "double", "append", "nest"]))
            new = {"empty": [], "reverse": old[::-1], "double": old + old,
                   "nest": [old], "append": old + [draw(WEIRD)]}[how]
            return ("set", path, new), f"list-{how}", None
    return ("set", path, draw(WEIRD)), "weird", None


# --- damaged CSV inputs ----------------------------------------------------------------------------------

#: damage -> expected exit (None: either 0 or 2) for (train, road) files
CSV_DAMAGE: dict[str, tuple[int | None, int | None]] = {
    "valid": (0, 0), "header_units": (0, 0), "crlf": (0, 0), "trailing_blank": (0, 0), "negative_z": (None, 0),
    "bom": (None, None), "unsorted": (None, None), "three_columns": (None, None), "semicolon": (None, None),
    "comment": (None, None), "huge_values": (None, None), "duplicate_x": (None, 2), "million_rows": (None, None),
    "empty": (2, 2), "header_only": (2, 2), "latin1": (2, 2), "utf16": (2, 2), "text_in_number": (2, 2),
    "nan": (2, 2), "inf": (2, 2), "negative_load": (2, 0), "zero_loads": (2, 0), "too_short": (None, 2),
    "one_column": (2, 2), "binary": (2, 2), "missing_file": (2, 2), "directory": (2, 2), "short_coverage": (None, 2),
}


def _damage(draw, rows: list[str], header: str, target: str, damage: str) -> bytes | None:
    """The file's bytes for ``damage`` of the valid ``rows``; None for no file (missing) and b"/" for a folder."""
    text = lambda rs: ("\n".join([header, *rs]) + "\n").encode()  # noqa: E731
    rows = list(rows)
    i = draw(st.integers(0, len(rows) - 1))
    if damage in ("valid", "negative_z"):
        if damage == "negative_z":
            rows = [f"{r.split(',')[0]},{-abs(float(r.split(',')[1])) - 0.001:.6g}" for r in rows]
        return text(rows)
    if damage == "header_units":
        return ("\n".join(["x [m], P [N]" if target == "train" else "x [m], z [m]", *rows]) + "\n").encode()
    if damage == "crlf":
        return text(rows).replace(b"\n", b"\r\n")
    if damage == "trailing_blank":
        return text(rows) + b"\n\n"
    if damage == "bom":
        return b"\xef\xbb\xbf" + text(rows)
    if damage == "unsorted":
        j = draw(st.integers(0, len(rows) - 1))
        rows[i], rows[j] = rows[j], rows[i]
        return text(rows[::-1] if i == j else rows)
    if damage == "three_columns":
        return text([r + ",0" for r in rows])
    if damage == "semicolon":
        return text([r.replace(",", ";") for r in rows]).replace(b",", b";")
    if damage == "comment":
        return ("# measured 2026-12-18\n" + text(rows).decode()).encode()
    if damage == "huge_values":
        return text([f"{r.split(',')[0]},1e300" for r in rows])
    if damage == "duplicate_x":
        return text(rows[: i + 1] + [rows[i]] + rows[i + 1:])
    if damage == "million_rows":
        if target == "train":
            return text([f"{k * 0.5:.1f},1.0e5" for k in range(10**6)])
        return text([f"{-100 + k * 0.01:.2f},0" for k in range(10**6)])
    if damage == "empty":
        return b""
    if damage == "header_only":
        return (header + "\n").encode()
    if damage == "latin1":
        return ("# caf\u00e9 \u00b5m\n" + text(rows).decode()).encode("latin-1")
    if damage == "utf16":
        return text(rows).decode().encode("utf-16")
    if damage == "text_in_number":
        x, y = rows[i].split(",")
        bad = draw(st.sampled_from(["abc", "1,2", "0x10", "1e", "--1", "1.0.0", "one"]))
        rows[i] = f"{bad},{y}" if draw(st.booleans()) else f"{x},{bad}"
        return text(rows)
    if damage in ("nan", "inf"):
        x, y = rows[i].split(",")
        bad = draw(st.sampled_from(["nan", "NaN"] if damage == "nan" else ["inf", "-inf", "Infinity", "1e999"]))
        rows[i] = f"{bad},{y}" if draw(st.booleans()) else f"{x},{bad}"
        return text(rows)
    if damage == "negative_load":
        x, y = rows[i].split(",")
        rows[i] = f"{x},{-abs(float(y)) or -1.0:.6g}"  # negative, never "--y"
        return text(rows)
    if damage == "zero_loads":
        return text([f"{r.split(',')[0]},0.0" for r in rows])
    if damage == "too_short":
        return text(rows[: draw(st.integers(1, 3))])
    if damage == "one_column":
        return text([r.split(",")[0] for r in rows])
    if damage == "binary":
        return draw(st.binary(min_size=1, max_size=300))
    if damage == "missing_file":
        return None
    if damage == "directory":
        return b"/"
    if damage == "short_coverage":  # a profile over the middle third of the deck only
        n = len(rows)
        return text(rows[n // 3: max(n // 3 + 4, 2 * n // 3)])
    raise AssertionError(damage)


@st.composite
def csv_case(draw, slow: bool) -> Case:
    damages = [d for d in CSV_DAMAGE if slow or d != "million_rows"]
    damage = draw(st.sampled_from(damages))
    base = draw(st.sampled_from(RAIL + ROAD))
    target = "train" if base in RAIL else "road"
    ops: list[tuple] = []
    if target == "train":
        n = draw(st.integers(2, 6))
        xs = [0.0]
        for _ in range(n - 1):
            xs.append(xs[-1] + draw(num(1.5, 18.0)))
        rows = [f"{x:.3f},{draw(num(5e4, 2.5e5)):.1f}" for x in xs]
        header, key = "x_m,P_N", "load.csv"
        load = {"kind": "train", "csv": f"{CASE}/train.csv"}
        if base == "rail_passage":
            load["speed"] = 50.0
        ops.append(("set", ("load",), load))
        name = "train.csv"
    else:
        length, approach = sum(BASES[base]["model"]["spans"]), BASES[base]["load"]["approach"]
        xs, zs = _road_csv(draw, -approach - 5.0, length + 5.0)
        rows, header, key = _rows(xs, zs), "x,z", "load.roughness.path"
        ops.append(("set", ("load", "roughness"), {"kind": "csv", "path": f"{CASE}/road.csv"}))
        name = "road.csv"
    raw = _damage(draw, rows, header, target, damage)
    files = {} if raw is None else {name: raw}
    expect = CSV_DAMAGE[damage][0 if target == "train" else 1]
    command = draw(st.sampled_from(["run", "run", "run", "validate", "validate"]))
    return Case(base, ops, files, command, expect, key if expect == 2 else None, f"csv:{target}:{damage}",
                [], [], "csv")


# --- cases -----------------------------------------------------------------------------------------------


@dataclass
class Case:
    base: str
    ops: list[tuple]  #: applied to the base in order: ("set", path, value) | ("delete", path) | ("rename", path, new)
    files: dict[str, bytes]  #: written into the case folder (``@CASE@/<name>`` in values)
    command: str  #: "run" (validate, then run) or "validate"
    expect: int | None  #: the exit code the input must give (None: 0 or 2 (or 1 for a run))
    key: str | None  #: the key an exit 2 must name (a damaged CSV, a non-finite value, a bad load)
    label: str  #: the scenario or damage, for the summary
    mutated: list[str] = field(default_factory=list)  #: "what@dotted.path" of each mutation
    unknown: list[tuple] = field(default_factory=list)
    family: str = "kinds"

    def data(self) -> dict:
        d = copy.deepcopy(BASES[self.base])
        for op in self.ops:
            _apply(d, op)
        return d


def _dotted(path: tuple) -> str:
    return ".".join(str(p) for p in path)


def _flow(value: Any) -> str:
    text = yaml.safe_dump(value, default_flow_style=True, allow_unicode=True, width=10**6).strip()
    return text.removesuffix("\n...").removesuffix("...").strip()


def _subst(value: Any, folder: str) -> Any:
    if isinstance(value, str):
        return value.replace(CASE, folder)
    if isinstance(value, dict):
        return {k: _subst(v, folder) for k, v in value.items()}
    if isinstance(value, list):
        return [_subst(v, folder) for v in value]
    return value


def reproduction(case: Case, folder: str = "CASE") -> str:
    """``bridgesim <command> tests/fuzz/bases/<base>.yaml --set ...`` (deletions and renames as notes)."""
    parts = [f"bridgesim {case.command} tests/fuzz/bases/{case.base}.yaml"]
    notes = []
    for op in case.ops:
        if op[0] == "set":
            parts.append("--set " + shlex.quote(f"{_dotted(op[1])}={_flow(_subst(op[2], folder))}"))
        elif op[0] == "delete":
            notes.append(f"delete {_dotted(op[1])}")
        else:
            notes.append(f"rename {_dotted(op[1])} to {op[2]}")
    if case.files:
        notes.append("files: " + ", ".join(f"{folder}/{n} ({len(b)} bytes: {b[:60]!r})" for n, b in case.files.items()))
    return " ".join(parts) + (f"   # {'; '.join(notes)}" if notes else "")


def _bad_loads(data: dict) -> bool:
    """Inline train axles (well formed) with a negative load, or every load zero."""
    load = data.get("load")
    if not isinstance(load, dict) or load.get("kind") != "train" or not isinstance(load.get("axles"), list):
        return False
    axles = load["axles"]
    if not axles or not all(isinstance(a, list) and len(a) == 2 and all(type(v) in (int, float) for v in a)
                            for a in axles):
        return False
    if not all(math.isfinite(v) for a in axles for v in a):
        return False
    return any(a[1] < 0 for a in axles) or all(a[1] == 0 for a in axles)


@st.composite
def kinds_case(draw) -> Case:
    base = draw(st.sampled_from(RAIL + ROAD))
    ops, files, label = draw(rail_scenario(base) if base in RAIL else road_scenario(base))
    data = copy.deepcopy(BASES[base])
    for op in ops:
        _apply(data, op)
    mutated, unknown, nonfinite = [], [], []
    for _ in range(draw(st.sampled_from([0, 1, 1, 1, 2, 2]))):
        op, what, unk, *where = draw(mutation(data))
        _apply(data, op)
        ops.append(op)
        mutated.append(f"{what}@{where[0] if where else _dotted(op[1])}")
        if unk:
            unknown.append(unk)
        if what == "nonfinite":
            nonfinite.append(_dotted(op[1]))
        if not isinstance(data, dict) or not data:
            break
    expect = 0 if not mutated else _expected(data, unknown)
    key = None
    if _bad_loads(data):  # refused; and named, where it is the only mutation (another may be reported first)
        expect, key = 2, "load.axles" if len(mutated) == 1 else None
    elif len(mutated) == 1 and nonfinite:
        key = nonfinite[0]
    command = draw(st.sampled_from(["run", "validate"]))
    return Case(base, ops, files, command, expect, key, label, mutated, unknown)


# --- the oracle ------------------------------------------------------------------------------------------

_SECTIONS = {"model", "load", "analysis", "solver", "output", "sweep"}
_TOP_KEYS = {"name", "seed", "seed_spawn_key", "kind", "(top level)"}
_KEY = re.compile(r"^[A-Za-z_][\w-]*(\.[\w\[\]-]+)*$")


def _key_of(line: str, cfg: Path) -> str | None:
    """The key of an ``error: <source>[:line]: <key>: <message>`` line, None if it is not of that form."""
    if not line.startswith("error: "):
        return None
    rest = line[len("error: "):]
    for src in (str(cfg), "--set"):
        if rest.startswith(src):
            rest = re.sub(r"^:\d+", "", rest[len(src):])
            if rest.startswith(": ") and ": " in rest[2:]:
                return rest[2:].split(": ", 1)[0]
    return None


def _related(key: str, path: str) -> bool:
    return key == path or key.startswith(path + ".") or (path.startswith(key + ".") and "." in key)


def _section_damaged(case: Case, section: str) -> bool:
    """The mutations replaced, removed or retyped the section itself (so a message may name only it)."""
    return any(m.split("@", 1)[1] in (section, f"{section}.kind") or m.startswith("extra@" + section)
               for m in case.mutated)


def _keyed_lines(case: Case, cfg: Path, stderr: str) -> list[str]:
    problems = []
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    if not lines:
        return ["exit 2 without a message"]
    keys = []
    for ln in lines:
        key = _key_of(ln, cfg)
        if key is None:
            problems.append(f"exit 2 with a line not of the form 'error: <config>[:line]: <key>: <message>': {ln[:300]}")
            continue
        keys.append(key)
        if key in _SECTIONS:  # a rule across keys may name the section, if its message names the keys
            if not _section_damaged(case, key) and not re.search(rf"\b{key}\.[a-z_]+", ln.split(": ", 3)[-1]):
                problems.append(f"exit 2 names the section {key!r}, not the dotted key: {ln[:300]}")
        elif any(_dotted(u) == key for u in case.unknown):  # the unknown key the mutation added, as the user spelt it
            pass
        elif not _KEY.match(key) or ("." not in key and key not in _TOP_KEYS):
            problems.append(f"exit 2 names no dotted key ({key!r}): {ln[:300]}")
    if case.key and keys and not any(_related(k, case.key) for k in keys):
        problems.append(f"exit 2 does not name {case.key}: {' | '.join(ln[:200] for ln in lines)}")
    if case.family == "csv" and case.key and case.files and not any(n in stderr for n in case.files):
        problems.append(f"exit 2 does not name the CSV file: {' | '.join(ln[:200] for ln in lines)}")
    return problems


def _leftovers(root: Path) -> list[str]:
    if not root.exists():
        return []
    return [f"left behind: {p.relative_to(root)}" for p in root.rglob("*")
            if p.name.endswith(".partial") or p.name == ".lock" or p.name.startswith(".lock.")]


def _common(a: Answer, allowed: tuple[int, ...]) -> list[str]:
    if a.hang:
        killed = "; SIGTERM not served within the grace period, killed" if a.code is None else ""
        return [f"hang: {a.exception}{killed}" + (f"; stderr: {a.stderr.strip()[-300:]}" if a.stderr.strip() else "")]
    if a.crash:
        return [str(a.exception)]
    out = []
    if a.traceback:
        out.append("internal error, an exception escaped the command (the real CLI: exit 1, 'error: internal error'): "
                   + a.traceback.strip().splitlines()[-1][:300])
    if "Traceback" in a.stdout or "Traceback" in a.stderr:
        out.append("a traceback was printed")
    if a.code not in allowed and not a.traceback:
        out.append(f"exit {a.code}: {a.stderr.strip()[-300:]}")
    return out


def _speed_grid(run_dir: Path, data: dict) -> list[str]:
    a = data["analysis"]
    if a.get("kind") != "speed_sweep" or "line_speed" not in a or a.get("speeds") is not None:
        return []
    import h5py
    import numpy as np

    with h5py.File(run_dir / "run.h5", "r") as h:
        v = np.sort(np.asarray(h["speed"][...], dtype=float))
    step = float(a.get("speed_step", 10 / 3.6))
    stop = 1.2 * float(a["line_speed"])
    if stop <= 40.0:
        return []
    tol = 1e-9 * stop
    gaps = np.diff(np.concatenate([[40.0], v, [stop]]))
    if gaps.max() > step + tol:
        return [f"speed_sweep: stored speeds {len(v)} in [{v.min():.4g}, {v.max():.4g}] m/s leave a gap of "
                f"{gaps.max():.4g} m/s > analysis.speed_step {step:g} over [40, {stop:.4g}] m/s"]
    return []


def judge(case: Case, folder: Path, worker: Worker) -> tuple[list[str], dict]:
    """Write and run the case; the list of oracle violations (empty: handled) and a record of what happened."""
    from bridgesim.io.runs import problem

    folder.mkdir(parents=True, exist_ok=True)
    for name, raw in case.files.items():
        if raw == b"/":
            (folder / name).mkdir()
        else:
            (folder / name).write_bytes(raw)
    data = case.data()
    cfg = folder / "case.yaml"
    cfg.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True).replace(CASE, str(folder)),
                   encoding="utf-8")
    out = folder / "runs"
    rec: dict[str, Any] = {"base": case.base, "label": case.label, "mutated": case.mutated, "command": case.command,
                           "expect": case.expect, "repro": reproduction(case)}
    fails: list[str] = []
    v = worker.run(["validate", str(cfg), "--set", f"output.dir={out}"])
    rec["validate"] = {"code": v.code, "s": round(v.elapsed, 2), "stderr": v.stderr.strip()[-500:]}
    fails += [f"validate: {f}" for f in _common(v, (0, 2))]
    if v.code == 2 and not v.hang:
        fails += [f"validate: {f}" for f in _keyed_lines(case, cfg, v.stderr)]
    if case.expect is not None and v.code in (0, 2) and v.code != case.expect and not v.hang:
        fails.append(f"validate: expected exit {case.expect}, got {v.code}: {v.stderr.strip()[-300:]}")
    if out.exists() and any(out.iterdir()):
        fails.append("validate wrote into the output folder")
    if case.command == "run" and not (v.hang or v.crash):
        r = worker.run(["run", str(cfg), "--out", str(out)])
        rec["run"] = {"code": r.code, "s": round(r.elapsed, 2), "stderr": r.stderr.strip()[-500:]}
        fails += [f"run: {f}" for f in _common(r, (0, 1, 2))]
        last = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else ""
        if r.code == 0 and not r.hang:
            run_dir = Path(last)
            why = problem(run_dir) if run_dir.is_dir() else f"no run folder printed ({last!r})"
            if why is not None:
                fails.append(f"run: exit 0 without a complete run.h5 ({why})")
            else:
                fails += [f"run: {f}" for f in _speed_grid(run_dir, data)]
            if v.code == 2:
                fails.append("run: exit 0 where validate refused the config")
        elif r.code == 1 and not r.hang and not r.traceback:
            err = Path(last) / "error.txt"
            if not err.is_file():
                fails.append(f"run: exit 1 without error.txt in the run folder ({last!r})")
            else:
                text = err.read_text(errors="replace").strip()
                rec["error"] = text[:300]
                if text.startswith("MemoryError") or "MemoryError" in text.split(":", 1)[0]:
                    fails.append(f"run: exit 1 with a MemoryError (the work was not bounded at validation): {text[:200]}")
        elif r.code == 2 and not r.hang:
            fails += [f"run: {f}" for f in _keyed_lines(case, cfg, r.stderr)]
            if out.exists() and any(p.is_file() for p in out.rglob("*")):
                fails.append("run: exit 2 but files were written into the output folder")
            if v.code == 0:
                fails.append(f"run: exit 2 where validate accepted the config: {r.stderr.strip()[-300:]}")
        if case.expect is not None and r.code in (0, 1, 2) and r.code != case.expect and not r.hang \
                and v.code == case.expect:  # a wrong validate is reported once, above
            detail = rec.get("error") or r.stderr.strip()[-300:]
            fails.append(f"run: expected exit {case.expect}, got {r.code}: {detail[:300]}")
        if not (r.hang and r.code is None):  # SIGKILLed by the harness: a stale lock is expected (taken over later)
            fails += [f"run: {f}" for f in _leftovers(out)]
    rec["fails"] = fails
    return fails, rec


# --- the tests ---------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def worker():
    w = Worker([str(p) for p in BASE_FILES.values()])
    yield w
    w.close()
    w.log.unlink(missing_ok=True)  # what the worker printed (numba, warnings); kept only while it serves


def _log(rec: dict) -> None:
    path = os.environ.get("BRIDGESIM_FUZZ_LOG")
    if path:
        with open(path, "a", encoding="utf-8") as f:
            f.write(json.dumps(rec, default=str) + "\n")


def _fuzz(strategy, n: int, tmp_path: Path, worker: Worker, *, derandomize: bool) -> None:
    """Run ``n`` cases of ``strategy`` (every case, whatever the others gave); fail at the end with a summary."""
    counts = {"tried": 0, "handled": 0, "failed": 0, "drawn": 0}
    failures: list[tuple[Case, list[str]]] = []
    seen: set[str] = set()
    t0 = time.monotonic()
    rng_seed = int(os.environ.get("BRIDGESIM_FUZZ_SEED", str(random.SystemRandom().randrange(2**32))))

    @settings(max_examples=n, deadline=None, database=None, derandomize=derandomize,
              phases=[Phase.explicit, Phase.generate],
              suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                     HealthCheck.data_too_large, HealthCheck.filter_too_much])
    @given(case=strategy)
    def one(case: Case) -> None:
        # hypothesis draws near-duplicates (the same kinds and mutations, other numbers); each case costs a run,
        # so each shape (base, scenario, mutated keys, command; a damaged CSV's bytes) runs once
        ident = (case.base, case.label, tuple(case.mutated), case.command,
                 tuple(sorted((k, hashlib.sha1(v).hexdigest()) for k, v in case.files.items())) if case.family == "csv" else ())
        counts["drawn"] += 1
        assume(ident not in seen)
        seen.add(ident)
        i = counts["tried"]
        counts["tried"] += 1
        fails, rec = judge(case, tmp_path / f"case{i:04d}", worker)
        counts["failed" if fails else "handled"] += 1
        _log({"i": i, **rec})
        if fails:
            failures.append((case, fails))

    (one if derandomize else seed(rng_seed)(one))()
    wall = time.monotonic() - t0
    summary = (f"{counts['tried']} tried, {counts['handled']} handled, {counts['failed']} failed in {wall:.0f} s "
               f"({counts['drawn']} drawn, worker restarts {worker.restarts}{'' if derandomize else f', BRIDGESIM_FUZZ_SEED={rng_seed}'})")
    print(summary)
    _log({"summary": summary, **counts})
    assert not failures, summary + "\n" + "\n".join(
        f"- [{c.label} {' '.join(c.mutated)}] {'; '.join(f)}\n    {reproduction(c)}" for c, f in failures[:60])


def test_fuzz_beam_kinds(tmp_path, worker):
    """35 mutated railway and road configs, about half of them run."""
    _fuzz(kinds_case(), 35, tmp_path, worker, derandomize=True)


def test_fuzz_csv_inputs(tmp_path, worker):
    """15 damaged (or valid) train and road CSV files, most of them run."""
    _fuzz(csv_case(slow=False), 15, tmp_path, worker, derandomize=True)


@pytest.mark.slow
def test_fuzz_beam_kinds_many(tmp_path, worker):
    _fuzz(kinds_case(), 400, tmp_path, worker, derandomize=False)


@pytest.mark.slow
def test_fuzz_csv_inputs_many(tmp_path, worker):
    _fuzz(csv_case(slow=True), 160, tmp_path, worker, derandomize=False)


def test_fuzz_oracle_sees_the_faults(tmp_path, worker):
    """The oracle itself: a valid base passes; a traceback, a hang and a wrong key are each reported."""
    ok = Case("rail_passage", [], {}, "run", 0, None, "base")
    assert judge(ok, tmp_path / "ok", worker)[0] == []
    bad_key = Case("rail_passage", [("set", ("model", "spans"), [-1.0])], {}, "validate", 2, "load.axles", "k",
                   ["extreme@model.spans"])
    assert any("does not name load.axles" in f for f in judge(bad_key, tmp_path / "key", worker)[0])
    a = worker.run(["validate", "/nonexistent.yaml"], bound=HANG_S)
    assert a.code == 2 and not a.hang
    restarts = worker.restarts
    hung = worker.run(["run", str(BASE_FILES["road_mc"]), "--out", str(tmp_path / "hang"), "--force"], bound=0.05)
    assert hung.hang and worker.restarts == restarts + 1
    assert worker.run(["validate", str(BASE_FILES["road_mc"])]).code == 0  # a new worker serves the next case
