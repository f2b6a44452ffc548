"""Shared check of the bad-input contract: ``bridgesim validate --set`` exits 2 naming the key, without a traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import yaml


def assert_validate_with(cfg: dict, tmp_path: Path, setting: str, key: str | None) -> None:
    """Validate ``cfg`` with ``--set setting`` in a fresh process: exit 0 if ``key`` is None, else exit 2 naming ``key``."""
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(cfg))
    r = subprocess.run([sys.executable, "-m", "bridgesim", "validate", str(p), "--set", setting],
                       capture_output=True, text=True, timeout=300)
    if key is None:
        assert r.returncode == 0, r.stderr
    else:
        assert r.returncode == 2, r.stderr
        assert key in r.stderr and "Traceback" not in r.stderr
