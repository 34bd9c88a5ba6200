#!/usr/bin/env python3
"""The trajectory and time series of a consolidation run (scene keys snapshot_every, log_every), end to end:

1. recording changes nothing the run computes: the tables equal those of a run without it, byte for byte;
2. frames and rows are taken exactly at the multiples of the cadence of the run's own system, from step 0 to its
   last step (the probes' copies are not recorded): counted from costs.csv, which the run writes independently;
3. every format holds the same frames: GSD (read by the gsd package), the .pvd series of particles and contacts,
   the dump-local files; GSD's log/phi equals the time series' phi at the same step, time = step dt;
4. the contact network carries the wall stress: the contact forces on the top wall's particles, summed from the
   dump-local file, equal the time series' sigma_top x L^2 (an independent tally: the wall stress is summed from the
   particles' total forces);
5. an interrupted and resumed run records the same: time series and VTK/dump files byte for byte, GSD frame by frame.

    trajectory_test.py <gelmech-consolidate> <scratch dir>

Exit 0 with "trajectory checks passed", 1 on a failure, 77 when the gsd package is missing (Debian: python3-gsd).
"""
import csv
import filecmp
import glob
import json
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import numpy as np
    import gsd.hoomd
except ImportError:
    print("trajectory_test.py: python module gsd not found (Debian: apt-get install python3-gsd): skipped")
    sys.exit(77)

ARGS = ["--set", "n=250", "--set", "phi_targets=[0.2,0.26,0.32]", "--set", "max_test_strain=0.006",
        "--set", "probe_every=3", "--F0", "0.025", "--no-figures"]
EVERY, LOG_EVERY = 1500, 500
RECORD = ["--set", f"snapshot_every={EVERY}", "--set", f"log_every={LOG_EVERY}"]
RUN = "F0_0.025_seed_1"
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL", what, flush=True)


def run(exe, args, expect=0):
    p = subprocess.run([exe] + args, capture_output=True, text=True)
    if p.returncode != expect:
        print(p.stdout[-3000:], p.stderr[-3000:])
        raise SystemExit(f"trajectory_test.py: {' '.join(args[-4:])} returned {p.returncode}, expected {expect}")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def pvd_files(path):
    return [(float(d.get("timestep")), d.get("file")) for d in ET.parse(path).getroot().findall("./Collection/DataSet")]


def dump_local_frames(directory):
    """step -> (column names, rows as float lists) of every contacts_<k>.dump."""
    out = {}
    for f in sorted(glob.glob(os.path.join(directory, "contacts_*.dump"))):
        with open(f) as h:
            lines = h.read().splitlines()
        step, n = int(lines[1]), int(lines[3])
        cols = lines[8].split()[2:]
        out[step] = (cols, [[float(v) for v in line.split()] for line in lines[9:9 + n]])
        check(len(lines) == 9 + n, f"{f}: {len(lines) - 9} entries, header says {n}")
    return out


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    exe, scratch = sys.argv[1:]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    plain, full, split = (os.path.join(scratch, d) for d in ("plain", "full", "split"))
    run(exe, ARGS + ["--out", plain])
    run(exe, ARGS + RECORD + ["--out", full])
    for t in ("properties.csv", "stress_strain.csv", "contact_numbers.csv", "fits.csv"):
        check(filecmp.cmp(os.path.join(plain, t), os.path.join(full, t), shallow=False), f"{t} changed by recording")

    rec = os.path.join(full, "trajectories", RUN)
    traj = os.path.join(rec, "trajectory")
    summary = json.load(open(os.path.join(full, "summary.json")))
    dt = summary["runs"][0]["derived"]["dt"]
    side = summary["runs"][0]["derived"]["L"]
    main_steps = sum(int(r["compress_steps"]) + int(r["relax_steps"]) + int(r["move_steps"]) + int(r["hold_steps"])
                     for r in rows(os.path.join(full, "costs.csv")))
    want_frames = [EVERY * k for k in range(main_steps // EVERY + 1)]
    want_rows = [LOG_EVERY * k for k in range(main_steps // LOG_EVERY + 1)]

    series = rows(os.path.join(rec, "timeseries.csv"))
    check([int(r["step"]) for r in series] == want_rows,
          f"time series steps {[r['step'] for r in series][:4]}... ({len(series)}), expected {len(want_rows)} rows")
    check(all(float(r["time"]) == int(r["step"]) * dt for r in series), "time series: time != step dt")
    by_step = {int(r["step"]): r for r in series}

    with gsd.hoomd.open(os.path.join(traj, "trajectory.gsd"), "rb") as t:
        steps = [int(f.configuration.step) for f in t]
        check(steps == want_frames, f"GSD steps {steps[:4]}... ({len(steps)}), expected {len(want_frames)} frames")
        for f in t:
            r = by_step.get(int(f.configuration.step))
            if r is not None:
                check(f.log["phi"][0] == float(r["phi"]), f"GSD phi at step {f.configuration.step} != time series")
                check(f.log["time"][0] == float(r["time"]), f"GSD time at step {f.configuration.step}")
    for name in ("particles", "contacts"):
        entries = pvd_files(os.path.join(traj, name + ".pvd"))
        check([e[0] for e in entries] == [s * dt for s in want_frames], f"{name}.pvd times are not step dt")
        check(all(os.path.exists(os.path.join(traj, e[1])) for e in entries), f"{name}.pvd names a missing file")
    dumps = dump_local_frames(traj)
    check(sorted(dumps) == want_frames, f"dump-local steps {sorted(dumps)[:4]}..., expected the frames' steps")

    # 4: the top wall's contact forces against the wall stress of the same step
    with gsd.hoomd.open(os.path.join(traj, "trajectory.gsd"), "rb") as t:
        f0 = t[0]
        top_ids = set()
        ids = sorted(range(1, f0.particles.N + 1))  # gelmech's ids 1..N in the protocol's scenes (build.hpp)
        for pid, typeid in zip(ids, f0.particles.typeid):
            if f0.particles.types[typeid] == "top_wall":
                top_ids.add(pid)
    checked = 0
    for step, (cols, entries) in dumps.items():
        r = by_step.get(step)
        if r is None or not entries:
            continue
        c = {name: k for k, name in enumerate(cols)}
        fz = 0.0
        for e in entries:
            if int(e[c["id_i"]]) in top_ids:
                fz += e[c["fz"]]
            if int(e[c["id_j"]]) in top_ids:
                fz -= e[c["fz"]]
        sigma = float(r["sigma_top"])
        tol = 1e-9 * max(abs(sigma), 1e-6)  # round-off of two sums over a few hundred contacts of size <= 0.1
        check(abs(fz / side ** 2 - sigma) <= tol, f"step {step}: contact forces on the top wall {fz / side ** 2!r} "
              f"!= sigma_top {sigma!r}")
        checked += sigma != 0
    check(checked >= 3, f"only {checked} frames with a loaded top wall: the wall-stress check saw nothing")

    # 5: interrupted after the first target, resumed
    run(exe, ARGS + RECORD + ["--out", split, "--stop-after", "1"], expect=3)
    run(exe, ARGS + RECORD + ["--out", split, "--resume"])
    rec2 = os.path.join(split, "trajectories", RUN)
    check(filecmp.cmp(os.path.join(rec, "timeseries.csv"), os.path.join(rec2, "timeseries.csv"), shallow=False),
          "resumed time series differs")
    names = sorted(os.listdir(traj))
    check(names == sorted(os.listdir(os.path.join(rec2, "trajectory"))), "resumed trajectory has other files")
    for n in names:
        if n != "trajectory.gsd":
            check(filecmp.cmp(os.path.join(traj, n), os.path.join(rec2, "trajectory", n), shallow=False),
                  f"resumed {n} differs")
    with gsd.hoomd.open(os.path.join(traj, "trajectory.gsd"), "rb") as a, \
            gsd.hoomd.open(os.path.join(rec2, "trajectory", "trajectory.gsd"), "rb") as b:
        check(len(a) == len(b), f"resumed GSD has {len(b)} frames, uninterrupted {len(a)}")
        for fa, fb in zip(a, b):
            same = (fa.configuration.step == fb.configuration.step and
                    np.array_equal(fa.particles.position, fb.particles.position) and
                    np.array_equal(fa.particles.velocity, fb.particles.velocity) and
                    np.array_equal(fa.particles.image, fb.particles.image) and fa.log["phi"] == fb.log["phi"])
            check(same, f"resumed GSD frame at step {fa.configuration.step} differs")
    if failures:
        print(f"trajectory_test.py: {len(failures)} failures")
        return 1
    print(f"trajectory checks passed ({len(want_frames)} frames, {len(want_rows)} rows, {main_steps} steps, "
          f"{checked} wall-stress frames)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
