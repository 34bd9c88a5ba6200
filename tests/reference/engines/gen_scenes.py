#!/usr/bin/python3
"""Write the engine-oracle scene files <scene>.json (the single source of truth for the reference runs).

usage: /usr/bin/python3 gen_scenes.py [--out DIR]     (default: the directory of this script)

Deterministic: the random parts (cluster jitter, velocities, spins) come from random.Random(seed) with the
seed recorded in each scene's "generator" block. Floats are written with repr() (shortest round-trip form),
so every number parses back to the same IEEE double in Python, strtod/atof and nlohmann::json.
Standard library only (CI has no numpy).
"""
import argparse
import json
import math
import os
import random

PI = 3.14159265358979323846       # MY_PI in both engines (math_const.h)
RHO = 6.0 / math.pi               # density giving m = 1 for D = 1 (up to rounding, see engine_mass)
SCHEMA = "gelmech-engine-scene/1"

# contact law shared by the equal-sphere validation scenes (the LIGGGHTS validate_*.in parameters)
LIG = {"kn": 1.0, "kt": 1.0, "gamman": 0.5, "gammat": 0.5, "mu": 0.5, "mu_r": 0.5,
       "contact_distance_factor": 1.05}
# LAMMPS pair granular equivalent: damp = gamman (damping mass_velocity), xgammat = gammat/gamman,
# rolling sds kR = kt, muR = mu_r (both give k_r = k_t R_eff^2 and cap mu_r R_eff |F_n|), no table.
LMP = {"kn": 1.0, "damp": 0.5, "kt": 1.0, "xgammat": 1.0, "mu": 0.5,
       "kR": 1.0, "gammaR": 0.0, "muR": 0.5, "F0": 0.0}

# The "distinct" scenes: every coefficient differs from every other one (and from 1), so that swapping two of them
# in a law (gamma_t for gamma_n, mu for mu_r, k_n for k_t, ...) changes the trajectory. The equal-sphere scenes
# above set k_n = k_t, gamma_n = gamma_t, mu = mu_r, D = 1, m ~ 1 and no rolling damping, which hides such swaps.
# LIGGGHTS' epsd2 has no rolling stiffness or damping of its own (k_r = k_t R_eff^2, docs/engines.md 4.23).
LIG_DISTINCT = {"kn": 1.3, "kt": 0.55, "gamman": 0.37, "gammat": 0.23, "mu": 0.31, "mu_r": 0.17,
                "contact_distance_factor": 1.05}
# LAMMPS: gamma_t = xgammat*damp = 0.2294; rolling sds with its own stiffness kR and damping gammaR.
LMP_DISTINCT = {"kn": 1.3, "damp": 0.37, "kt": 0.55, "xgammat": 0.62, "mu": 0.31,
                "kR": 0.83, "gammaR": 0.071, "muR": 0.17, "F0": 0.0}
# two particle sizes and densities (m = 1.538 and 0.617, neither 1; R_eff = 0.24, m_eff = 0.440 for a mixed pair)
D_BIG, RHO_BIG = 1.2, 1.7
D_SMALL, RHO_SMALL = 0.8, 2.3


def engine_mass(diameter, density):
    """Mass exactly as both engines compute it from read_data's diameter and density (see docs/engines.md):
    LIGGGHTS AtomVecSphere::data_atom:   ((((4*PI/3)*r)*r)*r)*rho,  r = 0.5*d
    LAMMPS   AtomVecSphere::data_atom_post: rho * ((((4*PI/3)*r)*r)*r)
    Both are evaluated here; they agree for every particle we use (checked), and the engines' own value
    is checked again against a dump by make_reference.py."""
    r = 0.5 * diameter
    c = 4.0 * PI / 3.0
    m_lig = c * r * r * r * density
    m_lmp = density * (c * r * r * r)
    assert m_lig == m_lmp, (diameter, density, m_lig, m_lmp)
    return m_lig


def particle(pid, x, v=(0.0, 0.0, 0.0), w=(0.0, 0.0, 0.0), role="free", move=None, d=1.0, rho=RHO):
    p = {"id": pid, "diameter": d, "density": rho, "mass": engine_mass(d, rho),
         "x": [float(c) for c in x], "v": [float(c) for c in v], "omega": [float(c) for c in w], "role": role}
    if role == "moving":
        p["move_velocity"] = [float(c) for c in move]
        p["v"] = [float(c) for c in move]   # consistent at step 0 (fix move sets v only from step 1 on)
    return p


def base(name, desc, nsteps, box_lo, box_hi, periodic, engines, particles, lig=None, lmp=None,
         gravity=None, spring=None, dt=0.02, skin=0.25, seed=None, extra=None):
    s = {
        "schema": SCHEMA,
        "name": name,
        "description": desc,
        "units": "lj",
        "dt": dt,
        "nsteps": nsteps,
        "skin": skin,
        "box": {"lo": [float(c) for c in box_lo], "hi": [float(c) for c in box_hi], "periodic": periodic},
        "engines": engines,
        "contact": {},
        "external": {"gravity": gravity, "pair_spring": spring},
        "output": {
            "every": 1,
            "columns": ["id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz",
                        "fx", "fy", "fz", "tx", "ty", "tz"],
            "unwrapped": any(periodic),
            "frames": nsteps + 1,
            "atoms": len(particles),
        },
        "generator": {"script": "gen_scenes.py", "seed": seed},
        "particles": particles,
    }
    if "liggghts" in engines:
        s["contact"]["liggghts"] = dict(lig or LIG)
    if "lammps" in engines:
        s["contact"]["lammps"] = dict(lmp or LMP)
    if extra:
        s.update(extra)
    return s


def two_body_box():
    return [-10.0, -10.0, -10.0], [10.0, 10.0, 10.0], [False, False, False]


def spring_K():
    return {"K": 0.02 / 0.98, "ids": [1, 2],
            "note": "F_1 = K (x_2 - x_1), F_2 = -F_1; K = 0.02/0.98 balances k_n delta at delta = 0.02"}


def scenes():
    out = []
    lo, hi, per = two_body_box()
    both = ["liggghts", "lammps"]

    out.append(base("headon", "head-on collision: gap 0.2, closing speed 0.2, contact for ~2.3 time units "
                    "(LIGGGHTS validate_a)", 400, lo, hi, per, both,
                    [particle(1, (-0.6, 0.0, 0.0), v=(0.1, 0.0, 0.0)),
                     particle(2, (0.6, 0.0, 0.0), v=(-0.1, 0.0, 0.0))]))

    out.append(base("oblique_spin", "oblique collision, impact parameter 0.5, sphere 1 spins "
                    "(wx = 0.1, wz = 0.2): friction and rolling in a transient contact (validate_a2)",
                    400, lo, hi, per, both,
                    [particle(1, (-0.6, -0.25, 0.0), v=(0.1, 0.0, 0.0), w=(0.1, 0.0, 0.2)),
                     particle(2, (0.6, 0.25, 0.0), v=(-0.1, 0.0, 0.0))]))

    out.append(base("sliding", "pair in contact (overlap 0.02) held by the central spring F_1 = K (x_2 - x_1); "
                    "relative tangential velocity 0.3 along y: the contact slides at the Coulomb cap for ~38 steps, "
                    "then the orbiting pair flies apart (the spring is too weak for the centripetal force) and "
                    "the spring brings it back into a second contact near step 700 (validate_b)", 1500, lo, hi, per, both,
                    [particle(1, (-0.49, 0.0, 0.0), v=(0.0, -0.15, 0.0)),
                     particle(2, (0.49, 0.0, 0.0), v=(0.0, 0.15, 0.0))], spring=spring_K()))

    out.append(base("rolling_cap", "pair in contact (overlap 0.02) held by the central spring; counter-rotation "
                    "about z (w1z = +0.1, w2z = -0.1, pure rolling) plus twist w1x = 0.05: rolling spring "
                    "reaches its cap (validate_c)", 1500, lo, hi, per, both,
                    [particle(1, (-0.49, 0.0, 0.0), w=(0.05, 0.0, 0.1)),
                     particle(2, (0.49, 0.0, 0.0), w=(0.0, 0.0, -0.1))], spring=spring_K()))

    # 5. wall_layer: two free spheres under gravity on a 4x4 square layer of frozen wall spheres (spacing 1)
    walls = []
    pid = 3
    for iy in range(4):
        for ix in range(4):
            walls.append(particle(pid, (-1.5 + ix, -1.5 + iy, 0.0), role="frozen"))
            pid += 1
    free = [particle(1, (-1.0, -1.0, 0.74), v=(0.3, 0.1, 0.0), w=(0.0, 0.0, 0.2)),
            particle(2, (1.0, 0.0, 0.74), v=(-0.25, 0.15, 0.0), w=(0.3, -0.1, 0.0))]
    out.append(base("wall_layer", "two free spheres under gravity (g = 0.1, -z) dropped just above two "
                    "hollows of a 4x4 square layer of frozen wall spheres (spacing 1.0, z = 0), launched along the "
                    "layer (|v| ~ 0.3) with spin: they slide and roll in contact with the layer (sphere 1 crosses into the "
                    "next hollow)",
                    400, [-4.0, -4.0, -2.0], [4.0, 4.0, 4.0], [False, False, False], both, free + walls,
                    gravity=[0.0, 0.0, -0.1]))

    # 6. cluster: 50 free particles in a periodic 3x3 column between a frozen bottom layer and a top layer
    #    moving down at V0; jittered lattice with small overlaps (also across the periodic boundary)
    seed = 20261213
    rng = random.Random(seed)
    L = 3.0
    V0 = 0.02
    jit = 0.04
    nlayer = 6
    dz = 0.97
    z1 = 0.70
    sites = []
    for k in range(nlayer):
        for iy in range(3):
            for ix in range(3):
                sites.append((-1.5 + ix, -1.5 + iy, z1 + dz * k))
    drop = set(rng.sample(range(len(sites)), len(sites) - 50))

    def wrap(c):  # into [-L/2, L/2): exact for |c| < L (Sterbenz)
        if c < -0.5 * L:
            c += L
        elif c >= 0.5 * L:
            c -= L
        return c

    free = []
    pid = 1
    for n, (sx, sy, sz) in enumerate(sites):
        if n in drop:
            continue
        x = wrap(sx + rng.uniform(-jit, jit))
        y = wrap(sy + rng.uniform(-jit, jit))
        z = sz + rng.uniform(-jit, jit)
        v = tuple(rng.uniform(-0.05, 0.05) for _ in range(3))
        w = tuple(rng.uniform(-0.1, 0.1) for _ in range(3))
        free.append(particle(pid, (x, y, z), v=v, w=w))
        pid += 1
    bottom, top = [], []
    ztop = z1 + dz * (nlayer - 1) + 0.70
    for iy in range(3):
        for ix in range(3):
            bottom.append(particle(pid, (-1.0 + ix, -1.0 + iy, 0.0), role="frozen"))
            pid += 1
    for iy in range(3):
        for ix in range(3):
            top.append(particle(pid, (-1.0 + ix, -1.0 + iy, ztop), role="moving", move=(0.0, 0.0, -V0)))
            pid += 1
    cl_particles = free + bottom + top
    desc = ("50 free spheres (jittered simple-cubic lattice, spacing 1.0 in x,y and 0.97 in z, jitter +-0.04, "
            "overlaps up to ~0.1 including across the periodic x/y boundary) in a periodic 3x3 column; "
            "bottom: 3x3 frozen wall layer at z = 0, top: 3x3 wall layer moving down at V0 = 0.02 "
            "(fix move linear); random velocities (+-0.05) and spins (+-0.1), gravity 0.01 (-z)")
    box_lo, box_hi = [-0.5 * L, -0.5 * L, -1.0], [0.5 * L, 0.5 * L, 9.0]
    out.append(base("cluster", desc, 400, box_lo, box_hi, [True, True, False], both, cl_particles,
                    gravity=[0.0, 0.0, -0.01], seed=seed))

    lmp_f0 = dict(LMP)
    lmp_f0.update({"kR": 4.0, "muR": 1.0, "F0": 0.005,
                   "table": {"keyword": "RSQ", "N": 2001, "rlo": 0.5, "rhi": 1.0, "cutoff": 1.0,
                             "tablength": 2001, "style": "linear"}})
    out.append(base("cluster_F0", desc + "; LAMMPS only: constant attraction F0 = 0.005 while overlapping "
                    "(pair_style hybrid/overlay granular table) and the seed's rolling law (sds kR = 4 k_t, "
                    "muR = 2 mu_r = 1.0)", 400, box_lo, box_hi, [True, True, False], ["lammps"],
                    cl_particles, lmp=lmp_f0, gravity=[0.0, 0.0, -0.01], seed=seed))

    lmp_p = dict(lmp_f0)
    lmp_p["damp"] = 0.75          # the seed's gamma_n, so that the pair settles within the run
    out.append(base("pair_F0", "two spheres overlapping by 0.001, at rest, counter-rotating about z "
                    "(w1z = +0.05, w2z = -0.05: rolling without slip, zero total angular momentum), with the "
                    "constant attraction F0 = 0.005 (table), gamma_n = 0.75 and the seed's rolling law: pulled "
                    "in, they settle at delta = F0/k_n = 0.005 (the undamped rolling spring keeps the spins "
                    "oscillating)", 2000, lo, hi, per, ["lammps"],
                    [particle(1, (-0.4995, 0.0, 0.0), w=(0.0, 0.0, 0.05)),
                     particle(2, (0.4995, 0.0, 0.0), w=(0.0, 0.0, -0.05))], lmp=lmp_p))
    out += distinct_scenes()
    out += wall_scenes()
    out.append(stale_history_scene())
    # the 68-atom cluster in LIGGGHTS with contact_distance_factor 1.0: stale histories through rebuilds, wraps
    cl = json.loads(json.dumps(next(s for s in out if s["name"] == "cluster")))
    cl["name"] = "cluster_cdf1"
    cl["description"] = ("cluster in LIGGGHTS with contact_distance_factor 1.0 (its default): separated pairs keep "
                         "their stale history through steps and lose it at a rebuild that finds them apart")
    cl["engines"] = ["liggghts"]
    cl["contact"] = {"liggghts": dict(LIG, contact_distance_factor=1.0)}
    out.append(cl)
    out.append(wall_pairs_scene())
    out += hertz_scenes(out)
    out += types_scenes(out)
    return out


def sym(d11, d12, d22):
    return [[d11, d12], [d12, d22]]


# Two materials: every coefficient of every type pair distinct (type pair (1, 1) has the *_DISTINCT values), so
# that a law reading the coefficients of the wrong pair, or of (a, b) for (b, a) in a mixed pair's partner, fails.
LIG_TYPES = {"kn": sym(1.3, 1.05, 0.85), "kt": sym(0.55, 0.47, 0.41), "gamman": sym(0.37, 0.31, 0.27),
             "gammat": sym(0.23, 0.19, 0.16), "mu": sym(0.31, 0.43, 0.52), "mu_r": sym(0.17, 0.13, 0.09),
             "contact_distance_factor": 1.05}
LMP_TYPES = {"kn": sym(1.3, 1.05, 0.85), "damp": sym(0.37, 0.31, 0.27), "kt": sym(0.55, 0.47, 0.41),
             "xgammat": sym(0.62, 0.57, 0.51), "mu": sym(0.31, 0.43, 0.52), "kR": sym(0.83, 0.71, 0.64),
             "gammaR": sym(0.071, 0.058, 0.049), "muR": sym(0.17, 0.13, 0.09), "F0": 0.0}


def types_scenes(scenes):
    """Atom types: the two-size scenes with two materials, each particle's type drawn independently of its size
    (a seeded coin), wall particles included; both engines read per-type-pair coefficients (LIGGGHTS
    `peratomtypepair 2`, LAMMPS one `pair_coeff a b` per pair). plane_walls_types (LIGGGHTS only: LAMMPS' fix
    wall/gran has one set of coefficients): the plane walls are of material 2 (`primitive type 2`)."""
    out = []
    seed = 20271225
    rng = random.Random(seed)
    for name, engines in (("cluster_distinct", ["liggghts", "lammps"]), ("plane_walls", ["liggghts"])):
        s = json.loads(json.dumps(next(q for q in scenes if q["name"] == name)))
        s["name"] = name.replace("_distinct", "") + "_types"
        s["engines"] = engines
        s["types"] = 2
        for p in s["particles"]:
            p["type"] = rng.choice((1, 2))
        s["contact"] = {"liggghts": dict(LIG_TYPES)}
        if "lammps" in engines:
            s["contact"]["lammps"] = dict(LMP_TYPES)
        n2 = sum(p["type"] == 2 for p in s["particles"])
        s["description"] = (s["description"] + "; two materials (types drawn at random, independent of size: %d of "
                            "type 1, %d of type 2), every coefficient of every type pair distinct"
                            % (len(s["particles"]) - n2, n2))
        if s.get("walls"):
            for w in s["walls"]:
                w["type"] = 2
            s["description"] = (s["description"].replace(" (the walls use the particles' own)", "") +
                                "; the plane walls are of material 2 (LIGGGHTS primitive type 2)")
        s["generator"] = dict(s["generator"], types_seed=seed)
        out.append(s)
    return out


def hertz_scenes(scenes):
    """The two-size scenes with LAMMPS' Hertz normal force (pair granular hertz kn damp, mass_velocity damping):
    F = kn sqrt(R_eff delta) delta, kn = 2.9 (a distinct value; the stiffness at delta = 0.05, R_eff = 0.24 is
    0.24 k_n-units, near the Hookean scenes' 1.3)."""
    out = []
    for name in ("oblique_distinct", "cluster_distinct"):
        s = json.loads(json.dumps(next(q for q in scenes if q["name"] == name)))
        s["name"] = name.replace("_distinct", "_hertz")
        s["description"] = s["description"] + "; LAMMPS only, Hertz normal force (hertz kn = 2.9 damp 0.37)"
        s["engines"] = ["lammps"]
        s["contact"] = {"lammps": dict(LMP_DISTINCT, normal="hertz", kn=2.9)}
        out.append(s)
    return out


def wall_pairs_scene():
    """Overlapping wall particles: a frozen 3x3 layer of big spheres (spacing 1.1 < D = 1.2: neighbours overlap by
    0.1) and two small prescribed spheres ploughing through the gaps above it (overlapping the frozen ones, sliding
    past them at 0.05), two free small spheres falling onto the layer. The engines compute the wall-wall pairs
    (frozen-frozen at rest, prescribed-frozen sliding: history, caps) and dump their forces; every coefficient
    distinct."""
    both = ["liggghts", "lammps"]
    big = dict(d=D_BIG, rho=RHO_BIG)
    small = dict(d=D_SMALL, rho=RHO_SMALL)
    ps = []
    pid = 1
    ps.append(particle(pid, (0.05, 0.5, 1.05), v=(0.02, -0.01, -0.03), w=(0.1, 0.2, -0.1), **small))
    pid += 1
    ps.append(particle(pid, (-0.6, -0.6, 1.15), v=(-0.01, 0.03, 0.0), w=(-0.2, 0.0, 0.3), **small))
    pid += 1
    for iy in range(3):
        for ix in range(3):
            ps.append(particle(pid, (-1.1 + 1.1 * ix, -1.1 + 1.1 * iy, 0.0), role="frozen", **big))
            pid += 1
    ps.append(particle(pid, (-1.6, -0.55, 0.7), role="moving", move=(0.05, 0.0, 0.0), **small))
    pid += 1
    ps.append(particle(pid, (1.0, 0.55, 0.72), role="moving", move=(-0.04, 0.01, 0.0), **small))
    desc = ("frozen 3x3 layer of big spheres (D = 1.2, rho = 1.7) at spacing 1.1 (neighbours overlap by 0.1), two small "
            "prescribed spheres (D = 0.8, rho = 2.3) sliding through the gaps above it at 0.05 and 0.041 (overlapping "
            "the frozen ones: wall-wall contacts with history and caps), two free small spheres falling onto the layer, "
            "gravity 0.05; the engines compute and dump the forces between wall particles; every coefficient distinct")
    return base("wall_pairs", desc, 400, [-4.0, -4.0, -2.0], [4.0, 4.0, 4.0], [False, False, False], both, ps,
                gravity=[0.0, 0.0, -0.05], lig=LIG_DISTINCT, lmp=LMP_DISTINCT)


def distinct_scenes():
    """Scenes in which every contact coefficient is distinct, with two radii and masses != 1 (and rolling damping
    in LAMMPS): they fail when a law swaps two coefficients or mixes up R_i, R_j, R_eff, m_eff."""
    out = []
    both = ["liggghts", "lammps"]
    lo, hi, per = two_body_box()
    big = dict(d=D_BIG, rho=RHO_BIG)
    small = dict(d=D_SMALL, rho=RHO_SMALL)
    contacts = dict(lig=LIG_DISTINCT, lmp=LMP_DISTINCT)

    # oblique collision of a big and a small sphere, both spinning, held by the central spring so that they collide
    # again after each contact (3 contacts in 600 steps; each slides and rolls at the cap near its start and end,
    # where mu |F_n| and mu_r R_eff |F_n| are small, and sticks in between: replay.py --caps counts the steps).
    spring = {"K": 0.08, "ids": [1, 2],
              "note": "F_1 = K (x_2 - x_1), F_2 = -F_1: brings the pair back after each contact"}
    out.append(base("oblique_distinct", "oblique collision of a big (D = 1.2, rho = 1.7) and a small (D = 0.8, "
                    "rho = 2.3) sphere, impact parameter 0.35, closing speed 0.25, both spinning about all three "
                    "axes; a central spring (K = 0.08) brings them back into contact (3 contacts); every contact "
                    "coefficient distinct (LAMMPS: rolling damping gammaR)", 600, lo, hi, per, both,
                    [particle(1, (-0.65, -0.2, 0.05), v=(0.15, 0.02, 0.0), w=(0.12, -0.08, 0.35), **big),
                     particle(2, (0.5, 0.15, -0.05), v=(-0.1, 0.0, 0.01), w=(-0.3, 0.2, -0.15), **small)],
                    spring=spring, **contacts))

    # a small cluster of both sizes in a periodic x/y column: frozen bottom layer, moving top layer, gravity
    seed = 20270114
    rng = random.Random(seed)
    a = 1.22                       # lattice spacing in x, y (big walls do not touch: 1.22 > D_BIG)
    L = 3 * a                      # periodic box length 3.66 > cutghost = 2*0.6*1.05 + 0.25 = 1.51
    nfree = 18
    sizes = [big] * (nfree // 2) + [small] * (nfree - nfree // 2)
    rng.shuffle(sizes)
    jit = 0.04
    z1, dz = 1.15, 1.1

    def wrap(c):  # into [-L/2, L/2): exact for |c| < L (Sterbenz)
        if c < -0.5 * L:
            c += L
        elif c >= 0.5 * L:
            c -= L
        return c

    free = []
    pid = 1
    for k in range(2):
        for iy in range(3):
            for ix in range(3):
                x = wrap(-a + a * ix + rng.uniform(-jit, jit))
                y = wrap(-a + a * iy + rng.uniform(-jit, jit))
                z = z1 + dz * k + rng.uniform(-jit, jit)
                v = tuple(rng.uniform(-0.08, 0.08) for _ in range(3))
                w = tuple(rng.uniform(-0.3, 0.3) for _ in range(3))
                free.append(particle(pid, (x, y, z), v=v, w=w, **sizes[pid - 1]))
                pid += 1
    bottom, top = [], []
    for iy in range(3):
        for ix in range(3):
            bottom.append(particle(pid, (-a + a * ix, -a + a * iy, 0.0), role="frozen", **big))
            pid += 1
    V0 = 0.02
    ztop = z1 + dz + 1.15
    for iy in range(2):
        for ix in range(2):
            top.append(particle(pid, (-0.25 * L + 0.5 * L * ix, -0.25 * L + 0.5 * L * iy, ztop), role="moving",
                                move=(0.0, 0.0, -V0), **big))
            pid += 1
    desc = ("18 free spheres, 9 big (D = 1.2, rho = 1.7) and 9 small (D = 0.8, rho = 2.3) in random order on two "
            "jittered 3x3 layers (spacing 1.22 in x, y, 1.1 in z, jitter +-0.04) in a periodic 3.66 x 3.66 column; "
            "bottom: 3x3 frozen big spheres at z = 0, top: 2x2 big spheres moving down at V0 = 0.02; random "
            "velocities (+-0.08) and spins (+-0.3), gravity 0.05 (-z); every contact coefficient distinct")
    out.append(base("cluster_distinct", desc, 400, [-0.5 * L, -0.5 * L, -1.0], [0.5 * L, 0.5 * L, 6.0],
                    [True, True, False], both, free + bottom + top, gravity=[0.0, 0.0, -0.05], seed=seed,
                    **contacts))
    return out


def wall_scenes():
    """Spheres against plane walls (LIGGGHTS fix wall/gran primitive zplane, LAMMPS fix wall/gran zplane): a
    floor whose surface moves along x (`shear`) and a resting ceiling; two sizes, every coefficient distinct."""
    both = ["liggghts", "lammps"]
    big = dict(d=D_BIG, rho=RHO_BIG)
    small = dict(d=D_SMALL, rho=RHO_SMALL)
    free = [
        # big, 0.02 above the floor, launched along x with spin about all axes: slides, then rolls
        particle(1, (-2.0, 0.0, 0.62), v=(0.12, 0.03, -0.05), w=(0.2, -0.1, 0.3), **big),
        # small pair near the floor closing on each other: wall and pair contacts at once
        particle(2, (0.0, 0.0, 0.45), v=(-0.05, 0.08, -0.02), w=(-0.3, 0.1, 0.2), **small),
        particle(3, (-0.83, 0.05, 0.43), v=(0.06, -0.02, -0.03), w=(0.1, 0.25, -0.15), **small),
        # big, rising into the ceiling (z = 3, contact from z = 2.4) against gravity, spinning
        particle(4, (2.4, 1.2, 2.25), v=(-0.04, 0.02, 0.2), w=(0.1, 0.3, -0.2), **big),
        # small, dropped from 0.3 above the floor: impact, rebound, then rest and roll
        particle(5, (1.6, -1.2, 0.7), v=(0.0, 0.05, 0.0), w=(0.0, 0.0, 0.4), **small),
    ]
    walls = [{"axis": "z", "position": 0.0, "side": 1, "shear": [0.05, 0.0, 0.0]},
             {"axis": "z", "position": 3.0, "side": -1, "shear": None}]
    desc = ("5 free spheres (2 big: D = 1.2, rho = 1.7; 3 small: D = 0.8, rho = 2.3) between a plane floor at z = 0 "
            "whose surface moves along x at 0.05 and a resting plane ceiling at z = 3, gravity 0.05 (-z): sliding "
            "and rolling on the moving floor (the wall's rolling history), a small pair touching each other and the "
            "floor, a big sphere rising into the ceiling, a small one dropped onto the floor; every contact "
            "coefficient distinct (the walls use the particles' own)")
    return [base("plane_walls", desc, 600, [-4.0, -4.0, -1.0], [4.0, 4.0, 4.0], [False, False, False], both, free,
                 gravity=[0.0, 0.0, -0.05], lig=LIG_DISTINCT, lmp=LMP_DISTINCT, extra={"walls": walls})]


def stale_history_scene():
    """LIGGGHTS with its default contact_distance_factor 1.0 (no "close" band): a big and a small sphere held
    together by a central spring rattle in and out of contact while they slide and roll; each time they separate
    the pair keeps its (stale) tangential and rolling history, and the next contact resumes it unless a neighbour
    rebuild found them apart in between (docs/engines.md 3.7, 4.31). Every coefficient distinct."""
    lo, hi, per = two_body_box()
    big = dict(d=D_BIG, rho=RHO_BIG)
    small = dict(d=D_SMALL, rho=RHO_SMALL)
    spring = {"K": 0.02, "ids": [1, 2],
              "note": "F_1 = K (x_2 - x_1), F_2 = -F_1: pulls the pair back after each separation"}
    return base("rattle_cdf1", "a big (D = 1.2, rho = 1.7) and a small (D = 0.8, rho = 2.3) sphere overlapping by "
                "0.01, separating at 0.07 with a tangential velocity and spins about all axes, held by a central "
                "spring (K = 0.02): they bounce in and out of contact (damped) while sliding and rolling; LIGGGHTS "
                "with contact_distance_factor 1.0 keeps each separated pair's history and resumes it at the next "
                "contact", 1000, lo, hi, per, ["liggghts"],
                [particle(1, (-0.5, 0.0, 0.0), v=(-0.03, 0.02, 0.0), w=(0.1, -0.2, 0.15), **big),
                 particle(2, (0.49, 0.0, 0.0), v=(0.04, -0.03, 0.01), w=(-0.2, 0.1, 0.3), **small)],
                spring=spring, lig=dict(LIG_DISTINCT, contact_distance_factor=1.0))


def dumps(s):
    """JSON text: one key per line at the top level, small objects inline, one particle per line."""
    out = ["{"]
    keys = list(s.keys())
    for n, k in enumerate(keys):
        sep = "," if n + 1 < len(keys) else ""
        if k == "particles":
            out.append(' "particles": [')
            for m, p in enumerate(s[k]):
                out.append("  " + json.dumps(p) + ("," if m + 1 < len(s[k]) else ""))
            out.append(" ]" + sep)
        elif isinstance(s[k], dict) and k == "contact":
            out.append(' "contact": {')
            ck = list(s[k].keys())
            for m, e in enumerate(ck):
                out.append("  %s: %s%s" % (json.dumps(e), json.dumps(s[k][e]), "," if m + 1 < len(ck) else ""))
            out.append(" }" + sep)
        else:
            out.append(" %s: %s%s" % (json.dumps(k), json.dumps(s[k]), sep))
    out.append("}")
    text = "\n".join(out) + "\n"
    assert json.loads(text) == s
    return text


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    a = ap.parse_args()
    for s in scenes():
        path = os.path.join(a.out, s["name"] + ".json")
        with open(path, "w") as f:
            f.write(dumps(s))
        print("wrote", path, len(s["particles"]), "particles")


if __name__ == "__main__":
    main()
