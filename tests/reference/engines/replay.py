#!/usr/bin/python3
"""Independent re-implementation of docs/engines.md (both engines), checked against the stored engine data.

usage: replay.py [--scene S] [--engine E] [--order bins|simple] [--quiet]

For every committed <scene>.<engine>.f64 this re-runs the scene from <scene>.json with the per-step algorithm
written down in docs/engines.md (written from that document, in plain Python floats = IEEE doubles, same
operation order) and reports the largest deviation from the engine, per quantity, relative to the largest
magnitude of that quantity in the scene. Two-particle scenes must agree bitwise; many-body scenes agree
to the last bits unless the order in which contact forces are summed differs from the engine's neighbour
order (--order bins emulates it, --order simple sums in (i, j) index order, to show the size of that effect).
Exit 0 when every scene is within its bound (bitwise for 2 atoms, 1e-12 relative otherwise), else 1.
Standard library only.
"""
import argparse
import array
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
EPSILON_LMP = 1e-10       # pair_granular.cpp: frame-update threshold


def load_f64(path):
    a = array.array("d")
    with open(path, "rb") as f:
        a.frombytes(f.read())
    if sys.byteorder != "little":
        a.byteswap()
    return a


class Table:
    """LAMMPS pair_style table, style linear, RSQ table matching the internal grid (see docs)."""

    def __init__(self, c):
        t = c["table"]
        n = t["tablength"]
        self.F0 = float(c["F0"])
        inner = float(t["rlo"])
        self.cut = float(t["cutoff"])
        self.innersq = inner * inner
        self.delta = (self.cut * self.cut - self.innersq) / (n - 1)
        self.invdelta = 1.0 / self.delta
        self.rsq = [self.innersq + i * self.delta for i in range(n)]
        self.f = [(-self.F0) / math.sqrt(q) for q in self.rsq]
        self.df = [self.f[i + 1] - self.f[i] for i in range(n - 1)]
        self.cutsq = self.cut * self.cut

    def fpair(self, rsq):
        it = int((rsq - self.innersq) * self.invdelta)
        frac = (rsq - self.rsq[it]) * self.invdelta
        return self.f[it] + frac * self.df[it]


class Sim:
    def __init__(self, s, engine, order):
        self.s, self.engine, self.order = s, engine, order
        P = s["particles"]
        self.n = len(P)
        self.x = [list(p["x"]) for p in P]
        self.v = [list(p["v"]) for p in P]
        self.w = [list(p["omega"]) for p in P]
        self.m = [p["mass"] for p in P]
        self.r = [0.5 * p["diameter"] for p in P]
        self.role = [p["role"] for p in P]
        self.mv = [p.get("move_velocity") for p in P]
        self.x0 = [list(p["x"]) for p in P]          # fix move's xoriginal
        self.img = [[0, 0, 0] for _ in P]
        self.f = [[0.0] * 3 for _ in P]
        self.t = [[0.0] * 3 for _ in P]
        self.dt = s["dt"]
        self.dtf = 0.5 * self.dt * 1.0
        self.dtfrot = self.dtf / 0.4
        self.lo, self.hi = s["box"]["lo"], s["box"]["hi"]
        self.per = s["box"]["periodic"]
        self.prd = [self.hi[k] - self.lo[k] for k in range(3)]
        self.skin = s["skin"]
        self.c = s["contact"][engine]
        # atom types (README: `types`): each coefficient a number or a matrix over type pairs
        self.type = [int(p.get("type", 1)) for p in P]
        self.cpair = {}
        self.cdf = self.c.get("contact_distance_factor", 1.0) if engine == "liggghts" else 1.0
        self.table = Table(self.c) if engine == "lammps" and float(self.c.get("F0", 0.0)) > 0 else None
        self.hist = {}        # (i, j, shift) -> [6 doubles]   (i = the atom whose list holds the pair)
        self.flag = {}        # LIGGGHTS contact flag / LAMMPS touch flag of a list entry
        self.step = 0
        self.rebuilds = []
        self.g = s["external"].get("gravity")
        self.spring = s["external"].get("pair_spring")
        # plane walls (fix wall/gran, docs/engines.md 7.6): per wall, the axis, position, surface velocity and
        # each atom's wall history (tangential then rolling, zeroed at the first step without contact)
        self.walls = []
        for w in s.get("walls") or []:
            self.walls.append({"axis": "xyz".index(w["axis"]), "pos": w["position"], "type": int(w.get("type", 1)),
                               "vwall": list(w["shear"]) if w.get("shear") else [0.0, 0.0, 0.0],
                               "hist": [[0.0] * 6 for _ in P]})
        # per step (1..nsteps): contacts evaluated, of which at the Coulomb cap, at the rolling cap (--caps)
        self.caps = []

    def coeffs(self, ta, tb):
        """The contact coefficients of atom types ta and tb: a matrix entry's [ta-1][tb-1], a number as it is."""
        key = (ta, tb)
        if key not in self.cpair:
            self.cpair[key] = {k: (v[ta - 1][tb - 1] if isinstance(v, list) else v) for k, v in self.c.items()}
        return self.cpair[key]

    # ---------------------------------------------------------------- neighbour lists
    def shifts(self):
        rng = [(-1, 0, 1) if self.per[k] else (0,) for k in range(3)]
        return [(a, b, c) for a in rng[0] for b in rng[1] for c in rng[2]]

    def ghost_x(self, j, sh):
        # ghost coordinate = x_j + shift*prd, one rounding per component (AtomVec pack_comm with pbc)
        return [self.x[j][k] + sh[k] * self.prd[k] if sh[k] else self.x[j][k] for k in range(3)]

    def build(self):
        """Neighbour list at a (re)build: entries (i, j, shift), i local, j local (j > i, shift 0) or a ghost
        image; order: --order simple = by i, then (shift != 0, j, shift); --order bins = the engines' bin order."""
        entries = []
        for i in range(self.n):
            for j in range(self.n):
                for sh in self.shifts():
                    if sh == (0, 0, 0) and j <= i:
                        continue
                    if sh != (0, 0, 0) and j == i:
                        continue
                    xj = self.ghost_x(j, sh)
                    d = [self.x[i][k] - xj[k] for k in range(3)]
                    rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
                    radsum = (self.r[i] + self.r[j]) * self.cdf
                    cut = radsum + self.skin
                    if rsq <= cut * cut:
                        entries.append((i, j, sh, rsq, radsum))
        if self.order == "bins":
            entries = self.bin_order(entries)
        else:
            entries.sort(key=lambda e: (e[0], e[2] != (0, 0, 0), e[1], e[2]))
        # history transfer: keep the values of flagged entries whose pair still touches at the build
        # (LIGGGHTS: rsq < (cdf*radsum)^2; LAMMPS: rsq < radsum^2), keyed by atom and partner tag; the partner
        # of a local/local pair gets the negated copy (both engines, newton off)
        partner = {}
        for (i, j, sh), h in self.hist.items():
            if not self.flag.get((i, j, sh)):
                continue
            partner[(i, j)] = h
            if sh == (0, 0, 0):
                partner[(j, i)] = [-q for q in h]
        newh, newflag = {}, {}
        for (i, j, sh, rsq, radsum) in entries:
            key = (i, j, sh)
            if rsq < radsum * radsum and (i, j) in partner:
                newh[key] = list(partner[(i, j)])
                newflag[key] = 1
            else:
                newh[key] = [0.0] * 6
                newflag[key] = 0
        self.hist, self.flag = newh, newflag
        self.list = [(e[0], e[1], e[2]) for e in entries]
        self.xhold = [list(p) for p in self.x]

    def bin_order(self, entries):
        """Order of the engines' half/size/bin/newtoff lists (LAMMPS npair_half_size_bin_newtoff,
        LIGGGHTS Neighbor::granular_bin_no_newton): atoms i in local-index order; for each i the bins of the
        stencil in (dz, dy, dx) lexicographic order; inside a bin, atoms in increasing index (owned atoms,
        then ghosts in creation order). Bin geometry as NBinStandard::setup_bins / NBin::coord2bin."""
        cutneigh = self.cutneighmax()
        binsizeinv = 1.0 / (0.5 * cutneigh)
        nbin, bininv = [], []
        for k in range(3):
            bbox = self.hi[k] - self.lo[k]
            nb = max(1, int(bbox * binsizeinv))
            nbin.append(nb)
            bininv.append(1.0 / (bbox / nb))
        ghosts = self.ghost_list(cutneigh)
        gidx = {g: self.n + k for k, g in enumerate(ghosts)}

        def c2b(p):
            b = []
            for k in range(3):
                if p[k] >= self.hi[k]:
                    b.append(int((p[k] - self.hi[k]) * bininv[k]) + nbin[k])
                elif p[k] >= self.lo[k]:
                    b.append(min(int((p[k] - self.lo[k]) * bininv[k]), nbin[k] - 1))
                else:
                    b.append(int((p[k] - self.lo[k]) * bininv[k]) - 1)
            return b

        out = []
        byi = {}
        for e in entries:
            byi.setdefault(e[0], []).append(e)
        for i in range(self.n):
            bi = c2b(self.x[i])

            def key(e):
                j, sh = e[1], e[2]
                bj = c2b(self.ghost_x(j, sh))
                return ((bj[2] - bi[2], bj[1] - bi[1], bj[0] - bi[0]), j if sh == (0, 0, 0) else gidx[(j, sh)])
            out += sorted(byi.get(i, []), key=key)
        return out

    def cutneighmax(self):
        if self.engine == "liggghts":
            return 2 * max(self.r) * self.cdf + self.skin
        return 2 * max(self.r) + self.skin

    def ghost_list(self, cut):
        """Ghost images in creation order (CommBrick::borders): per periodic dimension x, y, z, first the
        atoms with x <= lo + cutghost become images at +prd, then those with x >= hi - cutghost at -prd;
        candidates are the owned atoms and all ghosts of earlier dimensions, in index order."""
        ghosts = []
        have = [(j, (0, 0, 0)) for j in range(self.n)]
        for dim in range(3):
            if not self.per[dim]:
                continue
            new = []
            for side in (-1, 1):
                for (j, sh) in have:
                    p = self.ghost_x(j, sh)
                    if side == -1 and p[dim] <= self.lo[dim] + cut:
                        s2 = list(sh); s2[dim] += 1; new.append((j, tuple(s2)))
                    if side == 1 and p[dim] >= self.hi[dim] - cut:
                        s2 = list(sh); s2[dim] -= 1; new.append((j, tuple(s2)))
            ghosts += new
            have += new
        return ghosts

    def decide(self):
        trig = 0.25 * self.skin * self.skin
        for i in range(self.n):
            d = [self.x[i][k] - self.xhold[i][k] for k in range(3)]
            if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > trig:
                return True
        return False

    def pbc(self):
        for i in range(self.n):
            for k in range(3):
                if not self.per[k]:
                    continue
                if self.x[i][k] < self.lo[k]:
                    self.x[i][k] += self.prd[k]
                    self.img[i][k] -= 1
                if self.x[i][k] >= self.hi[k]:
                    self.x[i][k] -= self.prd[k]
                    self.x[i][k] = max(self.x[i][k], self.lo[k])
                    self.img[i][k] += 1

    # ---------------------------------------------------------------- forces
    def forces(self, setup):
        self.tally = [0, 0, 0]      # contacts, sliding (Coulomb cap), rolling cap
        for i in range(self.n):
            self.f[i] = [0.0, 0.0, 0.0]
            self.t[i] = [0.0, 0.0, 0.0]
        pair = self.pair_liggghts if self.engine == "liggghts" else self.pair_lammps
        for (i, j, sh) in self.list:
            pair(i, j, sh, not setup)
        if self.table:
            for (i, j, sh) in self.list:
                xj = self.ghost_x(j, sh)
                d = [self.x[i][k] - xj[k] for k in range(3)]
                rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
                if rsq < self.table.cutsq:
                    fp = self.table.fpair(rsq)
                    for k in range(3):
                        self.f[i][k] += d[k] * fp
                    if sh == (0, 0, 0):
                        for k in range(3):
                            self.f[j][k] -= d[k] * fp
        # post_force fixes, in input order: spring (addforce a, b), gravity
        if self.spring:
            a, b = (q - 1 for q in self.spring["ids"])
            K = self.spring["K"]
            fa = [K * (self.x[b][k] - self.x[a][k]) for k in range(3)]
            for k in range(3):
                self.f[a][k] += fa[k]
            for k in range(3):
                self.f[b][k] += -fa[k]
        if self.g and any(self.g):
            for i in range(self.n):
                if self.role[i] == "free":
                    for k in range(3):
                        acc = self.g[k]                # |g| * (+-1), exact for an axis-aligned g
                        self.f[i][k] += self.m[i] * acc
        # then the walls, in input order, on the free atoms
        wall = self.wall_liggghts if self.engine == "liggghts" else self.wall_lammps
        for w in self.walls:
            for i in range(self.n):
                if self.role[i] == "free":
                    wall(i, w, not setup)

    def wall_liggghts(self, i, w, update):
        """fix wall/gran ... primitive type 1 zplane Z0: two-sided, gap |d| - R <= 0, r = R - overlap, en = d/r,
        R_eff = R, m_eff = m; the surface model's wall rotation cr w / r drives epsd2 (docs/engines.md 7.6)."""
        c, a, h = self.coeffs(w["type"], self.type[i]), w["axis"], w["hist"][i]  # primitive type T: pair (T, t_i)
        radi = self.r[i]
        dd = self.x[i][a] - w["pos"]
        gap = (dd if dd > 0 else -dd) - radi
        if not gap <= 0:
            for k in range(6):
                h[k] = 0.0
            return
        self.tally[0] += 1
        deltan = -gap
        r = radi - deltan
        rinv = 1.0 / r
        d = [0.0, 0.0, 0.0]
        d[a] = dd
        en = [d[0] * rinv, d[1] * rinv, d[2] * rinv]
        meff = self.m[i]
        vi, wi, vw = self.v[i], self.w[i], w["vwall"]
        vr = [vi[k] - vw[k] for k in range(3)]
        vn = vr[0] * en[0] + vr[1] * en[1] + vr[2] * en[2]
        vt = [vr[k] - vn * en[k] for k in range(3)]
        cr = radi - 0.5 * deltan
        wr = [cr * wi[k] * rinv for k in range(3)]
        vtr = [vt[0] - (d[2] * wr[1] - d[1] * wr[2]), vt[1] - (d[0] * wr[2] - d[2] * wr[0]),
               vt[2] - (d[1] * wr[0] - d[0] * wr[1])]
        Fn = -(meff * c["gamman"]) * vn + c["kn"] * deltan
        dt, kt = self.dt, c["kt"]
        if update:
            for k in range(3):
                h[k] += vtr[k] * dt
            rsht = h[0] * en[0] + h[1] * en[1] + h[2] * en[2]
            for k in range(3):
                h[k] -= rsht * en[k]
        shrmag = math.sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2])
        Ft = [-(kt * h[0]), -(kt * h[1]), -(kt * h[2])]
        Ft_friction = c["mu"] * abs(Fn)
        if kt * shrmag > Ft_friction:
            self.tally[1] += 1
            if shrmag != 0.0:
                ratio = Ft_friction / (kt * shrmag)
                Ft = [q * ratio for q in Ft]
                if update:
                    h[0], h[1], h[2] = -Ft[0] / kt, -Ft[1] / kt, -Ft[2] / kt
            else:
                Ft = [0.0, 0.0, 0.0]
        else:
            Ft = [Ft[k] - (meff * c["gammat"]) * vtr[k] for k in range(3)]
        tor = [en[1] * Ft[2] - en[2] * Ft[1], en[2] * Ft[0] - en[0] * Ft[2], en[0] * Ft[1] - en[1] * Ft[0]]
        # epsd2 with reff = R and the wall rotation wr (not omega)
        wdot = wr[0] * en[0] + wr[1] * en[1] + wr[2] * en[2]
        wt = [wr[k] - en[k] * wdot for k in range(3)]
        s_ = dt * (kt * radi * radi)
        rt = [h[3] + wt[0] * s_, h[4] + wt[1] * s_, h[5] + wt[2] * s_]
        mag = math.sqrt(rt[0] * rt[0] + rt[1] * rt[1] + rt[2] * rt[2])
        rmax = abs(Fn) * radi * c["mu_r"]
        if mag > rmax:
            self.tally[2] += 1
            rt = [q * (rmax / mag) for q in rt]
        if update:
            h[3], h[4], h[5] = rt
        for k in range(3):
            self.f[i][k] += Fn * en[k] + Ft[k]
            self.t[i][k] += -cr * tor[k] - rt[k]

    def wall_lammps(self, i, w, update):
        """fix wall/gran granular ... zplane lo hi: the nearer plane, dz^2 <= R^2, r = sqrt(dz^2), n = dz/r,
        R_eff = R, m_eff = m, slip velocity and tangential torque with the full radius (docs/engines.md 7.6)."""
        c, a, h = self.c, w["axis"], w["hist"][i]
        radi = self.r[i]
        dd = self.x[i][a] - w["pos"]
        rsq = dd * dd
        if not rsq <= radi * radi:
            for k in range(6):
                h[k] = 0.0
            return
        self.tally[0] += 1
        r = math.sqrt(rsq)
        rinv = 1.0 / r
        n = [0.0, 0.0, 0.0]
        n[a] = dd * rinv
        vi, wi, vw = self.v[i], self.w[i], w["vwall"]
        vr = [vi[k] - vw[k] for k in range(3)]
        vnnr = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2]
        meff = self.m[i]
        delta = radi - r
        pref = c["damp"] * meff
        Fntot = c["kn"] * delta + -pref * vnnr
        vt = [vr[k] - n[k] * vnnr for k in range(3)]
        wr = [radi * wi[k] for k in range(3)]
        vtr = [vt[0] - (n[2] * wr[1] - n[1] * wr[2]), vt[1] - (n[0] * wr[2] - n[2] * wr[0]),
               vt[2] - (n[1] * wr[0] - n[0] * wr[1])]
        Fscrit = c["mu"] * abs(Fntot)
        kt, dampt, dt = c["kt"], c["xgammat"] * pref, self.dt
        if update:
            rsht = h[0] * n[0] + h[1] * n[1] + h[2] * n[2]
            if abs(rsht) * kt > EPSILON_LMP * Fscrit:
                shrmag = math.sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2])
                for k in range(3):
                    h[k] -= rsht * n[k]
                prj = math.sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2])
                sc = shrmag / prj if prj > 0 else 0.0
                for k in range(3):
                    h[k] *= sc
            for k in range(3):
                h[k] += vtr[k] * dt
        fs = [-kt * h[k] - dampt * vtr[k] for k in range(3)]
        fsm = math.sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2])
        if fsm > Fscrit:
            self.tally[1] += 1
            if math.sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) != 0.0:
                for k in range(3):
                    h[k] = -1.0 / kt * (Fscrit * fs[k] / fsm + dampt * vtr[k])
                fs = [q * (Fscrit / fsm) for q in fs]
            else:
                fs = [0.0, 0.0, 0.0]
        rr = wi
        vrl = [radi * (rr[1] * n[2] - rr[2] * n[1]), radi * (rr[2] * n[0] - rr[0] * n[2]),
               radi * (rr[0] * n[1] - rr[1] * n[0])]
        kR, gR = c["kR"], c["gammaR"]
        Frcrit = c["muR"] * abs(Fntot)
        if update:
            rdn = h[3] * n[0] + h[4] * n[1] + h[5] * n[2]
            if abs(rdn) * kR > EPSILON_LMP * Frcrit:
                rmag = math.sqrt(h[3] * h[3] + h[4] * h[4] + h[5] * h[5])
                for k in range(3):
                    h[3 + k] -= rdn * n[k]
                prj = math.sqrt(h[3] * h[3] + h[4] * h[4] + h[5] * h[5])
                sc = rmag / prj if prj > 0 else 0.0
                for k in range(3):
                    h[3 + k] *= sc
            for k in range(3):
                h[3 + k] += vrl[k] * dt
        fr = [-kR * h[3 + k] - gR * vrl[k] for k in range(3)]
        frm = math.sqrt(fr[0] * fr[0] + fr[1] * fr[1] + fr[2] * fr[2])
        if frm > Frcrit:
            self.tally[2] += 1
            if math.sqrt(h[3] * h[3] + h[4] * h[4] + h[5] * h[5]) != 0.0:
                for k in range(3):
                    h[3 + k] = -1.0 / kR * (Frcrit * fr[k] / frm + gR * vrl[k])
                fr = [q * (Frcrit / frm) for q in fr]
            else:
                fr = [0.0, 0.0, 0.0]
        tor = [n[1] * fs[2] - n[2] * fs[1], n[2] * fs[0] - n[0] * fs[2], n[0] * fs[1] - n[1] * fs[0]]
        tr = [radi * (n[1] * fr[2] - n[2] * fr[1]), radi * (n[2] * fr[0] - n[0] * fr[2]),
              radi * (n[0] * fr[1] - n[1] * fr[0])]
        for k in range(3):
            self.f[i][k] += n[k] * Fntot + fs[k]
            self.t[i][k] += -radi * tor[k] + tr[k]

    def pair_liggghts(self, i, j, sh, update):
        c = self.coeffs(self.type[i], self.type[j])
        xi, xj = self.x[i], self.ghost_x(j, sh)
        delx, dely, delz = xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]
        rsq = delx * delx + dely * dely + delz * delz
        radi, radj = self.r[i], self.r[j]
        radsum = radi + radj
        key = (i, j, sh)
        h = self.hist[key]
        if not rsq < radsum * radsum:
            if rsq < (self.cdf * self.cdf) * radsum * radsum:
                for k in range(6):
                    h[k] = 0.0
            return
        self.flag[key] = 1
        self.tally[0] += 1
        r = math.sqrt(rsq)
        rinv = 1.0 / r
        enx, eny, enz = delx * rinv, dely * rinv, delz * rinv
        mi, mj = self.m[i], self.m[j]
        meff = mi * mj / (mi + mj)
        vi, vj, wi, wj = self.v[i], self.v[j], self.w[i], self.w[j]
        # surface model default
        vr1, vr2, vr3 = vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]
        vn = vr1 * enx + vr2 * eny + vr3 * enz
        vt1, vt2, vt3 = vr1 - vn * enx, vr2 - vn * eny, vr3 - vn * enz
        deltan = radsum - r
        cri, crj = radi - 0.5 * deltan, radj - 0.5 * deltan
        wr1 = (cri * wi[0] + crj * wj[0]) * rinv
        wr2 = (cri * wi[1] + crj * wj[1]) * rinv
        wr3 = (cri * wi[2] + crj * wj[2]) * rinv
        vtr1 = vt1 - (delz * wr2 - dely * wr3)
        vtr2 = vt2 - (delx * wr3 - delz * wr1)
        vtr3 = vt3 - (dely * wr1 - delx * wr2)
        # normal hooke/stiffness
        gamman = meff * c["gamman"]
        gammat = meff * c["gammat"]
        Fn = -gamman * vn + c["kn"] * deltan
        Fi = [Fn * enx, Fn * eny, Fn * enz]
        # tangential history
        dt = self.dt
        if update:
            h[0] += vtr1 * dt
            h[1] += vtr2 * dt
            h[2] += vtr3 * dt
            rsht = h[0] * enx + h[1] * eny + h[2] * enz
            h[0] -= rsht * enx
            h[1] -= rsht * eny
            h[2] -= rsht * enz
        kt = c["kt"]
        shrmag = math.sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2])
        Ft1, Ft2, Ft3 = -(kt * h[0]), -(kt * h[1]), -(kt * h[2])
        Ft_shear = kt * shrmag
        Ft_friction = c["mu"] * abs(Fn)
        if Ft_shear > Ft_friction:
            self.tally[1] += 1
            if shrmag != 0.0:
                ratio = Ft_friction / Ft_shear
                Ft1 *= ratio
                Ft2 *= ratio
                Ft3 *= ratio
                if update:
                    h[0], h[1], h[2] = -Ft1 / kt, -Ft2 / kt, -Ft3 / kt
            else:
                Ft1 = Ft2 = Ft3 = 0.0
        else:
            Ft1 -= gammat * vtr1
            Ft2 -= gammat * vtr2
            Ft3 -= gammat * vtr3
        tor1 = eny * Ft3 - enz * Ft2
        tor2 = enz * Ft1 - enx * Ft3
        tor3 = enx * Ft2 - eny * Ft1
        Ti = [-cri * tor1, -cri * tor2, -cri * tor3]
        Tj = [-crj * tor1, -crj * tor2, -crj * tor3]
        Fi = [Fi[0] + Ft1, Fi[1] + Ft2, Fi[2] + Ft3]
        Fj = [-(Fn * enx) + -Ft1, -(Fn * eny) + -Ft2, -(Fn * enz) + -Ft3]
        # rolling epsd2
        reff = radi * radj / (radi + radj)
        w1, w2, w3 = wi[0] - wj[0], wi[1] - wj[1], wi[2] - wj[2]
        wdot = w1 * enx + w2 * eny + w3 * enz
        wt1, wt2, wt3 = w1 - enx * wdot, w2 - eny * wdot, w3 - enz * wdot
        kr = kt * reff * reff
        s_ = dt * kr
        rt = [h[3] + wt1 * s_, h[4] + wt2 * s_, h[5] + wt3 * s_]
        mag = math.sqrt(rt[0] * rt[0] + rt[1] * rt[1] + rt[2] * rt[2])
        rmax = abs(Fn) * reff * c["mu_r"]
        if mag > rmax:
            self.tally[2] += 1
            fac = rmax / mag
            rt = [rt[0] * fac, rt[1] * fac, rt[2] * fac]
        if update:
            h[3], h[4], h[5] = rt
        Ti = [Ti[k] - rt[k] for k in range(3)]
        Tj = [Tj[k] + rt[k] for k in range(3)]
        for k in range(3):
            self.f[i][k] += Fi[k]
            self.t[i][k] += Ti[k]
        if sh == (0, 0, 0):
            for k in range(3):
                self.f[j][k] += Fj[k]
                self.t[j][k] += Tj[k]

    def pair_lammps(self, i, j, sh, update):
        c = self.coeffs(self.type[i], self.type[j])
        xi, xj = self.x[i], self.ghost_x(j, sh)
        delx, dely, delz = xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]
        rsq = delx * delx + dely * dely + delz * delz
        radi, radj = self.r[i], self.r[j]
        radsum = radi + radj
        Reff = radi * radj / radsum
        key = (i, j, sh)
        h = self.hist[key]
        if not rsq < radsum * radsum:
            self.flag[key] = 0
            for k in range(6):
                h[k] = 0.0
            return
        r = math.sqrt(rsq)
        rinv = 1.0 / r
        nx, ny, nz = delx * rinv, dely * rinv, delz * rinv
        vi, vj, wi, wj = self.v[i], self.v[j], self.w[i], self.w[j]
        vr1, vr2, vr3 = vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]
        vnnr = vr1 * nx + vr2 * ny + vr3 * nz
        vn1, vn2, vn3 = nx * vnnr, ny * vnnr, nz * vnnr
        mi, mj = self.m[i], self.m[j]
        meff = mi * mj / (mi + mj)
        delta = radsum - r
        if c.get("normal", "hooke") == "hertz":
            # normal hertz (pair_granular.cpp): Fne = knfac delta with knfac = E, then Fne *= a, a = sqrt(delta Reff)
            Fne = (c["kn"] * delta) * math.sqrt(delta * Reff)
        else:
            Fne = c["kn"] * delta
        pref = c["damp"] * meff
        Fdamp = -pref * vnnr
        Fntot = Fne + Fdamp
        vt1, vt2, vt3 = vr1 - vn1, vr2 - vn2, vr3 - vn3
        wr1 = radi * wi[0] + radj * wj[0]
        wr2 = radi * wi[1] + radj * wj[1]
        wr3 = radi * wi[2] + radj * wj[2]
        vtr1 = vt1 - (nz * wr2 - ny * wr3)
        vtr2 = vt2 - (nx * wr3 - nz * wr1)
        vtr3 = vt3 - (ny * wr1 - nx * wr2)
        self.flag[key] = 1
        self.tally[0] += 1
        Fncrit = abs(Fntot)
        Fscrit = c["mu"] * Fncrit
        kt = c["kt"]
        dampt = c["xgammat"] * pref
        dt = self.dt
        if update:
            rsht = h[0] * nx + h[1] * ny + h[2] * nz
            if abs(rsht) * kt > EPSILON_LMP * Fscrit:
                shrmag = math.sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2])
                h[0] -= rsht * nx
                h[1] -= rsht * ny
                h[2] -= rsht * nz
                prj = math.sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2])
                sc = shrmag / prj if prj > 0 else 0.0
                h[0] *= sc
                h[1] *= sc
                h[2] *= sc
            h[0] += vtr1 * dt
            h[1] += vtr2 * dt
            h[2] += vtr3 * dt
        fs1 = -kt * h[0] - dampt * vtr1
        fs2 = -kt * h[1] - dampt * vtr2
        fs3 = -kt * h[2] - dampt * vtr3
        fs = math.sqrt(fs1 * fs1 + fs2 * fs2 + fs3 * fs3)
        if fs > Fscrit:
            self.tally[1] += 1
            shrmag = math.sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2])
            if shrmag != 0.0:
                h[0] = -1.0 / kt * (Fscrit * fs1 / fs + dampt * vtr1)
                h[1] = -1.0 / kt * (Fscrit * fs2 / fs + dampt * vtr2)
                h[2] = -1.0 / kt * (Fscrit * fs3 / fs + dampt * vtr3)
                fs1 *= Fscrit / fs
                fs2 *= Fscrit / fs
                fs3 *= Fscrit / fs
            else:
                fs1 = fs2 = fs3 = 0.0
        rr1, rr2, rr3 = wi[0] - wj[0], wi[1] - wj[1], wi[2] - wj[2]
        vrl1 = Reff * (rr2 * nz - rr3 * ny)
        vrl2 = Reff * (rr3 * nx - rr1 * nz)
        vrl3 = Reff * (rr1 * ny - rr2 * nx)
        kR, gR = c["kR"], c["gammaR"]
        Frcrit = c["muR"] * Fncrit
        if update:
            rdn = h[3] * nx + h[4] * ny + h[5] * nz
            if abs(rdn) * kR > EPSILON_LMP * Frcrit:
                rmag = math.sqrt(h[3] * h[3] + h[4] * h[4] + h[5] * h[5])
                h[3] -= rdn * nx
                h[4] -= rdn * ny
                h[5] -= rdn * nz
                prj = math.sqrt(h[3] * h[3] + h[4] * h[4] + h[5] * h[5])
                sc = rmag / prj if prj > 0 else 0.0
                h[3] *= sc
                h[4] *= sc
                h[5] *= sc
            h[3] += vrl1 * dt
            h[4] += vrl2 * dt
            h[5] += vrl3 * dt
        fr1 = -kR * h[3] - gR * vrl1
        fr2 = -kR * h[4] - gR * vrl2
        fr3 = -kR * h[5] - gR * vrl3
        fr = math.sqrt(fr1 * fr1 + fr2 * fr2 + fr3 * fr3)
        if fr > Frcrit:
            self.tally[2] += 1
            rmag = math.sqrt(h[3] * h[3] + h[4] * h[4] + h[5] * h[5])
            if rmag != 0.0:
                h[3] = -1.0 / kR * (Frcrit * fr1 / fr + gR * vrl1)
                h[4] = -1.0 / kR * (Frcrit * fr2 / fr + gR * vrl2)
                h[5] = -1.0 / kR * (Frcrit * fr3 / fr + gR * vrl3)
                fr1 *= Frcrit / fr
                fr2 *= Frcrit / fr
                fr3 *= Frcrit / fr
            else:
                fr1 = fr2 = fr3 = 0.0
        fx, fy, fz = nx * Fntot + fs1, ny * Fntot + fs2, nz * Fntot + fs3
        tor1 = ny * fs3 - nz * fs2
        tor2 = nz * fs1 - nx * fs3
        tor3 = nx * fs2 - ny * fs1
        tr1 = Reff * (ny * fr3 - nz * fr2)
        tr2 = Reff * (nz * fr1 - nx * fr3)
        tr3 = Reff * (nx * fr2 - ny * fr1)
        di = radi - 0.5 * delta
        F, T = self.f, self.t
        F[i][0] += fx
        F[i][1] += fy
        F[i][2] += fz
        T[i][0] -= di * tor1
        T[i][1] -= di * tor2
        T[i][2] -= di * tor3
        T[i][0] += tr1
        T[i][1] += tr2
        T[i][2] += tr3
        if sh == (0, 0, 0):
            dj = radj - 0.5 * delta
            F[j][0] -= fx
            F[j][1] -= fy
            F[j][2] -= fz
            T[j][0] -= dj * tor1
            T[j][1] -= dj * tor2
            T[j][2] -= dj * tor3
            T[j][0] -= tr1
            T[j][1] -= tr2
            T[j][2] -= tr3

    # ---------------------------------------------------------------- integration
    def initial(self):
        for i in range(self.n):
            if self.role[i] == "free":
                dtfm = self.dtf / self.m[i]
                for k in range(3):
                    self.v[i][k] += dtfm * self.f[i][k]
                for k in range(3):
                    self.x[i][k] += self.dt * self.v[i][k]
                dtir = self.dtfrot / (self.r[i] * self.r[i] * self.m[i])
                for k in range(3):
                    self.w[i][k] += dtir * self.t[i][k]
            elif self.role[i] == "moving":
                delta = float(self.step) * self.dt
                for k in range(3):
                    self.v[i][k] = self.mv[i][k]
                    self.x[i][k] = self.x0[i][k] + self.mv[i][k] * delta

    def final(self):
        for i in range(self.n):
            if self.role[i] == "free":
                dtfm = self.dtf / self.m[i]
                for k in range(3):
                    self.v[i][k] += dtfm * self.f[i][k]
                dtir = self.dtfrot / (self.r[i] * self.r[i] * self.m[i])
                for k in range(3):
                    self.w[i][k] += dtir * self.t[i][k]

    def frame(self, out):
        for i in range(self.n):
            pos = [self.x[i][k] + self.img[i][k] * self.prd[k] if self.per[k] else self.x[i][k]
                   for k in range(3)]
            out.append(float(i + 1))
            out.extend(pos)
            out.extend(self.v[i])
            out.extend(self.w[i])
            out.extend(self.f[i])
            out.extend(self.t[i])

    def run(self):
        out = array.array("d")
        self.pbc()
        self.build()
        self.forces(setup=True)
        self.frame(out)
        for st in range(1, self.s["nsteps"] + 1):
            self.step = st
            self.initial()
            if self.decide():
                self.pbc()
                self.build()
                self.rebuilds.append(st)
            self.forces(setup=False)
            self.caps.append(self.tally)
            self.final()
            self.frame(out)
        return out


GROUPS = [("x", (1, 2, 3)), ("v", (4, 5, 6)), ("w", (7, 8, 9)), ("f", (10, 11, 12)), ("t", (13, 14, 15))]


def compare(a, b, nat):
    res = {}
    for name, ks in GROUPS:
        dmax, smax, first = 0.0, 0.0, None
        for row in range(len(a) // 16):
            for k in ks:
                d = abs(a[row * 16 + k] - b[row * 16 + k])
                if d > 0 and first is None:
                    first = row // nat
                dmax = max(dmax, d)
                smax = max(smax, abs(b[row * 16 + k]))
        res[name] = (dmax, smax, first)
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene")
    ap.add_argument("--engine")
    ap.add_argument("--order", choices=["bins", "simple"], default="bins")
    ap.add_argument("--dir", default=HERE, help="where the .f64 files are")
    ap.add_argument("--caps", action="store_true",
                    help="also print how often contacts were at the Coulomb cap and at the rolling cap (steps 1..n)")
    a = ap.parse_args()
    bad = 0
    n = 0
    for fn in sorted(os.listdir(HERE)):
        if not fn.endswith(".json") or fn.count(".") != 1:
            continue
        with open(os.path.join(HERE, fn)) as f:
            s = json.load(f)
        if a.scene and s["name"] != a.scene:
            continue
        for e in s["engines"]:
            if a.engine and e != a.engine:
                continue
            path = os.path.join(a.dir, "%s.%s.f64" % (s["name"], e))
            if not os.path.exists(path):
                continue
            ref = load_f64(path)
            sim = Sim(s, e, a.order)
            mine = sim.run()
            nat = len(s["particles"])
            res = compare(mine, ref, nat)
            rel = [d / sc if sc > 0 else (0.0 if d == 0 else math.inf) for d, sc, _ in res.values()]
            # NaN is sticky: max() would skip a NaN that is not first, and a trajectory gone NaN would pass.
            worst = math.nan if any(math.isnan(r) for r in rel) else max(rel)
            bitwise = all(d == 0 for d, _, _ in res.values())
            ok = bitwise if nat == 2 else worst <= 1e-12
            n += 1
            meta = os.path.join(a.dir, "%s.%s.meta.json" % (s["name"], e))
            rb = ""
            if os.path.exists(meta):
                with open(meta) as f:
                    m = json.load(f)
                if "rebuild_steps" in m:
                    # The steps at which LAMMPS rebuilt its lists re-wrap the atoms: a replay that rebuilds at
                    # other steps follows another trajectory of image flags, so a mismatch fails.
                    same = m["rebuild_steps"] == sim.rebuilds
                    rb = " rebuilds %s" % ("match" if same else "DIFFER %s vs %s" % (sim.rebuilds, m["rebuild_steps"]))
                    if not same:
                        ok = False
            bad += 0 if ok else 1
            print("%-13s %-8s %s  worst rel %.2e%s" % (s["name"], e, "bitwise" if (bitwise and ok) else
                                                      ("ok     " if ok else "FAIL   "), worst, rb))
            if a.caps:
                tot = [sum(c[k] for c in sim.caps) for k in range(3)]
                steps = [sum(1 for c in sim.caps if c[k]) for k in range(3)]
                print("      caps: %d contact-steps, %d at the Coulomb cap, %d at the rolling cap; steps with a "
                      "contact %d, with one sliding %d, with one rolling at the cap %d (of %d)" %
                      (tot[0], tot[1], tot[2], steps[0], steps[1], steps[2], len(sim.caps)))
            for name, (d, sc, first) in res.items():
                if d:
                    print("      %s: max|diff| %.3e (rel %.2e), first differing frame %s" %
                          (name, d, d / sc, first))
    print("%d passed, %d failed" % (n - bad, bad))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
