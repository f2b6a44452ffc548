r"""Work estimates of the ``model.kind: beam`` rows (train_passage, speed_sweep, vehicle_passage, vbi_monte_carlo).

Closed forms only (no mode is computed): see :mod:`bridgesim.experiments.work` for how they are used.

Modes.  Span :math:`j` alone, simply supported, has :math:`f_{nj} = n^2 f_{1j}`,
:math:`f_{1j} = (\pi/L_j)^2\sqrt{EI_j/m_j}/(2\pi)`, so a single span keeps
:math:`N = \lfloor\sqrt{f_{max}/f_1}\rfloor` modes.  A continuous beam is those spans joined by :math:`S - 1`
slope-continuity constraints; by Rayleigh's theorem on constraints its count below :math:`f` lies between
:math:`N_d(f) - (S-1)` and :math:`N_d(f) = \sum_j\lfloor\sqrt{f/f_{1j}}\rfloor` (the decoupled spans), so
:math:`N_d` bounds the count, its :math:`k`-th frequency is at most the :math:`(k+S-1)`-th decoupled one,
and its first at least :math:`\min_j f_{1j}`.

Samples.  A passage of a train of length :math:`\ell` at speed :math:`v` over a deck of length :math:`L`
lasts :math:`(\ell + L)/v + t_{tail}` and is sampled every :math:`\Delta t` (default
:math:`1/(n_{spp} f_{top})`); a road passage is stepped at ``analysis.dt`` (default
:math:`\min(1/\omega_{top}, 0.25/\omega_{veh}, 1/(10 v n_{max}))`) over the deck and at the approach step
over ``load.approach``, on a profile of :math:`(x_1 - x_0)/\Delta x` samples per realisation.

Rates, measured on a 2-core AVX-512 Xeon and taken on the fast side, so that the time is about a lower
bound (a refused run would take at least about that long; measured runs took 1-4 times the estimate):

* exact railway step :math:`2.5\times10^{-8} + 3\times10^{-9} N` s in a sweep (2 threads; measured 5.9e-8 s
  at N = 3 modes), :math:`3\times10^{-8} + 8\times10^{-9} N` s in a passage (one thread); each axle event
  (an axle crossing a support) :math:`N (10^{-8} + 5\times10^{-9} n_{deck})` s, :math:`n_{deck}` the axles on
  the deck at once (the modal forces restart from them), so that the axle count of a custom train
  (``load.axles`` / ``load.csv``) is a key of the cost;
* road RK4 step :math:`2\times10^{-8}(N + n_v) n_a` s on the deck (measured 2.4e-8 s per unit) and
  :math:`2\times10^{-8}(n_v + 4) n_a` s on the approach (:math:`n_v` vehicle coordinates, :math:`n_a` axles);
* ISO 8608 profile synthesis :math:`4\times10^{-9} n_{fft}\log_2 n_{fft}` s per realisation.

Memory (measured peak resident sets agree within 20 %, the estimate above): 16 + 36 n_p bytes per railway
output sample at :math:`n_p` points (measured 46 B at one point), the road's mode-shape tables
:math:`8 (2 n_s + 13) r n_a N` bytes (:math:`n_s` speeds, :math:`r = 2 n_{steps} + 1` rows, 13 for the
evaluation's temporaries), 24 n_x + 16 n_fft bytes per ISO 8608 profile realisation held at once.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from bridgesim.experiments.work import Work

if TYPE_CHECKING:
    from bridgesim.config import Experiment


def _spans(exp: "Experiment") -> tuple[np.ndarray, np.ndarray]:
    """(L_j [m], f_1j [Hz]): span lengths and the first simply supported frequency of each span alone."""
    m = exp.model
    L = np.asarray(m.spans, dtype=float)
    EI = np.broadcast_to(np.asarray(m.bending_stiffness, dtype=float), L.shape)
    mu = np.broadcast_to(np.asarray(m.mass_per_length, dtype=float), L.shape)
    return L, (math.pi / L) ** 2 * np.sqrt(EI / mu) / (2 * math.pi)


def _ladder(f1: np.ndarray, k: int) -> np.ndarray:
    """The k lowest frequencies of the decoupled spans, n^2 f_1j, ascending [Hz]."""
    n = np.arange(1, k + 1, dtype=float)
    return np.sort((n[:, None] ** 2 * f1[None, :]).ravel())[:k]


def default_max_frequency(exp: "Experiment", f1: np.ndarray) -> float:
    """The default model.max_frequency [Hz]: max(30, 9 f1) for one span, max(30, 1.5 f1, f3) bounded above otherwise."""
    if f1.size == 1:
        return float(max(30.0, 9.0 * f1[0]))
    lad = _ladder(f1, f1.size + 2)
    return float(max(30.0, 1.5 * lad[f1.size - 1], lad[-1]))


def mode_count(v: dict[str, float], f1: np.ndarray, fdef: float) -> tuple[float, float]:
    """(modes, highest kept frequency [Hz]) of ``v["model.modes"]`` or ``v["model.max_frequency"]`` (default ``fdef``).

    Exact for one span, an upper bound for a continuous beam.
    """
    S = f1.size
    fmax = v.get("model.max_frequency", fdef)
    if "model.modes" in v:
        n = max(1, int(v["model.modes"]))
        return float(n), float(n * n * f1[0] if S == 1 else _ladder(f1, n + S - 1)[-1])
    n = max(1.0, float(np.sum(np.floor(np.sqrt(fmax / f1) * (1 + 1e-12)))))
    return n, float(n * n * f1[0]) if S == 1 else fmax


def _fe_cost(f1: np.ndarray, n: float, f_top: float) -> tuple[float, float]:
    """(bytes, seconds) of the Hermite FE eigenproblem that brackets a continuous beam's roots (none for one span)."""
    if f1.size == 1:
        return 0.0, 0.0
    per_span = np.maximum(24.0, np.ceil(12.0 * (np.sqrt(2.0 * f_top / f1) + 1.0)))  # the count doubles once
    dof = 2.0 * per_span.sum()
    return 6.0 * 8.0 * dof**2, 2.0 * dof**3 / 5e9 + 60.0 * n * (4 * f1.size) ** 3 / 1e9


def _mean_inverse(lo: float, hi: float) -> float:
    """Mean of 1/v over [lo, hi] [s/m] (the passage time of a unit length, averaged over the speeds)."""
    return math.log(hi / lo) / (hi - lo) if hi > lo * (1 + 1e-9) else 1.0 / hi


def _speed_count(a, lad_sum: float, n: float, coach: list[float], vals: dict[str, float]) -> tuple[float, float, float]:
    """(count, lowest, highest) [m/s] of the speeds of a speed_sweep (the default grid bounded with its refinement)."""
    if a.speeds is not None:
        return vals["analysis.speeds.num"], min(a.speeds.start, a.speeds.stop), max(a.speeds.start, a.speeds.stop)
    lo, hi = 40.0, 1.2 * vals["analysis.line_speed"]
    if hi <= lo:
        return 1.0, hi, hi
    base = math.ceil((hi - lo) / vals["analysis.speed_step"] - 1e-9) + 1.0
    if not a.refine or not coach:
        return base, lo, hi
    res = sum(D * (1 / lo - 1 / hi) * lad_sum + n for D in coach)  # resonances f_n D / i in [lo, hi]
    return max(base, min(base + 5 * res, (hi - lo) / 0.05 + 2)), lo, hi


def railway(exp: "Experiment") -> Work | None:
    """Modes, output samples, speeds and passages of ``train_passage`` / ``speed_sweep``."""
    from bridgesim.loads.train import trains_from_section

    m, a, ld = exp.model, exp.analysis, exp.load
    if ld.kind != "train":
        return None
    try:
        trains = trains_from_section(ld)
    except (ValueError, OSError):
        return None  # the row's check names the train input
    if not trains:
        return None
    L, f1 = _spans(exp)
    length, S = float(L.sum()), L.size
    lens = np.array([float(t.positions[-1]) for t in trains])
    counts_of = np.array([float(t.n_axles) for t in trains])
    # the custom train (load.axles or load.csv, last in the list): its axle count is a key of the cost
    custom = "load.csv" if ld.csv is not None else "load.axles" if ld.axles is not None else None
    coach = sorted({t.coach_length for t in trains if t.coach_length})
    npt = len(a.points) if a.points is not None else S
    passage = a.kind == "train_passage"
    if passage and ld.speed is None:
        return None
    fdef = default_max_frequency(exp, f1)
    vals: dict[str, float] = {}
    usual: dict[str, float] = {}
    if m.modes is None:
        vals["model.max_frequency"] = float(m.max_frequency) if m.max_frequency is not None else fdef
        usual["model.max_frequency"] = fdef
    else:
        vals["model.modes"], usual["model.modes"] = float(m.modes), min(float(m.modes), 10.0)
    n0, ftop0 = mode_count(vals, f1, fdef)
    if a.time_step is not None:
        vals["analysis.time_step"], usual["analysis.time_step"] = float(a.time_step), 1.0 / (20 * ftop0)
    else:
        vals["analysis.samples_per_period"], usual["analysis.samples_per_period"] = float(a.samples_per_period), 20.0
    vals["analysis.tail"] = float(a.tail) if a.tail is not None else 2.0 / float(f1.min())
    usual["analysis.tail"] = 2.0 / float(f1.min())
    if passage:
        vals["load.speed"], usual["load.speed"] = float(ld.speed), max(40.0, float(ld.speed))
    elif a.speeds is not None:
        vals["analysis.speeds.num"], usual["analysis.speeds.num"] = float(a.speeds.num), min(float(a.speeds.num), 100.0)
    else:
        vals["analysis.speed_step"], usual["analysis.speed_step"] = float(a.speed_step), 10 / 3.6
        vals["analysis.line_speed"], usual["analysis.line_speed"] = float(a.line_speed), min(float(a.line_speed), 100.0)

    if custom is not None:
        vals[custom], usual[custom] = counts_of[-1], min(counts_of[-1], 64.0)

    def cost(v: dict[str, float]) -> tuple[float, float, dict[str, float]]:
        n, f_top = mode_count(v, f1, fdef)
        ax = counts_of.copy()
        if custom is not None:
            ax[-1] = v[custom]
        axles = float(ax.sum())
        on_deck = ax * np.minimum(1.0, length / np.maximum(lens, 1e-9))  # axles on the deck at once, per train
        dt = v["analysis.time_step"] if "analysis.time_step" in v else 1.0 / (v["analysis.samples_per_period"] * f_top)
        tail = v["analysis.tail"]
        fe_b, fe_s = _fe_cost(f1, n, f_top)
        lad_sum = f1[0] * n * (n + 1) * (2 * n + 1) / 6 if S == 1 else n * f_top / 3
        if passage:
            speed = v["load.speed"]
            n_v, inv, n_t, ln = 1.0, 1.0 / speed, 1.0, float(lens[0])
            samples = ((ln + length) * inv + tail) / dt
            nbytes = samples * (16 + 36 * npt)
            step = 3e-8 + 8e-9 * n
        else:
            n_v, lo, hi = _speed_count(a, lad_sum, n, coach, v)
            inv, n_t, ln = n_v * _mean_inverse(lo, hi), float(len(trains)), float(lens.sum())
            samples = ((ln + n_t * length) * inv + n_t * n_v * tail) / dt
            grid = (float(lens.max()) + length) / (float(L.min()) / 100.0)  # static maxima: the train moved in L/100
            nbytes = 48.0 * n_t * n_v * npt + 24.0 * grid
            step = 2.5e-8 + 3e-9 * n
            fe_s += axles * npt * (100.0 * length / float(L.min()) * 2e-8 + 1e-5)  # static maxima, a Python loop
        nbytes += fe_b + 8.0 * n * (6 * S + 2 * npt) + 64.0 * axles * (S + 1)
        # each axle event (an axle crossing a support) restarts the modal forces of the axles on the deck
        events = float(np.sum(ax * (S + 1) * n * (1e-8 + 5e-9 * on_deck))) * n_v
        seconds = samples * step + events + fe_s
        counts = {"modes": n, "time samples": samples / (n_t * n_v), "axles": axles}
        if not passage:
            counts.update({"trains": n_t, "speeds": n_v})
        return nbytes, seconds, counts

    return Work(vals, usual, cost, units={"model.max_frequency": "Hz", "analysis.time_step": "s", "analysis.tail": "s",
                                          "load.speed": "m/s", "analysis.speed_step": "m/s", "analysis.line_speed": "m/s",
                                          "load.csv": "axles", "load.axles": "axles"},
                integer=frozenset({"analysis.samples_per_period", "analysis.speeds.num", "model.modes", "load.csv",
                                   "load.axles"}),
                resolved=frozenset(k for k, given in (("model.max_frequency", m.max_frequency), ("analysis.tail", a.tail))
                                   if given is None))


def _vehicle(spec, gravity: float):
    """The :class:`~bridgesim.loads.vehicles.Vehicle` of a ``load.vehicle`` spec (no bridge needed)."""
    from bridgesim.loads import vehicles as V

    k = spec.kind
    if k in ("moving_force", "moving_mass"):
        return V.moving_mass(1.0) if k == "moving_mass" else V.moving_force(1.0)
    if k == "sprung_mass":
        return V.sprung_mass(spec.mass, spec.stiffness, spec.damping)
    if k == "quarter_car":
        return V.quarter_car(spec.body_mass, spec.suspension_stiffness, spec.suspension_damping, spec.axle_mass,
                             spec.tyre_stiffness, spec.tyre_damping)
    if k == "half_car":
        return V.half_car(spec.body_mass, spec.pitch_inertia, [(x.position, x.suspension_stiffness, x.suspension_damping,
                                                                x.axle_mass, x.tyre_stiffness, x.tyre_damping)
                                                               for x in spec.axles])
    return V.truck_2axle() if k == "truck_2axle" else V.truck_5axle()


def road(exp: "Experiment") -> Work | None:
    """Modes, deck and approach steps, profile samples, speeds and realisations of the road rows."""
    from bridgesim.loads.vehicles import convoy

    a, ld = exp.analysis, exp.load
    if ld.kind != "vehicle":
        return None
    try:
        vehs = [_vehicle(ld.vehicle, ld.gravity)] + [_vehicle(c.vehicle, ld.gravity) for c in ld.convoy]
        veh = convoy(vehs, [c.spacing for c in ld.convoy])
        w_v = float(np.max(veh.natural_frequencies())) if veh.n_dof else 0.0
    except (ValueError, np.linalg.LinAlgError):
        return None  # the row's check names the vehicle
    if not math.isfinite(w_v):
        return None
    L, f1 = _spans(exp)
    length = float(L.sum())
    na, nv, rigid = veh.n_axles, veh.n_dof, bool(np.any(veh.rigid_mass > 0))
    r = ld.roughness
    iso = r.kind == "iso8608"
    mc = a.kind == "vbi_monte_carlo"
    if not mc and ld.speed is None:
        return None
    npt = 1 if mc else len(a.points or [0])
    fdef = default_max_frequency(exp, f1)
    vals: dict[str, float] = {"load.approach": float(ld.approach), "load.profile_spacing": float(ld.profile_spacing),
                              "analysis.free_vibration": float(a.free_vibration)}
    usual: dict[str, float] = {"load.approach": 50.0, "load.profile_spacing": 0.02, "analysis.free_vibration": 0.0}
    if exp.model.modes is None:
        vals["model.max_frequency"] = float(exp.model.max_frequency) if exp.model.max_frequency is not None else fdef
        usual["model.max_frequency"] = fdef
    else:
        vals["model.modes"], usual["model.modes"] = float(exp.model.modes), min(float(exp.model.modes), 10.0)
    if mc:
        vals["analysis.realisations"], usual["analysis.realisations"] = float(a.realisations), 100.0
        vals["analysis.speeds.num"], usual["analysis.speeds.num"] = float(a.speeds.num), min(float(a.speeds.num), 13.0)
        v_lo, v_hi = min(a.speeds.start, a.speeds.stop), max(a.speeds.start, a.speeds.stop)
    else:
        vals["load.speed"], usual["load.speed"] = float(ld.speed), max(10.0, float(ld.speed))
    for key, given in (("analysis.dt", a.dt), ("analysis.approach_dt", a.approach_dt)):
        if given is not None:
            vals[key] = float(given)

    def limits(v: dict[str, float], s: float) -> float:
        """min(0.25/omega_veh, 1/(10 v n_max)) [s] at speed s (inf on a smooth road under a force)."""
        dx = v["load.profile_spacing"]
        n_max = r.band[1] if iso else 2.0 / r.length if r.kind in ("bump", "ramp") else 1 / (4 * dx) if r.kind == "csv" else 0.0
        return min(0.25 / w_v if w_v > 0 else math.inf, 1 / (10 * s * n_max) if n_max > 0 else math.inf)

    def steps(v: dict[str, float], f_top: float, s: float) -> tuple[float, float]:
        """(dt, approach_dt) [s] at speed s: given, or the defaults of bridgesim.analyses.road.study.step_sizes."""
        lim = limits(v, s)
        return (v.get("analysis.dt", min(1 / (2 * math.pi * f_top), lim)),
                v.get("analysis.approach_dt", lim if math.isfinite(lim) else 0.05))

    auto = {k: x for k, x in vals.items() if k not in ("analysis.dt", "analysis.approach_dt")}
    dt0, adt0 = steps(auto, mode_count(auto, f1, fdef)[1], v_hi if mc else float(ld.speed))
    usual.update({"analysis.dt": dt0, "analysis.approach_dt": adt0})

    def cost(v: dict[str, float]) -> tuple[float, float, dict[str, float]]:
        n, f_top = mode_count(v, f1, fdef)
        dx, approach, free = v["load.profile_spacing"], v["load.approach"], v["analysis.free_vibration"]
        lo, hi = (v_lo, v_hi) if mc else (v["load.speed"],) * 2
        n_v = v["analysis.speeds.num"] if mc else 1.0
        reals = v["analysis.realisations"] if mc else 1.0
        speeds = np.linspace(lo, hi, int(min(n_v, 64)))
        dt = steps(v, f_top, hi)[0]
        deck = ((veh.length + length) / speeds + free) / dt
        app = np.array([approach / s / max(dt, steps(v, f_top, s)[1]) for s in speeds])
        rows = 2 * float(deck.max()) + 1
        tables = 8.0 * (n_v * (3 if rigid else 2) + 13) * rows * na * n
        n_x = (approach + 2 * veh.length + 4 + length + hi * free) / dx + 2
        nfft = 2.0 ** math.ceil(math.log2(2 * n_x))
        per_real = 24 * n_x + 16 * nfft if iso else 40 * n_x
        block = max(1.0, min(reals, math.floor(2e8 / (16 * n_x))))
        nbytes = tables + block * per_real + 8.0 * n * (6 * L.size + 2)
        nbytes += 8 * n_v * reals * (npt + 4) * 4 if mc else 8 * (deck.max() + 1) * (6 * (n + nv) + 3 * na + 4 * npt)
        c = 2e-8 if mc else 1e-7
        rk4_steps = reals * n_v * float(np.mean(deck * (n + nv) * max(na, 1) + app * (nv + 4) * max(na, 1)))
        seconds = rk4_steps * c + reals * (4e-9 * nfft * math.log2(nfft) + 1e-4 if iso else 1e-8 * n_x)
        counts = {"modes": n, "deck steps": float(deck.max()), "approach steps": float(app.max()), "profile samples": n_x}
        if mc:
            counts.update({"speeds": n_v, "realisations": reals})
        return nbytes, seconds, counts

    return Work(vals, usual, cost, units={"load.approach": "m", "load.profile_spacing": "m", "analysis.free_vibration": "s",
                                          "model.max_frequency": "Hz", "load.speed": "m/s", "analysis.dt": "s",
                                          "analysis.approach_dt": "s"},
                integer=frozenset({"analysis.realisations", "analysis.speeds.num", "model.modes"}),
                resolved=frozenset({"model.max_frequency"} if exp.model.max_frequency is None else ()))
