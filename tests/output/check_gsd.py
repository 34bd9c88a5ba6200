#!/usr/bin/env python3
"""Reads gelmech's GSD trajectories with the gsd package's own readers, the C file layer (gsd.hoomd over gsd.fl)
and the pure-Python one (gsd.pygsd), and compares every value with the CSV written beside them by
output_reader_fixture. The expected GSD values are derived here, independently of gelmech's writer: particles in
increasing id, periodic x and y wrapped into [lo, hi) with the image count changed to match, positions shifted
by the box centre and rounded to float32, diameter = 2 radius.

    check_gsd.py <dir>     (the fixture's gsd/ directory)

Exit 0 = all equal, 1 = a mismatch, 77 = the gsd package is not installed (Debian: python3-gsd).
"""
import csv
import os
import sys

try:
    import numpy as np
    import gsd.fl
    import gsd.hoomd
    import gsd.pygsd
except ImportError:
    print("check_gsd.py: python module gsd not found (Debian: apt-get install python3-gsd)")
    sys.exit(77)

failures = []
BOX_LO = np.array([-2.5, 0.0, 0.0])   # make_output_sample's box (tests/output/sample.hpp)
BOX_HI = np.array([7.25, 10.0 / 3.0, 12.0])
PERIODIC = (True, True, False)
TYPES = ["network", "bottom_wall", "top_wall"]


def check(cond, what):
    if not cond:
        failures.append(what)


def expected_frame(path):
    with open(path, newline="") as f:
        rows = sorted(csv.DictReader(f), key=lambda r: int(r["id"]))
    x = np.array([[float(r[c]) for c in "xyz"] for r in rows])
    image = np.array([[int(r[c]) for c in ("ix", "iy", "iz")] for r in rows], dtype=np.int32)
    length = BOX_HI - BOX_LO
    for k in range(3):
        if not PERIODIC[k]:
            continue
        below, above = x[:, k] < BOX_LO[k], x[:, k] >= BOX_HI[k]
        x[below, k] += length[k]
        image[below, k] -= 1
        x[above, k] -= length[k]
        image[above, k] += 1
    centre = (BOX_LO + BOX_HI) / 2
    return {
        "step": int(rows[0]["step"]),
        "position": (x - centre).astype(np.float32),
        "image": image,
        "velocity": np.array([[float(r[c]) for c in ("vx", "vy", "vz")] for r in rows]).astype(np.float32),
        "typeid": np.array([int(r["group"]) for r in rows], dtype=np.uint32),
        "diameter": np.array([2 * float(r["radius"]) for r in rows]).astype(np.float32),
        "mass": np.array([float(r["mass"]) for r in rows]).astype(np.float32),
        "box": length.astype(np.float32),
        "log": (float(rows[0]["log_a"]), float(rows[0]["log_b"])),
    }


def equal(a, b):
    return a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a, b)


def check_frame(name, frame, want):
    check(frame.configuration.step == want["step"], f"{name}: step {frame.configuration.step}, expected {want['step']}")
    check(frame.configuration.dimensions == 3, f"{name}: dimensions {frame.configuration.dimensions}")
    check(np.array_equal(frame.configuration.box[:3], want["box"]) and not np.any(frame.configuration.box[3:]),
          f"{name}: box {frame.configuration.box}")
    check(frame.particles.N == len(want["typeid"]), f"{name}: N = {frame.particles.N}")
    check(list(frame.particles.types) == TYPES, f"{name}: types {frame.particles.types}")
    for key in ("position", "image", "velocity", "typeid", "diameter", "mass"):
        got = np.asarray(getattr(frame.particles, key))
        check(equal(got, want[key]), f"{name}: particles/{key} differs: {got[:3]} vs {want[key][:3]}")
    for key, value in zip(("a", "b"), want["log"]):
        got = frame.log.get(key)
        check(got is not None and got.dtype == np.float64 and got.shape == (1,) and got[0] == value,
              f"{name}: log/{key} = {got}, expected {value}")


def check_file(directory, gsd_name, expected):
    """expected: frame index -> csv file name; the file must have exactly `frames` frames."""
    path = os.path.join(directory, gsd_name)
    frames = expected.pop("frames")
    with gsd.hoomd.open(path, "rb") as t:   # the C file layer
        check(len(t) == frames, f"{gsd_name}: {len(t)} frames, expected {frames}")
        if len(t) == frames:
            for k, csv_name in expected.items():
                check_frame(f"{gsd_name}[{k}]", t[k], expected_frame(os.path.join(directory, csv_name)))
    with open(path, "rb") as raw:             # the pure-Python file layer
        f = gsd.pygsd.GSDFile(raw)
        check(f.schema == "hoomd" and f.gsd_version == (2, 0) and f.schema_version == (1, 4),
              f"{gsd_name}: pygsd schema {f.schema} {f.gsd_version} {f.schema_version}")
        check(f.application.startswith("gelmech "), f"{gsd_name}: application {f.application!r}")
        check(f.nframes == frames, f"{gsd_name}: pygsd {f.nframes} frames")
        t = gsd.hoomd.HOOMDTrajectory(f)
        last = max(expected)
        check_frame(f"{gsd_name}[{last}] (pygsd)", t[last], expected_frame(os.path.join(directory, expected[last])))


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    d = sys.argv[1]
    print(f"check_gsd.py: gsd {gsd.__version__}")
    check_file(d, "traj.gsd", {"frames": 3, 0: "traj_0.csv", 1: "traj_1.csv", 2: "traj_2.csv"})
    # resumed after step 100: frames 0 and 1 kept, then the new frames 2 ... 299
    check_file(d, "resumed.gsd", {"frames": 300, 0: "traj_0.csv", 1: "traj_1.csv", 2: "resumed_2.csv",
                                  3: "resumed_3.csv", 299: "resumed_299.csv"})
    for f in failures[:50]:
        print("MISMATCH", f)
    if failures:
        print(f"check_gsd.py: {len(failures)} mismatches")
        return 1
    print("check_gsd.py: all values equal")
    return 0


if __name__ == "__main__":
    sys.exit(main())
