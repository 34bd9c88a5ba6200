#!/usr/bin/env python3
"""High-precision references for gelmech::theory tests (tests/theory/*.cpp read reference.txt).

Every value is computed from the *definitions* of the seed's THEORY section, never from gelmech's closed forms:
  ec     Eq. (15) as printed, 4 mu F0 / (k_t D (sqrt(mubar^2+1) - mubar)), at 150 digits (where its cancellation
         is harmless), checked to be where the discriminant of Eq. (14) changes sign
  band   the roots of Eq. (14) by the plain quadratic formula at 150 digits, checked by the sign of
         k_t s - mu (k_n delta + F0) (Eq. 13) just inside and outside each edge
  integ  mpmath.quad (tanh-sinh) of sin^3 cos^2, cos^3 sin^2, sin^2 cos, cos^4 sin over [a, b]
  sigma  mpmath.quad of -K F_3 n_3 sin(theta) (Eq. 17) with F = -P n + T built from the vectors u = L e n (Eq. 5),
         delta = -u.n, s = |u - (u.n) n|, P = k_n delta, T = min(k s, f (P + F0)) per spring (or, with an external
         criterion / the paper's single angle / Eq. 19 as printed, the cap inside that criterion's band), split at
         the roots
  chain  Kantor-Webman scalings from their definitions
  yield  P_Y = q^2 n_c z alpha e_y (k_n,c/5 + 2 m_eff k_t,c/15) composed from the chain quantities (not Eq. 21's
         merged power), its exponent by mpmath.diff of ln P_Y in ln phi
  plfit  ordinary least squares of ln y on ln x with textbook standard errors

Inputs are first rounded to the binary precision of their class (f: 24 bits, d: 53, l: 64) so that the
C++ test reads back exactly the numbers the reference was computed for; class f rows are used by float, double
and long double, class d rows by double and long double, class l rows by long double only.
Run:  python3 tests/reference/theory/make_reference.py > tests/reference/theory/reference.txt
"""
import sys
from mpmath import mp, mpf, sqrt, atan, cos, sin, pi, log, exp, quad, diff

mp.dps = 150
BITS = {"f": 24, "d": 53, "l": 64}
HALF_PI_TOKEN = "halfpi"  # the exact pi/2 (the C++ side passes half_pi<Real>(), which the library maps to pi/2)


def rnd(x, cls):
    with mp.workprec(BITS[cls]):
        return +mpf(x)


def fmt(x):
    return mp.nstr(mpf(x), 40, min_fixed=1, max_fixed=0) if x != 0 else "0"


def out(*fields):
    print(" ".join(f if isinstance(f, str) else fmt(f) for f in fields))


# ---------------------------------------------------------------- Eq. (13)-(15)
def mubar(kn, kt, mu):
    return mu * kn / kt


def ec_printed(kn, kt, mu, F0, L):
    """Eq. (15) as printed with D = 2L. Its cancellation costs log10(4 mubar^2) digits, so it is evaluated with
    that many extra digits: the result keeps the working precision."""
    mb = mubar(kn, kt, mu)
    extra = 20 + (int(2 * mp.log10(mb)) if mb > 1 else 0)
    with mp.workdps(mp.dps + extra):
        return +(4 * mu * F0 / (kt * (2 * L) * (-mb + sqrt(mb * mb + 1))))


def disc(kn, kt, mu, F0, L, eo):
    a = mu * F0 / (kt * L * eo)
    mb = mubar(kn, kt, mu)
    return 1 - 4 * a * (mb + a), a, mb


def roots(kn, kt, mu, F0, L, eo):
    """The plain quadratic formula; (1 - sqrt(D)) cancels by log10(1/(a (mubar + a))) digits: evaluated with
    that many extra digits."""
    D, a, mb = disc(kn, kt, mu, F0, L, eo)
    assert D >= 0
    if a == 0:
        return mb, mpf("inf"), D, a, mb
    extra = 20 + max(0, int(-mp.log10(a * (mb + a))))
    with mp.workdps(mp.dps + extra):
        D2, a2, _ = disc(kn, kt, mu, F0, L, eo)
        lo, hi = (1 - sqrt(D2)) / (2 * a2), (1 + sqrt(D2)) / (2 * a2)
    return +lo, +hi, +D, a, mb


def slides(kn, kt, mu, F0, L, eo, th):  # Eq. (13) from Eq. (7)-(8)
    delta = L * eo * cos(th) ** 2
    s = L * eo * sin(th) * cos(th)
    return kt * s > mu * (kn * delta + F0)


def check_ec(kn, kt, mu, F0, L, ec):
    if F0 == 0 or mu == 0:
        assert ec == 0
        return
    # e_c is where the discriminant of Eq. (14) changes sign (real roots above, none below)
    f = lambda e: disc(kn, kt, mu, F0, L, e)[0]
    h = mpf(10) ** -60
    assert f(ec * (1 - h)) < 0 < f(ec * (1 + h)), (kn, kt, mu, F0, L)


def section_ec():
    print("# ec <class> k_n k_t mu F0 lever | e_c")
    cases = [
        ("f", 1, 1, 0.5, 0.005, 0.5),          # Table I
        ("f", 1, 1, 0.5, 0.025, 0.5),          # Table I, strong attraction
        ("f", 1, 5e11, 0.5, 0.005, 0.5),       # mubar = 1e-12
        ("f", 1, 5e-13, 0.5, 0.005, 0.5),      # mubar = 1e12
        ("f", 1, 1, 1e-12, 0.005, 0.5),        # mu -> 0
        ("f", 1, 1, 1e6, 0.005, 0.5),          # mu -> infinity
        ("f", 1, 1, 0.5, 1e-30, 0.5),          # F0 -> 0
        ("f", 1e9, 1e-3, 0.3, 2.5, 7.25),      # huge stiffness ratio, chain lever
        ("f", 2.5e-4, 3.1e-8, 0.5, 0.005, 9.9), # chain-level stiffnesses
        ("d", 1, 1e-300 * 1e292, 0.7, 1e-3, 0.5),
        ("d", 1, 1, 0.5, 0.005, 0.5),
        ("l", 1, 3, 0.1, 0.01, 0.5),
    ]
    for cls, kn, kt, mu, F0, L in cases:
        kn, kt, mu, F0, L = (rnd(v, cls) for v in (kn, kt, mu, F0, L))
        ec = ec_printed(kn, kt, mu, F0, L)
        check_ec(kn, kt, mu, F0, L, ec)
        out("ec", cls, kn, kt, mu, F0, L, ec)


def section_band():
    print("# band <class> k_n k_t mu F0 lever e_o | tan_lo cot_hi theta_lo theta_hi chi_lo chi_hi width disc kappa")
    print("#   kappa = e_c/(e_o - e_c), the condition number of the band near the double root")
    contacts = {
        "table": (1, 1, 0.5, 0.005, 0.5),
        "strong": (1, 1, 0.5, 0.025, 0.5),
        "mubar_small": (1, 5e11, 0.5, 0.005, 0.5),
        "mubar_large": (1, 5e-13, 0.5, 0.005, 0.5),
        "stiff_ratio": (1e9, 1e-3, 0.3, 2.5, 7.25),
        "F0_tiny": (1, 1, 0.5, 1e-30, 0.5),
        "mu_small": (1, 1, 1e-12, 0.005, 0.5),
    }
    factors = {"f": [1 + 2.0 ** -4, 1 + 2.0 ** -10, 1.5, 3, 100, 1e8],
               "d": [1 + 1e-9, 1 + 1e-12, 1e15],
               "l": [1 + 1e-15]}
    for name, (kn, kt, mu, F0, L) in contacts.items():
        for cls, fs in factors.items():
            c = [rnd(v, cls) for v in (kn, kt, mu, F0, L)]
            ec = ec_printed(*c)
            for f in fs:
                eo = rnd(ec * mpf(f), cls)
                if not eo > ec:
                    eo = rnd(ec * (1 + 2 * mpf(2) ** -BITS[cls]), cls)
                emit_band(cls, c, eo, ec)
    # F0 = 0: the band is (atan mubar, pi/2) exactly
    for cls in ("f",):
        for mu in (0.5, 1e-12, 1e12):
            c = [rnd(v, cls) for v in (1, 1, mu, 0, 0.5)]
            emit_band(cls, c, rnd(0.01, cls), mpf(0))


def emit_band(cls, c, eo, ec):
    kn, kt, mu, F0, L = c
    tlo, thi, D, a, mb = roots(kn, kt, mu, F0, L, eo)
    th_lo = atan(tlo)
    th_hi = pi / 2 if thi == mpf("inf") else atan(thi)
    cot_hi = 0 if thi == mpf("inf") else 1 / thi
    chi_lo = pi / 2 - th_lo
    chi_hi = pi / 2 - th_hi
    width = th_hi - th_lo
    # the definition: slides just inside, sticks just outside each edge
    h = width * mpf(10) ** -30
    assert slides(kn, kt, mu, F0, L, eo, th_lo + h) and not slides(kn, kt, mu, F0, L, eo, th_lo - h)
    if thi != mpf("inf"):
        assert slides(kn, kt, mu, F0, L, eo, th_hi - h) and not slides(kn, kt, mu, F0, L, eo, th_hi + h)
    kappa = ec / (eo - ec)
    out("band", cls, kn, kt, mu, F0, L, eo, tlo, cot_hi, th_lo, th_hi, chi_lo, chi_hi, width, D, kappa)


# ---------------------------------------------------------------- Eq. (18), (20)
def section_integ():
    print("# integ <class> a b | int sin^3cos^2  int cos^3sin^2  int sin^2cos  int cos^4sin   (b = halfpi: exact pi/2)")
    mp.dps = 60
    hp = pi / 2
    pairs = []
    for b in (1e-8, 1e-4, 0.1, 0.5, 1.0, 1.5, "hp-1e-4", "hp-1e-7", HALF_PI_TOKEN):
        pairs.append(("f", 0, b))
    for a in (1e-6, 0.3, 0.7853981, 1.2, "hp-1e-3", "hp-1e-6"):
        pairs.append(("f", a, HALF_PI_TOKEN))
    pairs += [("f", 0.7, 0.7000011), ("f", 1e-5, 2e-5), ("f", "hp-2e-5", "hp-1e-5"), ("f", 0.2, 1.3),
              ("d", 0.9, 0.9 + 1e-12), ("d", "hp-1e-10", "hp-1e-11"), ("d", 0, 1e-60), ("d", "hp-1e-12", HALF_PI_TOKEN),
              ("l", 1e-3, 1e-3 * (1 + 1e-15))]
    for cls, a, b in pairs:
        def val(v):
            if v == HALF_PI_TOKEN:
                return hp
            if isinstance(v, str):
                return rnd(hp - mpf(v[3:]), cls)
            return rnd(v, cls)
        A, B = val(a), val(b)
        fs = [lambda t: sin(t) ** 3 * cos(t) ** 2, lambda t: cos(t) ** 3 * sin(t) ** 2,
              lambda t: sin(t) ** 2 * cos(t), lambda t: cos(t) ** 4 * sin(t)]
        # antiderivatives, evaluated at 1200 digits where their cancellation (up to ~400 digits here) is harmless
        Fs = [lambda t: -cos(t) ** 3 / 3 + cos(t) ** 5 / 5, lambda t: sin(t) ** 3 / 3 - sin(t) ** 5 / 5,
              lambda t: sin(t) ** 3 / 3, lambda t: -cos(t) ** 5 / 5]
        vals = []
        for f, F in zip(fs, Fs):
            # mpmath.quad's tolerance is absolute: integrate f / S on [-1, 1] with S = |f| at the midpoint, so that
            # tiny integrals (near theta = 0 or pi/2) keep their relative accuracy
            mid, half = (A + B) / 2, (B - A) / 2
            S = abs(f(mid)) or mpf(1)
            v = half * S * quad(lambda x: f(mid + half * x) / S, [-1, 1])
            with mp.workdps(1200):
                w = F(B) - F(A)
            assert abs(v / w - 1) < mpf(10) ** -45, (A, B, v, w)
            vals.append(v)
        out("integ", cls, A, HALF_PI_TOKEN if b == HALF_PI_TOKEN else B, *vals)
    mp.dps = 150


# ---------------------------------------------------------------- Eq. (17)-(20)
def sigma_ref(kn, kt, mu, F0, q, nc, zc, alpha, m, mu_r, kr, band, slip, eo, crit=None):
    """sigma_33 of Eq. (17) by quadrature of the literal integrand. crit = (k_n, k_t, lever) of an external
    sliding criterion (its band decides who slides; the forces stay the chain's)."""
    K = q * nc * zc * alpha
    springs = [(kt, mu)]
    if m == 2 and slip == "coulomb":
        springs.append((kr * kt, mu_r))
    m_eff = 1 + (m - 1) * kr
    cuts = {mpf(0), pi / 2}
    th_r = []
    th_hi = []
    ckn, ckt, cL = crit if crit is not None else (kn, kt, q)
    for j, (k, f) in enumerate(springs):
        kc = ckt if j == 0 else kr * ckt     # the criterion's spring: k_t or kr k_t
        ec = ec_printed(ckn, kc, f, F0, cL) if (f * F0) != 0 else mpf(0)
        if eo > ec:
            tlo, thi, *_ = roots(ckn, kc, f, F0, cL, eo)
            lo = atan(tlo)
            hi = pi / 2 if thi == mpf("inf") else atan(thi)
            cuts.add(lo)
            if band == "exact":
                cuts.add(hi)
            th_r.append(lo)
            th_hi.append(hi if band == "exact" else pi / 2)
        else:
            th_r.append(None)
            th_hi.append(None)

    def integrand(th):
        n = (sin(th), mpf(0), cos(th))
        u = (mpf(0), mpf(0), -q * eo * n[2])                   # u_i = q e_ij n_j, e = diag(0, 0, -e_o)
        un = sum(u[i] * n[i] for i in range(3))
        delta = -un
        sv = tuple(u[i] - un * n[i] for i in range(3))         # tangential displacement vector
        s = sqrt(sum(x * x for x in sv))
        P = kn * delta
        T = mpf(0)
        if slip == "coulomb":
            for j, (k, f) in enumerate(springs):
                if band == "exact" and crit is None:
                    T += min(k * s, f * (P + F0))      # Coulomb pointwise, Eq. (13)
                else:
                    inside = th_r[j] is not None and th_r[j] < th < th_hi[j]
                    T += f * (P + F0) if inside else k * s
        else:
            sl = th_r[0] is not None and th_r[0] < th < th_hi[0]
            T = mu * P if sl else m_eff * kt * s
        Tv = tuple((T * x / s) if s != 0 else mpf(0) for x in sv)
        F3 = -P * n[2] + Tv[2]
        return -K * F3 * n[2] * sin(th)

    return quad(integrand, sorted(cuts))


def section_sigma():
    print("# sigma <class> k_n k_t mu F0 q n_c z_c alpha m mu_r kr_ratio band slip crit_k_n crit_k_t crit_lever e_o"
          " | sigma33 elastic   (crit_* = - : the chain contact decides who slides)")
    mp.dps = 50
    base = dict(kn=1, kt=1, mu=0.5, F0=0.005, q=0.5, nc=1, zc=4, alpha=0.5, m=1, mu_r=0.5, kr=1, band="exact", slip="coulomb")
    variants = [
        ("f", {}),
        ("f", {"m": 2}),
        ("f", {"m": 2, "mu_r": 0.3, "kr": 0.5}),
        ("f", {"m": 2, "mu_r": 0.9, "kr": 2}),
        ("f", {"band": "paper"}),
        ("f", {"band": "paper", "m": 2, "mu_r": 0.3}),
        ("f", {"slip": "seed_eq19"}),
        ("f", {"slip": "seed_eq19", "m": 2}),
        ("f", {"F0": 0}),
        ("f", {"kt": 5e11}),            # mubar = 1e-12
        ("f", {"kt": 5e-13}),           # mubar = 1e12
        ("f", {"kn": 0.0253, "kt": 2.5e-4, "q": 9.94, "nc": 0.00485, "alpha": 0.39}),  # chains at phi = 0.2
        ("f", {"F0": 1e-20}),
        # the seed's mixed reading: chain forces at phi = 0.2, sliding decided by the particle contact (lever D/2)
        ("f", {"kn": 0.0253, "kt": 2.5e-4, "q": 9.94, "nc": 0.00485, "alpha": 0.39, "crit": (1, 1, 0.5)}),
        ("f", {"kn": 0.0253, "kt": 2.5e-4, "q": 9.94, "nc": 0.00485, "alpha": 0.39, "crit": (1, 1, 0.5),
               "m": 2, "mu_r": 0.3}),
        ("f", {"crit": (1, 0.2, 0.5), "band": "paper"}),
    ]
    factors = {"f": [0.5, 1 + 2.0 ** -10, 1.5, 3, 100, 1e6], "d": [1 + 1e-9]}
    for cls0, v in variants:
        p = dict(base)
        p.update(v)
        for cls, fs in factors.items():
            pr = {k: (rnd(x, cls) if not isinstance(x, str) and k not in ("m", "crit") else x) for k, x in p.items()}
            crit = tuple(rnd(x, cls) for x in pr["crit"]) if "crit" in pr else None
            ckn, ckt, cL = crit if crit is not None else (pr["kn"], pr["kt"], pr["q"])
            ecs = [ec_printed(ckn, ckt, pr["mu"], pr["F0"], cL)]
            if pr["m"] == 2 and pr["slip"] == "coulomb":
                ecs.append(ec_printed(ckn, pr["kr"] * ckt, pr["mu_r"], pr["F0"], cL))
            ec = min(ecs)
            for f in fs:
                eo = rnd(ec * mpf(f), cls) if ec > 0 else rnd(mpf(f) * mpf("0.01"), cls)
                if f > 1 and ec > 0 and not eo > ec:
                    continue
                s = sigma_ref(pr["kn"], pr["kt"], pr["mu"], pr["F0"], pr["q"], pr["nc"], pr["zc"], pr["alpha"],
                              pr["m"], pr["mu_r"], pr["kr"], pr["band"], pr["slip"], eo, crit)
                m_eff = 1 + (pr["m"] - 1) * pr["kr"]
                el = pr["q"] * pr["nc"] * pr["zc"] * pr["alpha"] * pr["q"] * eo * (pr["kn"] / 5 + 2 * m_eff * pr["kt"] / 15)
                out("sigma", cls, pr["kn"], pr["kt"], pr["mu"], pr["F0"], pr["q"], pr["nc"], pr["zc"], pr["alpha"],
                    str(pr["m"]), pr["mu_r"], pr["kr"], pr["band"], pr["slip"],
                    *(crit if crit is not None else ("-", "-", "-")), eo, s, el)
    mp.dps = 150


# ---------------------------------------------------------------- Kantor-Webman and Eq. (21)
def chain(phi, D, kn, kt, d, df, d1, cq, cN, ckn, ckt):
    nu = 1 / (d - df)
    q = cq * D * phi ** (-nu)
    Nc = cN * (q / D) ** d1
    nc = phi / (pi * D ** 3 / 6) / Nc
    knc = ckn * kn * phi ** (d1 * nu)
    ktc = ckt * kt * phi ** ((2 + d1) * nu)
    return q, Nc, nc, knc, ktc


YIELD_FIELDS = "D k_n k_t mu F0 mu_r kr_ratio m d d_f d_1 c_q c_N c_kn c_kt alpha_0 alpha_exp z level"
YIELD_DEFAULT = dict(D=1, kn=1, kt=1, mu=0.5, F0=0.005, mu_r=0.5, kr=1, m=2, d=3, df=2.3, d1=1.6, cq=1, cN=1,
                     ckn=1, ckt=1, a0=3.3, ae=mpf(4) / 3, z=4, level="particle")
YIELD_KEYS = ["D", "kn", "kt", "mu", "F0", "mu_r", "kr", "m", "d", "df", "d1", "cq", "cN", "ckn", "ckt", "a0", "ae", "z", "level"]


def ey_ref(p, phi):
    q, Nc, nc, knc, ktc = chain(phi, p["D"], p["kn"], p["kt"], p["d"], p["df"], p["d1"], p["cq"], p["cN"], p["ckn"], p["ckt"])
    if p["level"] == "particle":
        kn_, kt_, L = p["kn"], p["kt"], p["D"] / 2
    elif p["level"] == "chain_stiffness":
        kn_, kt_, L = knc, ktc, p["D"] / 2
    else:
        kn_, kt_, L = knc, ktc, q
    e = ec_printed(kn_, kt_, p["mu"], p["F0"], L)
    if p["m"] == 2:
        e = min(e, ec_printed(kn_, p["kr"] * kt_, p["mu_r"], p["F0"], L))
    return e


def PY_ref(p, phi):
    q, Nc, nc, knc, ktc = chain(phi, p["D"], p["kn"], p["kt"], p["d"], p["df"], p["d1"], p["cq"], p["cN"], p["ckn"], p["ckt"])
    alpha = p["a0"] * phi ** p["ae"]
    m_eff = 1 + (p["m"] - 1) * p["kr"]
    # sigma_33 = q n_c z alpha int(...) with P = k_n,c q e cos^2 and T = m_eff k_t,c q e sin cos, no sliding:
    return q * nc * p["z"] * alpha * q * ey_ref(p, phi) * (knc / 5 + 2 * m_eff * ktc / 15)


def section_chain():
    print("# chain <class> phi D k_n k_t d d_f d_1 c_q c_N c_kn c_kt | q N_c n_c k_n,c k_t,c")
    mp.dps = 60
    for cls, phi, dfv, d1, cs in [("f", 0.2, 2.3, 1.6, (1, 1, 1, 1)), ("f", 1e-6, 2.3, 1.6, (1, 1, 1, 1)),
                                  ("f", 0.999, 2.3, 1.6, (1, 1, 1, 1)), ("f", 0.145, 1.8, 1.0, (1.7, 0.6, 2.0, 0.3)),
                                  ("d", 1e-12, 2.5, 1.3, (1, 1, 1, 1)), ("d", 0.5, 2.9, 1.6, (1, 1, 1, 1))]:
        vals = [rnd(v, cls) for v in (phi, 1, 1, 1, 3, dfv, d1) + cs]
        phi_, D, kn, kt, d, df, d1_, cq, cN, ckn, ckt = vals
        out("chain", cls, *vals, *chain(phi_, D, kn, kt, d, df, d1_, cq, cN, ckn, ckt))
    mp.dps = 150


def section_yield():
    print("# yield <class> phi " + YIELD_FIELDS + " | P_Y exponent e_y")
    mp.dps = 60
    variants = [
        ("f", {}), ("f", {"m": 1}), ("f", {"F0": 0.025}), ("f", {"level": "chain_stiffness"}),
        ("f", {"level": "chain"}), ("f", {"mu_r": 0.2}), ("f", {"mu_r": 0.2, "level": "chain"}),
        ("f", {"cq": 1.7, "cN": 0.6, "ckn": 2.0, "ckt": 0.3, "kt": 0.4, "df": 1.8, "d1": 1.0, "z": 3.76}),
        ("f", {"kr": 0.5, "ae": 1.0, "a0": 1.0}),
    ]
    phis = {"f": [1e-6, 1e-3, 0.05, 0.145, 0.2, 0.34, 0.6, 0.999], "d": [1e-9]}
    for _, v in variants:
        p = dict(YIELD_DEFAULT)
        p.update(v)
        for cls, ph in phis.items():
            pr = {k: (rnd(x, cls) if k not in ("m", "level") else x) for k, x in p.items()}
            for phi in ph:
                if pr["level"] != "particle" and phi < 1e-3:
                    continue  # chain-level e_y ~ phi^-(3 + d_1) nu overflows float below ~1e-4: physically moot
                phi = rnd(phi, cls)
                P = PY_ref(pr, phi)
                if P < mpf(10) ** -300:
                    continue
                slope = diff(lambda lx: log(PY_ref(pr, exp(lx))), log(phi))
                fields = [pr[k] if k not in ("m", "level") else str(pr[k]) for k in YIELD_KEYS]
                out("yield", cls, phi, *fields, P, slope, ey_ref(pr, phi))
    mp.dps = 150


def section_plfit():
    print("# plfit <class> n x_1..x_n y_1..y_n | prefactor exponent se_lnA se_b cov r2 s")
    mp.dps = 60
    data = [("f", [0.1, 0.145, 0.2, 0.25, 0.29, 0.34], [2.1e-5, 9.0e-5, 3.3e-4, 8.1e-4, 1.45e-3, 2.9e-3]),
            ("f", [1, 2, 4, 8, 16], [3.0, 5.9, 12.5, 23.0, 49.0]),
            ("d", [1e-8, 1e-7, 1e-6, 1e-5], [1e30, 3e27, 1.1e25, 2e22])]
    for cls, xs, ys in data:
        xs = [rnd(x, cls) for x in xs]
        ys = [rnd(y, cls) for y in ys]
        n = len(xs)
        lx = [log(x) for x in xs]
        ly = [log(y) for y in ys]
        mx = sum(lx) / n
        my = sum(ly) / n
        sxx = sum((a - mx) ** 2 for a in lx)
        sxy = sum((a - mx) * (b - my) for a, b in zip(lx, ly))
        syy = sum((b - my) ** 2 for b in ly)
        b = sxy / sxx
        lnA = my - b * mx
        ssr = sum((l2 - lnA - b * l1) ** 2 for l1, l2 in zip(lx, ly))
        s2 = ssr / (n - 2)
        out("plfit", cls, str(n), *xs, *ys, exp(lnA), b, sqrt(s2 * (mpf(1) / n + mx * mx / sxx)), sqrt(s2 / sxx),
            -mx * s2 / sxx, 1 - ssr / syy, sqrt(s2))
    mp.dps = 150


if __name__ == "__main__":
    print("# gelmech theory references, generated by tests/reference/theory/make_reference.py (mpmath "
          + __import__("mpmath").__version__ + "); 40 significant digits")
    section_ec()
    section_band()
    section_integ()
    section_sigma()
    section_chain()
    section_yield()
    section_plfit()
