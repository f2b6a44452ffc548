"""Progress display of runs and sweeps: rich on a terminal, an HTML bar in Jupyter, nothing otherwise.

Every display is a context manager yielding the callback the analyses call,
``update(done, total, what)`` (:data:`bridgesim.experiments.Progress`).  Nothing
heavy is imported here: rich and IPython load only when a bar is shown.
"""

from __future__ import annotations

import contextlib
import html
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager as ContextManager
from typing import Any

Update = Callable[[int, int, str], None]


def _silent(done: int, total: int, what: str) -> None:
    """The callback that shows nothing."""


def none() -> ContextManager[Update]:
    """No progress display: the callback does nothing."""
    return contextlib.nullcontext(_silent)


def terminal() -> ContextManager[Update]:
    """A rich progress bar on stderr when it is a terminal, nothing otherwise (CI logs stay clean).

    The bar is transient: it disappears when the block ends.
    """
    if not sys.stderr.isatty():
        return none()

    @contextlib.contextmanager
    def bar() -> Iterator[Update]:
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

        with Progress(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                      TimeElapsedColumn(), TimeRemainingColumn(), transient=True) as prog:
            task = prog.add_task("running", total=None)

            def update(done: int, total: int, what: str) -> None:
                prog.update(task, completed=done, total=total, description=what)

            yield update

    return bar()


def in_notebook() -> bool:
    """True inside a Jupyter kernel (an IPython shell with a kernel); IPython is never imported here."""
    ipython = sys.modules.get("IPython")
    get = getattr(ipython, "get_ipython", None)
    shell = get() if callable(get) else None
    return shell is not None and getattr(shell, "kernel", None) is not None


def _bar_html(done: int, total: int, what: str, elapsed: float) -> str:
    """The notebook bar: an HTML ``<progress>`` element and ``what done/total elapsed``."""
    value = f' value="{done}" max="{total}"' if total > 0 else ""
    count = f"{done}/{total}" if total > 0 else f"{done}"
    return (f'<div style="font-family: monospace"><progress{value} style="width: 20em"></progress> '
            f"{html.escape(what)} {count} ({elapsed:.1f} s)</div>")


@contextlib.contextmanager
def notebook(display: Callable[..., Any] | None = None, html_class: Callable[[str], Any] | None = None,
             every: float = 0.2) -> Iterator[Update]:
    """A progress bar for Jupyter: one HTML output updated in place (no widget library needed).

    Parameters
    ----------
    display, html_class : callable, optional
        ``IPython.display.display`` and ``IPython.display.HTML`` (the defaults); tests pass stand-ins.
    every : float
        Smallest interval between two redraws, in s (the last state is always drawn).
    """
    if display is None or html_class is None:
        from IPython import display as ipython_display

        display = display or ipython_display.display
        html_class = html_class or ipython_display.HTML
    t0 = time.monotonic()
    state = {"done": 0, "total": 0, "what": "starting", "drawn": 0.0}
    handle = display(html_class(_bar_html(0, 0, "starting", 0.0)), display_id=True)

    def draw() -> None:
        now = time.monotonic()
        state["drawn"] = now
        if handle is not None:
            handle.update(html_class(_bar_html(state["done"], state["total"], state["what"], now - t0)))

    def update(done: int, total: int, what: str) -> None:
        state.update(done=done, total=total, what=what)
        if time.monotonic() - state["drawn"] >= every or (total > 0 and done >= total):
            draw()

    try:
        yield update
    finally:
        draw()


def choose(progress: bool | Callable[[], ContextManager[Update]] = True) -> ContextManager[Update]:
    """The display for ``progress``: :func:`notebook` in Jupyter, else :func:`terminal`; :func:`none` for False.

    Parameters
    ----------
    progress : bool or callable
        True (choose by where the code runs), False (nothing), or a factory of a
        context manager yielding an ``update(done, total, what)`` callback.
    """
    if callable(progress) and not isinstance(progress, bool):
        return progress()
    if not progress:
        return none()
    if in_notebook():
        return notebook()
    return terminal()
