"""numpy's PCG64 streams continued in numba (bridgesim.solvers.pcg64), for the compiled traffic Monte Carlo."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from bridgesim.loads.poisson_traffic import LognormalWeights, realisation_rng, sample_lane_arrivals, two_lane_traffic
from bridgesim.solvers import pcg64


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


def test_stream_words_refuses_what_it_cannot_continue():
    with pytest.raises(TypeError, match="PCG64"):
        pcg64.stream_words(np.random.Generator(np.random.MT19937(1)))
    rng = np.random.default_rng(1)
    rng.integers(0, 10, dtype=np.uint32)
    with pytest.raises(ValueError, match="32-bit"):
        pcg64.stream_words(rng)
