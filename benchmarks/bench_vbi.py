"""Benchmark: road vehicle-bridge interaction, DAF Monte Carlo (issue 12).

1000 ISO 8608 class A road realisations x 20 speeds (10-30 m/s) of ``truck_2axle`` on a 25 m simply
supported deck (EI = 3.0e10 N m^2, m = 12 t/m, 2 % damping, 10 modes), 50 m approach: 20 000 coupled
passages as one numba batch (RK4, default step).  Baseline in the same process: ``scipy.integrate.solve_ivp``
(RK45, rtol 1e-6, atol 1e-9) on the same coupled equations (``tests/oracles.py::coupled_rhs``) for a few
of these passages.  Reports the time per passage of each, their ratio, the batch wall time and the DAF
difference of the cases solved both ways.  Then it times a whole ``bridgesim run configs/road_vbi.yaml``
process (fresh output folder) beside the run's own compute time from its log line ``done in ... s``.

Run as ``python benchmarks/bench_vbi.py`` (about 1 minute on 2 cores).
"""

from __future__ import annotations

import os
import platform
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))

from oracles import coupled_rhs  # noqa: E402  (the plain-numpy twin of the kernel, the baseline)

from bridgesim.analyses.road.study import VbiStudy  # noqa: E402
from bridgesim.loads.roughness import Iso8608  # noqa: E402
from bridgesim.loads.vehicles import truck_2axle  # noqa: E402
from bridgesim.models.beam import BeamParameters, beam_modes  # noqa: E402
from bridgesim.models.vbi import VbiSystem, initial_vehicle_state, run_batch, static_response  # noqa: E402

SPEEDS = np.linspace(10.0, 30.0, 20)
REALISATIONS = 1000
APPROACH = 50.0


def _study() -> VbiStudy:
    modes = beam_modes(BeamParameters(spans=(25.0,), bending_stiffness=3.0e10, mass_per_length=12_000.0,
                                      damping=0.02, modes=10))
    system = VbiSystem(modes, float(modes.length), truck_2axle())
    return VbiStudy(system, Iso8608("A"), APPROACH, 0.02, np.random.SeedSequence(2026))


def _ivp_passage(study: VbiStudy, speed: float, grid, z0, tables, s: int) -> tuple[float, float]:
    """One passage by solve_ivp from the start of the approach; returns (wall time [s], max deflection [m])."""
    from scipy.integrate import solve_ivp

    sysm = study.system
    nm = len(sysm.modes.omega)
    f = coupled_rhs(sysm, speed, APPROACH, grid, 0)
    y0 = np.concatenate([np.zeros(2 * nm), z0[0], np.zeros(sysm.vehicle.n_dof)])
    t_eval = tables.times(s)
    t0 = time.perf_counter()
    sol = solve_ivp(f, (0.0, float(t_eval[-1])), y0, t_eval=t_eval, method="RK45", rtol=1e-6, atol=1e-9)
    wall = time.perf_counter() - t0
    phi = sysm.shapes(np.array([12.5]))[:, 0]
    return wall, float(np.max(-(sol.y[:nm].T @ phi)))


def main() -> None:
    print(f"machine: {platform.node()} {platform.machine()} {os.cpu_count()} cores, {platform.processor() or ''}"
          f" load average {os.getloadavg()[0]:.1f} (shared with other jobs: absolute times are indicative only)")
    study = _study()
    sysm = study.system
    t0 = time.perf_counter()
    tables = study.tables(SPEEDS)
    grid = study.grid(float(SPEEDS.max()), REALISATIONS)
    z0 = initial_vehicle_state(sysm, grid, APPROACH)
    t_setup = time.perf_counter() - t0
    pts = np.array([12.5])
    # compile (cached on disk after the first run) outside the timing
    small = study.grid(float(SPEEDS.max()), 2)
    run_batch(sysm, study.tables(SPEEDS[:1]), small, initial_vehicle_state(sysm, small, APPROACH), pts)
    t0, c0 = time.perf_counter(), time.process_time()
    out = run_batch(sysm, tables, grid, z0, pts)
    t_batch, c_batch = time.perf_counter() - t0, time.process_time() - c0
    n_pass = SPEEDS.size * REALISATIONS
    steps = int(tables.n_steps.sum() * REALISATIONS)
    st = np.array([(-static_response(sysm, tables, s, pts)).max() for s in range(SPEEDS.size)])
    daf = out["max_deflection"][:, :, 0] / st[:, None]
    print(f"study: {n_pass} passages ({REALISATIONS} realisations x {SPEEDS.size} speeds), dt = {tables.dt:.3g} s, "
          f"{steps / 1e6:.1f} M deck steps, threads = {os.environ.get('NUMBA_NUM_THREADS', 'all')}")
    print(f"  set-up (tables, {REALISATIONS} profiles): {t_setup:.2f} s;  batch: {t_batch:.2f} s  "
          f"({t_batch / n_pass * 1e3:.3f} ms per passage);  total {t_setup + t_batch:.2f} s  (target <= 30 s)")
    threads = int(os.environ.get("NUMBA_NUM_THREADS", os.cpu_count() or 1))
    print(f"  batch CPU time {c_batch:.2f} s over {threads} threads: {c_batch / threads:.2f} s wall on an idle machine "
          f"({c_batch / steps * 1e9:.0f} ns CPU per deck step)")
    print(f"  DAF mean at {SPEEDS[0]:.0f}, {SPEEDS[10]:.1f}, {SPEEDS[-1]:.0f} m/s: "
          f"{daf[0].mean():.3f}, {daf[10].mean():.3f}, {daf[-1].mean():.3f}")
    cases = [0, 10, 19]
    walls, diffs = [], []
    for s in cases:
        wall, dmax = _ivp_passage(study, float(SPEEDS[s]), grid, z0, tables, s)
        walls.append(wall)
        diffs.append(abs(dmax / out["max_deflection"][s, 0, 0] - 1.0))
        print(f"  solve_ivp RK45 at {SPEEDS[s]:.1f} m/s: {wall:.2f} s; max deflection differs from the kernel's by "
              f"{diffs[-1]:.1e} (relative)")
    ivp = float(np.mean(walls))
    per = t_batch / n_pass
    print(f"ratio solve_ivp / numba batch per passage: {ivp / per:.0f}x  (target >= 200x); "
          f"whole study by solve_ivp would take ~{ivp * n_pass / 3600:.1f} h")
    _whole_run()


def _whole_run() -> None:
    """Time ``bridgesim run configs/road_vbi.yaml`` as a user waits for it, beside its in-process compute time."""
    cfg = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs", "road_vbi.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "bridgesim", "run", cfg, "--out", tmp], capture_output=True, text=True)
        wall = time.perf_counter() - t0
    m = re.search(r"done in ([0-9.]+) s", r.stderr)
    inner = f"{float(m.group(1)):.2f} s in-process" if m else "in-process time not reported"
    status = "ok" if r.returncode == 0 else f"failed ({r.returncode}): {r.stderr[-300:]}"
    print(f"bridgesim run configs/road_vbi.yaml (whole process): {wall:.2f} s; {inner}  {status}")


if __name__ == "__main__":
    main()
