"""gelmech.protocol: the scene against gelmech-consolidate's own --print-scene (the program reads the same keys),
a tiny consolidation run (a few seconds) whose measurements are checked against quantities recomputed here
(phi from the gap, contact numbers by the independent brute-force path of gelmech.analysis, z_mean by numpy), an
interrupted run resumed to the uninterrupted one's results bit for bit, reading a work folder back, and the
results folder."""
import _thread
import json
import math
import os
import subprocess
import threading
import time

import numpy as np
import pytest

from gelmech import analysis, protocol

TINY = dict(n=150, F0=0.025, phi_targets=[0.2, 0.3], max_test_strain=0.006, probe_every=3, snapshot=0)


def check(err, tol, what):
    assert np.all(err <= tol), f"{what}: {err} > {tol}"


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    work = tmp_path_factory.mktemp("tiny") / "work"
    scene = protocol.Scene(TINY)
    calls = []
    out = protocol.run(scene, str(work), progress=calls.append)
    return scene, out, str(work), calls


def program_scene(*args):
    exe = os.environ.get("GELMECH_CONSOLIDATE")
    if not exe:
        pytest.skip("GELMECH_CONSOLIDATE (the gelmech-consolidate program) not given")
    r = subprocess.run([exe, "--print-scene", *args], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


def test_scene_is_the_programs_scene():
    assert protocol.Scene().to_dict() == program_scene()
    s = protocol.Scene({"n": 300, "phi_targets": [0.2, 0.3]}, mu=0.4, rolling="none")
    assert s.to_dict() == program_scene("--set", "n=300", "--set", "phi_targets=[0.2,0.3]", "--set", "mu=0.4",
                                        "--set", "rolling=none", "--F0", "0.005")
    assert sorted(protocol.Scene.keys()) == sorted(program_scene().keys())
    fast = protocol.Scene(accuracy="fast")
    assert fast.to_dict() == program_scene("--accuracy", "fast") and fast.accuracy == "fast"
    assert protocol.Scene(preset="paper").to_dict() == program_scene("--preset", "paper")


def test_scene_attributes_and_derived_quantities():
    s = protocol.Scene(n=400, phi0=0.05)
    assert s.n == 400 and s.phi_targets == [0.12, 0.19, 0.24, 0.29, 0.34]
    # L = (n (pi/6) / (phi0 aspect))^(1/3), H0 = n (pi/6) / (phi0 L^2) (docs/protocol.md)
    L = (400 * math.pi / 6 / (0.05 * 200 / 30)) ** (1 / 3)
    check(abs(s.box_side() - L) / L, 4e-16, "L")
    check(abs(s.initial_gap() - 400 * math.pi / 6 / (0.05 * L * L)) / s.initial_gap(), 1e-15, "H0")
    s.mu = 0.3
    s.update({"phi0": 0.04, "phi_targets": [0.1, 0.2]})
    assert s.mu == 0.3 and s.phi_targets == [0.1, 0.2]
    s.override("F0=0.01")
    assert s.F0 == 0.01 and s.accuracy == "balanced"
    s.equilibrium_window = 100
    assert s.accuracy == "custom"


def test_scene_errors_name_parameter_and_value():
    with pytest.raises(ValueError, match=r"gelmech::protocol::scene: mu = -1 must be finite and >= 0"):
        protocol.Scene(mu=-1)
    with pytest.raises(ValueError, match=r"mue is not a scene parameter; did you mean mu\?"):
        protocol.Scene(mue=0.5)
    with pytest.raises(ValueError, match=r"n = 100.7 must be an integer"):
        protocol.Scene({"n": 100.7})
    with pytest.raises(ValueError, match=r"brownian = 1 has the wrong type \(expected true or false\)"):
        protocol.Scene(brownian=1)
    s = protocol.Scene()
    with pytest.raises(ValueError, match=r"phi_targets = 0.2 must increase"):
        s.phi_targets = [0.3, 0.2]
    with pytest.raises(ValueError, match=r"mu = -1"):
        s.mu = -1
    assert s.mu == 0.5 and s.phi_targets[0] == 0.12     # unchanged after the errors
    with pytest.raises(ValueError, match=r"rolling = spin must be none, seed or reff"):
        s.rolling = "spin"


def test_tiny_run_measurements(tiny):
    scene, out, work, calls = tiny
    assert out.complete and len(out) == 2 and out.particles > scene.n
    assert os.path.exists(os.path.join(work, "checkpoint.bin"))
    L = out.side
    for k, m in enumerate(out.measurements):
        assert m["phi_target"] == scene.phi_targets[k]
        assert m["positions"].shape == (scene.n, 3) and m["ids"].shape == (scene.n,)
        # phi = n (pi/6) D^3 / (L^2 H_ref), recomputed from the reported gap
        check(abs(m["phi"] - scene.n * math.pi / 6 / (L * L * m["gap"])) / m["phi"], 4e-16, "phi from the gap")
        # contacts among free particles, found again from the stored positions by the kernel's contact detection
        # of a fresh system (x-y periodic), must be the run's own count at that state
        z = analysis.contact_numbers(m["positions"], 0.5, box_lo=[0, 0, -1e3], box_hi=[L, L, 1e3],
                                     periodic=(True, True, False))
        assert np.array_equal(z, m["contact_numbers_free"])
        assert np.all(m["contact_numbers"] >= m["contact_numbers_free"])     # + wall contacts
        e = m["loading"]["strain"]
        assert e[0] == 0 and np.all(np.diff(e) > 0)
        check(np.abs(m["loading"]["sigma"] - 0.5 * (m["loading"]["sigma_top"] + m["loading"]["sigma_bottom"])), 0.0, "sigma")
    props = out.evaluate()
    for p, m in zip(props["phis"], out.measurements):
        assert p["phi"] == m["phi"]
        check(abs(p["z_mean"] - np.mean(m["contact_numbers"])), 1e-14, "z_mean")
    # progress: reported, fractions in [0, 1]
    assert len(calls) > 2 and all(0 <= c["fraction"] <= 1 for c in calls)


def test_flocculation_stage(tiny, tmp_path):
    """A run with the flocculation stage: its samples in the first measurement, flocculate_every apart in steps, the
    last at flocculate_time, the stage's steps in the costs; a run without it has none."""
    scene, out, work, calls = tiny
    f = out.measurements[0]["flocculation"]
    assert f["end"] == "" and f["time"].size == 0 and out.measurements[0]["costs"]["flocculate"]["steps"] == 0
    s = protocol.Scene(dict(TINY, phi_targets=[0.2], flocculate_time=2000, flocculate_every=500))
    r = protocol.run(s, str(tmp_path / "floc"))
    m = r.measurements[0]
    f = m["flocculation"]
    assert f["end"] == "time" and f["time"].size == 5
    every = round(500 / r.dt)
    assert np.array_equal(f["step"][:4], every * np.arange(4)) and f["step"][4] == round(2000 / r.dt)
    check(np.abs(f["time"] - f["step"] * r.dt), 0.0, "time = step dt")
    assert m["costs"]["flocculate"]["steps"] == f["step"][-1]
    assert f["z_mean"][0] == 0 and f["clusters"][0] == s.n and f["z_mean"][-1] > 1   # isolated spheres flocculate
    assert np.all((f["largest"] > 0) & (f["largest"] <= 1)) and f["spans"].dtype == np.uint8


def test_resume_gives_the_uninterrupted_run(tiny, tmp_path):
    scene, full, _, _ = tiny
    work = str(tmp_path / "work")
    first = protocol.run(scene, work, max_targets=1)
    assert not first.complete and len(first) == 1
    rest = protocol.run(scene, work, resume=True)
    assert rest.complete and rest.resumed_at == 1 and len(rest) == 2
    for a, b in zip(full.measurements, rest.measurements):
        for key in ("phi", "gap", "step", "ids", "positions", "contact_numbers", "contact_numbers_free"):
            assert np.array_equal(a[key], b[key]), key
        for key in ("strain", "sigma_top", "sigma_bottom", "hold_steps"):
            assert np.array_equal(a["loading"][key], b["loading"][key]), key
    back = protocol.read_run(scene, work)
    assert back.complete and np.array_equal(back.measurements[1]["positions"], full.measurements[1]["positions"])


def test_read_run_refuses_what_is_not_this_scenes(tiny, tmp_path):
    scene, _, work, _ = tiny
    other = scene.copy()
    other.F0 = 0.02
    with pytest.raises(ValueError, match=r"belongs to a different scene: F0 = 0.025 in the file, 0.02 in this run"):
        protocol.read_run(other, work)
    with pytest.raises(ValueError, match=r"holds no checkpoint.bin"):
        protocol.read_run(scene, str(tmp_path))


def test_results_folder(tiny, tmp_path):
    scene, out, _, _ = tiny
    folder = tmp_path / "results"
    protocol.write_results(str(folder), {"tiny": out})
    summary = json.loads((folder / "summary.json").read_text())
    assert [r["label"] for r in summary["runs"]] == ["tiny"]
    assert (folder / "properties.csv").exists()
    protocol.write_results(str(folder), {"tiny": out})       # gelmech's own folder: replaced
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep")
    with pytest.raises(ValueError, match=r"did not make"):
        protocol.write_results(str(mine), {"tiny": out})
    assert (mine / "notes.txt").read_text() == "keep"


def test_ctrl_c_stops_a_run(tmp_path):
    # a run of about a minute, interrupted after half a second as Ctrl-C would: KeyboardInterrupt, promptly
    scene = protocol.Scene(n=600, snapshot=0)
    timer = threading.Timer(0.5, _thread.interrupt_main)
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        protocol.run(scene, str(tmp_path / "work"))
    timer.cancel()
    # the progress callback checks for signals at every stage report (about every second of a compression)
    assert time.monotonic() - t0 < 10
