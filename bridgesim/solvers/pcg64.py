r"""numpy's ``PCG64`` streams inside numba kernels: the same numbers as ``numpy.random.Generator``, to the bit.

A kernel that must reproduce draws made today by ``numpy.random.default_rng``
(PCG64, O'Neill 2014, the XSL-RR output of a 128-bit LCG) takes the generator's
state from Python (:func:`stream_words`) and continues the stream itself:

.. math::

    s_{k+1} = a\,s_k + c \bmod 2^{128}, \qquad
    \mathrm{out}_k = \mathrm{rotr}_{64}\big(\mathrm{hi}(s_{k+1}) \oplus \mathrm{lo}(s_{k+1}),\ s_{k+1} \gg 122\big),

with numpy's multiplier :math:`a` = ``0x2360ED051FC65DA44385DF649FCCF645`` and
the increment :math:`c` of the stream (odd).  On top of it:

- :func:`next_double`: ``(out >> 11) 2^-53``, numpy's ``next_double`` (also
  ``Generator.uniform()`` on [0, 1): ``0 + 1 * d``);
- :func:`standard_normal`: numpy's ziggurat (``random_standard_normal``, 256
  layers; Marsaglia and Tsang 2000 as modified by numpy), with the tables numba
  ships for its own ``Generator`` support;
- :func:`skip_normals`: the same ziggurat, but only its accept/reject tests, so a
  kernel can step over normals it does not use (a normal takes one 64-bit output
  99 % of the time and more after a rejection, so a stream of normals cannot be
  jumped: it has to be walked);
- :func:`advance`: jump over ``delta`` outputs in O(log delta) LCG compositions
  (Brown 1994; numpy's ``pcg_advance_lcg_128``), for draws of one output each
  (uniforms).

The 128-bit products are one LLVM ``i128`` multiply-add (:func:`muladd128`).  No
state is shared: a stream is four local ``uint64`` words ``(s_hi, s_lo, c_hi,
c_lo)``, so ``prange`` iterations that own their streams are independent of the
thread count.  ``tests/analyses/slab/test_traffic_kernel.py`` checks every function against numpy.

Glossary
--------
s_hi, s_lo : high and low 64 bits of the LCG state :math:`s`
c_hi, c_lo : high and low 64 bits of the increment :math:`c`
out        : one 64-bit output word
"""

from __future__ import annotations

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic
from numba.np.random._constants import fi_double, ki_double, wi_double, ziggurat_nor_inv_r, ziggurat_nor_r

__all__ = ["muladd128", "next_uint64", "next_double", "standard_normal", "skip_normals", "advance", "stream_words"]

_U = np.uint64
_MULT_HI = _U(2549297995355413924)
_MULT_LO = _U(4865540595714422341)
_MULT2 = ((int(_MULT_HI) << 64 | int(_MULT_LO)) ** 2) % (1 << 128)  # a^2 mod 2^128: two steps at once
_MULT2_HI = _U(_MULT2 >> 64)
_MULT2_LO = _U(_MULT2 & ((1 << 64) - 1))
_ZERO = _U(0)
_ONE = _U(1)
_SH58 = _U(58)
_SH11 = _U(11)
_SH8 = _U(8)
_SH9 = _U(9)
_M63 = _U(63)
_M64 = _U(64)
_BYTE = _U(0xFF)
_MANT = _U(0x000FFFFFFFFFFFFF)
_TO_UNIT = 1.0 / 9007199254740992.0  # 2^-53
_KI = np.ascontiguousarray(ki_double, dtype=np.uint64)
_WI = np.ascontiguousarray(wi_double, dtype=np.float64)
_FI = np.ascontiguousarray(fi_double, dtype=np.float64)
_NOR_R = float(ziggurat_nor_r)
_NOR_INV_R = float(ziggurat_nor_inv_r)


@intrinsic
def muladd128(typingctx, a_hi, a_lo, b_hi, b_lo, c_hi, c_lo):
    """``a b + c mod 2^128`` on (hi, lo) pairs of uint64 words (one LLVM ``i128`` multiply and add).

    Parameters
    ----------
    a_hi, a_lo, b_hi, b_lo, c_hi, c_lo : uint64
        The 128-bit operands as high and low words.

    Returns
    -------
    (uint64, uint64)
        High and low words of the result.
    """
    if not all(isinstance(x, types.Integer) for x in (a_hi, a_lo, b_hi, b_lo, c_hi, c_lo)):
        return None
    u64 = types.uint64
    sig = types.UniTuple(u64, 2)(u64, u64, u64, u64, u64, u64)

    def codegen(context, builder, signature, args):
        i128 = ir.IntType(128)
        vals = [context.cast(builder, v, t, u64) for v, t in zip(args, signature.args)]
        shift = ir.Constant(i128, 64)

        def join(hi, lo):
            return builder.or_(builder.shl(builder.zext(hi, i128), shift), builder.zext(lo, i128))

        r = builder.add(builder.mul(join(vals[0], vals[1]), join(vals[2], vals[3])), join(vals[4], vals[5]))
        hi = builder.trunc(builder.lshr(r, shift), ir.IntType(64))
        lo = builder.trunc(r, ir.IntType(64))
        return context.make_tuple(builder, signature.return_type, (hi, lo))

    return sig, codegen


@njit(cache=True, error_model="numpy", inline="always")
def _output(s_hi, s_lo):  # pragma: no cover - compiled
    """XSL-RR: ``rotr(hi ^ lo, s >> 122)`` of a state."""
    v = s_hi ^ s_lo
    rot = s_hi >> _SH58
    return (v >> rot) | (v << ((_M64 - rot) & _M63))


@njit(cache=True, error_model="numpy", inline="always")
def next_uint64(s_hi, s_lo, c_hi, c_lo):  # pragma: no cover - compiled
    """One PCG64 step: the new state and its XSL-RR output.

    Parameters
    ----------
    s_hi, s_lo, c_hi, c_lo : uint64
        State and increment words.

    Returns
    -------
    (uint64, uint64, uint64)
        ``(s_hi, s_lo, out)`` after the step.
    """
    s_hi, s_lo = muladd128(s_hi, s_lo, _MULT_HI, _MULT_LO, c_hi, c_lo)
    return s_hi, s_lo, _output(s_hi, s_lo)


@njit(cache=True, error_model="numpy", inline="always")
def next_double(s_hi, s_lo, c_hi, c_lo):  # pragma: no cover - compiled
    """A uniform on [0, 1) as numpy's ``next_double``: ``(out >> 11) 2^-53``.

    Returns
    -------
    (uint64, uint64, float)
        ``(s_hi, s_lo, u)``.
    """
    s_hi, s_lo, r = next_uint64(s_hi, s_lo, c_hi, c_lo)
    return s_hi, s_lo, float(r >> _SH11) * _TO_UNIT


@njit(cache=True, error_model="numpy")
def _tail(s_hi, s_lo, c_hi, c_lo, rabs, idx, x):  # pragma: no cover - compiled
    """The ziggurat after a rejected first test (about 1 % of the draws): ``(s_hi, s_lo, accepted, x)``.

    ``idx == 0``: the normal tail beyond r = 3.654 (exact, Marsaglia 1964), which always returns a value;
    otherwise the wedge test ``f_{i} + (f_{i-1} - f_i) u < exp(-x^2/2)``.
    """
    if idx == 0:
        while True:
            s_hi, s_lo, u1 = next_double(s_hi, s_lo, c_hi, c_lo)
            xx = -_NOR_INV_R * np.log1p(-u1)
            s_hi, s_lo, u2 = next_double(s_hi, s_lo, c_hi, c_lo)
            yy = -np.log1p(-u2)
            if yy + yy > xx * xx:
                if (rabs >> _SH8) & _ONE:
                    return s_hi, s_lo, True, -(_NOR_R + xx)
                return s_hi, s_lo, True, _NOR_R + xx
    s_hi, s_lo, u = next_double(s_hi, s_lo, c_hi, c_lo)
    return s_hi, s_lo, (_FI[idx - 1] - _FI[idx]) * u + _FI[idx] < np.exp(-0.5 * x * x), x


@njit(cache=True, error_model="numpy", inline="always")
def standard_normal(s_hi, s_lo, c_hi, c_lo):  # pragma: no cover - compiled
    """One standard normal, the value numpy's ``Generator.standard_normal`` draws from this state.

    Returns
    -------
    (uint64, uint64, float)
        ``(s_hi, s_lo, z)``.
    """
    while True:
        s_hi, s_lo, r = next_uint64(s_hi, s_lo, c_hi, c_lo)
        idx = np.intp(r & _BYTE)
        r = r >> _SH8
        rabs = (r >> _ONE) & _MANT
        x = float(rabs) * _WI[idx]
        if r & _ONE:
            x = -x
        if rabs < _KI[idx]:
            return s_hi, s_lo, x
        s_hi, s_lo, ok, x = _tail(s_hi, s_lo, c_hi, c_lo, rabs, idx, x)
        if ok:
            return s_hi, s_lo, x


@njit(cache=True, error_model="numpy", inline="always")
def _accepts(r):  # pragma: no cover - compiled
    """The ziggurat's first test on one output: ``rabs < k_idx`` (about 99 % true)."""
    return ((r >> _SH9) & _MANT) < _KI[np.intp(r & _BYTE)]


@njit(cache=True, error_model="numpy", inline="always")
def _tail_of(s_hi, s_lo, c_hi, c_lo, r):  # pragma: no cover - compiled
    """:func:`_tail` for an output ``r`` whose first test failed: ``(s_hi, s_lo, accepted)``."""
    idx = np.intp(r & _BYTE)
    rabs = (r >> _SH9) & _MANT
    s_hi, s_lo, ok, _x = _tail(s_hi, s_lo, c_hi, c_lo, rabs, idx, float(rabs) * _WI[idx])
    return s_hi, s_lo, ok


@njit(cache=True, error_model="numpy", inline="always")
def skip_normals(s_hi, s_lo, c_hi, c_lo, count):  # pragma: no cover - compiled
    """Step over ``count`` standard normals (the state :func:`standard_normal` would leave), testing only.

    Two outputs per iteration come from the same state, :math:`s_1 = a s + c` and
    :math:`s_2 = a^2 s + (a + 1) c`: two independent products instead of a chain of two (a walk
    takes about 20 % less time than one output after the other).

    Returns
    -------
    (uint64, uint64)
        The state after the ``count`` draws.
    """
    d_hi, d_lo = muladd128(c_hi, c_lo, _MULT_HI, _MULT_LO, c_hi, c_lo)  # (a + 1) c
    i = 0
    while i < count:
        t_hi, t_lo = muladd128(s_hi, s_lo, _MULT_HI, _MULT_LO, c_hi, c_lo)
        u_hi, u_lo = muladd128(s_hi, s_lo, _MULT2_HI, _MULT2_LO, d_hi, d_lo)
        r = _output(t_hi, t_lo)
        if not _accepts(r):  # rare: finish normal i from s_1, then pair again
            s_hi, s_lo, ok = _tail_of(t_hi, t_lo, c_hi, c_lo, r)
            i += 1 if ok else 0
            continue
        i += 1
        if i == count:
            return t_hi, t_lo
        s_hi, s_lo = u_hi, u_lo
        r = _output(u_hi, u_lo)
        if _accepts(r):
            i += 1
        else:
            s_hi, s_lo, ok = _tail_of(u_hi, u_lo, c_hi, c_lo, r)
            i += 1 if ok else 0
    return s_hi, s_lo


@njit(cache=True, error_model="numpy")
def advance(s_hi, s_lo, c_hi, c_lo, delta):  # pragma: no cover - compiled
    """The state after ``delta >= 0`` outputs, in O(log delta) steps (numpy's ``pcg_advance_lcg_128``).

    Returns
    -------
    (uint64, uint64)
    """
    acc_mh, acc_ml = _ZERO, _ONE
    acc_ph, acc_pl = _ZERO, _ZERO
    cur_mh, cur_ml = _MULT_HI, _MULT_LO
    cur_ph, cur_pl = c_hi, c_lo
    d = _U(delta)
    while d > _ZERO:
        if d & _ONE:
            acc_mh, acc_ml = muladd128(acc_mh, acc_ml, cur_mh, cur_ml, _ZERO, _ZERO)
            acc_ph, acc_pl = muladd128(acc_ph, acc_pl, cur_mh, cur_ml, cur_ph, cur_pl)
        cur_ph, cur_pl = muladd128(cur_mh, cur_ml, cur_ph, cur_pl, cur_ph, cur_pl)  # (a + 1) c
        cur_mh, cur_ml = muladd128(cur_mh, cur_ml, cur_mh, cur_ml, _ZERO, _ZERO)
        d = d >> _ONE
    return muladd128(acc_mh, acc_ml, s_hi, s_lo, acc_ph, acc_pl)


def stream_words(rng: np.random.Generator) -> np.ndarray:
    """The state of a PCG64 ``Generator`` as ``(s_hi, s_lo, c_hi, c_lo)``, shape (4,) uint64.

    Raises
    ------
    TypeError
        Unless ``rng`` is driven by PCG64 (``numpy.random.default_rng``).
    ValueError
        If it holds a buffered 32-bit half word (a kernel continuing the stream would skip it).
    """
    st = rng.bit_generator.state
    if st["bit_generator"] != "PCG64":
        raise TypeError(f"need a PCG64 generator, got {st['bit_generator']}")
    if st["has_uint32"]:
        raise ValueError("the generator holds a buffered 32-bit word; draw 64-bit values only before handing it over")
    s, c = int(st["state"]["state"]), int(st["state"]["inc"])
    m = (1 << 64) - 1
    return np.array([s >> 64, s & m, c >> 64, c & m], dtype=np.uint64)
