"""Benchmark: the table of issue 14, each line as a user meets it and beside its in-process computation.

Every line times the whole process (``bridgesim run`` / ``sweep`` as a subprocess, numba's
disk cache warm, as on any second run) beside the in-process time of the same computation,
and every ratio's baseline is measured in this same run:

1. fractional Duffing (``pasternak`` ``time_history``), 1e6 steps, full memory;
2. SRK4 ``monte_carlo`` of the girder with bounded noise, 4e4 paths x 2.5e4 steps (1e9 path-steps):
   the whole process, the analysis in-process, the engine alone on the same system, and a
   vectorised numpy SRK4 (baseline of the engine's speed-up);
3. 400 x 400 basin of the cable-stayed deck, 1e4 RK4 steps, parameters where most paths stay
   bounded: whole process without and with the uncertainty test (``analysis.perturbation``),
   the engine alone, and a vectorised numpy RK4 (baseline);
4. a sweep of 8 equal SRK4 points with ``--workers 1`` (baseline) and ``--workers 2``, once with
   numba's default threads and with ``NUMBA_NUM_THREADS=1`` (three interleaved pairs, the median), then
   with points 3x longer; a sweep of 8 tiny points measures the fixed cost C (start-up, validation,
   the first point's numba initialisation, combining) and with it the best ratio 2 workers can reach;
5. ``bridgesim run`` on a complete run and ``bridgesim --help``, beside ``python -c pass``.

Targets (issue 14): engine >= 1.5e8 path-steps/s; monte_carlo within 10 % of the engine;
bounded basin <= 8 s whole process, the uncertainty test adding <= 25 %; ``--workers 2`` never
slower, and <= 0.55x with single-threaded points; reuse <= 0.3 s; ``--help`` < 0.2 s.

Run as ``python benchmarks/bench_issue14.py`` (a few minutes on 2 idle cores); ``--quick``
shrinks every size by about 10x to check the script itself (its figures are then not the table's).
"""

from __future__ import annotations

import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

QUICK = "--quick" in sys.argv
BIN = Path(sys.executable).with_name("bridgesim")
CMD = [str(BIN)] if BIN.exists() else [sys.executable, "-m", "bridgesim"]

# sizes of the table (QUICK: about 10x smaller)
FRAC_STEPS = 100_000 if QUICK else 1_000_000
MC_PATHS, MC_STEPS = (8_000, 12_500) if QUICK else (40_000, 25_000)
BASIN_N, BASIN_STEPS = (128, 10_000) if QUICK else (400, 10_000)
SWEEP_PATHS, SWEEP_STEPS = (2_000, 5_000) if QUICK else (8_000, 12_500)


def machine() -> str:
    cpu = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import numba

    return (f"{platform.node()}: {cpu}, {os.cpu_count()} logical cores, python {platform.python_version()}, "
            f"numpy {np.__version__}, numba {numba.__version__} ({numba.get_num_threads()} threads)")


def load() -> str:
    return "load average " + " ".join(f"{x:.2f}" for x in os.getloadavg())


def whole(args: list[str], env: dict | None = None) -> float:
    """Wall time of one ``bridgesim`` subprocess (it must succeed)."""
    t = time.perf_counter()
    r = subprocess.run([*CMD, *args], capture_output=True, text=True, env=env)
    dt = time.perf_counter() - t
    if r.returncode != 0:
        raise RuntimeError(f"bridgesim {' '.join(args)} failed:\n{r.stderr}")
    return dt


def median_whole(args: list[str], n: int = 5) -> float:
    whole(args)  # page cache
    return statistics.median(whole(args) for _ in range(n))


def write(tmp: Path, name: str, cfg: dict) -> Path:
    p = tmp / f"{name}.yaml"
    p.write_text(yaml.safe_dump({"name": name, "seed": 14, **cfg, "output": {"dir": str(tmp / "runs")}}, sort_keys=False))
    return p


def timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def experiment(path: Path):
    from bridgesim.config import load as load_cfg

    return load_cfg(path, None)


def run_in_process(path: Path) -> float:
    from bridgesim.experiments import run_analysis

    exp = experiment(path)
    return timed(lambda: run_analysis(exp))


ROWS: list[tuple[str, str, str, str]] = []


def row(what: str, whole_s: str, inproc: str, note: str) -> None:
    ROWS.append((what, whole_s, inproc, note))
    print(f"  {what}: whole process {whole_s}; in-process {inproc}; {note}", flush=True)


# --- 1. fractional -----------------------------------------------------------------------------
def fractional(tmp: Path) -> None:
    base = yaml.safe_load((ROOT / "configs" / "pasternak.yaml").read_text())
    dt = 0.02
    cfg = {"model": base["model"], "load": base["load"],
           "analysis": {"kind": "time_history", "output_every": 1000, "Omega": 1.0},
           "solver": {"kind": "fractional", "method": "gl", "dt": dt, "t_end": FRAC_STEPS * dt}}
    p = write(tmp, "frac", cfg)
    small = write(tmp, "frac_small", {**cfg, "solver": {**cfg["solver"], "t_end": 1000 * dt}})
    whole(["run", str(small), "--force"])  # fills numba's disk cache if this is its first run
    run_in_process(small)  # loads the kernels into this process
    w = whole(["run", str(p), "--force"])
    i = run_in_process(p)
    row(f"fractional Duffing (pasternak time_history), {FRAC_STEPS:.0e} steps, full memory",
        f"{w:.2f} s", f"{i:.2f} s", f"gap {w - i:.2f} s (start-up, cache load, writing)")


# --- 2. SRK4 monte_carlo -------------------------------------------------------------------------
MC_MODEL = {"kind": "girder", "dimensionless": {"lam": 0.00078, "beta": -0.52, "Gamma": 0.0022}}
MC_LOAD = {"kind": "moving_loads", "count": 1, "speed": 0.32, "speed_noise": 0.1, "window": False}


def mc_config(paths: int, steps: int, dt: float = 0.02) -> dict:
    return {"model": MC_MODEL, "load": MC_LOAD,
            "analysis": {"kind": "monte_carlo", "axis": "speed", "values": {"start": 0.32, "stop": 0.32, "num": 1}},
            "solver": {"kind": "srk4", "dt": dt, "t_end": steps * dt, "transient": steps * dt / 2, "paths": paths}}


def engine_rate_duffing() -> float:
    """Best path-steps/s of the engine on the Duffing with bounded noise (as bench_srk4)."""
    from bench_srk4 import DT, NOISE, PARAMS, _y0, duffing_bounded_rhs

    from bridgesim.solvers.ensemble import integrate_ensemble

    paths, steps = (10_000, 1_000) if QUICK else (20_000, 5_000)
    y0 = _y0(paths)
    integrate_ensemble(duffing_bounded_rhs, y0[:256], PARAMS, dt=DT, n_steps=10, noise=NOISE, seed=0)
    return max(paths * steps / timed(lambda r=r: integrate_ensemble(duffing_bounded_rhs, y0, PARAMS, dt=DT,
                                                                    n_steps=steps, noise=NOISE, seed=r))
               for r in range(3))


def monte_carlo(tmp: Path) -> None:
    from bench_srk4 import bench_numpy

    from bridgesim.analyses.girder import simulation as gsim
    from bridgesim.experiments import girder as gexp

    p = write(tmp, "mc", mc_config(MC_PATHS, MC_STEPS))
    small = write(tmp, "mc_small", mc_config(256, 100))
    whole(["run", str(small), "--force"])
    run_in_process(small)
    ps = MC_PATHS * MC_STEPS
    w = whole(["run", str(p), "--force"])
    # the engine alone on the same system: the analysis's own ensemble call, nothing around it
    exp = experiment(p)
    s = gexp.resolve(exp)
    integ = gexp._integration(exp)
    Om = math.pi * s.speed
    y0 = np.repeat(s.initial(np.array([Om])), MC_PATHS, axis=0)

    def engine() -> float:
        return timed(lambda: gsim.integrate(s, np.full(MC_PATHS, Om), y0, integ, sample_start=0, sample_every=0,
                                            sample_components=(0,), progress=lambda d, t: None, noisy=True,
                                            moment_components=(0,)))

    # best of two, alternating, so that a first-touch or a neighbour's burst does not fall on one side only
    i, e = math.inf, math.inf
    for _ in range(2):
        i = min(i, run_in_process(p))
        e = min(e, engine())
    duff = engine_rate_duffing()
    npy = bench_numpy(10_000, 200)
    row(f"SRK4 monte_carlo, {MC_PATHS:.0e} paths x {MC_STEPS:.1e} steps ({ps:.0e} path-steps)",
        f"{w:.2f} s = {ps / w:.3e} path-steps/s", f"analysis {i:.2f} s, its engine call {e:.2f} s",
        f"whole/engine {w / e:.3f}, analysis/engine {i / e:.3f} (target <= 1.10)")
    row("SRK4 engine, Duffing with bounded noise (bench_srk4's system)", "-", f"{duff:.3e} path-steps/s",
        f"target >= 1.5e8: {'met' if duff >= 1.5e8 else 'NOT met'}; numpy SRK4 baseline {npy:.3e} -> "
        f"engine/numpy {duff / npy:.1f}x, whole-process monte_carlo/numpy {ps / w / npy:.1f}x")


# --- 3. basin ----------------------------------------------------------------------------------
def basin_config(n: int, steps: int, perturbation: float, dt: float = 0.05) -> dict:
    return {"model": {"kind": "cable_stayed", "dimensionless": {"lam": 0.1, "Gamma": 0.02, "alpha": 0.0}},
            "load": {"kind": "moving_loads", "count": 1, "speed": 0.75 / math.pi, "speed_noise": 0.0, "window": False},
            "analysis": {"kind": "basin", "theta0": {"start": -0.6, "stop": 0.6, "num": n},
                         "y0": {"start": -0.6, "stop": 0.6, "num": n}, "box": 5, "perturbation": perturbation},
            "solver": {"kind": "rk4", "dt": dt, "t_end": steps * dt}}


def basin(tmp: Path) -> None:
    from bench_basin import bench_numpy  # the same numpy RK4 baseline as bench_basin

    from bridgesim.io.hdf5 import read_result
    from bridgesim.models import cable_stayed as model
    from bridgesim.solvers.ensemble import RK4, integrate_ensemble

    p0 = write(tmp, "basin", basin_config(BASIN_N, BASIN_STEPS, 0.0))
    p1 = write(tmp, "basin_unc", basin_config(BASIN_N, BASIN_STEPS, 1e-3))
    small = write(tmp, "basin_small", basin_config(16, 600, 1e-3))
    whole(["run", str(small), "--force"])
    ps = BASIN_N * BASIN_N * BASIN_STEPS
    # three interleaved pairs, medians: a single pair on this VM varied from -5 % to +32 % for a cost that is
    # +20 % by design (a fifth of the cells re-run)
    pairs = [(whole(["run", str(p0), "--force"]), whole(["run", str(p1), "--force"])) for _ in range(1 if QUICK else 3)]
    w0 = statistics.median(a for a, _ in pairs)
    w1 = statistics.median(b for _, b in pairs)
    extra = statistics.median(b / a - 1 for a, b in pairs)
    runs = sorted((tmp / "runs" / "basin_unc").glob("*/run.h5"))
    r = read_result(runs[-1])
    safe = float(r.variables["safe_fraction"].data)
    unc = float(r.variables["uncertain_fraction"].data)
    err = float(r.variables["uncertain_fraction_stderr"].data) if "uncertain_fraction_stderr" in r.variables else math.nan
    # the engine alone: every path of the grid for every step, the model kernel, no stages
    exp = experiment(p0)
    th = np.linspace(-0.6, 0.6, BASIN_N)
    TH, YV = np.meshgrid(th, th)
    y0 = np.zeros((BASIN_N * BASIN_N, 3))
    y0[:, 0], y0[:, 1] = TH.ravel(), YV.ravel()
    prm = np.array([0.1, -3 * math.pi**2 / 32, 0.02, 0.0, 0.75, 0.0])
    integrate_ensemble(model.rhs, y0[:256], prm, dt=0.05, n_steps=10, tableau=RK4)
    ts = math.sqrt(1 / (3 * math.pi**2 / 32))
    e = timed(lambda: integrate_ensemble(model.rhs, y0, prm, dt=0.05, n_steps=BASIN_STEPS, tableau=RK4,
                                         moment_components=(), escape_threshold=exp.solver.escape_factor * ts))
    tn = bench_numpy(40, 2000)
    rn = 40 * 40 * 2000 / tn
    row(f"basin {BASIN_N} x {BASIN_N}, {BASIN_STEPS:.0e} RK4 steps, safe fraction {safe:.2f}",
        f"{w0:.2f} s ({'met' if w0 <= 8 else 'NOT met'} <= 8 s); {w1:.2f} s with the uncertainty test "
        f"(+{100 * extra:.0f} %, {'met' if extra <= 0.25 else 'NOT met'}, target <= 25 %; medians of {len(pairs)} pairs)",
        f"engine {e:.2f} s = {ps / e:.3e} path-steps/s",
        f"f(1e-3) = {unc:.4f} +- {err:.4f}; numpy RK4 baseline {rn:.3e} -> engine/numpy {ps / e / rn:.1f}x")


# --- 4. sweep ----------------------------------------------------------------------------------
def sweep(tmp: Path) -> None:
    cfg = mc_config(SWEEP_PATHS, SWEEP_STEPS)
    p = write(tmp, "sweep", cfg)
    grid = ["--grid", "load.speed_noise=0.10:0.17:8"]  # 8 equal-cost points
    whole(["run", str(write(tmp, "sweep_small", mc_config(256, 100))), "--force"])
    env1 = {**os.environ, "NUMBA_NUM_THREADS": "1"}

    def pair(path: Path, env: dict | None) -> tuple[float, float]:
        return (whole(["sweep", str(path), *grid, "--workers", "1", "--force"], env=env),
                whole(["sweep", str(path), *grid, "--workers", "2", "--force"], env=env))

    a1, a2 = pair(p, None)
    # single-threaded points: three interleaved pairs, the median ratio (a point's time varies by about 10 %
    # from run to run on this VM, and the sweep's fixed cost -- start-up, validation, the first point's
    # numba initialisation, combining -- is about 1.1 s beside 8 points of about 1.1 s)
    pairs = [pair(p, env1) for _ in range(1 if QUICK else 3)]
    ratios = sorted(b2 / b1 for b1, b2 in pairs)
    b1, b2 = sorted(pairs, key=lambda t: t[1] / t[0])[len(pairs) // 2]
    med = ratios[len(ratios) // 2]
    long_p = write(tmp, "sweep_long", mc_config(SWEEP_PATHS, 3 * SWEEP_STEPS))
    long_pairs = sorted((pair(long_p, env1) for _ in range(1 if QUICK else 3)), key=lambda t: t[1] / t[0])
    c1, c2 = long_pairs[len(long_pairs) // 2]  # the median pair
    # the fixed cost C of a sweep (start-up, validation, the first point's numba initialisation, combining),
    # measured as a sweep of 8 tiny points; with a point's time T = (t1 - C) / 8 the best ratio two workers
    # can reach is (C + 4 T) / (C + 8 T)
    tiny = write(tmp, "sweep_tiny", mc_config(256, 100))
    fixed = statistics.median(whole(["sweep", str(tiny), *grid, "--workers", "1", "--force"], env=env1) for _ in range(3))
    t_point = (b1 - fixed) / 8.0
    row(f"sweep of 8 SRK4 points ({SWEEP_PATHS} paths x {SWEEP_STEPS} steps each)",
        f"workers 1: {a1:.2f} s, workers 2: {a2:.2f} s -> {a2 / a1:.2f}x (target <= 1); "
        f"NUMBA_NUM_THREADS=1: {b1:.2f} s vs {b2:.2f} s -> median {med:.3f}x of "
        f"{', '.join(f'{r:.3f}' for r in ratios)}",
        "-", f"baseline: workers 1; a sweep's fixed cost C = {fixed:.2f} s (8 tiny points) beside T = {t_point:.2f} s "
             f"per point bounds 2 workers at (C + 4T)/(C + 8T) = {(fixed + 4 * t_point) / (fixed + 8 * t_point):.3f}x")
    t_long = (c1 - fixed) / 8.0
    row(f"sweep of 8 SRK4 points, 3x longer ({SWEEP_PATHS} paths x {3 * SWEEP_STEPS} steps each)",
        f"NUMBA_NUM_THREADS=1: workers 1: {c1:.2f} s, workers 2: {c2:.2f} s -> median {c2 / c1:.3f}x of "
        f"{', '.join(f'{b / a:.3f}' for a, b in long_pairs)} ({'met' if c2 / c1 <= 0.55 else 'NOT met'}, target <= 0.55)", "-",
        f"baseline: workers 1; bound (C + 4T)/(C + 8T) = {(fixed + 4 * t_long) / (fixed + 8 * t_long):.3f}x")


# --- 5. start-up -------------------------------------------------------------------------------
def startup(tmp: Path) -> None:
    p = write(tmp, "reuse", mc_config(256, 100))
    whole(["run", str(p)])
    reuse = median_whole(["run", str(p)])
    help_ = median_whole(["--help"])
    subprocess.run([sys.executable, "-c", "pass"], check=True)
    py = statistics.median(timed(lambda: subprocess.run([sys.executable, "-c", "pass"], check=True)) for _ in range(5))
    row("bridgesim run on a complete run", f"{reuse:.3f} s (target <= 0.3 s)", "-", f"python -c pass {py:.3f} s")
    row("bridgesim --help", f"{help_:.3f} s (target < 0.2 s)", "-", f"python -c pass {py:.3f} s")


def main() -> None:
    print(f"machine: {machine()}")
    print(f"{load()} at the start{' (QUICK sizes: not the issue table)' if QUICK else ''}")
    with tempfile.TemporaryDirectory(prefix="bench14-") as d:
        tmp = Path(d)
        parts = [globals()[a] for a in sys.argv[1:] if a in globals()] or [startup, fractional, monte_carlo, basin, sweep]
        for part in parts:
            print(f"== {part.__name__}", flush=True)
            part(tmp)
    print(f"{load()} at the end")
    print("\n| what | whole process | in-process | baseline and ratios |\n|---|---|---|---|")
    for r in ROWS:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()
