"""bridgesim: dynamics of bridges under service loads.

The Python API (:mod:`bridgesim.api`), loaded on first use so that ``import bridgesim``
imports neither numba, scipy nor matplotlib:

* :func:`run` (a run as ``bridgesim run`` makes it, returned as an ``xarray.Dataset``),
  :func:`sweep`, :func:`validate`, :func:`open_run`, :func:`plot` (a ``matplotlib`` figure);
* :class:`ConfigError` (bad input, ``.problems`` as ``(dotted key, message)`` pairs) and
  :class:`RunError` (a failed run, ``.log``).

``bridgesim.plot`` and ``bridgesim.sweep`` are also the packages of the plotters and of the
sweep machinery; calling them calls :func:`bridgesim.api.plot` and :func:`bridgesim.api.sweep`.
"""

__version__ = "0.1.0"

#: names of the Python API, resolved lazily by :func:`__getattr__`
_API = ("run", "sweep", "validate", "open_run", "plot", "ConfigError", "RunError")
#: names that are also submodules: the module itself is returned (calling it calls the API function)
_MODULES = ("plot", "sweep")

__all__ = ["__version__", *_API]


def __getattr__(name: str):
    """The API's names, imported on first use (PEP 562).

    Raises
    ------
    AttributeError
        For any other name.
    """
    import importlib

    if name in _MODULES:
        return importlib.import_module(f"bridgesim.{name}")
    if name in _API:
        value = getattr(importlib.import_module("bridgesim.api"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'bridgesim' has no attribute {name!r}")


def __dir__() -> list[str]:
    """The module's names with the lazily loaded API."""
    return sorted({*globals(), *_API})
