"""The one reader of numeric CSV inputs (train axle lists, road profiles, and later WIM records, measured records, mode shapes).

An input declares its columns once, as a :class:`TableSpec` of :class:`Column` (name, units, order, bounds),
and :func:`read_table` reads a file against it or refuses it with a :class:`TableError` whose message is one
line naming the file, the row and the column, and which carries the dotted config key the file came from
(``load.csv``, ``load.roughness.path``), so that the caller can report it as that key's problem.

The rules, in the order they are checked:

* the file exists, is a regular file and is at most ``max_bytes`` (default 50 MB) long;
* it is UTF-8 (strict; a leading byte-order mark is allowed);
* lines that are blank or start with ``#`` are skipped (comments);
* the first remaining line is a header when its first cell is not a number (the header is optional unless
  ``header="required"``); a header names every declared column, in order, by its name and units, written
  ``x_m``, ``x [m]``, ``x (m)``, ``x/m`` or just ``x`` (case and spaces do not matter; a column may declare
  aliases): ``P_kN`` where ``P_N`` is declared is refused rather than read as newtons;
* every data row holds the declared columns, no more (a further column would be data the run ignores:
  refused, unless the input declares ``extra_columns``), and each of their cells is a finite number read by
  :func:`float` (``nan``, ``inf`` and text are refused);
* each column's bounds (``minimum``, ``maximum``) and order (``increasing``: strictly, ``non-decreasing``);
* at least ``min_rows`` and at most ``max_rows`` data rows (default 100 000); reading stops at the first
  row past the limit, so that a file of a million rows is refused in the time it takes to count them.

Rows are counted as lines of the file (1-based, comments and the header included), as an editor shows them.
"""

from __future__ import annotations

import csv
import hashlib
import io
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
from numpy.typing import NDArray

__all__ = ["MAX_BYTES", "MAX_ROWS", "Column", "TableSpec", "Table", "TableError", "read_table"]

#: default largest file [bytes] (50 MB)
MAX_BYTES = 50_000_000
#: default largest number of data rows
MAX_ROWS = 100_000


class TableError(ValueError):
    """A CSV input that cannot be used.

    Attributes
    ----------
    key : str
        Dotted config key that named the file (e.g. ``load.csv``).
    path : str
        The file.
    detail : str
        One line naming the file, and where known the row and the column, with what is wrong and the fix.
    """

    def __init__(self, key: str, path: str | Path, detail: str):
        self.key = key
        self.path = str(path)
        self.detail = detail
        super().__init__(detail)


@dataclass(frozen=True)
class Column:
    """One declared column.

    Attributes
    ----------
    name : str
        Symbol, e.g. ``"x"``.
    units : str
        UDUNITS units, e.g. ``"m"``, ``"N"`` (``"1"`` for a dimensionless column: the header is then the bare name).
    long_name : str
        What the column holds, for messages.
    order : {None, "increasing", "non-decreasing"}
        Required order down the rows.
    minimum, maximum : float or None
        Inclusive bounds.
    aliases : tuple of str
        Other accepted header names (without units), e.g. ``("r",)`` for a profile height ``z``.
    """

    name: str
    units: str
    long_name: str = ""
    order: Literal["increasing", "non-decreasing"] | None = None
    minimum: float | None = None
    maximum: float | None = None
    aliases: tuple[str, ...] = ()

    @property
    def header(self) -> str:
        """The canonical header cell, ``name_units`` (``name`` when dimensionless)."""
        return self.name if self.units == "1" else f"{self.name}_{self.units}"

    def accepts(self, cell: str) -> bool:
        """Whether a header cell names this column with its units (or without units)."""
        c = re.sub(r"\s+", "", cell).lower()
        unit = re.escape(self.units.lower())
        for n in (self.name, *self.aliases):
            if re.fullmatch(rf"{re.escape(n.lower())}(?:_{unit}|\[{unit}\]|\({unit}\)|/{unit})?", c):
                return True
        return False


@dataclass(frozen=True)
class TableSpec:
    """The columns and limits of one kind of CSV input.

    Attributes
    ----------
    what : str
        What the file is, for messages (e.g. ``"train axle list"``).
    columns : tuple of Column
    min_rows, max_rows : int
        Bounds on the number of data rows.
    max_bytes : int
        Largest file [bytes].
    header : {"optional", "required"}
    extra_columns : bool
        Whether rows may hold columns beyond the declared ones (ignored); False refuses them.
    """

    what: str
    columns: tuple[Column, ...]
    min_rows: int = 1
    max_rows: int = MAX_ROWS
    max_bytes: int = MAX_BYTES
    header: Literal["optional", "required"] = "optional"
    extra_columns: bool = False

    @property
    def header_line(self) -> str:
        """The canonical header, e.g. ``x_m,P_N``."""
        return ",".join(c.header for c in self.columns)


@dataclass(frozen=True)
class Table:
    """A CSV input as read.

    Attributes
    ----------
    path : str
    columns : dict of str to ndarray, shape (n_rows,)
        Keyed by column name, in the file's order.
    rows : ndarray of int, shape (n_rows,)
        The file line of each data row (1-based).
    sha256 : str
        SHA-256 of the file's bytes (provenance: the run's config names the file, not its content).
    """

    path: str
    columns: dict[str, NDArray[np.float64]] = field(default_factory=dict)
    rows: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    sha256: str = ""

    def __getitem__(self, name: str) -> NDArray[np.float64]:
        """The values of column ``name``."""
        return self.columns[name]

    def __len__(self) -> int:
        """Number of data rows."""
        return int(self.rows.size)


def _is_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def read_table(path: str | Path, spec: TableSpec, key: str) -> Table:
    """Read ``path`` against ``spec`` (module docstring for the rules).

    Parameters
    ----------
    path
        The CSV file.
    spec
        Its declared columns and limits.
    key
        Dotted config key that named the file; carried by the error.

    Returns
    -------
    Table

    Raises
    ------
    TableError
        At the first broken rule, naming the file, the row and the column.
    """
    p = Path(path)
    cols = spec.columns
    expect = f"columns {spec.header_line}"

    def fail(msg: str, row: int | None = None, col: int | None = None) -> TableError:
        where = str(p)
        if row is not None:
            where += f", row {row}"
        if col is not None:
            where += f", column {col + 1} ({cols[col].header})" if col < len(cols) else f", column {col + 1}"
        return TableError(key, p, f"{where}: {msg}")

    try:
        size = p.stat().st_size
    except OSError as exc:
        raise fail(f"cannot be read ({exc.strerror or exc}); give a {spec.what} CSV with {expect}") from None
    if not p.is_file():
        raise fail(f"is not a file; give a {spec.what} CSV with {expect}")
    if size > spec.max_bytes:
        raise fail(f"is {size / 1e6:.1f} MB, above the {spec.max_bytes / 1e6:g} MB limit of a {spec.what} file")
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise fail(f"cannot be read ({exc.strerror or exc})") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        row = raw.count(b"\n", 0, exc.start) + 1
        raise fail(f"is not UTF-8 text (byte 0x{raw[exc.start]:02x}); save it as UTF-8 CSV with {expect}",
                   row) from None
    reader = csv.reader(io.StringIO(text, newline=""))
    data: list[list[float]] = []
    lines: list[int] = []
    header_seen = False
    prev: list[float | None] = [None] * len(cols)
    try:
        for cells in reader:
            row = reader.line_num
            if not cells or not "".join(cells).strip() or cells[0].lstrip().startswith("#"):
                continue
            cells = [c.strip() for c in cells]
            if not data and not header_seen and not _is_number(cells[0]):
                header_seen = True
                for j, col in enumerate(cols):
                    if j >= len(cells) or not col.accepts(cells[j]):
                        got = repr(cells[j]) if j < len(cells) else "nothing"
                        raise fail(f"the header names {got} where {col.header} ({col.long_name or col.name} in "
                                   f"{col.units}) is expected; the header is {spec.header_line}", row, j)
                continue
            if not data and not header_seen and spec.header == "required":
                raise fail(f"the first line must be the header {spec.header_line}", row)
            if len(data) >= spec.max_rows:
                raise fail(f"has more than {spec.max_rows} data rows, the limit of a {spec.what} file; "
                           "thin or cut the file", row)
            if len(cells) < len(cols) or (len(cells) > len(cols) and not spec.extra_columns):
                raise fail(f"has {len(cells)} column(s), expected {len(cols)} ({spec.header_line})"
                           + ("; a column this input does not read is refused, not ignored" if len(cells) > len(cols)
                              else ""), row)
            vals: list[float] = []
            for j, col in enumerate(cols):
                try:
                    v = float(cells[j])
                except ValueError:
                    raise fail(f"{cells[j]!r} is not a number", row, j) from None
                if not math.isfinite(v):
                    raise fail(f"{cells[j]} is not a finite number", row, j)
                if col.minimum is not None and v < col.minimum:
                    raise fail(f"{v:g} is below the minimum {col.minimum:g} {col.units} of {col.long_name or col.name}",
                               row, j)
                if col.maximum is not None and v > col.maximum:
                    raise fail(f"{v:g} is above the maximum {col.maximum:g} {col.units} of {col.long_name or col.name}",
                               row, j)
                last = prev[j]
                if last is not None and (col.order == "increasing" and v <= last
                                         or col.order == "non-decreasing" and v < last):
                    word = "increase strictly" if col.order == "increasing" else "not decrease"
                    raise fail(f"{v:g} follows {last:g}: {col.name} must {word} down the file (sort it)", row, j)
                prev[j] = v
                vals.append(v)
            data.append(vals)
            lines.append(row)
    except csv.Error as exc:
        raise fail(f"is not valid CSV ({exc})", reader.line_num) from None
    if len(data) < spec.min_rows:
        what = "no data rows" if not data else f"{len(data)} data row(s)"
        raise fail(f"has {what}; a {spec.what} needs at least {spec.min_rows} rows of {expect}")
    arr = np.asarray(data, dtype=float).reshape(len(data), len(cols))
    return Table(str(p), {c.name: np.ascontiguousarray(arr[:, j]) for j, c in enumerate(cols)},
                 np.asarray(lines, dtype=np.int64), hashlib.sha256(raw).hexdigest())
