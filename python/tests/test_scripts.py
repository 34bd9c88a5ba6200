"""The study scripts of docs/reproduction.md on synthetic results folders whose answers are known: where an unloading
branch reaches zero stress (scripts/unloading_table.py) and Eq. 21 with the measured inputs
(scripts/eq21_measured.py)."""
import csv
import json
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from gelmech import theory as th

SCRIPTS = pathlib.Path(__file__).resolve().parents[2] / "scripts"
BUILD = pathlib.Path(__import__("gelmech").__file__).resolve().parents[2]  # <build>/python/gelmech/__init__.py


def write_csv(path, header, rows):
    with open(path, "w", newline="") as fh:
        fh.write("# synthetic\n")
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)


def table_rows(out):
    return [[c.strip() for c in line.strip().strip("|").split("|")] for line in out.splitlines()
            if line.startswith("| ") and not line.startswith("| folder")]


def test_unloading_table_interpolates_the_zero_crossing(tmp_path):
    d = tmp_path / "res"
    d.mkdir()
    # one gelled state (E = 0.2, loading origin -1e-4), one not gelled (ignored)
    write_csv(d / "properties.csv", ["run", "phi_target", "phi", "gelled", "E", "strain_zero"],
              [["r1", "0.29", "0.2875", "1", "0.2", "-0.0001"], ["r1", "0.12", "0.12", "0", "nan", "nan"]])
    rows = [["r1", "0.29", "0.2875", "loading", 0.0, 2e-5], ["r1", "0.29", "0.2875", "loading", 0.004, 8.2e-4]]
    # branch 0: 8e-4 at 0.004, 4e-4 at 0.002, 1e-4 at 0, -2e-4 at -0.002: zero at -0.002 * 1/3
    for e, s in [(0.004, 8e-4), (0.002, 4e-4), (0.0, 1e-4), (-0.002, -2e-4)]:
        rows.append(["r1", "0.29", "0.2875", "unloading_0", e, s])
    # branch 1 never reaches zero stress
    for e, s in [(0.008, 1.6e-3), (0.005, 1.0e-3), (0.002, 3e-4)]:
        rows.append(["r1", "0.29", "0.2875", "unloading_1", e, s])
    write_csv(d / "stress_strain.csv", ["run", "phi_target", "phi", "branch", "strain", "sigma"], rows)
    out = subprocess.run([sys.executable, str(SCRIPTS / "unloading_table.py"), str(d)], check=True,
                         capture_output=True, text=True).stdout
    t = table_rows(out)
    assert len(t) == 2
    zero = -0.002 / 3
    assert abs(float(t[0][6]) - zero) <= 5e-6  # printed to 5 decimals
    assert abs(float(t[0][7]) - (zero + 1e-4)) <= 5e-6
    assert abs(float(t[0][8]) - (8e-4 - 4e-4) / 0.002 / 0.2) <= 5e-4  # first step's stiffness over E: 1.000
    assert t[1][6] == "–" and t[1][7] == "not reached"
    assert f"median {zero + 1e-4:+.5f} over 1 states" in out


def test_eq21_measured_recovers_a_known_miss_factor(tmp_path):
    d = tmp_path / "res"
    d.mkdir()
    scene = {"F0": 0.025, "kt": 0.8, "mu": 0.45, "mu_r": 0.35, "rolling": "seed"}
    d_f, factor, A, a = 2.1, 1.7, 1.3, 0.4
    phis = [0.18, 0.23, 0.27, 0.31]
    points = []
    for i, phi in enumerate(phis):
        z, alpha = 2.6 + 0.4 * i, A * phi ** a
        y = th.YieldParams(F0=scene["F0"], k_t=scene["kt"], mu=scene["mu"], mu_r=scene["mu_r"], m=2, d_f=d_f, z=z,
                           alpha_prefactor=alpha, alpha_exponent=0.0)
        P = factor * th.yield_stress(y, np.array([phi]))[0]
        points.append({"phi": phi, "z_mean": z, "alpha_particles": alpha, "yield_stress_offset": P,
                       "yield_strain_offset": 0.03})
    points.append({"phi": 0.12, "z_mean": 2.2, "alpha_particles": None, "yield_stress_offset": None,
                   "yield_strain_offset": None})  # not gelled: skipped
    run = {"label": "r1", "scene": scene, "d_f": {"value": d_f, "se": 0.1}, "phis": points,
           "fits": [{"quantity": "alpha", "ok": True, "prefactor": A, "exponent": a}],
           "theory_fit": {"alpha_0": 9.0}}
    (d / "summary.json").write_text(json.dumps({"runs": [run]}))
    out = subprocess.run([sys.executable, str(SCRIPTS / "eq21_measured.py"), str(BUILD), str(d)], check=True,
                         capture_output=True, text=True).stdout
    t = table_rows(out)
    assert len(t) == len(phis)
    for row in t:
        assert abs(float(row[8]) - factor) <= 1e-3  # r = P_Y / P_model, printed to 3 digits
    y = th.YieldParams(F0=scene["F0"], k_t=scene["kt"], mu=scene["mu"], mu_r=scene["mu_r"], m=2)
    ey = th.yield_strain(y, np.array([0.2]))["strain"][0]
    assert abs(float(t[0][10]) - ey) <= 5e-5
    assert f"factor exp(mean ln r) = {factor:.3g}" in out
    assert "slope of ln r against ln φ +0.00" in out or "slope of ln r against ln φ -0.00" in out
    assert f"α_0 required = {A * factor:.2f}" in out
