#!/usr/bin/env python3
"""Compares the frames LAMMPS wrote back after reading gelmech's dumps (read_dump.lmp) with the values
output_reader_fixture wrote (CSV, 17 digits): timestep, atom count, boundary flags, box bounds, and per atom
id, type, x, y, z, vx, vy, vz, all exactly.

    compare_dump.py <dir>      (the fixture's lammps/ directory, after lmp ran there)
"""
import csv
import os
import sys

CASES = [("lammps_single_7.dump", "single_7", 7), ("lammps_traj_0.dump", "traj_0", 0),
         ("lammps_traj_100.dump", "traj_100", 100), ("lammps_traj_200.dump", "traj_200", 200)]


def read_lammps(path):
    with open(path) as f:
        lines = f.read().split("\n")
    assert lines[0] == "ITEM: TIMESTEP", lines[0]
    step, n = int(lines[1]), int(lines[3])
    assert lines[4].startswith("ITEM: BOX BOUNDS "), lines[4]
    flags = lines[4].split()[3:]
    bounds = [tuple(float(w) for w in lines[5 + d].split()) for d in range(3)]
    columns = lines[8].split()[2:]
    atoms = {}
    for line in lines[9:9 + n]:
        row = dict(zip(columns, line.split()))
        atoms[int(row["id"])] = row
    return step, n, flags, bounds, atoms


def main():
    d = sys.argv[1]
    failures = []
    for dump, stem, step in CASES:
        with open(os.path.join(d, stem + ".csv"), newline="") as f:
            expected = list(csv.DictReader(f))
        with open(os.path.join(d, stem + "_box.csv"), newline="") as f:
            box = list(csv.DictReader(f))
        got_step, n, flags, bounds, atoms = read_lammps(os.path.join(d, dump))
        if got_step != step:
            failures.append(f"{dump}: timestep {got_step}, expected {step}")
        if n != len(expected) or len(atoms) != len(expected):
            failures.append(f"{dump}: {n} atoms, expected {len(expected)}")
        want_flags = ["pp" if int(b["periodic"]) else "ff" for b in box]
        if flags != want_flags:
            failures.append(f"{dump}: boundary {flags}, expected {want_flags}")
        for k in range(3):
            if bounds[k] != (float(box[k]["lo"]), float(box[k]["hi"])):
                failures.append(f"{dump}: bounds along {'xyz'[k]} {bounds[k]}, expected {box[k]['lo']} {box[k]['hi']}")
        for r in expected:
            a = atoms.get(int(r["id"]))
            if a is None:
                failures.append(f"{dump}: atom {r['id']} missing")
                continue
            if int(a["type"]) != int(r["type"]):
                failures.append(f"{dump}: atom {r['id']} type {a['type']}, expected {r['type']}")
            for c in ("x", "y", "z", "vx", "vy", "vz"):
                if float(a[c]) != float(r[c]):
                    failures.append(f"{dump}: atom {r['id']} {c} = {a[c]}, expected {r[c]}")
    for f in failures[:50]:
        print("MISMATCH", f)
    if failures:
        print(f"compare_dump.py: {len(failures)} mismatches")
        return 1
    print(f"compare_dump.py: LAMMPS read {len(CASES)} frames with every value equal")
    return 0


if __name__ == "__main__":
    sys.exit(main())
