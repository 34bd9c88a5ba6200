#!/usr/bin/python3
"""Run the reference engines (LIGGGHTS 3.8.0, LAMMPS 29Sep2021 update 2) on a scene JSON and store the result.

usage:
  make_reference.py --scene S --engine E --out DIR [--keep-dumps DIR] [--repeat N]
  make_reference.py --all [--out DIR] [--repeat N]         regenerate everything that is committed
  make_reference.py --verify [--scene S] [--engine E]      rerun into a temp dir, compare with the committed files

  S = scene name (<S>.json next to this script) or a path to a scene JSON; E = liggghts | lammps.
  --repeat N  run each engine N times and require bitwise identical outputs (determinism check).

The scene JSON is the single source of truth: this script writes the engine's data file and input script from
it (also kept in inputs/ for reading), runs the engine in a temporary directory (1 MPI rank, no mpirun), and
converts the text dumps (%.17g, so exact) into raw little-endian float64 files (layout: README.md).
Exit codes: 0 ok, 1 failure / mismatch, 77 a needed engine binary is missing (ctest SKIP_RETURN_CODE).
Standard library only; run with /usr/bin/python3.
"""
import argparse
import array
import hashlib
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
BINARIES = {"liggghts": "liggghts", "lammps": "lmp"}
SKIP = 77
COLS = ["id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz", "tx", "ty", "tz"]
PAIR_COLS = ["step", "id_i", "id_j", "periodic", "fx", "fy", "fz", "tx_over_r", "ty_over_r", "tz_over_r",
             "shear_x", "shear_y", "shear_z", "rtorque_x", "rtorque_y", "rtorque_z", "delta"]


def fnum(x):
    """Exact decimal form of a double for the engines' parsers (atof/strtod round correctly)."""
    x = float(x)
    if x == 0.0:
        return "0.0" if math.copysign(1.0, x) > 0 else "-0.0"
    return repr(x)


def load_scene(spec):
    path = spec if spec.endswith(".json") else os.path.join(HERE, spec + ".json")
    with open(path) as f:
        s = json.load(f)
    if s.get("schema") != "gelmech-engine-scene/1":
        raise SystemExit("%s: unknown schema %r" % (path, s.get("schema")))
    ids = [p["id"] for p in s["particles"]]
    if ids != sorted(ids) or len(set(ids)) != len(ids) or ids[0] != 1 or ids[-1] != len(ids):
        raise SystemExit("%s: particle ids must be 1..N in order" % path)
    check_types(s, path)
    return s


def ntypes(s):
    return int(s.get("types", 1))


def check_types(s, path):
    """Atom types: `types` N (default 1), each particle's `type` in 1..N (default 1), each contact coefficient a
    number (every type pair) or an N x N symmetric matrix; a LAMMPS plane wall has one set (no matrices)."""
    n = ntypes(s)
    if n < 1:
        raise SystemExit("%s: types must be >= 1" % path)
    for p in s["particles"]:
        if not 1 <= int(p.get("type", 1)) <= n:
            raise SystemExit("%s: particle %d has type %r outside 1..%d" % (path, p["id"], p.get("type"), n))
    for engine, c in s["contact"].items():
        for k, v in c.items():
            if not isinstance(v, list):
                continue
            if len(v) != n or any(len(row) != n for row in v) or any(v[a][b] != v[b][a] for a in range(n)
                                                                      for b in range(n)):
                raise SystemExit("%s: contact.%s.%s must be a number or a symmetric %d x %d matrix" % (path, engine, k, n, n))
            if engine == "lammps" and k == "F0":
                raise SystemExit("%s: contact.lammps.F0 must be one number (one attraction table for all types)" % path)
        if engine == "lammps" and s.get("walls") and any(isinstance(v, list) for v in c.values()):
            raise SystemExit("%s: LAMMPS' fix wall/gran has one set of coefficients: no matrices with plane walls" % path)
    for w in s.get("walls") or []:
        if not 1 <= int(w.get("type", 1)) <= n:
            raise SystemExit("%s: a wall has type %r outside 1..%d" % (path, w.get("type"), n))


def pair_contact(c, a, b):
    """The contact coefficients of atom types a and b (1-based): a matrix entry's [a-1][b-1], a number as it is."""
    return {k: (v[a - 1][b - 1] if isinstance(v, list) else v) for k, v in c.items()}


def peratomtypepair(v, n):
    """LIGGGHTS' `peratomtypepair N v11 v12 ... vNN` values of a number (every pair) or an N x N matrix."""
    rows = v if isinstance(v, list) else [[v] * n for _ in range(n)]
    return "%d %s" % (n, " ".join(fnum(rows[a][b]) for a in range(n) for b in range(n)))


def ranges(ids):
    """Contiguous id ranges [(lo, hi), ...] of a sorted id list."""
    out = []
    for i in ids:
        if out and i == out[-1][1] + 1:
            out[-1][1] = i
        else:
            out.append([i, i])
    return out


def role_groups(s):
    """[(group, [ids], move_velocity or None)], in a fixed order: free, frozen, then one group per velocity."""
    free = [p["id"] for p in s["particles"] if p["role"] == "free"]
    frozen = [p["id"] for p in s["particles"] if p["role"] == "frozen"]
    moving = {}
    for p in s["particles"]:
        if p["role"] == "moving":
            moving.setdefault(tuple(p["move_velocity"]), []).append(p["id"])
        elif p["role"] not in ("free", "frozen"):
            raise SystemExit("unknown role %r" % p["role"])
    groups = [("free", free, None), ("frozen", frozen, None)]
    for k, (vel, ids) in enumerate(sorted(moving.items())):
        groups.append(("mv%d" % (k + 1), ids, vel))
    return groups


def group_cmds(name, ids):
    return ["group %s id <> %d %d" % (name, lo, hi) for lo, hi in ranges(ids)]


def write_data(s, engine, path):
    lo, hi = s["box"]["lo"], s["box"]["hi"]
    P = s["particles"]
    L = ["# %s: generated by make_reference.py from %s.json (%s) -- do not edit" % (s["name"], s["name"], engine),
         "", "%d atoms" % len(P), "%d atom types" % ntypes(s), ""]
    for k, ax in enumerate("xyz"):
        L.append("%s %s %slo %shi" % (fnum(lo[k]), fnum(hi[k]), ax, ax))
    L += ["", "Atoms # sphere" if engine == "lammps" else "Atoms", ""]
    for p in P:
        L.append("%d %d %s %s %s %s %s" % (p["id"], int(p.get("type", 1)), fnum(p["diameter"]), fnum(p["density"]),
                                          fnum(p["x"][0]), fnum(p["x"][1]), fnum(p["x"][2])))
    L += ["", "Velocities", ""]
    for p in P:
        L.append("%d %s" % (p["id"], " ".join(fnum(c) for c in p["v"] + p["omega"])))
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")


def gravity_cmd(s, group):
    g = s["external"].get("gravity")
    if not g or not any(g):
        return []
    nz = [c for c in g if c != 0.0]
    if len(nz) != 1:
        raise SystemExit("gravity must have one non-zero component (exact acceleration in both engines)")
    mag = abs(nz[0])
    vec = [0.0 if c == 0.0 else math.copysign(1.0, c) for c in g]
    return ["fix grav %s gravity %s vector %s" % (group, fnum(mag), " ".join(fnum(c) for c in vec))]


def spring_cmds(s):
    sp = s["external"].get("pair_spring")
    if not sp:
        return []
    a, b = sp["ids"]
    K = fnum(sp["K"])
    L = ["group sp_a id %d" % a, "group sp_b id %d" % b]
    for ax, q in zip("xyz", "xyz"):
        L.append("variable fa%s equal %s*(%s[%d]-%s[%d])" % (ax, K, q, b, q, a))
        # not "-v_fa": a v_ reference to an equal-style variable goes through its "%.15g" text form
        L.append("variable fb%s equal %s*(%s[%d]-%s[%d])" % (ax, K, q, a, q, b))
    L.append("fix spa sp_a addforce v_fax v_fay v_faz")
    L.append("fix spb sp_b addforce v_fbx v_fby v_fbz")
    return L


def lammps_gran(c):
    """The pair granular coefficients: `normal` hooke (default) or hertz (F = kn sqrt(R_eff delta) delta), damping
    mass_velocity, linear_history, rolling sds, no twisting."""
    normal = c.get("normal", "hooke")
    if normal not in ("hooke", "hertz"):
        raise SystemExit("contact.lammps.normal must be hooke or hertz, not %r" % normal)
    return ("%s %s %s tangential linear_history %s %s %s rolling sds %s %s %s twisting none damping mass_velocity"
            % ((normal,) + tuple(fnum(c[k]) for k in ("kn", "damp", "kt", "xgammat", "mu", "kR", "gammaR", "muR"))))


def wall_cmds(s, engine):
    """One `fix wall/gran` per plane wall, acting on the free atoms, defined after gravity (post_force order: pair,
    gravity, walls; docs/engines.md 7.6). LIGGGHTS: `primitive type 1 zplane Z0` (two-sided; the wall's material is
    atom type 1's, the particles' own). LAMMPS: `zplane lo NULL` for a floor (side +1), `zplane NULL hi` for a
    ceiling, with the pair's granular coefficients. `shear dim v`: the wall surface moves tangentially."""
    L = []
    for k, w in enumerate(s.get("walls") or []):
        ax, pos, side = w["axis"], fnum(w["position"]), int(w["side"])
        if ax not in ("x", "y", "z") or side not in (1, -1):
            raise SystemExit("wall %d: axis must be x, y or z and side +1 or -1" % k)
        shear = ""
        if w.get("shear"):
            nz = [(d, c) for d, c in zip("xyz", w["shear"]) if c != 0.0]
            if len(nz) != 1 or nz[0][0] == ax:
                raise SystemExit("wall %d: shear must have one non-zero component, tangential to the wall" % k)
            shear = " shear %s %s" % (nz[0][0], fnum(nz[0][1]))
        if engine == "liggghts":
            L.append("fix wall%d free wall/gran model hooke/stiffness tangential history rolling_friction epsd2 "
                     "primitive type %d %splane %s%s" % (k + 1, int(w.get("type", 1)), ax, pos, shear))
        else:
            c = s["contact"]["lammps"]
            gran = lammps_gran(c)
            lohi = "%s NULL" % pos if side == 1 else "NULL %s" % pos
            L.append("fix wall%d free wall/gran granular %s %splane %s%s" % (k + 1, gran, ax, lohi, shear))
    return L


def dump_cols(s):
    pos = "xu yu zu" if s["output"]["unwrapped"] else "x y z"
    cols = "id %s vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz" % pos
    if any(s["box"]["periodic"]):
        cols += " ix iy iz"
    return cols


def write_table(s, path):
    """Constant attraction -F0 for r < cutoff, as an RSQ table whose points coincide with LAMMPS' internal
    linear table (N == tablength, RSQ, rhi == cutoff: PairTable::compute_table takes the 'match' branch and
    uses f[i] = -F0 / sqrt(rsq_i) exactly, no spline)."""
    c = s["contact"]["lammps"]
    t = c["table"]
    F0, n, rlo, rhi = float(c["F0"]), int(t["N"]), float(t["rlo"]), float(t["rhi"])
    if not (t["keyword"] == "RSQ" and n == t["tablength"] and rhi == t["cutoff"]):
        raise SystemExit("table must be RSQ with N == tablength and rhi == cutoff")
    L = ["# constant attraction F0=%s for r < %s (generated by make_reference.py; -F0 at every point)"
         % (fnum(F0), fnum(rhi)), "", "CONST", "N %d RSQ %s %s" % (n, fnum(rlo), fnum(rhi)), ""]
    for i in range(n):
        # same expression as PairTable::read_table for RSQ (r is recomputed there; ours only has to be close)
        r = math.sqrt(rlo * rlo + (rhi * rhi - rlo * rlo) * i / (n - 1))
        L.append("%d %s %s %s" % (i + 1, fnum(r), fnum(F0 * (r - rhi)), fnum(-F0)))
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")


def write_input(s, engine, tdir):
    per = s["box"]["periodic"]
    bnd = " ".join("p" if q else "f" for q in per)
    n = s["nsteps"]
    groups = role_groups(s)
    L = ["# %s (%s): generated by make_reference.py from %s.json -- do not edit" % (s["name"], engine, s["name"])]
    if engine == "liggghts":
        c = s["contact"]["liggghts"]
        L += ["atom_style granular", "atom_modify map array sort 0 0", "boundary %s" % bnd, "newton off",
              "communicate single vel yes", "units lj", "processors 1 1 1", "read_data data.txt",
              "neighbor %s bin" % fnum(s["skin"]), "neigh_modify delay 0 every 1 check yes",
              "neigh_modify contact_distance_factor %s" % fnum(c["contact_distance_factor"])]
        for k, (key, name) in enumerate([("kn", "kn"), ("kt", "kt"), ("gamman", "gamman"), ("gammat", "gammat"),
                                         ("mu", "coefficientFriction"), ("mu_r", "coefficientRollingFriction")]):
            L.append("fix m%d all property/global %s peratomtypepair %s" % (k + 1, name, peratomtypepair(c[key], ntypes(s))))
        L += ["pair_style gran model hooke/stiffness tangential history rolling_friction epsd2", "pair_coeff * *"]
    else:
        c = s["contact"]["lammps"]
        L += ["units lj", "atom_style sphere", "atom_modify map array sort 0 0", "boundary %s" % bnd,
              "newton off", "comm_modify vel yes", "processors 1 1 1", "read_data data.txt",
              "neighbor %s bin" % fnum(s["skin"]), "neigh_modify delay 0 every 1 check yes"]
        nt = ntypes(s)
        # one `pair_coeff a b` per type pair (all given: LAMMPS' granular mixing rules are not used)
        grans = [("* *" if nt == 1 else "%d %d" % (a, b), lammps_gran(pair_contact(c, a, b)))
                 for a in range(1, nt + 1) for b in range(a, nt + 1)]
        if float(c.get("F0", 0.0)) > 0.0:
            t = c["table"]
            write_table(s, os.path.join(tdir, "attr.table"))
            L.append("pair_style hybrid/overlay granular table %s %d" % (t["style"], t["tablength"]))
            L += ["pair_coeff %s granular %s" % g for g in grans]
            L.append("pair_coeff * * table attr.table CONST %s" % fnum(t["cutoff"]))
        else:
            L.append("pair_style granular")
            L += ["pair_coeff %s %s" % g for g in grans]
    L.append("timestep %s" % fnum(s["dt"]))
    for name, ids, _ in groups:
        if ids:
            L += group_cmds(name, ids)
    L += spring_cmds(s)
    L += gravity_cmd(s, "free")
    L += wall_cmds(s, engine)
    L.append("fix integr free nve/sphere")
    for name, ids, vel in groups:
        if vel is not None:
            L.append("fix %s %s move linear %s" % (name, name, " ".join(fnum(q) for q in vel)))
    cols = dump_cols(s)
    L.append("dump dat all custom 1 traj.dump %s" % cols)
    if engine == "liggghts":
        fmt = " ".join("%d" if w in ("id", "ix", "iy", "iz") else "%.17g" for w in cols.split())
        L.append('dump_modify dat sort id format "%s"' % fmt)
        L.append("dump mass all custom %d mass.dump id mass radius" % (10 * n + 1000))
        L.append('dump_modify mass sort id format "%d %.17g %.17g"')
        if len(s["particles"]) == 2:
            L.append("compute pgl all pair/gran/local id force torque history delta")
            L.append("dump loc all local 1 pairs.dump %s" % " ".join("c_pgl[%d]" % k for k in range(1, 17)))
            L.append('dump_modify loc format "%s"' % " ".join(["%.17g"] * 16))
        L += ["thermo_style custom step atoms ke", "thermo 100", "thermo_modify norm no lost error"]
    else:
        L.append("dump_modify dat sort id format float %.17g")
        L.append("dump mass all custom %d mass.dump id mass radius" % (10 * n + 1000))
        L.append("dump_modify mass sort id format float %.17g")
        L += ["thermo_style custom step nbuild ndanger", "thermo 1", "thermo_modify norm no lost error"]
    L.append("run %d" % n)
    text = "\n".join(L) + "\n"
    with open(os.path.join(tdir, "in.txt"), "w") as f:
        f.write(text)
    return text


def parse_atom_dump(path, natoms, nframes, ncol_out, with_images):
    """-> (array('d') frames*natoms*16, array('i') frames*natoms*3 or None)."""
    data = array.array("d")
    img = array.array("i") if with_images else None
    expect = 16 + (3 if with_images else 0)
    with open(path) as f:
        lines = f.read().split("\n")
    k = 0
    frame = 0
    while k < len(lines) and lines[k].strip() != "":
        if lines[k] != "ITEM: TIMESTEP":
            raise SystemExit("%s: bad dump at line %d" % (path, k + 1))
        step = int(lines[k + 1])
        if step != frame:
            raise SystemExit("%s: frame %d has timestep %d" % (path, frame, step))
        n = int(lines[k + 3])
        if n != natoms:
            raise SystemExit("%s: step %d has %d atoms, expected %d" % (path, step, n, natoms))
        k += 8  # TIMESTEP, step, NUMBER, n, BOX, 3 bounds
        if not lines[k].startswith("ITEM: ATOMS"):
            raise SystemExit("%s: bad ATOMS header at line %d" % (path, k + 1))
        k += 1
        for a in range(natoms):
            w = lines[k + a].split()
            if len(w) != expect or int(w[0]) != a + 1:
                raise SystemExit("%s: step %d row %d malformed or not sorted by id" % (path, step, a))
            data.extend(float(x) for x in w[:16])
            if with_images:
                img.extend(int(x) for x in w[16:19])
        k += natoms
        frame += 1
    if frame != nframes:
        raise SystemExit("%s: %d frames, expected %d" % (path, frame, nframes))
    return data, img


def parse_local_dump(path):
    """LIGGGHTS pair/gran/local dump -> array('d') of 17-double records (step + 16 entries)."""
    out = array.array("d")
    with open(path) as f:
        lines = f.read().split("\n")
    k = 0
    while k < len(lines) and lines[k].strip() != "":
        step = int(lines[k + 1])
        n = int(lines[k + 3])
        k += 9
        for a in range(n):
            w = lines[k + a].split()
            if len(w) != 16:
                raise SystemExit("%s: bad local row" % path)
            out.append(float(step))
            out.extend(float(x) for x in w)
        k += n
    return out


def to_le_bytes(arr):
    a = array.array(arr.typecode, arr)
    if sys.byteorder != "little":
        a.byteswap()
    return a.tobytes()


def engine_version(log):
    with open(log) as f:
        first = f.readline().strip()
    return first


def run_once(s, engine, tdir):
    write_data(s, engine, os.path.join(tdir, "data.txt"))
    write_input(s, engine, tdir)
    cmd = [shutil.which(BINARIES[engine]), "-in", "in.txt", "-log", "log.txt", "-screen", "none"]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    r = subprocess.run(cmd, cwd=tdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env)
    if r.returncode != 0:
        tail = ""
        if os.path.exists(os.path.join(tdir, "log.txt")):
            with open(os.path.join(tdir, "log.txt")) as f:
                tail = "".join(f.readlines()[-20:])
        raise SystemExit("%s %s failed (rc %d):\n%s\n%s" % (engine, s["name"], r.returncode,
                                                           r.stdout.decode(errors="replace")[-2000:], tail))
    nat, nfr = len(s["particles"]), s["nsteps"] + 1
    per = any(s["box"]["periodic"])
    data, img = parse_atom_dump(os.path.join(tdir, "traj.dump"), nat, nfr, 16, per)
    # the mass the engine actually uses must equal the JSON's
    with open(os.path.join(tdir, "mass.dump")) as f:
        ml = f.read().split("\n")
    for a, p in enumerate(s["particles"]):
        w = ml[9 + a].split()
        if int(w[0]) != p["id"] or float(w[1]) != p["mass"] or float(w[2]) != 0.5 * p["diameter"]:
            raise SystemExit("%s %s: engine mass/radius of id %s is %s/%s, JSON says %r" %
                             (engine, s["name"], w[0], w[1], w[2], p["mass"]))
    pairs = None
    if os.path.exists(os.path.join(tdir, "pairs.dump")):
        pairs = parse_local_dump(os.path.join(tdir, "pairs.dump"))
    with open(os.path.join(tdir, "log.txt")) as f:
        log = f.read()
    nb = re.findall(r"Neighbor list builds = (\d+)", log)
    meta_run = {"engine_version": engine_version(os.path.join(tdir, "log.txt")),
                "neighbor_builds": int(nb[-1]) if nb else None}
    if engine == "lammps":
        # thermo 1 prints "step nbuild ndanger": the steps at which the lists were rebuilt (atoms re-wrapped)
        steps, prev = [], None
        for m in re.finditer(r"^\s+(\d+)\s+(\d+)\s+(\d+)\s*$", log, re.M):
            st, nbld = int(m.group(1)), int(m.group(2))
            if prev is not None and nbld > prev:
                steps.append(st)
            prev = nbld
        meta_run["rebuild_steps"] = steps
        meta_run["dangerous_builds"] = int(re.findall(r"Dangerous builds = (\d+)", log)[-1])
    return data, img, pairs, meta_run


def check_files():
    """Every <scene>.<engine>.meta.json's data files (.f64, images, pairs) hash to the sha256 it records, and every
    scene's engines have their meta file: the committed reference cannot change unnoticed."""
    bad = n = 0
    for name in sorted(os.listdir(HERE)):
        if not re.match(r"^[A-Za-z0-9_]+\.json$", name):
            continue
        with open(os.path.join(HERE, name)) as f:
            scene = json.load(f)
        for e in scene.get("engines", []):
            base = "%s.%s" % (scene["name"], e)
            meta_path = os.path.join(HERE, base + ".meta.json")
            if not os.path.exists(meta_path):
                print("MISSING %s.meta.json" % base)
                bad += 1
                continue
            with open(meta_path) as f:
                meta = json.load(f)
            entries = [(meta["file"], meta["sha256"])]
            for sub in ("images", "pairs"):
                if sub in meta:
                    entries.append((meta[sub]["file"], meta[sub]["sha256"]))
            for fname, digest in entries:
                n += 1
                path = os.path.join(HERE, fname)
                if not os.path.exists(path):
                    print("MISSING %s" % fname)
                    bad += 1
                    continue
                with open(path, "rb") as f:
                    got = hashlib.sha256(f.read()).hexdigest()
                if got != digest:
                    print("MISMATCH %s: sha256 %s, its meta file says %s" % (fname, got, digest))
                    bad += 1
    print("%d files checked, %d bad" % (n, bad))
    return 1 if bad or n == 0 else 0


def produce(s, engine, out, keep=None, repeat=1):
    if shutil.which(BINARIES[engine]) is None:
        print("engine binary %r not found: skipping" % BINARIES[engine])
        sys.exit(SKIP)
    if engine not in s["engines"]:
        raise SystemExit("scene %s is not defined for %s" % (s["name"], engine))
    results = []
    for k in range(repeat):
        tdir = tempfile.mkdtemp(prefix="gelmech_%s_%s_" % (s["name"], engine))
        try:
            results.append(run_once(s, engine, tdir))
            if k == 0:
                with open(os.path.join(tdir, "in.txt")) as f:
                    input_text = f.read()
                with open(os.path.join(tdir, "data.txt")) as f:
                    data_text = f.read()
                if keep:
                    os.makedirs(keep, exist_ok=True)
                    dst = os.path.join(keep, "%s.%s" % (s["name"], engine))
                    if os.path.exists(dst):
                        shutil.rmtree(dst)
                    shutil.copytree(tdir, dst)
        finally:
            shutil.rmtree(tdir, ignore_errors=True)
    data, img, pairs, meta_run = results[0]
    for other in results[1:]:
        if to_le_bytes(other[0]) != to_le_bytes(data) or (pairs is not None and
                                                          to_le_bytes(other[2]) != to_le_bytes(pairs)):
            raise SystemExit("%s %s: runs are not bitwise identical" % (s["name"], engine))
    os.makedirs(out, exist_ok=True)
    base = "%s.%s" % (s["name"], engine)
    blob = to_le_bytes(data)
    with open(os.path.join(out, base + ".f64"), "wb") as f:
        f.write(blob)
    nat, nfr = len(s["particles"]), s["nsteps"] + 1
    meta = {"scene": s["name"], "engine": engine, "engine_version": meta_run["engine_version"],
            "file": base + ".f64", "dtype": "float64 little-endian", "shape": [nfr, nat, 16], "columns": COLS,
            "frame_k_is_step": True, "positions": "unwrapped (xu yu zu)" if s["output"]["unwrapped"] else "x y z",
            "sha256": hashlib.sha256(blob).hexdigest(), "bytes": len(blob),
            "neighbor_builds": meta_run["neighbor_builds"],
            "input_sha256": hashlib.sha256((input_text + data_text).encode()).hexdigest(),
            "deterministic_repeats": repeat}
    for k in ("rebuild_steps", "dangerous_builds"):
        if k in meta_run:
            meta[k] = meta_run[k]
    if img is not None:
        ib = to_le_bytes(img)
        with open(os.path.join(out, base + ".img.i32"), "wb") as f:
            f.write(ib)
        meta["images"] = {"file": base + ".img.i32", "dtype": "int32 little-endian", "shape": [nfr, nat, 3],
                          "columns": ["ix", "iy", "iz"], "sha256": hashlib.sha256(ib).hexdigest()}
    if pairs is not None:
        pb = to_le_bytes(pairs)
        with open(os.path.join(out, base + ".pairs.f64"), "wb") as f:
            f.write(pb)
        meta["pairs"] = {"file": base + ".pairs.f64", "dtype": "float64 little-endian",
                         "shape": [len(pairs) // 17, 17], "columns": PAIR_COLS,
                         "sha256": hashlib.sha256(pb).hexdigest()}
    with open(os.path.join(out, base + ".meta.json"), "w") as f:
        json.dump(meta, f, indent=1)
        f.write("\n")
    os.makedirs(os.path.join(out, "inputs"), exist_ok=True)
    with open(os.path.join(out, "inputs", base + ".in"), "w") as f:
        f.write(input_text)
    print("%-14s %-8s %4d frames x %3d atoms  %9d bytes  sha256 %s" %
          (s["name"], engine, nfr, nat, len(blob), meta["sha256"][:16]))
    return meta


def all_jobs(scene=None, engine=None):
    jobs = []
    for fn in sorted(os.listdir(HERE)):
        if not fn.endswith(".json") or fn.count(".") != 1:
            continue
        s = load_scene(os.path.join(HERE, fn))
        if scene and s["name"] != scene:
            continue
        for e in s["engines"]:
            if engine and e != engine:
                continue
            jobs.append((s, e))
    return jobs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene")
    ap.add_argument("--engine", choices=sorted(BINARIES))
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--keep-dumps", metavar="DIR")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--all", action="store_true")
    ap.add_argument("--verify", action="store_true")
    ap.add_argument("--check-files", action="store_true",
                    help="check every committed data file against the sha256 of its meta file (no engines needed)")
    a = ap.parse_args()
    if a.check_files:
        sys.exit(check_files())
    if a.all or a.verify:
        jobs = all_jobs(a.scene, a.engine)
    else:
        if not (a.scene and a.engine):
            ap.error("--scene and --engine (or --all / --verify) are required")
        jobs = [(load_scene(a.scene), a.engine)]
    missing = sorted({BINARIES[e] for _, e in jobs if shutil.which(BINARIES[e]) is None})
    if missing:
        print("engine binaries not found: %s -- skipping (exit 77)" % ", ".join(missing))
        sys.exit(SKIP)
    if a.verify:
        bad = 0
        nbad_jobs = 0
        tmp = tempfile.mkdtemp(prefix="gelmech_verify_")
        try:
            for s, e in jobs:
                base = "%s.%s" % (s["name"], e)
                with open(os.path.join(HERE, base + ".meta.json")) as f:
                    ref = json.load(f)
                new = produce(s, e, tmp, repeat=a.repeat)
                before = bad
                for key in ("sha256", "input_sha256"):
                    if new[key] != ref[key]:
                        print("MISMATCH %s: %s %s != committed %s" % (base, key, new[key], ref[key]))
                        bad += 1
                for sub in ("images", "pairs"):
                    if (sub in ref) != (sub in new) or (sub in ref and ref[sub]["sha256"] != new[sub]["sha256"]):
                        print("MISMATCH %s: %s" % (base, sub))
                        bad += 1
                with open(os.path.join(HERE, base + ".f64"), "rb") as f:
                    if hashlib.sha256(f.read()).hexdigest() != ref["sha256"]:
                        print("MISMATCH %s: committed .f64 does not match its meta sha256" % base)
                        bad += 1
                nbad_jobs += bad > before
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        print("%d passed, %d failed" % (len(jobs) - nbad_jobs, nbad_jobs))
        sys.exit(1 if bad else 0)
    for s, e in jobs:
        produce(s, e, a.out, keep=a.keep_dumps, repeat=a.repeat)


if __name__ == "__main__":
    main()
