"""Figures from stored runs only: this package never recomputes anything.

:func:`render` chooses the plotter of the runs' stored layout (root attribute
``layout``, or the registry row of (model, analysis) for older runs): one module
``bridgesim.plot.<layout>`` per layout of :mod:`bridgesim.analyses.layouts`.  It
overlays several runs of one layout: analytic results as lines, simulations as markers, as
in the thesis's figures.  Axis labels come from ``long_name`` and ``units``.
Matplotlib is imported here and nowhere else.
"""

from __future__ import annotations

import sys
import types
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from bridgesim.io.hdf5 import StoredRun


#: ``savefig`` options of the figure files ``bridgesim plot`` writes
SAVE_OPTIONS = {"dpi": 150, "bbox_inches": "tight"}


class PlotError(ValueError):
    """The runs cannot be drawn together; the message says what to pass instead."""


#: symbols written out in long_name (ASCII, as stored) and their math text on axes
_GREEK = (
    "alpha", "beta", "pi", "nu", "kappa", "rho", "epsilon", "gamma", "Gamma", "delta", "Delta", "eta",
    "theta", "Theta", "vartheta", "lambda", "Lambda", "mu", "xi", "sigma", "tau", "phi", "psi", "chi", "omega", "Omega", "zeta",
)


def math_text(text: str) -> str:
    r"""``text`` with the Greek symbols of stored long_names as matplotlib math text.

    ``theta(0)`` -> ``$\theta$(0)``, ``lambda/Gamma`` -> ``$\lambda/\Gamma$``, ``sigma_v`` -> ``$\sigma_{v}$``,
    ``dtheta/dtau`` -> ``$d\theta/d\tau$``; words that merely contain the letters are left alone.
    """
    import re

    names = "|".join(sorted(_GREEK, key=len, reverse=True))
    sym = rf"(?:d)?(?:{names})(?:_[A-Za-z0-9]+)?"
    pattern = re.compile(rf"(?<![A-Za-z$\\])({sym}(?:/{sym})*)(?![A-Za-z])")

    def one(m: "re.Match[str]") -> str:
        parts = []
        for tok in m.group(1).split("/"):
            d = "d" if tok.startswith("d") and tok[1:].split("_")[0] in _GREEK else ""
            core, _, sub = tok[len(d):].partition("_")
            parts.append(f"{d}\\{core}" + (f"_{{{sub}}}" if sub else ""))
        return "$" + "/".join(parts) + "$"

    return pattern.sub(one, text)


def label(v) -> str:
    """Axis label ``long_name [units]`` (units ``1`` shown as dimensionless), symbols as math text."""
    units = "-" if v.units in ("1", "") else v.units
    return f"{math_text(v.long_name)} [{units}]"


def legend(ax, **kwargs):
    """A legend that never covers data: the best place inside the axes, else outside on the right.

    Drawn once to measure it; it moves out of the axes if it would hide a line vertex (lines are
    sampled ten times per segment), a marker, an error bar or an image.

    Returns
    -------
    matplotlib.legend.Legend or None
        None when nothing in the axes has a label.
    """
    import numpy as np

    if not ax.get_legend_handles_labels()[1] and "handles" not in kwargs:
        return None
    leg = ax.legend(loc="best", **kwargs)
    fig = ax.figure
    fig.canvas.draw()
    box = leg.get_window_extent()

    def inside(xy: np.ndarray) -> bool:
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        return bool(np.any((xy[:, 0] >= box.x0) & (xy[:, 0] <= box.x1) & (xy[:, 1] >= box.y0) & (xy[:, 1] <= box.y1)))

    covers = bool(ax.images)
    for line in ax.get_lines():
        xy = np.asarray(line.get_xydata(), dtype=float)
        if covers or xy.size == 0:
            break
        if len(xy) > 1 and line.get_linestyle() not in ("None", "", " "):
            f = np.linspace(0.0, 1.0, 10, endpoint=False)
            xy = (xy[:-1, None, :] * (1 - f)[None, :, None] + xy[1:, None, :] * f[None, :, None]).reshape(-1, 2)
        covers = inside(line.get_transform().transform(xy))
    for coll in ax.collections:
        if covers:
            break
        off = np.asarray(coll.get_offsets(), dtype=float)
        if off.size and len(off) > 1:
            covers = inside(coll.get_offset_transform().transform(off))
        for seg in getattr(coll, "get_segments", lambda: [])():
            if covers:
                break
            covers = len(seg) > 0 and inside(coll.get_transform().transform(np.asarray(seg, dtype=float)))
    if covers:
        leg.remove()
        leg = ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, **kwargs)
    return leg


def run_label(run: "StoredRun") -> str:
    """Short legend label of a run: its name and the swept/override-relevant bits."""
    name = run.attrs.get("name", run.path.parent.name)
    return f"{name} ({run.path.parent.name})"


def track_branches(amp, flags, jump: float = 0.15):
    """Reorder roots sorted by value into continuous curves, so that a line never jumps across a fold.

    Parameters
    ----------
    amp : ndarray, shape (n, k)
        Roots at each of n abscissae (NaN where absent), in any order.
    flags : ndarray, shape (n, k)
        Per-root stability flags, permuted along.
    jump : float
        Largest step (relative to the data range) that still continues a curve.

    Returns
    -------
    (ndarray, ndarray), shape (n, m)
        Curves and their flags; each column is NaN outside its own stretch.
    """
    import numpy as np

    amp = np.asarray(amp, dtype=float)
    flags = np.asarray(flags)
    n = amp.shape[0]
    finite = amp[np.isfinite(amp)]
    scale = jump * (float(finite.max() - finite.min()) if finite.size > 1 else 1.0) or jump
    curves: list[np.ndarray] = []
    cflags: list[np.ndarray] = []
    for i in range(n):
        idx = [j for j in range(amp.shape[1]) if np.isfinite(amp[i, j])]
        alive = [c for c in range(len(curves)) if i > 0 and np.isfinite(curves[c][i - 1])]
        pairs = sorted((abs(amp[i, j] - curves[c][i - 1]), j, c) for j in idx for c in alive)
        used_j: set[int] = set()
        used_c: set[int] = set()
        for dist, j, c in pairs:
            if dist <= scale and j not in used_j and c not in used_c:
                curves[c][i], cflags[c][i] = amp[i, j], flags[i, j]
                used_j.add(j)
                used_c.add(c)
        for j in idx:
            if j not in used_j:
                curves.append(np.full(n, np.nan))
                cflags.append(np.full(n, -1, dtype=flags.dtype))
                curves[-1][i], cflags[-1][i] = amp[i, j], flags[i, j]
    if not curves:
        return amp, flags
    return np.column_stack(curves), np.column_stack(cflags)


def layout_of(run: "StoredRun") -> str:
    """The stored layout of a run: its root attribute ``layout``, else the registry row of (model, analysis).

    Sweeps are ``"sweep"``; runs whose (model, analysis) the registry does not know are
    ``"analysis:<kind>"`` (drawn by the generic plotter).
    """
    if run.attrs.get("kind") == "sweep":
        return "sweep"
    if run.attrs.get("layout"):
        return str(run.attrs["layout"])
    from bridgesim import registry

    model, analysis = str(run.attrs.get("model", "")), str(run.attrs.get("analysis", "?"))
    try:
        return registry.row(model, analysis).layout
    except registry.RegistryError:
        return f"analysis:{analysis}"


def plotter(layout: str) -> Callable:
    """The ``draw(plt, runs) -> Figure`` function of a stored layout: ``bridgesim.plot.<layout>.draw``.

    Sweeps use :func:`bridgesim.plot.generic.draw_sweep`; layouts without a module (and
    unknown analyses) fall back to :func:`bridgesim.plot.generic.draw`.
    """
    import importlib

    from bridgesim.plot import generic

    if layout == "sweep":
        return generic.draw_sweep
    if layout.isidentifier():
        try:
            return importlib.import_module(f"bridgesim.plot.{layout}").draw
        except ModuleNotFoundError as exc:
            if exc.name != f"bridgesim.plot.{layout}":
                raise
    return generic.draw


def formats() -> list[str]:
    """File extensions a figure can be written as (``png``, ``pdf``, ``svg``, ...)."""
    from matplotlib.backend_bases import FigureCanvasBase

    return sorted(FigureCanvasBase.get_supported_filetypes())


def check_output(output: str | Path) -> None:
    """Refuse a figure path that cannot be written, before anything is drawn.

    Raises
    ------
    PlotError
        An unknown extension (listing the valid ones), a directory, or a parent
        that is not a folder.
    """
    out = Path(output)
    ext = out.suffix.lower().lstrip(".")
    if out.is_dir():
        raise PlotError(f"{out}: is a directory; give a file name such as {out / 'figure.png'}")
    if out.exists() and not out.is_file() and not ext:
        return  # a device or pipe: written as PNG
    if not ext or ext not in formats():
        raise PlotError(f"{out}: unknown figure format {out.suffix or '(none)'!r}; "
                        f"use one of: {', '.join('.' + f for f in formats())}")
    parent = out.parent
    if parent.exists() and not parent.is_dir():
        raise PlotError(f"{out}: {parent} is not a directory")


class _IntoAxes:
    """A stand-in for ``matplotlib.pyplot`` that makes a plotter draw into one existing Axes.

    A one-panel layout draws into ``ax``; a layout of several panels fills the area of
    ``ax`` (its subplot spec) with them.  Everything but ``subplots`` and ``figure`` is
    pyplot's own.
    """

    def __init__(self, plt, ax):
        self._plt, self._ax = plt, ax

    def __getattr__(self, name: str):
        return getattr(self._plt, name)

    def subplots(self, nrows: int = 1, ncols: int = 1, *, sharex=False, sharey=False, squeeze: bool = True,
                 subplot_kw: dict | None = None, gridspec_kw: dict | None = None, **fig_kw):
        """``pyplot.subplots`` inside the target Axes (``figsize`` and other figure options are ignored).

        Returns
        -------
        (Figure, Axes or ndarray of Axes)
            The target's figure and the panels, squeezed as pyplot does.
        """
        import numpy as np

        fig = self._ax.figure
        axes = np.empty((nrows, ncols), dtype=object)
        if nrows == ncols == 1:
            axes[0, 0] = self._ax
        else:
            spec = self._ax.get_subplotspec()
            if spec is None:
                raise PlotError("this layout draws several panels: give an ax made by subplots or add_subplot, "
                                "or call without ax")
            grid = spec.subgridspec(nrows, ncols, **(gridspec_kw or {}))
            self._ax.remove()
            for i in range(nrows):
                for j in range(ncols):
                    kw = dict(subplot_kw or {})
                    for name, share in (("sharex", sharex), ("sharey", sharey)):
                        first = {True: (0, 0), "all": (0, 0), "col": (0, j), "row": (i, 0)}.get(share)
                        if first is not None and first != (i, j):
                            kw[name] = axes[first]
                    axes[i, j] = fig.add_subplot(grid[i, j], **kw)
        if squeeze:
            return fig, axes[0, 0] if axes.size == 1 else axes.squeeze()
        return fig, axes

    def figure(self, *args, **kwargs):
        """Refused: a layout that builds its own figure (the 3-D joint PDF) cannot draw into one Axes.

        Raises
        ------
        PlotError
            Always.
        """
        raise PlotError("this layout builds its own figure (it has a 3-D panel); call without ax")


def figure(runs: Sequence["StoredRun"], *, title: str | None = None, ax=None):
    """The figure of ``runs`` drawn by their layout's plotter, not written anywhere.

    Shared by :func:`render` (``bridgesim plot``) and :func:`bridgesim.plot` (the Python API):
    the same plotter draws the same figure.  Pyplot makes the figure, in the current backend.

    Parameters
    ----------
    runs : sequence of StoredRun
        Runs of one layout, overlaid.
    title : str, optional
        Figure title.
    ax : matplotlib.axes.Axes, optional
        Draw into this Axes (a layout of several panels fills its area) instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    PlotError
        If the runs are of different layouts (they cannot share axes), or lack a variable their plot needs.
    """
    import matplotlib.pyplot as plt

    # runs of one layout share axes (e.g. mean_square with monte_carlo, moments with traffic_monte_carlo)
    layouts = {layout_of(r) for r in runs}
    if len(layouts) != 1:
        raise PlotError(f"cannot overlay runs of different result layouts {sorted(layouts)}; plot them separately")
    layout = layouts.pop()
    before = set(plt.get_fignums())
    try:
        fig = plotter(layout)(plt if ax is None else _IntoAxes(plt, ax), list(runs))
    except KeyError as exc:  # a run written without a variable its plot reads
        for num in set(plt.get_fignums()) - before:
            plt.close(num)
        paths = ", ".join(str(r.path) for r in runs)
        raise PlotError(f"{paths}: the stored run has no variable {exc.args[0]!r}, which the {layout} plot needs; "
                        "recompute it with this version of bridgesim (run --force)") from None
    if title:
        fig.suptitle(title)
    return fig


def render(runs: Sequence["StoredRun"], output: str | Path, *, title: str | None = None) -> Path:
    """Draw ``runs`` into ``output`` and return its path.

    The figure is drawn in memory (:func:`figure`) and written through a temporary file renamed into
    place; an existing non-regular ``output`` (a device such as ``/dev/null``) is
    written directly and never replaced.

    Raises
    ------
    PlotError
        If the runs are of different layouts (they cannot share axes), lack a
        variable their plot needs, or the output cannot be written (naming the
        path and the cause).
    """
    import io
    import os

    check_output(output)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = figure(runs, title=title)
    out = Path(output)
    buf = io.BytesIO()
    try:
        fig.savefig(buf, **SAVE_OPTIONS, format=out.suffix.lower().lstrip(".") or "png")
    finally:
        plt.close(fig)
    try:
        if out.exists() and not out.is_file():  # a device or a pipe: write into it, never replace it
            with open(out, "wb") as fh:
                fh.write(buf.getbuffer())
            return out
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(f".{out.name}.partial{os.getpid()}")
        try:
            with open(tmp, "wb") as fh:
                fh.write(buf.getbuffer())
            tmp.replace(out)
        finally:
            tmp.unlink(missing_ok=True)
    except OSError as exc:
        raise PlotError(f"{out}: cannot write the figure: {exc.strerror or exc}") from None
    return out


class _CallableModule(types.ModuleType):
    """The package ``bridgesim.plot``, callable as ``bridgesim.plot(ds_or_path, ax=None)`` (:func:`bridgesim.api.plot`).

    ``bridgesim.plot`` is both this package (``bridgesim.plot.render``, the plotters) and the
    API's function: importing the package makes it an attribute of ``bridgesim``, so the
    package itself answers the call.
    """

    def __call__(self, ds_or_path, ax=None, *, title: str | None = None):
        """Draw a run as ``bridgesim plot`` does and return the figure: see :func:`bridgesim.api.plot`."""
        from bridgesim.api import plot

        return plot(ds_or_path, ax=ax, title=title)


sys.modules[__name__].__class__ = _CallableModule
