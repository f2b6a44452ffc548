"""The config layer stands below the physics: its modules import nothing of models, solvers or analyses at module
level (issue 19), so that validation and ``bridgesim --help`` do not load the numeric stack."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

CONFIG = Path(__file__).resolve().parents[2] / "bridgesim" / "config"
FORBIDDEN = ("bridgesim.models", "bridgesim.solvers", "bridgesim.analyses")


def _module_level_imports(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out = []
    for node in tree.body:  # module level only: imports inside functions are lazy by design
        if isinstance(node, ast.ImportFrom) and node.module:
            out.append(node.module)
        elif isinstance(node, ast.Import):
            out += [a.name for a in node.names]
    return out


@pytest.mark.parametrize("path", sorted(CONFIG.glob("*.py")), ids=lambda p: p.name)
def test_config_modules_import_no_physics_at_module_level(path):
    bad = [m for m in _module_level_imports(path) if m.startswith(FORBIDDEN)]
    assert not bad, f"{path.name} imports {bad} at module level"
