#!/usr/bin/python3
"""Physical sanity checks computed from the stored engine data (no engine needed).

usage: check_physics.py [--dir DIR] [--verbose]

  headon       restitution vs the analytic linear spring-dashpot value for the engines' damping
               convention F_n = k_n delta - gamma_n m_eff v_n:  e = exp(-beta pi / w), beta = gamma_n/2,
               w = sqrt(k_n/m_eff - beta^2)  (contact ends when delta returns to 0; F_n may turn attractive)
  pair_F0      settled overlap vs F0/k_n (and vs the exact LAMMPS table force at that overlap)
  sliding      |F_t| vs mu |F_n| in every contact step (F_n incl. damping; pair force = total - spring)
  rolling_cap  rolling torque vs its cap  mu_r R_eff |F_n|  (LIGGGHTS epsd2)  /  muR R_eff |F_n| (LAMMPS sds)
               and the untouched twist (torsion is not resisted by either model)
  oblique_distinct  unequal radii, every coefficient distinct: Coulomb cap mu |F_n| and rolling cap
               mu_r R_eff |F_n| (muR R_eff |F_n|) hold, both are reached (counted), and the torque on the small sphere
               is the tangential force's with lever R_2 - delta/2 minus the rolling torque on the big one
  all          Newton's third law of the stored totals (two-body scenes), fix move linear exactness
  lig vs lmp   largest difference between the two engines on the same scene
Exit 0 when every check passes. Standard library only.
"""
import argparse
import array
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def load(d, scene, engine):
    with open(os.path.join(HERE, scene + ".json")) as f:
        s = json.load(f)
    a = array.array("d")
    with open(os.path.join(d, "%s.%s.f64" % (scene, engine)), "rb") as f:
        a.frombytes(f.read())
    if sys.byteorder != "little":
        a.byteswap()
    n = len(s["particles"])
    assert len(a) == (s["nsteps"] + 1) * n * 16
    return s, a, n


def row(a, n, frame, atom):
    o = (frame * n + atom) * 16
    return a[o:o + 16]


def sub(p, q):
    return [p[k] - q[k] for k in range(3)]


def dot(p, q):
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]


def cross(p, q):
    return [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]]


def norm(p):
    return math.sqrt(dot(p, p))


def pair_decomp(s, a, n, fr):
    """Pair force on particle 1 (total minus the central spring), unit normal n = (x1 - x2)/r, overlap."""
    r1, r2 = row(a, n, fr, 0), row(a, n, fr, 1)
    x1, x2 = r1[1:4], r2[1:4]
    d = sub(x1, x2)
    r = norm(d)
    en = [c / r for c in d]
    F = list(r1[10:13])
    sp = s["external"].get("pair_spring")
    if sp:
        K = sp["K"]
        F = [F[k] - K * (x2[k] - x1[k]) for k in range(3)]
    Fn = dot(F, en)
    Ft = [F[k] - Fn * en[k] for k in range(3)]
    delta = 0.5 * (s["particles"][0]["diameter"] + s["particles"][1]["diameter"]) - r   # radsum - r
    return en, F, Fn, Ft, delta, r1, r2


class Report:
    def __init__(self):
        self.fail = 0
        self.lines = []

    def check(self, ok, text):
        self.lines.append(("PASS " if ok else "FAIL ") + text)
        if not ok:
            self.fail += 1

    def info(self, text):
        self.lines.append("     " + text)


def scheme_restitution(kn, gamma, m, v0, gap, dt):
    """e of a head-on pair integrated with the engines' scheme (velocity Verlet, damping force evaluated
    with the half-step velocity available at force time, contact while r < D); one dimension."""
    x1, x2, v1, v2, f1 = -0.5 - 0.5 * gap, 0.5 + 0.5 * gap, 0.5 * v0, -0.5 * v0, 0.0
    meff = m * m / (m + m)
    touched = False
    for _ in range(int(round(60.0 / dt))):
        v1 += 0.5 * dt * f1 / m
        v2 -= 0.5 * dt * f1 / m
        x1 += dt * v1
        x2 += dt * v2
        delta = 1.0 - (x2 - x1)
        f1 = 0.0
        if delta > 0:
            touched = True
            f1 = -(kn * delta - gamma * meff * (v1 - v2) * -1.0)    # force on 1 along -x
        elif touched:
            pass
        v1 += 0.5 * dt * f1 / m
        v2 -= 0.5 * dt * f1 / m
    return (v2 - v1) / v0


def headon(rep, d):
    for e in ("liggghts", "lammps"):
        s, a, n = load(d, "headon", e)
        c = s["contact"][e]
        gamma = c["gamman"] if e == "liggghts" else c["damp"]
        m = s["particles"][0]["mass"]
        meff = 0.5 * m
        beta = 0.5 * gamma
        w = math.sqrt(c["kn"] / meff - beta * beta)
        e_an = math.exp(-beta * math.pi / w)
        v0 = row(a, n, 0, 0)[4] - row(a, n, 0, 1)[4]
        v1 = row(a, n, s["nsteps"], 0)[4] - row(a, n, s["nsteps"], 1)[4]
        e_num = -v1 / v0
        steps = [fr for fr in range(s["nsteps"] + 1) if row(a, n, fr, 0)[10] != 0.0]
        e_s = scheme_restitution(c["kn"], gamma, m, v0, 0.2, s["dt"])
        e_fine = scheme_restitution(c["kn"], gamma, m, v0, 0.2, s["dt"] / 20)
        rep.check(abs(e_num - e_s) < 1e-6 and abs(e_fine - e_an) < 5e-4,
                  "headon %-8s restitution %.6f (same scheme in 1-D: %.6f; with dt/20: %.6f) vs analytic "
                  "exp(-beta pi/w) = %.6f, beta = gamma_n/2 = %g, w = %.6f; contact %d steps vs pi/w = %.4f"
                  % (e, e_num, e_s, e_fine, e_an, beta, w, len(steps), math.pi / w))
    rep.info("headon: the O(dt) gap to the analytic value comes from the damping force using the half-step "
             "velocity v(n-1/2) (both engines): at dt = 0.02 it lowers e by 0.6 %")


def pair_f0(rep, d):
    s, a, n = load(d, "pair_F0", "lammps")
    c = s["contact"]["lammps"]
    F0, kn = c["F0"], c["kn"]
    en, F, Fn, Ft, delta, r1, r2 = pair_decomp(s, a, n, s["nsteps"])
    # exact LAMMPS table force at that distance (docs/engines.md, pair table linear, RSQ 'match' branch)
    t = c["table"]
    N = t["tablength"]
    innersq = t["rlo"] * t["rlo"]
    dl = (t["cutoff"] * t["cutoff"] - innersq) / (N - 1)
    inv = 1.0 / dl
    x1, x2 = r1[1:4], r2[1:4]
    dd = sub(x1, x2)
    rsq = dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2]
    it = int((rsq - innersq) * inv)
    rs = [innersq + k * dl for k in (it, it + 1)]
    fk = [-F0 / math.sqrt(q) for q in rs]
    fp = fk[0] + ((rsq - rs[0]) * inv) * (fk[1] - fk[0])
    Ftab = -fp * math.sqrt(rsq)
    vrel = norm(sub(r1[4:7], r2[4:7]))
    rep.check(abs(delta - F0 / kn) < 1e-6 * F0 and vrel < 1e-6,
              "pair_F0  lammps   settled overlap %.12f vs F0/k_n = %.12f (rel %.1e); table force there = "
              "F0 (1 %+.2e); residual |v_rel| %.1e" % (delta, F0 / kn, delta / (F0 / kn) - 1, Ftab / F0 - 1, vrel))
    rep.info("pair_F0: the table force is linear in r^2 of F/r, so it deviates from F0 by ~1e-8 relative "
             "between grid points: a LAMMPS-compatible F0 must reproduce the table, not use F0 itself")


def load_pairs(d, scene):
    a = array.array("d")
    with open(os.path.join(d, "%s.liggghts.pairs.f64" % scene), "rb") as f:
        a.frombytes(f.read())
    if sys.byteorder != "little":
        a.byteswap()
    return {int(a[k * 17]): a[k * 17:(k + 1) * 17] for k in range(len(a) // 17)}


def sliding(rep, d):
    for e in ("liggghts", "lammps"):
        s, a, n = load(d, "sliding", e)
        c = s["contact"][e]
        mu = c["mu"]
        pairs = load_pairs(d, "sliding") if e == "liggghts" else None
        worst, worst_slide, atcap, nc, sep, over = 0.0, 0.0, 0, 0, None, 0
        spring_worst = 0.0
        for fr in range(s["nsteps"] + 1):
            en, F, Fn, Ft, delta, r1, r2 = pair_decomp(s, a, n, fr)
            if delta <= 0:
                if sep is None and fr > 0:
                    sep = fr
                continue
            nc += 1
            ratio = norm(Ft) / (mu * abs(Fn))
            worst = max(worst, ratio)
            if e == "lammps":
                atcap += abs(ratio - 1.0) < 1e-12
            else:
                # LIGGGHTS: the Coulomb test is on the spring part k_t |shear| only; the stored shear is
                # rescaled to the cap when sliding, and no tangential damping is added in that step
                sh = pairs[fr][10:13]
                spring = c["kt"] * norm(sh) / (mu * abs(Fn))
                spring_worst = max(spring_worst, spring)
                if abs(spring - 1.0) < 1e-12:
                    atcap += 1
                    worst_slide = max(worst_slide, ratio)
                elif ratio > 1.0:
                    over += 1
        if e == "lammps":
            rep.check(worst <= 1 + 1e-12, "sliding  lammps   %d contact steps (first separation at step %s): "
                      "max |F_t|/(mu|F_n|) = %.15f (cap on |k_t xi + damping|), %d steps at the cap"
                      % (nc, sep, worst, atcap))
        else:
            rep.check(spring_worst <= 1 + 1e-12 and worst_slide <= 1 + 1e-12,
                      "sliding  liggghts %d contact steps (first separation at step %s): max k_t|shear|/(mu|F_n|) "
                      "= %.15f; %d sliding steps with |F_t| = mu|F_n| (max ratio %.15f); %d sticking steps where "
                      "spring + damping exceed the cap (max |F_t|/(mu|F_n|) = %.2f, near separation)"
                      % (nc, sep, spring_worst, atcap, worst_slide, over, worst))


def rolling(rep, d):
    for e in ("liggghts", "lammps"):
        s, a, n = load(d, "rolling_cap", e)
        c = s["contact"][e]
        R1 = 0.5 * s["particles"][0]["diameter"]
        reff = R1 * R1 / (R1 + R1)
        coef = c["mu_r"] if e == "liggghts" else c["muR"]
        worst, atcap, twist = 0.0, 0, 0.0
        w1x0 = row(a, n, 0, 0)[7]
        for fr in range(s["nsteps"] + 1):
            en, F, Fn, Ft, delta, r1, r2 = pair_decomp(s, a, n, fr)
            T1 = r1[13:16]
            lever = R1 - 0.5 * delta                      # both engines: torque lever R - delta/2
            Ttan = [-lever * q for q in cross(en, Ft)]     # torque of the tangential force on 1
            Mroll = [T1[k] - Ttan[k] for k in range(3)]
            cap = coef * reff * abs(Fn)
            ratio = norm(Mroll) / cap
            worst = max(worst, ratio)
            if abs(ratio - 1) < 1e-9:
                atcap += 1
            twist = max(twist, abs(r1[7] - w1x0))
        rep.check(worst <= 1 + 1e-9 and twist == 0.0,
                  "rolling  %-8s max |M_roll|/(%s R_eff |F_n|) = %.12f, %d of %d steps at the cap; "
                  "twist w1x stays %.3g exactly (torsion unresisted)" %
                  (e, "mu_r" if e == "liggghts" else "muR", worst, atcap, s["nsteps"] + 1, w1x0))


def oblique_distinct(rep, d):
    """Two radii: the caps use R_eff = R1 R2/(R1 + R2), the tangential torque levers R_i - delta/2 (docs 4.18, 5.16-17).
    Counts the steps at each cap: a scene that never reaches the Coulomb (rolling) cap cannot see a wrong mu (mu_r)."""
    sc = "oblique_distinct"
    for e in ("liggghts", "lammps"):
        s, a, n = load(d, sc, e)
        c = s["contact"][e]
        R1, R2 = (0.5 * p["diameter"] for p in s["particles"])
        reff = R1 * R2 / (R1 + R2)
        mu, mur = c["mu"], (c["mu_r"] if e == "liggghts" else c["muR"])
        pairs = load_pairs(d, sc) if e == "liggghts" else None
        nc = slide = roll = 0
        worst_t = worst_r = worst_lever = 0.0
        tscale = max(norm(row(a, n, fr, k)[13:16]) for fr in range(s["nsteps"] + 1) for k in range(2))
        for fr in range(1, s["nsteps"] + 1):
            en, F, Fn, Ft, delta, r1, r2 = pair_decomp(s, a, n, fr)
            if delta <= 0:
                continue
            nc += 1
            tor = cross(en, Ft)
            Mroll = [r1[13 + k] + (R1 - 0.5 * delta) * tor[k] for k in range(3)]     # T1 - tangential part
            T2 = [-(R2 - 0.5 * delta) * tor[k] - Mroll[k] for k in range(3)]          # lever R2 - delta/2, -M_roll
            worst_lever = max(worst_lever, norm(sub(T2, r2[13:16])) / tscale)
            if e == "lammps":
                rt = norm(Ft) / (mu * abs(Fn))                   # the capped force includes damping (5.11)
            else:
                rt = c["kt"] * norm(pairs[fr][10:13]) / (mu * abs(Fn))   # spring-only test (4.16)
            rr = norm(Mroll) / (mur * reff * abs(Fn))
            worst_t, worst_r = max(worst_t, rt), max(worst_r, rr)
            slide += abs(rt - 1.0) < 1e-9
            roll += abs(rr - 1.0) < 1e-9
        rep.check(worst_t <= 1 + 1e-9 and worst_r <= 1 + 1e-9 and slide >= 10 and roll >= 10 and worst_lever < 1e-12,
                  "distinct %-8s %s: %d contact steps, %d at the Coulomb cap (max %s/(mu|F_n|) = %.12f), %d at the "
                  "rolling cap %s R_eff |F_n| with R_eff = %g (max ratio %.12f); T_2 = -(R_2 - delta/2) n x F_t - M_roll "
                  "to %.1e of max |T|" % (e, sc, nc, slide, "|F_t|" if e == "lammps" else "k_t|shear|", worst_t, roll,
                                          "mu_r" if e == "liggghts" else "muR", reff, worst_r, worst_lever))


def newton3(rep, d):
    for sc in ("headon", "oblique_spin", "sliding", "rolling_cap", "oblique_distinct"):
        for e in ("liggghts", "lammps"):
            s, a, n = load(d, sc, e)
            worst = 0.0
            for fr in range(s["nsteps"] + 1):
                f1, f2 = row(a, n, fr, 0)[10:13], row(a, n, fr, 1)[10:13]
                worst = max(worst, max(abs(f1[k] + f2[k]) for k in range(3)))
            rep.check(worst == 0.0, "newton3  %-8s %-12s sum of the two total forces is exactly 0 (max %.1e)"
                      % (e, sc, worst))


def fixmove(rep, d):
    for sc, e in (("cluster", "liggghts"), ("cluster", "lammps"), ("cluster_F0", "lammps"),
                  ("cluster_distinct", "liggghts"), ("cluster_distinct", "lammps")):
        s, a, n = load(d, sc, e)
        worst = 0.0
        for k, p in enumerate(s["particles"]):
            if p["role"] != "moving":
                continue
            for fr in range(1, s["nsteps"] + 1):
                r = row(a, n, fr, k)
                delta = float(fr) * s["dt"]
                want = [p["x"][c] + p["move_velocity"][c] * delta for c in range(3)]
                worst = max(worst, max(abs(r[1 + c] - want[c]) for c in range(3)))
        rep.check(worst == 0.0, "fixmove  %-8s %-12s moving wall x == x0 + V*(step*dt) bitwise" % (e, sc))


def engines_diff(rep, d):
    groups = [("x", (1, 2, 3)), ("v", (4, 5, 6)), ("w", (7, 8, 9)), ("f", (10, 11, 12)), ("t", (13, 14, 15))]
    for sc in ("headon", "oblique_spin", "sliding", "rolling_cap", "wall_layer", "cluster", "oblique_distinct",
               "cluster_distinct"):
        s, a, n = load(d, sc, "liggghts")
        _, b, _ = load(d, sc, "lammps")
        parts = []
        for name, ks in groups:
            dm, sm = 0.0, 0.0
            for i in range(len(a) // 16):
                for k in ks:
                    dm = max(dm, abs(a[i * 16 + k] - b[i * 16 + k]))
                    sm = max(sm, abs(b[i * 16 + k]))
            parts.append("%s %.1e (%.0f%%)" % (name, dm, 100 * dm / sm if sm else 0))
        rep.info("lig-lmp %-12s max|diff| (of max |value|): %s" % (sc, ", ".join(parts)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", default=HERE)
    a = ap.parse_args()
    rep = Report()
    for fn in (headon, pair_f0, sliding, rolling, oblique_distinct, newton3, fixmove, engines_diff):
        fn(rep, a.dir)
    print("\n".join(rep.lines))
    total = sum(1 for l in rep.lines if l.startswith(("PASS", "FAIL")))
    print("%d passed, %d failed" % (total - rep.fail, rep.fail))
    sys.exit(1 if rep.fail else 0)


if __name__ == "__main__":
    main()
