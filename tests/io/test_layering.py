"""The io layer stands below the analyses (issue 19): it writes and reads :class:`bridgesim.result.Result`
and imports nothing of ``bridgesim.analyses``, anywhere in its modules (lazy imports included)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

IO = Path(__file__).resolve().parents[2] / "bridgesim" / "io"


@pytest.mark.parametrize("path", sorted(IO.glob("*.py")), ids=lambda p: p.name)
def test_io_modules_import_nothing_of_the_analyses(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = [n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module]
    found += [a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names]
    bad = [m for m in found if m.startswith("bridgesim.analyses")]
    assert not bad, f"{path.name} imports {bad}"
