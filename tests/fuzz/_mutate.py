"""Helpers shared by the config fuzzes (``test_fuzz_configs.py``, ``test_fuzz_beam.py``): odd values, paths into
a nested config, and the partial oracle of what a mutated config must give."""

from __future__ import annotations

from typing import Any

from hypothesis import strategies as st

WEIRD = st.one_of(
    st.sampled_from([float("nan"), float("inf"), float("-inf"), 1e308, -1e308, 5e-324, 0.0, -0.0, -1.0, 1e30,
                     10**30, -(10**30), 2**63, 2**64, -1, 0, 1, True, False, None, "", "x" * 300, "a\x00b",
                     "caf\u00e9", "\u202e", [], {}, [1, 2], {"a": 1}, [[[]]], "1e5", ".inf", "nan"]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.text(max_size=20),
    st.lists(st.floats(allow_nan=True), max_size=4),
)


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    """Every path to a value in a nested config (mapping keys and list indices)."""
    out = [prefix] if prefix else []
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, (*prefix, i))
    return out


def _parent(data: Any, path: tuple) -> Any:
    for p in path[:-1]:
        data = data[p]
    return data


def _non_finite(value: Any) -> bool:
    if isinstance(value, float):
        return value != value or value in (float("inf"), float("-inf"))
    if isinstance(value, dict):
        return any(_non_finite(v) for v in value.values())
    if isinstance(value, list):
        return any(_non_finite(v) for v in value)
    return False


def _resolves(data: Any, path: tuple) -> bool:
    for p in path:
        if isinstance(data, dict) and p in data:
            data = data[p]
        elif isinstance(data, list) and isinstance(p, int) and p < len(data):
            data = data[p]
        else:
            return False
    return True


def _expected(data: Any, unknown: list[tuple]) -> int | None:
    """2 when the final config must be refused: not a mapping, a required section missing, a non-finite number
    (outside the free-form sweep block), or a key the schema does not have; None (either) otherwise."""
    if not isinstance(data, dict) or "model" not in data or "analysis" not in data:
        return 2
    if _non_finite({k: v for k, v in data.items() if k != "sweep"}):
        return 2
    if any(_resolves(data, p) and "sweep" not in p for p in unknown):
        return 2
    return None
