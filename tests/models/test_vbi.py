"""Vehicle-bridge interaction kernel (bridgesim.models.vbi) against independent references."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import oracles
import pytest

sys.path.insert(0, str(Path(__file__).parent))
from vbi_fixtures import SimplySupportedModes  # noqa: E402

from bridgesim.loads import roughness as R  # noqa: E402
from bridgesim.loads import vehicles as V  # noqa: E402
from bridgesim.models import vbi  # noqa: E402

# Yang & Yau (1997) bridge: L = 25 m, E = 2.87 GPa, I = 2.9 m^4, m = 2303 kg/m
L, EI, MASS = 25.0, 2.87e9 * 2.9, 2303.0


def _flat(approach: float = 0.0, vehicle_length: float = 0.0, n: int = 1) -> R.ProfileGrid:
    return R.profile_grid(R.FlatProfile(), -approach - vehicle_length - 2, L + 60, 0.02, n, np.random.SeedSequence(0))


def _history(system, speed, dt, grid, approach=0.0, points=(L / 2,), free=0.0):
    tab = vbi.passage_tables(system, np.array([speed]), dt, approach, free)
    z0 = vbi.initial_vehicle_state(system, grid, approach)
    return tab, vbi.run_history(system, tab, grid, z0, np.asarray(points, float))


def _midspan(system, h):
    nm = len(system.modes.omega)
    return h.state[:, :nm] @ system.shapes(np.array([L / 2]))[:, 0]


def test_moving_force_matches_frybas_closed_form_series():
    """Undamped beam under a constant moving force: Fryba's series, 10 modes, to 1e-6 of the peak."""
    modes = SimplySupportedModes(L, EI, MASS, 10)
    p, v = 5750 * 9.80665, 27.78
    system = vbi.VbiSystem(modes, L, V.moving_force(p))
    _, h = _history(system, v, 1e-4, _flat())
    w1 = modes.omega[0]
    om = math.pi * v / L
    al = om / w1
    v0 = 2 * p * L**3 / (math.pi**4 * EI)
    t = h.time
    ref = np.zeros_like(t)
    for n in range(1, 11):
        ref += v0 / (n**2 * (n**2 - al**2)) * (np.sin(n * om * t) - al / n * np.sin(n * n * w1 * t)) * math.sin(n * math.pi / 2)
    u = -_midspan(system, h)
    assert np.max(np.abs(u - ref)) < 1e-6 * np.max(np.abs(ref))


@pytest.mark.parametrize("speed", [15.0, 40.0])
def test_sprung_mass_tends_to_moving_mass_when_stiff_and_to_moving_force_when_soft(speed):
    """Frýba's limits: k -> infinity gives the moving mass (inertia + convective terms), k -> 0 the moving force."""
    modes = SimplySupportedModes(L, EI, MASS, 6)
    m = 20_000.0
    grid = _flat()
    mass_sys = vbi.VbiSystem(modes, L, V.moving_mass(m))
    force_sys = vbi.VbiSystem(modes, L, V.moving_force(m * 9.80665))
    ref_mass = -_midspan(mass_sys, _history(mass_sys, speed, 2e-5, grid)[1])
    ref_force = -_midspan(force_sys, _history(force_sys, speed, 2e-5, grid)[1])
    scale = np.max(np.abs(ref_force))
    # the moving mass differs visibly from the moving force here, so the limits are distinguishable
    assert np.max(np.abs(ref_mass - ref_force)) > 0.02 * scale

    def err(k, ref):
        s = vbi.VbiSystem(modes, L, V.sprung_mass(m, k, 0.0))
        return np.max(np.abs(-_midspan(s, _history(s, speed, 2e-5, grid)[1]) - ref)) / scale

    stiff = [err(k, ref_mass) for k in (1e10, 1e11)]
    soft = [err(k, ref_force) for k in (1e3, 1e2)]
    assert stiff[1] < stiff[0] and stiff[1] < 2e-3
    assert soft[1] < soft[0] and soft[1] < 2e-3


def _energy_terms(system, tab, h, grid):
    veh = system.vehicle
    nm, nv = len(system.modes.omega), veh.n_dof
    om = system.modes.omega
    q, qd = h.state[:, :nm], h.state[:, nm:2 * nm]
    z, zd = h.state[:, 2 * nm:2 * nm + nv], h.state[:, 2 * nm + nv:]
    phi = tab.phi[0, : 2 * tab.n_steps[0] + 1 : 2]  # (nodes, na, nm)
    dphi = tab.dphi[0, : 2 * tab.n_steps[0] + 1 : 2]
    x = tab.positions(0, veh.axle_offset)
    r, rp, _ = grid(x, 0)
    w = np.einsum("kan,kn->ka", phi, q)
    delta = w + r - z[:, veh.axle_dof]
    energy = (0.5 * np.sum(qd**2 + om**2 * q**2, axis=1) + 0.5 * np.einsum("ki,ij,kj->k", zd, veh.mass, zd)
              + 0.5 * np.einsum("ki,ij,kj->k", z, veh.stiffness, z) + 0.5 * np.sum(veh.tyre_stiffness * delta**2, axis=1))
    v = tab.speeds[0]
    power = np.sum(-system.static_loads * np.einsum("kan,kn->ka", phi, qd)
                   + v * veh.tyre_stiffness * delta * (np.einsum("kan,kn->ka", dphi, q) + rp), axis=1)
    return energy, power


def test_energy_balance_of_the_undamped_coupled_system():
    """dE/dt = sum_a [-W_a phi_a.qdot + v k_t delta_a (phi_a'.q + r_a')] for an undamped half car on a bump."""
    from scipy.integrate import simpson

    modes = SimplySupportedModes(L, EI, MASS, 4)
    veh = V.half_car(12_000.0, 40_000.0, [(2.0, 4e5, 0.0, 700.0, 1.75e6, 0.0), (-3.0, 6e5, 0.0, 900.0, 1.75e6, 0.0)])
    system = vbi.VbiSystem(modes, L, veh)
    grid = R.profile_grid(R.Bump(0.02, 2.0, 8.0), -10, L + 20, 0.01, 1, np.random.SeedSequence(0))
    tab, h = _history(system, 20.0, 2e-4, grid)
    energy, power = _energy_terms(system, tab, h, grid)
    # while both axles are on the deck (phi' jumps at the supports would make the quadrature first order)
    x = tab.positions(0, veh.axle_offset)
    on = np.flatnonzero(np.all((x >= 0) & (x <= L), axis=1))
    assert on.size > 4000 and np.all(np.diff(on) == 1)
    k0, k1 = on[0], on[-1] + 1
    work = simpson(power[k0:k1], x=h.time[k0:k1])
    change = energy[k1 - 1] - energy[k0]
    assert abs(change) > 0.1 * np.max(energy)  # the energy does change: the balance is not trivial
    assert abs(change - work) < 1e-6 * np.max(energy)


def test_kernel_matches_converged_solve_ivp_on_a_continuous_beam():
    """Truck on a rough two-span continuous beam: RK4 kernel vs DOP853 at rtol 1e-10, 1e-6 of the peak."""
    from scipy.integrate import solve_ivp

    from bridgesim.models.beam import BeamParameters, beam_modes

    modes = beam_modes(BeamParameters(spans=(20.0, 25.0), bending_stiffness=2.0e10, mass_per_length=9000.0,
                                      damping=0.02, modes=4))
    length = float(modes.length)
    veh = V.truck_2axle()
    system = vbi.VbiSystem(modes, length, veh)
    grid = R.profile_grid(R.Iso8608("A"), -veh.length - 3, length + 40, 0.02, 1, np.random.SeedSequence(5))
    dt = 1e-4
    tab = vbi.passage_tables(system, np.array([25.0]), dt, 0.0)
    z0 = vbi.initial_vehicle_state(system, grid, 0.0)
    h = vbi.run_history(system, tab, grid, z0, np.array([10.0]))
    y0 = np.concatenate([np.zeros(8), z0[0], np.zeros(veh.n_dof)])
    f = oracles.coupled_rhs(system, 25.0, 0.0, grid)
    sol = solve_ivp(f, (0.0, h.time[-1]), y0, t_eval=h.time, method="DOP853", rtol=1e-10, atol=1e-13,
                    max_step=0.01)
    phi_p = system.shapes(np.array([10.0]))[:, 0]
    u_k, u_i = h.state[:, :4] @ phi_p, sol.y[:4].T @ phi_p
    assert np.max(np.abs(u_k - u_i)) < 1e-6 * np.max(np.abs(u_i))
    # tyre forces too
    assert np.max(np.abs(h.state[:, 8:12] - sol.y[8:12].T)) < 1e-6 * np.max(np.abs(sol.y[8:12]))


def test_rk4_scheme_converges_with_order_four():
    """Errors of the coupled solution at dt, dt/2, dt/4 against dt/32: observed order 4 +- 0.3."""
    modes = SimplySupportedModes(L, EI, MASS, 3, 0.02)
    system = vbi.VbiSystem(modes, L, V.truck_2axle())
    grid = _flat(vehicle_length=5.0)
    base = 2e-3  # h omega_max = 0.2 (axle hop): the asymptotic range
    ref_tab, ref = _history(system, 20.0, base / 32, grid)
    ends = []
    for k in range(3):
        dt = base / 2**k
        tab, h = _history(system, 20.0, dt, grid)
        stride = 2 ** (5 - k)
        assert tab.n_steps[0] * stride == ref_tab.n_steps[0]
        ends.append(np.max(np.abs(h.state - ref.state[::stride])))
    orders = np.log2(np.array(ends[:-1]) / np.array(ends[1:]))
    assert np.all(np.abs(orders - 4.0) < 0.3), orders


def test_quasi_static_passage_gives_unit_daf():
    """At walking speed the dynamic deflection equals the static influence line (DAF -> 1)."""
    modes = SimplySupportedModes(L, EI, MASS, 5, 0.05)
    system = vbi.VbiSystem(modes, L, V.truck_2axle())
    grid = _flat(vehicle_length=5.0)
    tab = vbi.passage_tables(system, np.array([0.5]), 2e-3, 0.0)
    z0 = vbi.initial_vehicle_state(system, grid, 0.0)
    out = vbi.run_batch(system, tab, grid, z0, np.array([L / 2]))
    st = -vbi.static_response(system, tab, 0, np.array([L / 2]))[:, 0]
    assert abs(out["max_deflection"][0, 0, 0] / st.max() - 1.0) < 5e-3
    # and the static influence line itself: two 60.3 kN axles 5 m apart, PL^3/(48EI) superposition
    w = system.static_loads
    x = np.linspace(0, L, 2001)
    b = L / 2

    def defl(a):  # deflection at b under a unit load at a (simply supported, Euler-Bernoulli)
        a = np.asarray(a)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        return lo * (L - hi) * (L**2 - lo**2 - (L - hi) ** 2) / (6 * EI * L)

    exact = max(w[0] * defl(x) + w[1] * defl(x - 5.0) * (x - 5.0 >= 0) for _ in [0]).max()
    assert abs(st.max() / exact - 1.0) < 5e-3


def test_loss_of_contact_is_detected_counted_and_clipped_when_unilateral():
    """A 10 cm bump at 30 m/s throws the light quarter car off the road."""
    modes = SimplySupportedModes(L, EI, MASS, 4, 0.02)
    qc = V.quarter_car(400.0, 3e4, 2e3, 50.0, 2e5, 0.0)
    grid = R.profile_grid(R.Bump(0.10, 1.0, 10.0), -5, L + 10, 0.01, 1, np.random.SeedSequence(0))
    bil = vbi.VbiSystem(modes, L, qc)
    _, hb = _history(bil, 30.0, 1e-4, grid)
    assert hb.stats[3] >= 1 and hb.force.min() < 0
    uni = vbi.VbiSystem(modes, L, qc, contact="unilateral")
    _, hu = _history(uni, 30.0, 1e-4, grid)
    assert hu.stats[3] >= 1 and hu.force.min() >= 0.0
    flat = _history(bil, 30.0, 1e-4, _flat())[1]
    assert flat.stats[3] == 0


def test_run_batch_in_blocks_of_roads_is_bit_identical_to_one_call_and_reports_each_block():
    """Kernel calls over blocks of realisations (the interrupt points) give the bits of one call over all of them."""
    modes = SimplySupportedModes(L, EI, MASS, 4, 0.02)
    system = vbi.VbiSystem(modes, L, V.truck_2axle())
    speeds = np.array([15.0, 25.0])
    tab = vbi.passage_tables(system, speeds, 1e-3, 5.0, 0.0, 5e-3)
    grid = R.profile_grid(R.Iso8608("C"), -12.0, L + 12.0, 0.05, 7, np.random.SeedSequence(3))
    z0 = vbi.initial_vehicle_state(system, grid, 5.0)
    pts = np.array([L / 2, L / 3])
    one = vbi.run_batch(system, tab, grid, z0, pts, steps_per_call=10**12)
    calls = []
    blocks = vbi.run_batch(system, tab, grid, z0, pts, steps_per_call=1, after_call=lambda d, n: calls.append((d, n)))
    assert calls == [(k, 7) for k in range(1, 8)]  # one road per call
    three = vbi.run_batch(system, tab, grid, z0, pts, steps_per_call=3 * int(tab.n_steps.sum() + tab.n_approach.sum() + 2))
    for k in one:
        assert one[k].shape[:2] == (2, 7)
        np.testing.assert_array_equal(blocks[k], one[k])
        np.testing.assert_array_equal(three[k], one[k])
    assert np.all(one["max_deflection"] > 0) and not np.all(one["max_deflection"][:, 0] == one["max_deflection"][:, 1])
