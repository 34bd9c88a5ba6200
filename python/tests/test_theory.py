"""gelmech.theory against references computed here, independently of the C++ code: the closed forms of Eq. (15)
and (21) written out in mpmath at 50 digits, the quadratic (14) solved in mpmath, scipy quadrature of the angular
integrals and of Eq. (17)'s integrand written from its definitions (Eq. 7-9, 11-13), numpy/scipy least squares.
Tolerances are stated with their reason next to each comparison; every comparison is `not (err <= tol)` -> fail,
so a NaN fails."""
import math

import mpmath
import numpy as np
import pytest
from scipy import integrate, stats

import gelmech
from gelmech import theory as th

mpmath.mp.dps = 50
EPS = np.finfo(float).eps


def rel_err(x, ref):
    x = np.asarray(x, dtype=float)
    ref = np.asarray(ref, dtype=float)
    return np.max(np.abs(x - ref) / np.abs(ref))


def check(err, tol, what):
    assert np.all(err <= tol), f"{what}: error {err} > {tol}"


def ec_mp(k_n, k_t, mu, F0, lever):
    """Eq. (15) as printed, e_c = 2 mu F0 / (k_t L (sqrt(mubar^2+1) - mubar)), at 50 digits (its cancellation
    costs ~2 log10(mubar) digits, far fewer than 50)."""
    k_n, k_t, mu, F0, lever = map(mpmath.mpf, (k_n, k_t, mu, F0, lever))
    mubar = mu * k_n / k_t
    return 2 * mu * F0 / (k_t * lever * (mpmath.sqrt(mubar**2 + 1) - mubar))


def test_critical_strain_table_one():
    # docs/theory.md: Table I gives e_c = 4*0.5*F0*(0.5 + sqrt(1.25)) = 0.016180 and 0.080902.
    e = th.critical_strain(k_n=1.0, k_t=1.0, mu=0.5, F0=np.array([0.005, 0.025]), lever=0.5)
    ref = [float(ec_mp(1, 1, 0.5, F0, 0.5)) for F0 in (0.005, 0.025)]
    # The library evaluates in double-word arithmetic and rounds once (<= 0.5 ulp); the reference is rounded once
    # too: at most 1 ulp apart.
    check(rel_err(e, ref), 1 * EPS, "e_c, Table I")
    check(abs(e[0] - 0.016180) / 0.016180, 3e-5, "e_c = 0.016180 (docs)")


def test_critical_strain_vectorised_over_parameters():
    rng = np.random.default_rng(12)
    mu = 10.0 ** rng.uniform(-6, 6, size=(4, 5))
    k_t = 10.0 ** rng.uniform(-3, 3, size=(5,))   # broadcasts over the last axis
    F0 = 10.0 ** rng.uniform(-8, 0, size=(4, 1))
    e = th.critical_strain(k_n=2.0, k_t=k_t, mu=mu, F0=F0, lever=0.5)
    assert e.shape == (4, 5)
    ref = np.empty((4, 5))
    for i in range(4):
        for j in range(5):
            ref[i, j] = float(ec_mp(2.0, k_t[j], mu[i, j], F0[i, 0], 0.5))
    # 1 ulp as above (mubar up to 1e9 here: the printed form's cancellation costs 18 of the 50 digits).
    check(rel_err(e, ref), 1 * EPS, "e_c over (mu, k_t, F0)")
    p = th.particle_contact(1.0, 1.0, 0.5, 0.005, 1.0)
    assert p.lever == 0.5
    assert th.critical_strain(p) == th.critical_strain(k_n=1.0, k_t=1.0, mu=0.5, F0=0.005, lever=0.5)


def test_sliding_band_against_the_quadratic():
    p = th.ContactParams(k_n=1.0, k_t=0.7, mu=0.4, F0=0.01, lever=0.5)
    ec = th.critical_strain(p)
    e_o = ec * np.array([1.5, 2.0, 5.0, 30.0, 1e3])
    b = th.sliding_band(p, e_o)
    mubar = 0.4 / 0.7
    assert np.all(b["sliding"]) and b["critical_strain"] == ec
    for k, e in enumerate(e_o):
        # Eq. (14): a t^2 - t + mubar + a = 0, a = mu F0 / (k_t L e_o), both roots at 50 digits.
        a = mpmath.mpf(0.4) * mpmath.mpf(0.01) / (mpmath.mpf(0.7) * mpmath.mpf(0.5) * mpmath.mpf(e))
        mb = mpmath.mpf(0.4) * 1 / mpmath.mpf(0.7)
        disc = 1 - 4 * a * (mb + a)
        t_lo = (1 - mpmath.sqrt(disc)) / (2 * a)
        t_hi = (1 + mpmath.sqrt(disc)) / (2 * a)
        # Away from the double root (e_o >= 1.5 e_c: kappa <= 2) the library bounds the edges by 12 ulps + 30 eps kappa.
        tol = 12 * EPS + 30 * EPS * 2
        check(abs(b["theta_lo"][k] - float(mpmath.atan(t_lo))) / float(mpmath.atan(t_lo)), tol, "theta_lo")
        check(abs(b["theta_hi"][k] - float(mpmath.atan(t_hi))) / float(mpmath.atan(t_hi)), tol, "theta_hi")
        check(abs(b["discriminant"][k] - float(disc)) / float(disc), 8 * EPS + 30 * EPS * 2, "discriminant")
    # theta_lo + theta_hi = pi/2 + atan(mubar) for every e_o >= e_c (docs/theory.md): a few ulps of pi.
    check(np.abs(b["theta_lo"] + b["theta_hi"] - (math.pi / 2 + math.atan(mubar))), 8 * EPS * math.pi, "band sum")
    below = th.sliding_band(p, 0.5 * ec)
    assert below["sliding"] is False and math.isnan(below["theta_lo"])


def test_contact_slides_agrees_with_the_band():
    p = th.particle_contact(1.0, 1.0, 0.5, 0.005, 1.0)
    e = 3 * th.critical_strain(p)
    b = th.sliding_band(p, e)
    theta = np.linspace(0, math.pi / 2, 1001)
    slides = th.contact_slides(p, e, theta)
    inside = (theta > b["theta_lo"]) & (theta < b["theta_hi"])
    near_edge = (np.abs(theta - b["theta_lo"]) < 1e-9) | (np.abs(theta - b["theta_hi"]) < 1e-9)
    assert slides.shape == theta.shape
    assert np.array_equal(slides[~near_edge], inside[~near_edge])


@pytest.mark.parametrize("name,f", [
    ("int_sin3cos2", lambda t: mpmath.sin(t) ** 3 * mpmath.cos(t) ** 2),
    ("int_cos3sin2", lambda t: mpmath.cos(t) ** 3 * mpmath.sin(t) ** 2),
    ("int_sin2cos", lambda t: mpmath.sin(t) ** 2 * mpmath.cos(t)),
    ("int_cos4sin", lambda t: mpmath.cos(t) ** 4 * mpmath.sin(t)),
])
def test_angular_integrals_against_quadrature(name, f):
    """mpmath's tanh-sinh quadrature at 50 digits of the integrand (limits as the doubles passed; pi/2 as the
    double pi/2 stands for pi/2 exactly, docs/theory.md)."""
    a = np.array([0.0, 0.1, 0.3, 1.0, 1.2])
    b = np.array([[0.2], [0.9], [math.pi / 2]])     # broadcast: (3, 5)
    got = getattr(th, name)(a[None, :] * (a[None, :] < b), b)
    assert got.shape == (3, 5)
    for i in range(3):
        for j in range(5):
            lo = a[j] if a[j] < b[i, 0] else 0.0
            hi = mpmath.pi / 2 if b[i, 0] == math.pi / 2 else mpmath.mpf(b[i, 0])
            ref = float(mpmath.quad(f, [mpmath.mpf(lo), hi]))
            # docs/theory.md bounds the closed forms by 24 ulps (+8 for arbitrary interior limits).
            check(abs(got[i, j] - ref), 32 * EPS * abs(ref), f"{name}[{i},{j}]")


def sigma33_by_quadrature(p, e_o):
    """Eq. (17) from its definitions: F_3 n_3 integrated over the hemisphere, T = min(k s, mu (P + F0)) pointwise
    (Coulomb with the attraction, T_r of the seed), two springs for m = 2; split at the kinks found numerically."""
    K = p.q * p.n_c * p.z_c * p.alpha
    qe = p.q * e_o
    springs = [(p.k_t, p.mu)] + ([(p.kr_ratio * p.k_t, p.mu_r)] if p.m == 2 else [])

    def integrand(theta):
        n3, st = math.cos(theta), math.sin(theta)
        delta, s = qe * n3 * n3, qe * st * n3            # Eq. (7), (8)
        P = p.k_n * delta                                # Eq. (11)
        T = sum(min(k * s, f * (P + p.F0)) for k, f in springs)   # Eq. (12)-(13)
        F3 = -P * n3 - T * st                            # Eq. (9), T along e_theta (e_theta_3 = -sin)
        return -K * F3 * n3 * st                         # Eq. (17)

    # kinks: where k s = f (P + F0), found on a fine grid and refined by brentq
    from scipy.optimize import brentq
    kinks = []
    for k, f in springs:
        g = lambda t: k * qe * math.sin(t) * math.cos(t) - f * (p.k_n * qe * math.cos(t) ** 2 + p.F0)
        grid = np.linspace(1e-12, math.pi / 2 - 1e-12, 4001)
        vals = np.array([g(t) for t in grid])
        for i in np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]:
            kinks.append(brentq(g, grid[i], grid[i + 1], xtol=1e-15, rtol=4 * EPS))
    pts = sorted([0.0] + kinks + [math.pi / 2])
    total = 0.0
    for lo, hi in zip(pts[:-1], pts[1:]):
        total += integrate.quad(integrand, lo, hi, epsabs=0, epsrel=1e-13, limit=200)[0]
    return total


@pytest.mark.parametrize("m", [1, 2])
def test_sigma33_closed_form_against_quadrature(m):
    y = th.YieldParams(F0=0.025, m=m)
    p = th.chain_stress_params(y, 0.2)
    e_c = th.onset_strain(p)
    e_o = e_c * np.array([0.5, 1.2, 3.0, 20.0])
    got = th.sigma33(p, e_o)
    for k, e in enumerate(e_o):
        ref = sigma33_by_quadrature(p, e)
        # quadrature to 1e-13 relative per piece; the kinks located to a few ulps (the force is continuous there,
        # so an edge error enters to second order); the closed form is bounded by 32 ulps.
        check(abs(got[k] - ref) / ref, 1e-12, f"sigma33 m={m} e_o={e / e_c} e_c")
        # gelmech's own quadrature (Boost Gauss-Kronrod, split at its band edges) agrees within its tolerance.
        q = th.sigma33_quadrature(p, e, "gauss_kronrod", 1e-12)
        assert q["converged"]
        check(abs(q["value"] - ref) / ref, 1e-11, "sigma33_quadrature")
    t = th.sigma33_terms(p, e_o)
    check(np.abs(t["normal"] + t["tangential_elastic"] + t["tangential_slip"] - t["total"]) / t["total"], 4 * EPS, "terms")
    # Below the onset sigma_33 is elastic: K q e_o (k_n/5 + 2 k_el/15), k_el = k_t (1 + (m-1) kr_ratio).
    K = p.q * p.n_c * p.z_c * p.alpha
    k_el = p.k_t * (1 + (m - 1) * p.kr_ratio)
    ref = K * p.q * e_o[0] * (p.k_n / 5 + 2 * k_el / 15)
    check(abs(th.sigma33_elastic(p, e_o[0]) - ref) / ref, 8 * EPS, "sigma33_elastic")
    check(abs(got[0] - ref) / ref, 8 * EPS, "sigma33 below e_c")


def py_yield_stress(y, phi):
    """Eq. (21) as docs/theory.md writes it, in mpmath: P_Y = (6/pi) z alpha_0 e_y c_q^(2-d_1)/(c_N D) phi^E
    [c_kn k_n/5 + (2 m_eff c_kt k_t/15) phi^(2 nu)], E = a + (d - d_f + 2(d_1 - 1))/(d - d_f), e_y = min(e_c, e_c,r)
    at particle level (lever D/2), m_eff = 1 + (m - 1) kr_ratio."""
    mp = mpmath.mpf
    phi = mp(phi)
    nu = 1 / (mp(y.d) - mp(y.d_f))
    E = mp(y.alpha_exponent) + (mp(y.d) - mp(y.d_f) + 2 * (mp(y.d_1) - 1)) * nu
    e_s = ec_mp(y.k_n, y.k_t, y.mu, y.F0, y.D / 2)
    e_r = ec_mp(y.k_n, mp(y.kr_ratio) * mp(y.k_t), y.mu_r, y.F0, y.D / 2) if y.m == 2 else mpmath.inf
    e_y = min(e_s, e_r)
    m_eff = 1 + (y.m - 1) * mp(y.kr_ratio)
    pref = 6 / mpmath.pi * mp(y.z) * mp(y.alpha_prefactor) * e_y * mp(y.c_q) ** (2 - mp(y.d_1)) / (mp(y.c_N) * mp(y.D))
    bracket = mp(y.c_kn) * mp(y.k_n) / 5 + 2 * m_eff * mp(y.c_kt) * mp(y.k_t) / 15 * phi ** (2 * nu)
    return pref * phi**E * bracket


@pytest.mark.parametrize("kw", [{}, {"F0": 0.025}, {"m": 1, "mu_r": 0.3}, {"mu_r": 0.2, "kr_ratio": 0.5, "d_f": 2.1,
                                                                           "c_q": 1.3, "z": 3.8}])
def test_yield_stress_against_eq21(kw):
    y = th.YieldParams(**kw)
    phi = np.array([0.01, 0.1, 0.19, 0.29, 0.34])
    got = th.yield_stress(y, phi)
    ref = np.array([float(py_yield_stress(y, f)) for f in phi])
    # docs/theory.md bounds P_Y by 16 + 2(|E| + 3 nu (3 + d_1)) |ln phi| ulps (the powers' exponents rounded).
    nu = 1 / (y.d - y.d_f)
    E = y.alpha_exponent + 1 + 2 * nu * (y.d_1 - 1)
    tol = (16 + 2 * (abs(E) + 3 * nu * (3 + y.d_1)) * np.abs(np.log(phi))) * EPS
    check(np.abs(got - ref) / ref, tol, "P_Y")
    # P_Y is sigma_33 at e_y with no contact sliding, through the chain scaling (an independent C++ path).
    ey = th.yield_strain(y, phi)["strain"]
    for k, f in enumerate(phi):
        el = th.sigma33_elastic(th.chain_stress_params(y, f), ey[k])
        check(abs(el - got[k]) / got[k], tol[k] + 16 * EPS, "P_Y = sigma33_elastic(chain, e_y)")
    # d ln P_Y / d ln phi against central differences of the mpmath P_Y (step 1e-6 in ln phi: truncation ~1e-12).
    h = mpmath.mpf("1e-6")
    for f in (0.1, 0.29):
        lf = mpmath.log(f)
        num = (mpmath.log(py_yield_stress(y, mpmath.exp(lf + h))) - mpmath.log(py_yield_stress(y, mpmath.exp(lf - h)))) / (2 * h)
        check(abs(th.yield_stress_exponent(y, f) - float(num)), 1e-9, "d ln P_Y / d ln phi")


def test_slope_near_four():
    # docs/theory.md: slope 4.053 at phi = 0.1, 4.212 at 0.34 with the defaults (printed to 3 decimals).
    y = th.YieldParams()
    check(abs(th.yield_stress_exponent(y, 0.1) - 4.053), 5e-4, "slope at 0.1")
    check(abs(th.yield_stress_exponent(y, 0.34) - 4.212), 5e-4, "slope at 0.34")


def test_chain_scaling_closed_forms():
    s = th.ChainScaling(d_f=2.2, d_1=1.4, c_q=1.5, c_N=0.8, c_kn=2.0, c_kt=0.5)
    phi = np.array([0.05, 0.2, 0.4])
    nu = 1 / (3 - 2.2)
    q = th.chain_length(s, phi, 2.0)
    check(rel_err(q, 1.5 * 2.0 * phi ** (-nu)), 8 * EPS, "q")
    N = th.chain_particle_number(s, phi)
    check(rel_err(N, 0.8 * (q / 2.0) ** 1.4), 32 * EPS, "N_c")
    n_c = th.chain_number_density(s, phi, 2.0)
    check(rel_err(n_c * N, phi / (math.pi * 8 / 6)), 32 * EPS, "n_c N_c")
    check(rel_err(th.chain_normal_stiffness(s, phi, 3.0), 2.0 * 3.0 * phi ** (1.4 * nu)), 16 * EPS, "k_n,c")
    check(rel_err(th.chain_tangential_stiffness(s, phi, 3.0), 0.5 * 3.0 * phi ** (3.4 * nu)), 16 * EPS, "k_t,c")


def test_rolling_and_kinematics():
    p = th.particle_contact(1.0, 1.0, 0.5, 0.005, 1.0)
    r = th.RollingParams(mu_r=0.3, kr_ratio=2.0)
    # rolling = sliding with k_t -> kr_ratio k_t and mu -> mu_r (Eq. 16 through Eq. 15)
    ref = float(ec_mp(1, 2.0, 0.3, 0.005, 0.5))
    check(abs(th.rolling_critical_strain(p, r) - ref) / ref, EPS, "e_c,r")
    y = th.network_yield_strain(p, r, 2)
    assert y["by_rolling"] == (y["rolling_strain"] < y["sliding_strain"])
    assert y["strain"] == min(y["rolling_strain"], y["sliding_strain"])
    # Eq. (16): theta^E = mu_r (k_n delta + F0) L / k_r, k_r = kr_ratio k_t L^2
    d = np.array([0.0, 0.01])
    check(rel_err(th.rolling_critical_angle(p, r, d), 0.3 * (d + 0.005) * 0.5 / (2.0 * 0.25)), 4 * EPS, "theta^E")
    u = th.affine_kinematics(0.01, np.array([0.2, 1.0]), 0.5)
    th_ = np.array([0.2, 1.0])
    check(rel_err(u["normal"], 0.005 * np.cos(th_) ** 2), 4 * EPS, "delta")
    check(rel_err(u["tangential"], 0.005 * np.sin(th_) * np.cos(th_)), 4 * EPS, "s")


def test_fit_power_law_against_scipy():
    rng = np.random.default_rng(3)
    x = np.linspace(0.1, 0.4, 9)
    y = 2.5 * x**3.9 * np.exp(rng.normal(0, 0.05, x.size))
    f = th.fit_power_law(x, y)
    lr = stats.linregress(np.log(x), np.log(y))
    # Same least-squares problem solved by scipy: agreement to rounding (the sums are O(10) in size).
    check(abs(f["exponent"] - lr.slope), 1e-12, "b")
    check(abs(f["log_prefactor"] - lr.intercept), 1e-12, "ln A")
    check(abs(f["se_exponent"] - lr.stderr), 1e-12, "se(b)")
    check(abs(f["se_log_prefactor"] - lr.intercept_stderr), 1e-12, "se(ln A)")
    check(abs(f["r_squared"] - lr.rvalue**2), 1e-12, "R^2")


def test_fit_yield_stress_recovers_its_parameters():
    truth = th.YieldParams(alpha_prefactor=2.0, d_1=1.7)
    phi = np.array([0.12, 0.16, 0.2, 0.25, 0.3, 0.34])
    P = th.yield_stress(truth, phi)
    r = th.fit_yield_stress(phi, P, th.YieldParams(), ["alpha_prefactor", "d_1"])
    assert r["converged"] and r["names"] == ["alpha_prefactor", "d_1"]
    # exact data: the optimum is the truth, to the step tolerance sqrt(eps) ~ 1.5e-8 relative
    check(abs(r["values"]["alpha_prefactor"] - 2.0) / 2.0, 1e-6, "alpha_0")
    check(abs(r["values"]["d_1"] - 1.7) / 1.7, 1e-6, "d_1")
    assert r["covariance"].shape == (2, 2)
    assert abs(r["params"].d_1 - 1.7) < 1e-6


def test_errors_name_parameter_and_value():
    with pytest.raises(ValueError, match=r"gelmech::theory::critical_strain: mu = -0.5 must be finite and >= 0"):
        th.critical_strain(k_n=1, k_t=1, mu=-0.5, F0=0.005, lever=0.5)
    with pytest.raises(gelmech.InvalidArgument, match=r"k_n = nan must be finite"):
        th.critical_strain(th.ContactParams(k_n=float("nan"), k_t=1, mu=0.5, F0=0.005, lever=0.5))
    with pytest.raises(ValueError, match=r"gelmech::theory::yield_stress: phi = 1.5 must lie in \(0, 1\)"):
        th.yield_stress(th.YieldParams(), np.array([0.2, 1.5]))
    with pytest.raises(ValueError, match=r"fit_power_law: y\[1\] = -2 must be finite and > 0"):
        th.fit_power_law([1, 2, 3], [1, -2, 3])
    with pytest.raises(ValueError, match=r"d_f = 3 must be finite and < d = 3"):
        th.chain_length(th.ChainScaling(d_f=3.0), 0.2)
    with pytest.raises(ValueError, match=r"band = 'foo'|band = foo must be exact or paper_single_angle"):
        th.StressParams(band="foo")
    with pytest.raises(ValueError, match=r"shapes = \(2,\), \(3,\) must broadcast"):
        th.int_sin2cos(np.zeros(2), np.ones(3))
    with pytest.raises(ValueError, match=r"free = alpha must name"):
        th.fit_yield_stress([0.1, 0.2, 0.3], [1, 2, 3], th.YieldParams(), ["alpha"])
    with pytest.raises(ValueError, match=r"m = 3 must be 1 \(sliding only\) or 2"):
        th.yield_stress(th.YieldParams(m=3), 0.2)
