"""Pasternak track experiments (thesis III-3-1): averaging (165) against fractional integration of (157),
force-response folds, the Melnikov threshold (174) and the fractional basin (Fig. 29), through the config layer."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bridgesim.analyses.layouts import BOUNDED, ESCAPED_NEGATIVE, ESCAPED_POSITIVE, basin_flags
from bridgesim.analyses.pasternak import averaging as av
from bridgesim.analyses.pasternak import melnikov as mel
from bridgesim.config import validate
from bridgesim.experiments import ExperimentError, check, derived_parameters, run_analysis
from bridgesim.experiments.pasternak import resolve
from bridgesim.models import pasternak as model

TABLE_V = {"length": 628.1, "youngs_modulus": 200e9, "area": 4.8, "density": 7850.0, "inertia": 12.0,
           "foundation_stiffness": 202.66, "foundation_damping": 192.0, "shear_viscosity": 5e6, "shear_modulus": 5e5}
SOLVER = {"kind": "fractional", "method": "gl", "dt": 0.02, "t_end": 700.0, "transient": 450.0}


def _exp(analysis: dict, *, alpha: float = 0.25, load: dict | None = None, model_: dict | None = None,
         solver: dict | None = None):
    cfg = {
        "model": model_ or {"kind": "pasternak", "physical": TABLE_V, "dimensionless": {"alpha": alpha}},
        "load": load or {"kind": "moving_loads", "count": 16, "spacing": 1 / 15, "physical": {"weight": 350e3}},
        "analysis": analysis,
        "solver": solver or SOLVER,
    }
    return validate(cfg)


def test_physical_input_gives_the_groups_of_table_v_and_lam_follows_the_order():
    exp = _exp({"kind": "frequency_response", "Omega": {"start": 0.9, "stop": 1.2, "num": 4}}, alpha=0.5)
    d = derived_parameters(exp)
    tv = model.table_v()
    g = model.dimensionless_groups(tv, alpha=0.5, N=16, d=tv.L / 15)
    for k in ("xi", "Omega0_sq", "beta", "lam", "P0", "F0N", "G0N", "eta", "omega0"):
        assert d[k].value == pytest.approx(getattr(g, k), rel=1e-12), k
    s = resolve(exp)
    # lam = eta omega0^alpha (153): other orders rescale it; a dimensionless lam override is held fixed
    assert float(s.lam_at(0.9)) == pytest.approx(g.eta * g.omega0**0.9)
    fixed = resolve(_exp({"kind": "frequency_response", "Omega": {"start": 0.9, "stop": 1.2, "num": 4}},
                         model_={"kind": "pasternak", "physical": TABLE_V, "dimensionless": {"alpha": 0.5, "lam": 0.03}}))
    assert float(fixed.lam_at(0.9)) == 0.03


def test_averaging_matches_fractional_integration_within_two_percent_away_from_the_resonance_jump():
    """Fig. 23 for alpha = 0.25: Eq. (165) against GL integration of (157) with full memory, one ensemble."""
    exp = _exp({"kind": "frequency_response", "method": "both", "Omega": {"start": 0.8, "stop": 1.4, "num": 13}})
    r = run_analysis(exp)
    Om = r.coords["Omega"].data
    amp, sim = r.variables["amplitude"].data, r.variables["amplitude_simulated"].data
    assert r.variables["stable"].data.dtype == np.int8
    assert list(r.variables["stable"].attrs["flag_values"]) == [-1, 0, 1]
    single = np.isfinite(amp).sum(axis=1) == 1
    away = single & (np.abs(Om - 1.04) > 0.05)
    assert away.sum() >= 9
    rel = np.abs(sim[away] - amp[away, 0]) / amp[away, 0]
    assert rel.max() < 0.02, rel.max()


def test_force_response_folds_bracket_the_bistable_range_and_the_two_starts_land_on_different_branches():
    """Fig. 26 (alpha = 0.8, Omega = 0.9, N = 3, d = L/2): three branches only for P01 < P0 < P02;
    inside, the integration from rest stays low and the one from the upper averaged state stays high."""
    def run(start: float, stop: float, num: int):
        return run_analysis(_exp({"kind": "force_response", "Omega": 0.9, "method": "both",
                                  "P0": {"start": start, "stop": stop, "num": num}},
                                 alpha=0.8, load={"kind": "moving_loads", "count": 3, "spacing": 0.5}))

    r = run(0.02, 0.065, 4)  # P0 = 0.02 (below P01), 0.035, 0.05, 0.065 (bistable)
    hi = run(0.10, 0.10, 1)  # above P02 (from rest, larger loads overshoot the saddle)
    P01, P02 = float(r.variables["P01"].data), float(r.variables["P02"].data)
    s = resolve(_exp({"kind": "force_response"}, alpha=0.8, load={"kind": "moving_loads", "count": 3, "spacing": 0.5}))
    lf = float(model.load_factor(3, 0.5))
    assert (P01, P02) == pytest.approx(av.folds(0.9, av.Coefficients(s.xi, s.Omega0_sq, s.beta, float(s.lam_at(0.8)), 0.8), lf))
    assert 0.02 < P01 < 0.035 and 0.065 < P02 < 0.10
    assert r.variables["amplitude_simulated"].dims == ("P0", "start")
    amps = np.concatenate([r.variables["amplitude"].data, hi.variables["amplitude"].data])
    stab = np.concatenate([r.variables["stable"].data, hi.variables["stable"].data])
    sims = np.concatenate([r.variables["amplitude_simulated"].data, hi.variables["amplitude_simulated"].data])
    assert list(np.isfinite(amps).sum(axis=1)) == [1, 3, 3, 3, 1]
    for i in (1, 2, 3):
        assert list(stab[i]) == [1, 0, 1]  # the middle branch is the saddle
        assert sims[i, 0] == pytest.approx(amps[i, 0], rel=0.03)  # from rest: lower branch
        assert sims[i, 1] == pytest.approx(amps[i, 2], rel=0.03)  # from the upper state: upper branch
    for i in (0, 4):
        assert sims[i, 0] == pytest.approx(sims[i, 1], rel=1e-3)  # one attractor outside [P01, P02]
        assert sims[i, 0] == pytest.approx(amps[i, 0], rel=0.03)


def test_force_response_families_equal_single_curves():
    """One curve per alpha (axis Omega) equals the frequency response at that order; one per N (axis d/L)
    equals Eq. (165) with F = P0 |sin(N tau0)/sin(tau0)|."""
    Om = {"start": 0.9, "stop": 1.3, "num": 9}
    fam = run_analysis(_exp({"kind": "force_response", "axis": "Omega", "values": Om, "alpha": [0.3, 0.9]}))
    assert fam.variables["amplitude"].dims == ("Omega", "alpha", "branch")
    for j, al in enumerate((0.3, 0.9)):
        one = run_analysis(_exp({"kind": "frequency_response", "Omega": Om}, alpha=al))
        np.testing.assert_allclose(fam.variables["amplitude"].data[:, j], one.variables["amplitude"].data, equal_nan=True)
        np.testing.assert_array_equal(fam.variables["stable"].data[:, j], one.variables["stable"].data)
    exp = _exp({"kind": "force_response", "axis": "spacing", "Omega": 1.14, "values": {"start": 0.05, "stop": 0.95, "num": 7},
                "count": [2, 16]}, alpha=0.8)
    r = run_analysis(exp)
    s = resolve(exp)
    d = r.coords["spacing"].data
    for j, N in enumerate((2, 16)):
        F = s.P0 * model.load_factor(N, d)
        ref = av.steady_states(1.14, av.Coefficients(s.xi, s.Omega0_sq, s.beta, s.lam, 0.8), F).amplitude
        np.testing.assert_allclose(r.variables["amplitude"].data[:, j], ref, rtol=1e-10, atol=1e-12, equal_nan=True)


@pytest.mark.parametrize("formula", ["corrected", "thesis"])
def test_melnikov_run_equals_the_analysis_function(formula):
    exp = _exp({"kind": "melnikov", "formula": formula, "Omega": {"start": 0.3, "stop": 2.0, "num": 5},
                "alpha": [0.1, 0.5, 1.0]}, load={"kind": "moving_loads", "count": 6, "spacing": 0.2})
    r = run_analysis(exp)
    s = resolve(exp)
    Om = r.coords["Omega"].data
    assert r.variables["P0cr"].dims == ("Omega", "alpha")
    for j, al in enumerate((0.1, 0.5, 1.0)):
        ref = mel.P0cr(Om, av.Coefficients(s.xi, s.Omega0_sq, s.beta, s.eta * s.omega0**al, al), 6, 0.2, formula=formula)
        np.testing.assert_allclose(r.variables["P0cr"].data[:, j], ref, rtol=1e-13)
    # Fig. 28(c): a sweep of eta sets lam = eta omega0^alpha
    e2 = _exp({"kind": "melnikov", "formula": formula, "Omega": [1.14], "alpha": [0.5], "eta": [0.0, 0.1]},
              load={"kind": "moving_loads", "count": 6, "spacing": 0.2})
    r2 = run_analysis(e2)
    for k, eta in enumerate((0.0, 0.1)):
        ref = mel.P0cr(1.14, av.Coefficients(s.xi, s.Omega0_sq, s.beta, eta * s.omega0**0.5, 0.5), 6, 0.2, formula=formula)
        assert float(r2.variables["P0cr"].data[0, 0, k]) == pytest.approx(float(ref), rel=1e-13)


def test_time_history_reaches_the_averaged_amplitude_and_gl_agrees_with_abm():
    load = {"kind": "moving_loads", "count": 16, "spacing": 1 / 15, "physical": {"weight": 350e3}}
    an = {"kind": "time_history", "Omega": 1.2, "output_every": 5}
    gl = run_analysis(_exp(an, alpha=0.5, load=load))
    abm = run_analysis(_exp(an, alpha=0.5, load=load, solver={**SOLVER, "method": "abm"}))
    s = resolve(_exp(an, alpha=0.5, load=load))
    F = s.P0 * float(model.load_factor(16, 1 / 15))
    ref = av.amplitude_roots(1.2, av.Coefficients(s.xi, s.Omega0_sq, s.beta, s.lam, 0.5), F)[0]
    assert np.isfinite(ref).sum() == 1
    a_gl, a_abm = float(gl.variables["steady_amplitude"].data), float(abm.variables["steady_amplitude"].data)
    assert a_gl == pytest.approx(ref, rel=0.02)
    assert a_abm == pytest.approx(a_gl, rel=0.01)
    t = gl.coords["time"].data
    assert gl.variables["displacement"].data.shape == t.shape == gl.variables["fractional_derivative"].data.shape
    assert int(gl.variables["escaped"].data) == 0


def test_fractional_basin_has_three_outcomes_with_finite_entropies_in_range():
    """Fig. 29 on a coarse grid: the centre is safe, far initial states escape on their own side."""
    exp = _exp({"kind": "basin", "Omega": 1.14, "theta0": {"start": -1.6, "stop": 1.6, "num": 20},
                "y0": {"start": -1.6, "stop": 1.6, "num": 20}, "box": 4, "perturbation": 0.01},
               alpha=0.5, load={"kind": "moving_loads", "count": 6, "spacing": 0.2, "P0": 0.02},
               solver={"kind": "fractional", "method": "gl", "dt": 0.05, "t_end": 120.0, "escape_factor": 3.0})
    r = run_analysis(exp)
    b = r.variables["basin"]
    assert b.dims == ("y0", "theta0") and b.data.dtype == np.int8
    assert list(b.attrs["flag_values"]) == list(basin_flags()["flag_values"])
    assert b.attrs["flag_meanings"] == "escaped_negative escaped_positive bounded"  # as for the cable-stayed deck
    assert set(np.unique(b.data)) == {ESCAPED_NEGATIVE, ESCAPED_POSITIVE, BOUNDED}
    th, v = r.coords["theta0"].data, r.coords["y0"].data
    centre = b.data[np.argmin(np.abs(v)), np.argmin(np.abs(th))]
    assert centre == BOUNDED
    # (+1.6, +1.6) runs off to +, (-1.6, -1.6) to -
    assert b.data[-1, -1] == ESCAPED_POSITIVE and b.data[0, 0] == ESCAPED_NEGATIVE
    safe = float(r.variables["safe_fraction"].data)
    assert safe == pytest.approx(float((b.data == BOUNDED).mean()))
    unc = float(r.variables["uncertain_fraction"].data)
    Sb, Sbb = float(r.variables["basin_entropy"].data), float(r.variables["boundary_basin_entropy"].data)
    assert 0 < safe < 1 and 0 <= unc < 0.5
    assert 0 < Sb <= Sbb <= math.log(3) + 1e-12



def _basin_exp(n: int, t_end: float, perturbation: float = 0.05):
    return _exp({"kind": "basin", "Omega": 1.14, "theta0": {"start": -1.6, "stop": 1.6, "num": n},
                 "y0": {"start": -1.6, "stop": 1.6, "num": n}, "box": 4, "perturbation": perturbation},
                alpha=0.5, load={"kind": "moving_loads", "count": 6, "spacing": 0.2, "P0": 0.02},
                solver={"kind": "fractional", "method": "gl", "dt": 0.05, "t_end": t_end, "escape_factor": 3.0})


def test_large_fractional_basin_samples_its_uncertainty_cells_and_stores_the_binomial_error():
    r = run_analysis(_basin_exp(66, 6.0))  # 4356 cells > 4096: the test re-runs 4096 of them
    v = r.variables["uncertain_fraction_stderr"]
    assert v.attrs["cells_sampled"] == 4096 and v.attrs["cells"] == 66 * 66
    f = float(r.variables["uncertain_fraction"].data)
    assert 0 < f < 1
    assert float(v.data) == pytest.approx(math.sqrt(f * (1 - f) / 4096), rel=1e-12)


@pytest.mark.slow
def test_sampled_fractional_uncertain_fraction_agrees_with_every_cell_perturbed_within_four_standard_errors():
    from bridgesim.analyses import basin as bas
    from bridgesim.analyses import basin_metrics
    from bridgesim.analyses.fractional import FractionalSettings
    from bridgesim.analyses.pasternak import simulation as sim

    exp = _basin_exp(150, 30.0)  # 22 500 cells: a random fifth (4500) is re-run
    r = run_analysis(exp)
    f = float(r.variables["uncertain_fraction"].data)
    err = float(r.variables["uncertain_fraction_stderr"].data)
    assert r.variables["uncertain_fraction_stderr"].attrs["cells_sampled"] == 4500
    # every cell perturbed, by the same classification but other random directions
    s, st = resolve(exp), FractionalSettings.of(exp.solver)
    a = exp.analysis
    Om = float(r.attrs["Omega"])
    from bridgesim.models.pasternak import forcing_sums

    F0N, G0N = forcing_sums(float(r.attrs["P0"]), s.count, s.spacing)
    rows = s.param_rows(1, lam=float(r.attrs["lam"]), F0N=F0N, G0N=G0N, Omega=Om)

    def classify(points: np.ndarray) -> np.ndarray:
        res = sim.integrate(s, np.repeat(np.atleast_2d(rows), points.shape[0], axis=0), points, st,
                            output_every=st.n_steps, progress=lambda d, t: None)
        return bas.classify(res.final, res.escaped)[0]

    pts = bas.grid(a.theta0.values(), a.y0.values())
    f_all = basin_metrics.uncertain_fraction_from_classifier(classify, pts, a.perturbation, rng=7)
    err_all = math.sqrt(f_all * (1 - f_all) / pts.shape[0])
    assert 0.01 < f_all < 0.5
    assert abs(f - f_all) < 4 * math.hypot(err, err_all)

def _bad(analysis: dict, **kw) -> set[str]:
    exp = _exp(analysis, **kw)
    keys = {k for k, _ in check(exp)}
    with pytest.raises(ExperimentError) as ei:
        run_analysis(exp)
    keys.add(ei.value.key)
    return keys


FR = {"kind": "frequency_response", "Omega": {"start": 0.9, "stop": 1.1, "num": 3}}


@pytest.mark.parametrize(
    ("analysis", "kw", "key"),
    [
        (FR, {"model_": {"kind": "pasternak", "physical": TABLE_V}}, "model.dimensionless.alpha"),
        (FR, {"model_": {"kind": "pasternak", "dimensionless": {"alpha": 0.5, "Omega0_sq": 1.1, "beta": -0.9, "lam": 0.05}},
              "load": {"kind": "moving_loads", "count": 2, "spacing": 1.0, "P0": 0.01}}, "model.dimensionless.xi"),
        (FR, {"load": {"kind": "moving_loads", "count": 16, "spacing": 1 / 15}}, "load.P0"),
        ({"kind": "frequency_response"}, {}, "analysis.Omega"),
        ({"kind": "time_history"}, {}, "analysis.Omega"),
        (FR, {"load": {"kind": "moving_loads", "count": 2, "spacing": 1.0, "P0": 0.01}}, "load.spacing"),
        ({"kind": "basin", "Omega": 1.0, "theta0": {"start": -1.0, "stop": 1.0, "num": 11},  # 101 x 101 cells need 11 GiB
          "y0": {"start": -1.0, "stop": 1.0, "num": 11}}, {"model_": {"kind": "pasternak", "physical": TABLE_V,
                                                      "dimensionless": {"alpha": 0.5, "beta": 0.2}}}, "model.dimensionless.beta"),
        ({"kind": "force_response", "axis": "eta"}, {}, "analysis.values"),
        ({"kind": "force_response", "alpha": [0.5], "count": [2]}, {}, "analysis.count"),
        ({"kind": "force_response", "alpha": [0.5, 1.5]}, {}, "analysis.alpha"),
        ({"kind": "force_response", "axis": "eta", "values": {"start": 0, "stop": 1, "num": 3}},
         {"model_": {"kind": "pasternak", "physical": TABLE_V, "dimensionless": {"alpha": 0.5, "lam": 0.1}}}, "analysis.axis"),
        ({"kind": "time_history", "Omega": 1.0}, {"alpha": 1.0, "solver": {**SOLVER, "method": "abm"}}, "solver.method"),
        ({"kind": "melnikov", "eta": [0.1]}, {"model_": {"kind": "pasternak", "physical": TABLE_V,
                                                         "dimensionless": {"alpha": 0.5, "lam": 0.1}}}, "analysis.eta"),
    ],
)
def test_bad_inputs_are_reported_under_the_key_to_change(analysis, kw, key):
    assert key in _bad(analysis, **kw)


@pytest.mark.slow
def test_every_order_of_fig23_matches_averaging_on_both_branches_of_the_resonance():
    """Fig. 23 family (alpha = 0.25 ... 1) on 41 frequencies: the integrations from rest and from the upper
    averaged state land within 3 % of the lowest and highest stable branches at every frequency not adjacent to a fold."""
    exp = _exp({"kind": "force_response", "axis": "Omega", "values": {"start": 0.7, "stop": 1.5, "num": 41},
                "alpha": [0.25, 0.5, 0.75, 1.0], "method": "both"}, solver={**SOLVER, "t_end": 1000.0, "transient": 600.0})
    r = run_analysis(exp)
    amp, st = r.variables["amplitude"].data, r.variables["stable"].data
    sim = r.variables["amplitude_simulated"].data
    Om = r.coords["Omega"].data
    checked = 0
    for j in range(4):
        for i in range(Om.size):
            stable = amp[i, j][st[i, j] == 1]
            n = np.isfinite(amp[max(i - 1, 0):i + 2, j]).sum(axis=1)
            if np.any(n != n[0]):  # next to a fold the upper and middle branches merge: averaging is O(1)-sensitive
                continue
            assert sim[i, j, 0] == pytest.approx(stable.min(), rel=0.03)
            assert sim[i, j, 1] == pytest.approx(stable.max(), rel=0.03)
            checked += 1
    assert checked >= 150


def test_analyses_that_integrate_nothing_check_and_run_without_a_solver_section():
    """averaging-only responses and the Melnikov threshold read no solver: the module copes with ``solver = None``."""
    from bridgesim.experiments import pasternak as P

    fr = {"kind": "frequency_response", "method": "averaging", "Omega": {"start": 0.9, "stop": 1.3, "num": 5}}
    mk = {"kind": "melnikov", "Omega": {"start": 0.5, "stop": 1.5, "num": 5}}
    for analysis, fn in ((fr, P.frequency_response), (mk, P.melnikov)):
        cfg = {"model": {"kind": "pasternak", "physical": TABLE_V, "dimensionless": {"alpha": 0.5}},
               "load": {"kind": "moving_loads", "count": 6, "spacing": 0.2, "physical": {"weight": 350e3}},
               "analysis": analysis}
        exp = validate(cfg)
        assert exp.solver is None and P.check(exp) == []
        r = fn(exp, lambda *a: None)
        ref = fn(validate({**cfg, "solver": SOLVER}), lambda *a: None)
        for name, v in r.variables.items():
            np.testing.assert_array_equal(v.data, ref.variables[name].data)
