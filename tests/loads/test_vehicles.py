"""Vehicle models: static equilibrium, frequencies, presets and convoys."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bridgesim.loads import vehicles as V

G = V.STANDARD_GRAVITY


def test_truck_2axle_static_loads_split_the_body_evenly():
    t = V.truck_2axle()
    assert t.static_axle_loads() == pytest.approx([(10_500 / 2 + 900) * G] * 2, rel=1e-12)
    assert t.axle_offset == pytest.approx([0.0, 5.0])


def test_truck_5axle_static_loads_balance_forces_and_moments_and_the_hinge_carries_no_moment():
    t = V.truck_5axle()
    geo = V.TRUCK_5AXLE_GEOMETRY
    w = t.static_axle_loads()
    x = np.array(geo["axles"])
    ma = np.array([750.0, 750.0, 1100.0, 1100.0, 1100.0])
    assert w.sum() == pytest.approx((3100 + 20_000 + ma.sum()) * G, rel=1e-12)
    # moments about the steer axle
    moment = 3100 * geo["tractor_centre_of_mass"] + 20_000 * geo["trailer_centre_of_mass"] + (ma * x).sum()
    assert (w * x).sum() == pytest.approx(moment * G, rel=1e-12)
    # the semitrailer alone, about the fifth wheel: no moment passes through the hinge
    k = geo["fifth_wheel"]
    trailer = slice(2, 5)
    lhs = (w[trailer] * (x[trailer] - k)).sum()
    rhs = G * (20_000 * (geo["trailer_centre_of_mass"] - k) + (ma[trailer] * (x[trailer] - k)).sum())
    assert lhs == pytest.approx(rhs, rel=1e-12)
    assert t.dof_names == ("body0_bounce", "body0_pitch", "body1_pitch", "axle1", "axle2", "axle3", "axle4", "axle5")
    assert np.all(w > 0)


def test_quarter_car_frequencies_match_the_two_dof_closed_form():
    mb, ks, ma, kt = 400.0, 2e4, 40.0, 2e5
    qc = V.quarter_car(mb, ks, 1e3, ma, kt)
    a = ks / mb + (ks + kt) / ma
    b = ks * kt / (mb * ma)
    w2 = np.array([(a - math.sqrt(a * a - 4 * b)) / 2, (a + math.sqrt(a * a - 4 * b)) / 2])
    assert qc.natural_frequencies() == pytest.approx(np.sqrt(w2), rel=1e-12)
    assert qc.static_axle_loads() == pytest.approx([(mb + ma) * G], rel=1e-12)


def test_sprung_mass_and_point_loads():
    assert V.sprung_mass(5750, 1.595e6).static_axle_loads(9.81) == pytest.approx([5750 * 9.81])
    assert V.moving_mass(100.0).static_axle_loads(10.0) == pytest.approx([1000.0])
    assert V.moving_force(123.0).static_axle_loads() == pytest.approx([123.0])


def test_convoy_places_each_vehicle_behind_the_one_ahead_with_its_gap():
    c = V.convoy([V.truck_2axle(), V.truck_5axle(), V.sprung_mass(1000, 1e5)], [10.0, 4.0])
    assert c.axle_offset == pytest.approx([0, 5, 15, 18.6, 25.6, 26.9, 28.2, 32.2])
    assert c.n_dof == 4 + 8 + 1
    assert c.static_axle_loads().sum() == pytest.approx(
        (V.truck_2axle().total_mass() + V.truck_5axle().total_mass() + 1000) * G, rel=1e-12)


def test_a_half_car_with_every_axle_at_one_position_is_refused():
    axle = (1e5, 0.0, 50.0, 1e6, 0.0)
    with pytest.raises(ValueError, match="two or more positions"):
        V.half_car(1000.0, 500.0, [(1.0, *axle), (1.0, *axle)])
