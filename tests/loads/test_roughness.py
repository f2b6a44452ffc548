"""ISO 8608 road profiles: class values, variance and periodogram against the standard's PSD."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bridgesim.loads import roughness as R


def test_class_values_are_the_geometric_means_16_times_4_to_the_k():
    expected = [16, 64, 256, 1024, 4096, 16384, 65536, 262144]
    assert [R.iso8608_gd0(c) / 1e-6 for c in "ABCDEFGH"] == pytest.approx(expected, rel=1e-12)
    # the geometric mean of the class limits (8 * 4**k, 32 * 4**k) e-6, not the upper limit
    assert R.iso8608_gd0("C") == pytest.approx(math.sqrt(128e-6 * 512e-6), rel=1e-12)


def test_cosine_amplitudes_carry_exactly_the_band_variance():
    """sum a_k^2 / 2 = G_d(n0) n0^2 (1/n_min - 1/n_max) for any period (bins clipped to the band)."""
    for band in [(0.011, 2.83), (0.01, 4.0)]:
        prof = R.Iso8608("D", band)
        for period in (100.0, 327.68):
            _, a = prof.amplitudes(period)
            assert 0.5 * np.sum(a**2) == pytest.approx(R.iso8608_variance("D", band), rel=1e-12)


def test_ensemble_variance_matches_sigma_squared():
    """Variance over 4000 realisations at 5 points vs sigma^2: within 4 standard errors (sqrt(2/N) sigma^2)."""
    prof = R.Iso8608("C")
    x = np.linspace(-30.0, 10.0, 2001)
    z, zp = prof.sample(x, 4000, np.random.SeedSequence(11))
    sigma2 = R.iso8608_variance("C")
    tol = 4.0 * math.sqrt(2.0 / 4000) * sigma2
    for j in (0, 500, 1000, 1500, 2000):
        assert abs(np.mean(z[:, j] ** 2) - sigma2) < tol
    # the slope is the derivative of the same sum (central differences, interior nodes)
    fd = (z[0, 2:] - z[0, :-2]) / (2 * (x[1] - x[0]))
    assert np.max(np.abs(fd - zp[0, 1:-1])) < 0.02 * np.max(np.abs(zp[0]))


def test_welch_periodogram_matches_the_iso_psd_in_the_band():
    """Welch PSD averaged over 200 realisations of 655 m vs G_d(n) = G_d(n0)(n/n0)^-2, 0.05-2 cycles/m,
    within 12 % (about 4 standard errors of the averaged estimate)."""
    from scipy.signal import welch

    prof = R.Iso8608("B")
    dx = 0.04
    x = dx * np.arange(16384)
    z, _ = prof.sample(x, 200, np.random.SeedSequence(3))
    n, p = welch(z, fs=1.0 / dx, nperseg=2048, axis=1)
    p = p.mean(axis=0)
    sel = (n >= 0.05) & (n <= 2.0)
    ratio = p[sel] / R.iso8608_psd(n[sel], "B")
    # average over octave-wide bands to compare against the statistical tolerance
    edges = 0.05 * 2.0 ** np.arange(0, 6)
    for lo, hi in zip(edges[:-1], edges[1:]):
        band = (n[sel] >= lo) & (n[sel] < hi)
        assert abs(ratio[band].mean() - 1.0) < 0.12, (lo, hi, ratio[band].mean())


def test_each_realisation_depends_only_on_its_seed_index():
    prof = R.Iso8608("A")
    x = np.linspace(0, 50, 1001)
    seed = np.random.SeedSequence(7, spawn_key=(2,))
    all5, _ = prof.sample(x, 5, seed)
    third, _ = prof.sample(x, 1, seed, first=3)
    assert np.array_equal(all5[3], third[0])
    assert not np.allclose(all5[2], all5[3])


def test_bump_ramp_and_csv_profiles():
    x = np.linspace(0, 10, 1001)
    z, zp = R.Bump(0.05, 2.0, 4.0).sample(x, 1)
    assert z.max() == pytest.approx(0.05) and x[np.argmax(z)] == pytest.approx(5.0)
    assert z[0, 0] == 0 and z[0, -1] == 0
    zr, _ = R.Ramp(0.03, 1.0, 2.0).sample(x, 1)
    assert zr[0, -1] == pytest.approx(0.03) and zr[0, 0] == 0.0
    grid = R.profile_grid(R.Bump(0.05, 2.0, 4.0), -1, 11, 0.01, 1, None)
    r, rp, _ = grid(np.array([4.5]), 0)
    assert r[0] == pytest.approx(0.025 * (1 - math.cos(math.pi / 2)), rel=1e-6)
    assert rp[0] == pytest.approx(0.025 * math.pi * math.sin(math.pi / 2), rel=1e-5)


def test_csv_profile_is_interpolated_by_a_cubic_spline(tmp_path):
    xs = np.linspace(0, 20, 81)
    path = tmp_path / "p.csv"
    np.savetxt(path, np.column_stack([xs, 0.01 * np.sin(xs / 2)]), delimiter=",", header="x,z", comments="")
    z, zp = R.CsvProfile(str(path)).sample(np.array([5.1, 30.0]), 1)
    assert z[0, 0] == pytest.approx(0.01 * math.sin(2.55), abs=1e-6)
    assert zp[0, 0] == pytest.approx(0.005 * math.cos(2.55), abs=1e-5)
    assert zp[0, 1] == 0.0  # flat beyond the data


def test_csv_profile_spline_reproduces_a_cubic_on_uneven_rows_and_reports_its_nyquist(tmp_path):
    xs = np.array([0.0, 0.3, 0.5, 1.2, 1.9, 2.0, 3.1])
    path = tmp_path / "p.csv"
    path.write_text("x [m],r [m]\n" + "".join(f"{float(a)!r},{float(1e-3 * (a**3 - 2 * a))!r}\n" for a in xs))
    p = R.CsvProfile(str(path))
    x = np.array([0.1, 1.5, 2.7])
    z, zp = p.sample(x, 2)
    np.testing.assert_allclose(z[1], 1e-3 * (x**3 - 2 * x), rtol=1e-12, atol=1e-15)  # not-a-knot: exact on a cubic
    np.testing.assert_allclose(zp[0], 1e-3 * (3 * x**2 - 2), rtol=1e-12)
    # spacings 0.3, 0.2, 0.7, 0.7, 0.1, 1.1: the sampling interval is their median
    assert p.spacing == pytest.approx(0.5) and p.n_max == pytest.approx(1.0) and p.extent == (0.0, 3.1)


@pytest.mark.parametrize(("text", "says"), [
    ("", "has no data rows"),
    (b"x_m,z_m\n0,0\n1,0\n2,0\xff\n3,0\n", "row 4: is not UTF-8"),
    ("0,0\n1,0\n2,zero\n3,0\n", "row 3, column 2 (z_m): 'zero' is not a number"),
    ("0,0\n1,0\n3,0\n2,0\n", "row 4, column 1 (x_m): 2 follows 3"),
    ("0,0\n1,0\n2,0\n", "has 3 data row(s); a road profile needs at least 4"),
    ("0,0\n1,0\n2,inf\n3,0\n", "row 3, column 2 (z_m): inf is not a finite number"),
    (None, "row 200002: has more than 200000 data rows"),
])
def test_each_bad_profile_csv_gets_its_own_message_with_the_key(tmp_path, text, says):
    from bridgesim.io.tables import TableError

    path = tmp_path / "p.csv"
    if text is None:
        text = "x_m,z_m\n" + "".join(f"{i * 0.01:.2f},0\n" for i in range(1_000_000))
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    with pytest.raises(TableError) as info:
        R.CsvProfile(str(path))
    assert info.value.key == "load.roughness.path" and says in str(info.value) and str(path) in str(info.value)
