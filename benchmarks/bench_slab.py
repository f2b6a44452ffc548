"""Benchmark: the slab's traffic Monte Carlo, compiled kernel against the numpy path it replaced (issue 25, item 3).

The case of the issue's table: ``configs/slab.yaml`` (Table IV plate, two opposite lanes, lambda = 0.15,
u_0 = 0.5, sigma_v = 0.3, lognormal weights) with 6 modes (n = 1..2, m = 1..3), ``analysis.kind:
traffic_monte_carlo``, 400 realisations to t = 30 at the default step h = 1e-3 (30 000 steps, about 9 vehicles
per realisation), after_exit "free" (formula exact).  In the same process, interleaved: the numpy path
(``tests/oracles.py::slab_traffic_samples``, every vehicle stepped at once, one core, batches of the old 2e8-byte
budget) and ``pooled_monte_carlo`` (the numba kernel, parallel over realisations).  Prints the CPU model and its
vector features, each wall time (median of the repeats), the ratio and the largest difference of the means
(round-off: the kernel draws the same numbers).  Then one whole ``bridgesim run`` of the case.

Run as ``python benchmarks/bench_slab.py`` (about 2 to 4 minutes: the numpy path takes 40 to 100 s per repeat);
``BENCH_SLAB_REPEATS`` sets the number of interleaved pairs (default 2).
"""

from __future__ import annotations

import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tests"))

from oracles import slab_traffic_samples  # noqa: E402

from bridgesim.analyses.slab.traffic_monte_carlo import pooled_monte_carlo  # noqa: E402
from bridgesim.config import load  # noqa: E402
from bridgesim.experiments.slab import _entropy, resolve  # noqa: E402

CONFIG = os.path.join(ROOT, "configs", "slab.yaml")
REALISATIONS = 400
SETS = ["model.modes={n: 2, m: 3}",
        "analysis={kind: traffic_monte_carlo, formula: exact, time: {start: 0.0, stop: 30.0, num: 301}, "
        f"realisations: {REALISATIONS}}}"]
STEP = 1e-3  # the analysis default
REPEATS = int(os.environ.get("BENCH_SLAB_REPEATS", "2"))
VECTOR_FLAGS = ("sse4_2", "avx", "avx2", "fma", "avx512f", "avx512dq", "avx512vl")


def machine() -> str:
    """CPU model, its vector features (from /proc/cpuinfo) and numba's code-generation target."""
    import llvmlite.binding as ll
    import numba

    cpu, flags = platform.processor() or "unknown", set()
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name") and cpu in ("unknown", platform.processor()):
                    cpu = line.split(":", 1)[1].strip()
                elif line.startswith("flags"):
                    flags = set(line.split(":", 1)[1].split())
                    break
    except OSError:
        pass
    vec = " ".join(f for f in VECTOR_FLAGS if f in flags) or "unknown"
    target = os.environ.get("NUMBA_CPU_NAME") or ll.get_host_cpu_name()
    return (f"{cpu}, {os.cpu_count()} logical cores; vector features: {vec}; numba {numba.__version__} targets {target} "
            f"with {numba.get_num_threads()} threads")


def main() -> None:
    exp = load(CONFIG, SETS)
    s = resolve(exp)
    a = exp.analysis
    t = a.time.values()
    pt = (a.point.x, a.point.y)
    seed = _entropy(exp)
    after = "free"
    lanes = s.lanes
    n_steps = int(np.ceil(t.max() / STEP))
    per_real = sum(ln.arrival_rate for ln in lanes) * float(t.max())
    old_chunk = int(max(1, min(256, 2.0e8 / (16.0 * per_real * (n_steps + 1)))))
    print(f"machine: {machine()}")
    print(f"case: configs/slab.yaml, {len(lanes)} lanes, {s.plate.mode_array.shape[0]} modes, {REALISATIONS} realisations "
          f"to t = {t.max():g}, h = {STEP:g} ({n_steps} steps), ~{per_real:.1f} vehicles per realisation, "
          f"after_exit {after}")
    t0 = time.perf_counter()
    pooled_monte_carlo(s.plate, lanes, pt, t[:11], realisations=2, seed=seed, step=STEP, after_exit=after)
    print(f"first kernel call in this process (compile or cache load + a tiny run): {time.perf_counter() - t0:.2f} s")
    olds, news, cpus = [], [], []
    for rep in range(REPEATS):
        t0 = time.perf_counter()
        old = slab_traffic_samples(s.plate, lanes, pt, t, realisations=REALISATIONS, seed=seed, step=STEP,
                                   after_exit=after, chunk=old_chunk)
        olds.append(time.perf_counter() - t0)
        t0, c0 = time.perf_counter(), time.process_time()
        new = pooled_monte_carlo(s.plate, lanes, pt, t, realisations=REALISATIONS, seed=seed, step=STEP, after_exit=after)
        news.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
        print(f"  pair {rep + 1}: numpy {olds[-1]:.2f} s, kernel {news[-1]:.3f} s ({cpus[-1]:.3f} CPU-s over its threads), "
              f"ratio {olds[-1] / news[-1]:.0f}x  (load average {os.getloadavg()[0]:.2f})")
    mean_old = old.mean(axis=0)
    rel = np.abs(new.mean - mean_old).max() / np.abs(mean_old).max()
    t_old, t_new = statistics.median(olds), statistics.median(news)
    print(f"numpy path (one core): {t_old:.2f} s; numba kernel: {t_new:.3f} s; ratio {t_old / t_new:.0f}x (target >= 20x); "
          f"medians of {REPEATS} interleaved pairs")
    print(f"largest difference of the means, relative to max |E[w]|: {rel:.1e} (same random numbers: round-off)")
    _whole_run()


def _whole_run() -> None:
    """Time ``bridgesim run`` of the case as a user waits for it, beside the run's own compute time."""
    with tempfile.TemporaryDirectory() as tmp:
        args = [sys.executable, "-m", "bridgesim", "run", CONFIG, "--out", tmp]
        for s in SETS:
            args += ["--set", s]
        t0 = time.perf_counter()
        r = subprocess.run(args, capture_output=True, text=True)
        wall = time.perf_counter() - t0
    m = re.search(r"done in ([0-9.]+) s", r.stderr)
    inner = f"{float(m.group(1)):.2f} s in-process" if m else "in-process time not reported"
    status = "ok" if r.returncode == 0 else f"failed ({r.returncode}): {r.stderr[-300:]}"
    print(f"bridgesim run configs/slab.yaml (the case, whole process): {wall:.2f} s; {inner}  {status}")


if __name__ == "__main__":
    main()
