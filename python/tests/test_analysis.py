"""gelmech.analysis on NumPy arrays against references computed here: contact numbers by brute-force pair
distances (minimum image), the contact-number histogram by numpy, the correlation length of a Poisson gas
(std/mean = 1/sqrt(mean) per cube), power laws by scipy.stats.linregress, a fractal dimension from exact
q(phi), a load-bearing set and an offset yield point worked out by hand."""
import math

import mpmath
import numpy as np
import pytest
from scipy import stats

from gelmech import analysis


def check(err, tol, what):
    assert np.all(err <= tol), f"{what}: {err} > {tol}"


def brute_force_contacts(x, r, L=None):
    d = x[:, None, :] - x[None, :, :]
    if L is not None:   # minimum image along x and y
        d[..., :2] -= L * np.round(d[..., :2] / L)
    dist = np.linalg.norm(d, axis=-1)
    touch = dist < (r[:, None] + r[None, :])
    np.fill_diagonal(touch, False)
    return touch.sum(axis=1)


def test_contact_numbers_of_a_lattice():
    # simple cubic, spacing 0.99 D: every sphere touches its 6 neighbours through the periodic faces
    k = np.arange(5)
    X, Y, Z = np.meshgrid(k, k, k, indexing="ij")
    x = 0.99 * np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1) + 0.2
    z = analysis.contact_numbers(x, 0.5, box_lo=[0, 0, 0], box_hi=[4.95, 4.95, 4.95], periodic=(True, True, True))
    assert z.dtype.kind == "i" and np.all(z == 6)
    z_open = analysis.contact_numbers(x, 0.5)           # bounded: faces 5, edges 4, corners 3
    assert sorted(set(z_open)) == [3, 4, 5, 6] and np.sum(z_open == 3) == 8


def test_contact_numbers_against_brute_force():
    rng = np.random.default_rng(5)
    n, L = 300, 8.0
    x = np.column_stack([rng.uniform(0, L, n), rng.uniform(0, L, n), rng.uniform(0, 6, n)])
    r = rng.uniform(0.4, 0.6, n)
    z = analysis.contact_numbers(x, r, box_lo=[0, 0, -1], box_hi=[L, L, 7], periodic=(True, True, False))
    ref = brute_force_contacts(x, r, L)
    assert ref.sum() > 100
    assert np.array_equal(z, ref)


def test_contact_number_distribution_against_numpy():
    rng = np.random.default_rng(1)
    z = rng.integers(0, 8, 500)
    counted = rng.uniform(size=500) < 0.7
    h = analysis.contact_number_distribution(z, counted)
    zc = z[counted]
    assert np.array_equal(h["counts"], np.bincount(zc))
    check(abs(h["mean"] - zc.mean()), 1e-14, "mean z")
    check(abs(h["std_dev"] - zc.std(ddof=1)), 1e-14, "std z")
    check(abs(h["mean_se"] - zc.std(ddof=1) / math.sqrt(zc.size)), 1e-14, "se")
    check(abs(h["fraction"].sum() - 1), 1e-15, "fractions sum to 1")
    h2 = analysis.contact_number_distribution(z, include_isolated=False)
    assert h2["n"] == np.count_nonzero(z)


def test_correlation_length_of_a_poisson_gas():
    # Uniform random centres: the count in a cube of side l is Poisson with mean m = rho l^3, so std/mean = m^(-1/2)
    # and the ratio falls through 0.5 at m = 4: q = (4/rho)^(1/3).
    rng = np.random.default_rng(2)
    n, L = 20000, 30.0
    x = rng.uniform(0, L, (n, 3))
    r = analysis.correlation_length(x, lo=[0, 0, 0], hi=[L, L, L], periodic=(True, True, True))
    assert r["status"] == "crossed" and r["particles"] == n
    q_ref = (4 / (n / L**3)) ** (1 / 3)
    # ~5000 cubes near q: the ratio is known to ~1 % (1/sqrt(2M)), and q ~ ratio^(-2/3) to ~1 %; 5 % is 5 sigma.
    check(abs(r["q"] - q_ref) / q_ref, 0.05, "q of a Poisson gas")
    c = r["curve"]
    sel = c["cubes"] > 1000
    check(np.abs(c["ratio"][sel] * np.sqrt(c["mean"][sel]) - 1), 0.05, "ratio = 1/sqrt(mean)")
    check(abs(r["global_density"] - n / L**3) / (n / L**3), 1e-14, "density")


def test_power_law_against_scipy():
    rng = np.random.default_rng(9)
    x = np.linspace(0.12, 0.34, 7)
    y = 0.7 * x**4.0 * np.exp(rng.normal(0, 0.1, x.size))
    f = analysis.power_law(x, y, "P_Y")
    lr = stats.linregress(np.log(x), np.log(y))
    check(abs(f["exponent"] - lr.slope), 1e-12, "b")
    check(abs(f["exponent_se"] - lr.stderr), 1e-12, "se(b)")
    # The t quantile from mpmath (the regularised incomplete beta inverted at 40 digits), not scipy: Debian's
    # scipy 1.10 stats.t.ppf(0.975, 5) is off by 1e-9 (3.8e-10 relative), Boost's quantile by an ulp.
    nu = x.size - 2
    mpmath.mp.dps = 40
    cdf = lambda u: 1 - mpmath.betainc(nu / 2, mpmath.mpf(1) / 2, 0, nu / (nu + u * u), regularized=True) / 2
    t = float(mpmath.findroot(lambda u: cdf(u) - mpmath.mpf("0.975"), 2.5))
    check(abs(f["t_factor"] - t) / t, 8 * np.finfo(float).eps, "Student t")
    check(abs(f["exponent_ci"][1] - (lr.slope + t * lr.stderr)), 1e-10, "interval")
    assert f["quantity"] == "P_Y"


def test_fractal_dimension_of_exact_data():
    phi = np.array([0.1, 0.15, 0.2, 0.3])
    q = 2.0 * phi ** (-1 / (3 - 2.3))
    r = analysis.fractal_dimension(phi, q)
    assert r["valid"]
    check(abs(r["d_f"] - 2.3), 1e-12, "d_f")       # exact data: the fit is exact to rounding
    check(abs(r["s"] - 1 / 0.7), 1e-12, "s")


def test_load_bearing_by_hand():
    rises = np.array([5.0, 3.0, 1.0, 1.0, -1.0])
    ends = np.array([[0, 1], [1, 2], [2, 3], [3, 4], [4, 5]])
    r = analysis.load_bearing(rises, ends, fraction=0.95)
    # positive total 10; 95 % = 9.5: 5 + 3 + 1 = 9 < 9.5, + 1 = 10 -> the four rising contacts
    assert r["loaded"] and r["set_size"] == 4 and r["rising"] == 4 and r["unloading"] == 1
    check(abs(r["contact_fraction"] - 0.8), 1e-15, "contact fraction")
    check(abs(r["total"] - 10), 1e-15, "total")
    # they touch particles 0..4 of the 6 named ones
    assert r["particles_counted"] == 6 and r["particles_in_set"] == 5
    check(abs(r["particle_fraction"] - 5 / 6), 1e-15, "particle fraction")
    assert list(r["in_set"]) == [True, True, True, True, False]


def test_loading_curve_of_a_bilinear_curve():
    eps = np.arange(0, 41) * 5e-4
    sig = np.where(eps <= 0.01, 100 * eps, 1 + 20 * (eps - 0.01))
    r = analysis.loading_curve(eps, sig, offset=1e-3)
    # E = 100 over the first 21 points; the 0.1 % line 100 (eps - 0.001) meets 1 + 20 (eps - 0.01) at
    # eps = 0.9/80 = 0.01125, sigma = 1.025 (on a straight segment: exact for the piecewise-linear curve).
    check(abs(r["modulus"] - 100) / 100, 1e-11, "E")
    assert r["yield_status"] == "crossed"
    check(abs(r["yield_strain"] - 0.01125), 1e-12, "yield strain")
    check(abs(r["yield_stress"] - 1.025), 1e-10, "yield stress")


def test_gelation_onset():
    r = analysis.gelation_onset([0.1, 0.12, 0.15, 0.2], [0.0, 1.0, 5.0, 9.0], [0.1, 0.5, 0.2, 0.3])
    # E - 3 se > 0 from index 2 on (1 - 1.5 < 0 at index 1)
    assert r["found"] and r["first_finite"] == 2 and r["bracket"] == (0.12, 0.15)
    check(abs(r["phi_g"] - 0.135), 1e-15, "phi_g")


def test_errors_name_parameter_and_value():
    with pytest.raises(ValueError, match=r"positions.shape = \(4, 2\) must be \(n, 3\)"):
        analysis.contact_numbers(np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"z\[1\] = -1 must be >= 0"):
        analysis.contact_number_distribution([1, -1, 2])
    with pytest.raises(ValueError, match=r"fraction = 1.5 must lie in \(0, 1\]"):
        analysis.load_bearing([1.0, 2.0], fraction=1.5)
    with pytest.raises(ValueError, match=r"region length along x = -1 must be finite and > 0"):
        analysis.correlation_length(np.zeros((10, 3)), lo=[0, 0, 0], hi=[-1, 1, 1])
    with pytest.raises(ValueError, match=r"strain\[2\] = 0.001 must be > strain\[1\] = 0.002"):
        analysis.loading_curve([0, 0.002, 0.001, 0.003, 0.004], [0, 1, 2, 3, 4])
