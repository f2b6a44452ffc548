"""Limits of the work estimates (:mod:`bridgesim.experiments.work`): memory and time, and how to set them.

Memory: ``MEMORY_FRACTION`` (1/2) of the memory available now (``MemAvailable`` of ``/proc/meminfo``, within a
cgroup's ``memory.max``; else ``os.sysconf``).  Time: :data:`DEFAULT_MAX_TIME` (1 h of estimated compute).
``--max-memory`` / ``--max-time`` of ``bridgesim run``, ``validate`` and ``sweep`` set the variables
``BRIDGESIM_MAX_MEMORY`` / ``BRIDGESIM_MAX_TIME`` (which may also be set directly, and reach sweep workers).
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass

#: fraction of the available memory a run may plan to allocate by default
MEMORY_FRACTION = 0.5
#: default limit on the estimated compute time of one run [s]
DEFAULT_MAX_TIME = 3600.0
ENV_MEMORY = "BRIDGESIM_MAX_MEMORY"
ENV_TIME = "BRIDGESIM_MAX_TIME"

_UNITS = {"": 1, "b": 1, "k": 1e3, "kb": 1e3, "m": 1e6, "mb": 1e6, "g": 1e9, "gb": 1e9, "t": 1e12, "tb": 1e12,
          "kib": 2**10, "mib": 2**20, "gib": 2**30, "tib": 2**40}
_SECONDS = {"": 1, "s": 1, "m": 60, "min": 60, "h": 3600, "d": 86400}


def _parse(text: str, units: dict[str, float], what: str, example: str) -> float:
    m = re.fullmatch(r"\s*([0-9.]+(?:e[+-]?[0-9]+)?)\s*([a-z]*)\s*", str(text).lower())
    if not m or m.group(2) not in units:
        raise ValueError(f"{text!r} is not a {what}; give {example}")
    v = float(m.group(1)) * units[m.group(2)]
    if not 0 < v < math.inf:
        raise ValueError(f"{text!r} must be a positive {what}")
    return v


def parse_bytes(text: str) -> float:
    """A memory size: bytes (``4e9``) or with a unit (``4GiB``, ``500MB``, ``2G``) [B].

    Raises
    ------
    ValueError
        If the text is not a positive size.
    """
    return _parse(text, _UNITS, "memory size", "bytes or a unit, e.g. 4GiB, 500MB, 8e9")


def parse_seconds(text: str) -> float:
    """A duration: seconds (``3600``) or with a unit (``90s``, ``30m``, ``2h``, ``1d``) [s].

    Raises
    ------
    ValueError
        If the text is not a positive duration.
    """
    return _parse(text, _SECONDS, "duration", "seconds or a unit, e.g. 90s, 30m, 2h, 1d")


def available_memory() -> float:
    """Memory available to a new allocation now [B]: ``MemAvailable``, capped by the cgroup's ``memory.max``."""
    avail = math.inf
    try:
        with open("/proc/meminfo", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    avail = float(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    if not math.isfinite(avail):
        try:
            avail = float(os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
        except (OSError, ValueError, AttributeError):
            avail = 8.0 * 2**30
    try:
        with open("/sys/fs/cgroup/memory.max", encoding="ascii") as fh:
            cap = fh.read().strip()
        if cap != "max":
            with open("/sys/fs/cgroup/memory.current", encoding="ascii") as fh:
                avail = min(avail, float(cap) - float(fh.read().strip()))
    except (OSError, ValueError):
        pass
    return max(avail, 0.0)


@dataclass(frozen=True)
class Limits:
    """The limits a run's estimate is held to: memory [B] and time [s], each with where it came from."""

    memory: float
    time: float
    memory_source: str
    time_source: str


class LimitError(ValueError):
    """A limit variable that holds no valid size or duration; ``key`` is the variable's name."""

    def __init__(self, key: str, message: str):
        self.key = key
        super().__init__(message)


def limits() -> Limits:
    """The limits in force: the environment's, else 1/2 of the available memory and :data:`DEFAULT_MAX_TIME`.

    ``BRIDGESIM_MAX_MEMORY`` / ``BRIDGESIM_MAX_TIME`` are set by ``--max-memory`` / ``--max-time``.

    Raises
    ------
    LimitError
        If a variable holds no valid size or duration.
    """
    mem, tim = os.environ.get(ENV_MEMORY), os.environ.get(ENV_TIME)
    try:
        m, ms = (parse_bytes(mem), "--max-memory") if mem else (
            MEMORY_FRACTION * available_memory(), "half the available memory; --max-memory to change it")
    except ValueError as exc:
        raise LimitError(ENV_MEMORY, str(exc)) from None
    try:
        t, ts = (parse_seconds(tim), "--max-time") if tim else (DEFAULT_MAX_TIME, "the default; --max-time to change it")
    except ValueError as exc:
        raise LimitError(ENV_TIME, str(exc)) from None
    return Limits(m, t, ms, ts)


def freeze() -> None:
    """Put the limits in force into the environment, so that a sweep's workers hold each point to the same ones.

    The memory available changes while the workers run (they use it); a point checked at planning must not be
    refused in a worker because its siblings hold memory.  Variables already set are kept.
    """
    lim = limits()
    os.environ.setdefault(ENV_MEMORY, repr(float(lim.memory)))
    os.environ.setdefault(ENV_TIME, repr(float(lim.time)))
