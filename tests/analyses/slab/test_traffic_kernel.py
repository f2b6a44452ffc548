"""The compiled traffic Monte Carlo against the numpy path it replaced: same streams, round-off, thread counts, blocks."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest
import yaml
from numba import njit
from oracles import slab_traffic_samples

from bridgesim.analyses.slab.traffic_monte_carlo import pooled_monte_carlo, traffic_monte_carlo
from bridgesim.loads.poisson_traffic import LognormalWeights, realisation_rng, sample_lane_arrivals, two_lane_traffic
from bridgesim.models.slab import SlabPlate
from bridgesim.solvers import pcg64

PLATE = SlabPlate.with_mode_counts(0.05, 3.0, 2, 3, load_scale=0.5)
POINT = (0.4, 0.5)


@njit(cache=False)
def _draw(w, n, kind):
    s_hi, s_lo, c_hi, c_lo = w[0], w[1], w[2], w[3]
    out = np.empty(n)
    for i in range(n):
        if kind == 0:
            s_hi, s_lo, out[i] = pcg64.standard_normal(s_hi, s_lo, c_hi, c_lo)
        else:
            s_hi, s_lo, out[i] = pcg64.next_double(s_hi, s_lo, c_hi, c_lo)
    return out, s_hi, s_lo


@njit(cache=False)
def _skip(w, n):
    return pcg64.skip_normals(w[0], w[1], w[2], w[3], n)


@njit(cache=False)
def _advance(w, n):
    return pcg64.advance(w[0], w[1], w[2], w[3], n)


def test_pcg64_streams_continue_numpy_generators_to_the_bit():
    """After the arrivals of a lane, the kernel's normals, skips, uniforms and jumps are numpy's, bit for bit."""
    lane = two_lane_traffic(0.5, 0.5, 0.3, LognormalWeights(1.0, 1.2))[1]
    rng = realisation_rng(11, 3, 1)
    sample_lane_arrivals(lane, 20.0, rng)
    w = pcg64.stream_words(rng)
    n = 400_000  # about 4000 wedge and 100 tail rejections of the ziggurat
    z, s_hi, s_lo = _draw(w, n, 0)
    np.testing.assert_array_equal(z, rng.standard_normal(n))
    after = pcg64.stream_words(rng)
    assert (s_hi, s_lo) == (after[0], after[1]) == _skip(w, n)
    u, _, _ = _draw(after, 1000, 1)
    np.testing.assert_array_equal(u, rng.uniform(size=1000))
    later = pcg64.stream_words(rng)
    assert _advance(after, 1000) == (later[0], later[1])
    rng.uniform(size=123_457)
    final = pcg64.stream_words(rng)
    assert _advance(later, 123_457) == (final[0], final[1])


@pytest.mark.parametrize("count", [0, 1, 2, 3, 8, 97, 4001])
def test_skipping_any_number_of_normals_leaves_numpys_state(count):
    """The paired walk of skip_normals (two outputs per product) ends where numpy does, odd counts and rejections included."""
    for seed in range(20):
        rng = np.random.default_rng(seed)
        w = pcg64.stream_words(rng)
        rng.standard_normal(count)
        after = pcg64.stream_words(rng)
        assert _skip(w, count) == (after[0], after[1])


def test_stream_words_refuses_what_it_cannot_continue():
    with pytest.raises(TypeError, match="PCG64"):
        pcg64.stream_words(np.random.Generator(np.random.MT19937(1)))
    rng = np.random.default_rng(1)
    rng.integers(0, 10, dtype=np.uint32)
    with pytest.raises(ValueError, match="32-bit"):
        pcg64.stream_words(rng)


@pytest.mark.parametrize("after_exit", ["drop", "free"])
@pytest.mark.parametrize("sigma", [0.0, 0.3])
def test_kernel_equals_the_numpy_path_to_round_off(after_exit, sigma):
    """The same vehicles, paths and exits as tests/oracles.slab_traffic_samples: every sample to 1e-13 of the largest."""
    lanes = two_lane_traffic(0.5, 0.5, sigma, LognormalWeights(1.0, 1.2))
    t = np.linspace(0.0, 6.0, 25)
    kw = dict(realisations=24, seed=7, step=2e-3, after_exit=after_exit)
    new = traffic_monte_carlo(PLATE, lanes, POINT, t, **kw).samples
    old = slab_traffic_samples(PLATE, lanes, POINT, t, **kw)
    assert np.abs(old).max() > 0.0
    np.testing.assert_allclose(new, old, rtol=0.0, atol=1e-13 * np.abs(old).max())


_THREADS = textwrap.dedent("""
    import sys
    import numpy as np
    import numba
    from bridgesim.analyses.slab.traffic_monte_carlo import traffic_monte_carlo
    from bridgesim.loads.poisson_traffic import LognormalWeights, two_lane_traffic
    from bridgesim.models.slab import SlabPlate
    plate = SlabPlate.with_mode_counts(0.05, 3.0, 2, 3, load_scale=0.5)
    lanes = two_lane_traffic(0.8, 0.5, 0.3, LognormalWeights(1.0, 1.2))
    assert numba.get_num_threads() == int(sys.argv[2])
    out = [traffic_monte_carlo(plate, lanes, (0.4, 0.5), np.linspace(0, 5, 21), realisations=37, seed=5, step=2e-3,
                               after_exit=a, chunk=16).samples for a in ("drop", "free")]
    np.save(sys.argv[1], np.stack(out))
""")


def test_results_are_identical_with_one_and_two_numba_threads(tmp_path):
    runs = []
    for threads in (1, 2):
        path = tmp_path / f"t{threads}.npy"
        env = {**os.environ, "NUMBA_NUM_THREADS": str(threads)}
        r = subprocess.run([sys.executable, "-c", _THREADS, str(path), str(threads)], env=env, capture_output=True,
                           text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        runs.append(np.load(path))
    assert np.abs(runs[0]).max() > 0.0
    np.testing.assert_array_equal(runs[0], runs[1])


def test_pooled_blocks_report_progress_and_do_not_change_the_samples():
    lanes = two_lane_traffic(0.5, 0.5, 0.3, LognormalWeights(1.0, 1.2))
    t = np.linspace(0.0, 3.0, 7)
    calls = []
    kw = dict(realisations=9, seed=3, step=5e-3, after_exit="free")
    small = pooled_monte_carlo(PLATE, lanes, POINT, t, work=2 * 1.0 * 3.0 * 601, progress=lambda d, n: calls.append((d, n)),
                               **kw)
    whole = traffic_monte_carlo(PLATE, lanes, POINT, t, **kw)
    assert calls == [(2, 9), (4, 9), (6, 9), (8, 9), (9, 9)]
    np.testing.assert_array_equal(small.mean, whole.mean)
    np.testing.assert_array_equal(small.var, whole.var)


def test_an_interrupt_from_progress_stops_between_blocks():
    lanes = two_lane_traffic(0.5, 0.5, 0.3, LognormalWeights(1.0, 1.2))
    calls = []

    def progress(done, total):
        calls.append(done)
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        pooled_monte_carlo(PLATE, lanes, POINT, np.linspace(0, 3, 7), realisations=50, seed=1, step=5e-3,
                           after_exit="drop", work=2 * 3.0 * 601, progress=progress)
    assert calls == [2]


_SIGTERM = textwrap.dedent("""
    import signal
    import numpy as np
    from bridgesim.analyses.slab.traffic_monte_carlo import pooled_monte_carlo
    from bridgesim.loads.poisson_traffic import LognormalWeights, two_lane_traffic
    from bridgesim.models.slab import SlabPlate

    def _term(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _term)  # as bridgesim run and sweep do
    plate = SlabPlate.with_mode_counts(0.05, 3.0, 2, 3, load_scale=0.5)
    lanes = two_lane_traffic(0.5, 0.5, 0.3, LognormalWeights(1.0, 1.2))
    try:
        pooled_monte_carlo(plate, lanes, (0.4, 0.5), np.linspace(0, 20, 41), realisations=200_000, seed=1, step=1e-3,
                           after_exit="free", progress=lambda d, n: print("block", d, flush=True))
    except KeyboardInterrupt:
        print("interrupted", flush=True)
        raise SystemExit(130)
""")


def test_sigterm_lands_between_kernel_blocks():
    """A long run (about 200 000 realisations, minutes) ends within a few blocks of SIGTERM."""
    proc = subprocess.Popen([sys.executable, "-c", _SIGTERM], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().startswith("block"), proc.stderr.read()
        t0 = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=60)
        waited = time.monotonic() - t0
    finally:
        proc.kill()
        proc.wait()
    assert proc.returncode == 130, err
    assert out.strip().endswith("interrupted")
    assert waited < 30.0


# Runs `bridgesim run` in-process, then lists every numba dispatcher that compiled an overload instead of loading it
# from the cache (as tests/solvers/test_fractional_cache.py does for the fractional kernels).
_PROBE = textwrap.dedent("""
    import gc, json, sys
    from bridgesim.cli import main
    sys.argv = ["bridgesim", "run", sys.argv[1], "-o", sys.argv[2], "--force"]
    try:
        main()
    except SystemExit as exc:
        if exc.code not in (0, None):
            raise
    from numba.core.registry import CPUDispatcher
    compiled = sorted(f"{d.py_func.__module__}.{d.__name__}" for d in gc.get_objects()
                      if isinstance(d, CPUDispatcher) and len(d.overloads) > sum(d.stats.cache_hits.values()))
    print("PROBE" + json.dumps(compiled))
""")


def test_a_second_fresh_process_of_a_traffic_monte_carlo_run_compiles_nothing(tmp_path):
    cfg = tmp_path / "slab.yaml"
    cfg.write_text(yaml.safe_dump({
        "name": "cache_slab", "seed": 2,
        "model": {"kind": "slab", "dimensionless": {"mu": 0.3, "aspect": 3.0}, "modes": {"n": 2, "m": 2}},
        "load": {"kind": "poisson_traffic", "lanes": [
            {"rate": 0.4, "mean_speed": 0.8, "speed_noise": 0.3, "weight_mean": 1.0, "weight_mean_square": 1.2, "y": y}
            for y in (0.25, 0.75)]},
        "analysis": {"kind": "traffic_monte_carlo", "time": {"start": 0.0, "stop": 2.0, "num": 5}, "realisations": 8,
                     "step": 0.01},
    }))

    def compiled() -> list[str]:
        r = subprocess.run([sys.executable, "-c", _PROBE, str(cfg), str(tmp_path / "runs")], capture_output=True,
                           text=True, timeout=600)
        assert r.returncode == 0, r.stderr[-2000:]
        return json.loads([ln for ln in r.stdout.splitlines() if ln.startswith("PROBE")][-1][len("PROBE"):])

    compiled()  # warms the cache (may compile)
    assert compiled() == []
