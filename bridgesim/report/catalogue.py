"""The verification catalogue (``verification/cases.yaml``): cases, thesis gallery, errata links.

The file is declarative; this module only validates it (pydantic, unknown keys rejected) so that a
typo in a case fails with the key to fix instead of producing a silently empty report.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


_FLOAT = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def _numbers(value: Any) -> Any:
    """YAML 1.1 reads ``4.0e10`` (no sign in the exponent) as a string: give function arguments their numbers."""
    if isinstance(value, str) and _FLOAT.match(value):
        return float(value)
    if isinstance(value, list):
        return [_numbers(v) for v in value]
    if isinstance(value, dict):
        return {k: _numbers(v) for k, v in value.items()}
    return value


class RunSpec(_Strict):
    """A config plus ``--set``-style overrides (the report size); run through the normal run folders."""

    config: str = Field(description="path of the experiment YAML, relative to the repository root")
    set: tuple[str, ...] = Field(default=(), description="overrides KEY=VALUE, as for bridgesim run --set")


class Quantity(_Strict):
    """What a case extracts, with its arguments.

    A function of :mod:`bridgesim.report.extract` (from a stored run) or of :mod:`bridgesim.report.direct`
    (solver-level cases without a run folder).
    """

    extract: str | None = None
    compute: str | None = None
    args: dict[str, Any] = Field(default_factory=dict)
    units: str = "1"
    description: str = ""

    @field_validator("args", mode="before")
    @classmethod
    def _args(cls, v: Any) -> Any:
        return _numbers(v)

    @model_validator(mode="after")
    def _one(self) -> "Quantity":
        if (self.extract is None) == (self.compute is None):
            raise ValueError("give exactly one of quantity.extract (from the run) or quantity.compute (direct)")
        return self


class Reference(_Strict):
    """The reference value of a case, its kind and its source.

    A function of :mod:`bridgesim.report.references` (closed form or an independent computation), a
    published ``value``, or ``in_run`` (the numerical counterpart the extractor returns beside the
    quantity, e.g. simulated markers of an analytic curve).
    """

    kind: Literal["closed_form", "published", "independent", "monte_carlo"]
    source: str
    function: str | None = None
    args: dict[str, Any] = Field(default_factory=dict)
    value: float | list[float] | None = None
    in_run: bool = False

    @field_validator("args", mode="before")
    @classmethod
    def _args(cls, v: Any) -> Any:
        return _numbers(v)

    @model_validator(mode="after")
    def _one(self) -> "Reference":
        if sum([self.function is not None, self.value is not None, self.in_run]) != 1:
            raise ValueError("give exactly one of reference.function, reference.value or reference.in_run: true")
        return self


class Tolerance(_Strict):
    """Pass when the measured error is at most ``value``.

    ``rel``: max |q - r| / |r|; ``abs``: max |q - r|; ``stderr``: max |q - r| / hypot(s, floor |r|)
    (k standard errors of the Monte Carlo, combined with an allowed model bias ``floor``);
    ``value``: the quantity itself is the error (a distance, e.g. Kolmogorov).
    """

    metric: Literal["rel", "abs", "stderr", "value"]
    value: float = Field(gt=0)
    floor: float = Field(default=0.0, ge=0, description="stderr metric: relative model bias combined with the standard error")


class Case(_Strict):
    """One verification case: config, quantity, reference, tolerance."""

    name: str = Field(pattern=r"^[a-z0-9_.\-]+$")
    group: str
    title: str
    run: RunSpec | None = None
    quantity: Quantity
    reference: Reference
    tolerance: Tolerance
    expect: Literal["pass", "discrepancy"] = "pass"
    note: str = ""
    errata: tuple[str, ...] = ()
    tests: tuple[str, ...] = ()

    @model_validator(mode="after")
    def _run_needed(self) -> "Case":
        if self.quantity.extract is not None and self.run is None:
            raise ValueError("quantity.extract reads a stored run: give run.config")
        if self.expect == "discrepancy" and not self.note:
            raise ValueError("a documented discrepancy needs a note saying which limit of the theory it shows")
        return self


class GalleryEntry(_Strict):
    """One thesis figure group: its configs, the thesis's claim, what bridgesim finds."""

    figure: str
    configs: tuple[str, ...]
    claim: str
    finding: Literal["reproduced", "reproduced_corrected", "not_reproducible", "published_form"]
    reason: str
    errata: tuple[str, ...] = ()


class Catalogue(_Strict):
    """The whole catalogue: cases, report sizes, thesis gallery."""

    cases: tuple[Case, ...]
    gallery: tuple[GalleryEntry, ...] = ()
    sizes: dict[str, tuple[str, ...]] = Field(default_factory=dict,
                                              description="report-size overrides per thesis config stem")

    @model_validator(mode="after")
    def _unique(self) -> "Catalogue":
        names = [c.name for c in self.cases]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise ValueError(f"duplicate case names: {sorted(dup)}")
        return self


class CatalogueError(ValueError):
    """The catalogue does not validate; the message names the key to fix."""


def load_catalogue(path: str | Path) -> Catalogue:
    """Read and validate ``verification/cases.yaml``.

    Raises
    ------
    CatalogueError
        Naming the offending key (``cases.3.tolerance.metric: ...``).
    """
    p = Path(path)
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise CatalogueError(f"{p}: cannot read the catalogue ({exc})") from None
    try:
        return Catalogue.model_validate(data)
    except ValidationError as exc:
        lines = [f"{p}: {'.'.join(str(x) for x in e['loc'])}: {e['msg']}" for e in exc.errors()]
        raise CatalogueError("\n".join(lines)) from None
