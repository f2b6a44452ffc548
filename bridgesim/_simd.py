"""Let numba's code generator use the full SIMD width of the host (512-bit vectors where there are any).

LLVM tunes AVX-512 hosts (Skylake-X and later) with ``prefer-256-bit``: loops
vectorise over 4 doubles although the registers hold 8.  The lane loops of the
ensemble engine are elementwise IEEE operations (no reductions, no fast-math,
no implicit contraction; FMA only where the source calls
:func:`bridgesim.fastmath.fma`), so the vector width changes the speed only, never a
bit of the result: measured on the project's AVX-512 Xeon, the Kasdin SRK4 kernel runs about 20 % faster with 512-bit vectors.

The setting is process-wide and must precede numba's first ``@njit`` decoration
(which creates the code generator), so :func:`prefer_full_width` is called at the
top of :mod:`bridgesim.fastmath` (which the model kernels import before they define
theirs) and of the package :mod:`bridgesim.solvers`.  A process that decorates some other numba function
first keeps LLVM's default: the same results, at the default speed.  It writes ``NUMBA_CPU_FEATURES`` (numba's own
knob, inherited by worker processes, so that every process keys its disk cache
on the same features) and numba's config; a value the user set is left alone.
"""

from __future__ import annotations

import os

_FLAG = "-prefer-256-bit"


def prefer_full_width() -> bool:
    """Drop LLVM's ``prefer-256-bit`` tuning for this process if numba has not compiled yet.

    Returns
    -------
    bool
        True if the host features (plus ``-prefer-256-bit``) are now numba's
        target features, False if the user set ``NUMBA_CPU_FEATURES`` or
        ``NUMBA_CPU_NAME`` or the code generator already exists.
    """
    if "NUMBA_CPU_FEATURES" in os.environ or "NUMBA_CPU_NAME" in os.environ:
        return os.environ.get("NUMBA_CPU_FEATURES", "").endswith(_FLAG)
    from numba.core import config
    from numba.core.registry import cpu_target

    # the first @njit decoration creates the target context and with it the code generator
    if "_toplevel_target_context" in vars(cpu_target):
        return config.CPU_FEATURES is not None and config.CPU_FEATURES.endswith(_FLAG)
    import llvmlite.binding as ll

    features = ll.get_host_cpu_features().flatten()
    if "+avx512f" not in features.split(","):
        return False
    value = f"{features},{_FLAG}"
    os.environ["NUMBA_CPU_FEATURES"] = value
    config.CPU_FEATURES = value
    return True
