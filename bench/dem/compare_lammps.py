#!/usr/bin/python3
"""gelmech vs LAMMPS on the seed's gel scene, in one run: both codes start from the same LAMMPS data file
(gelmech-gel-prep; regenerated when missing, tens of minutes), run the same number of steps with the same model,
dt, skin and wall speed, and are timed in interleaved repetitions so that machine noise affects both:

    repetition r: LAMMPS 1 rank, gelmech 1 thread, LAMMPS 2 ranks (mpirun), gelmech 2 threads [, lammps-law runs]
    (the order is rotated from one repetition to the next)

ns per particle-step = wall time of the timed loop / (steps x all particles, free + wall: LAMMPS' "atoms").
LAMMPS: "Loop time" of the run (setup excluded); gelmech: bench_dem_gel's timed sys.run(steps) (construction,
list build and setup forces excluded). Prints a Markdown table (medians) and writes it with the raw runs to
<work>/table.md and <work>/results.json. Standard library only.

usage: compare_lammps.py [--build DIR] [--data FILE] [--steps 5000] [--reps 3] [--V0 2e-3] [--skin 0.1]
                         [--laws seed,lammps] [--wait-policies default,PASSIVE] [--work DIR] [--lmp lmp]
                         [--mpirun mpirun] [--no-mpi] [--extra-build native=build-native ...]
       compare_lammps.py --summarize <work>/results.json [--max-others 0.2]

Besides the wall time, each run's CPU time is reported (gelmech: CLOCK_PROCESS_CPUTIME_ID over the timed loop;
LAMMPS: Loop time x "% CPU use" x ranks): on a machine shared with other work it is much less inflated than the
wall time, so its ratio is the more stable estimate of the work each code does.

OpenMP's wait policy matters on a shared machine: libgomp's threads spin at barriers by default and run many
times slower when another process wants the core; --wait-policies times gelmech's multi-threaded runs once per
listed OMP_WAIT_POLICY ("default" = as inherited from the environment; "SPIN<n>" = OMP_WAIT_POLICY unset and
GOMP_SPINCOUNT=n: threads spin n iterations, a few microseconds for n = 10000, before they sleep, which keeps
the wake-up cost of back-to-back parallel loops low without burning a shared core for long).
"""
import argparse
import json
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def cpu_seconds():
    """(busy CPU seconds of the whole machine, CPU seconds of our finished children) so far: their difference over
    a run is the CPU that other processes used meanwhile (what the load average cannot separate from ours)."""
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:]]
    busy = (sum(v[:8]) - v[3] - v[4]) / os.sysconf("SC_CLK_TCK")  # all but idle and iowait (guest is in user)
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return busy, ru.ru_utime + ru.ru_stime


def write_table(path, F0):
    """Constant attraction F0 for r < D = 1 as a pair_style table file (the seed's tables: keyword CONST,
    N 2001 R 0.5 1.0, E = F0 (r - 1), F = -F0), as gel.in reads them."""
    n, rlo, rhi = 2001, 0.5, 1.0
    with open(path, "w") as f:
        f.write("# constant attraction F0=%g inside contact (r<D=1)\n\nCONST\nN %d R %g %g\n\n" % (F0, n, rlo, rhi))
        for i in range(n):
            r = rlo + (rhi - rlo) * i / (n - 1)
            f.write("%d %.17g %.17g %.17g\n" % (i + 1, r, F0 * (r - 1.0), -F0))


def parse_lammps_log(text):
    m = re.search(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if not m:
        raise RuntimeError("no 'Loop time' line in the LAMMPS log")
    r = {"seconds": float(m.group(1)), "procs": int(m.group(2)), "steps": int(m.group(3)), "particles": int(m.group(4))}
    for name in ["Pair", "Neigh", "Comm", "Output", "Modify", "Other"]:
        if name == "Other":
            mm = re.search(r"^Other\s*\|\s*\|\s*([\d.eE+-]+)", text, re.M)
            r[name] = float(mm.group(1)) if mm else float("nan")
        else:
            mm = re.search(r"^%s\s*\|\s*[\d.eE+-]+\s*\|\s*([\d.eE+-]+)" % name, text, re.M)
            r[name] = float(mm.group(1)) if mm else float("nan")
    nb = re.search(r"Neighbor list builds = (\d+)", text)
    r["rebuilds"] = int(nb.group(1)) if nb else -1
    rows = re.findall(r"^\s*(\d+)\s+([-\d.eE+]+)\s+([-\d.eE+]+)\s+([-\d.eE+]+)\s*$",
                      text.split("Step")[-1].split("Loop time")[0], re.M)
    r["z_start"] = float(rows[0][2]) if rows else float("nan")
    r["z_end"] = float(rows[-1][2]) if rows else float("nan")
    r["ns_per_particle_step"] = 1e9 * r["seconds"] / (r["steps"] * r["particles"])
    # "65.3% CPU use with 1 MPI tasks x 1 OpenMP threads": CPU time of the loop per rank over its wall time
    cu = re.search(r"([\d.]+)% CPU use with (\d+) MPI tasks x (\d+) OpenMP threads", text)
    r["cpu_seconds"] = r["seconds"] * float(cu.group(1)) / 100.0 * int(cu.group(2)) if cu else float("nan")
    return r


def parse_gelmech(text):
    m = re.search(r"^RESULT (.*)$", text, re.M)
    if not m:
        raise RuntimeError("no RESULT line in bench_dem_gel's output:\n" + text)
    r = {}
    for kv in m.group(1).split():
        k, v = kv.split("=", 1)
        try:
            r[k] = int(v)
        except ValueError:
            try:
                r[k] = float(v)
            except ValueError:
                r[k] = v
    return r


def run(cmd, cwd, env=None, log=None):
    t0 = time.time()
    p = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if log:
        with open(log, "w") as f:
            f.write(p.stdout)
    if p.returncode != 0:
        raise RuntimeError("command failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stdout[-3000:]))
    return p.stdout, time.time() - t0


def make_jobs(laws, policies, no_mpi, labels):
    """(code, ranks or threads, OMP_WAIT_POLICY of a multi-threaded gelmech run) in the order of a repetition."""
    jobs = [("LAMMPS", 1, ""), ("gelmech:" + laws[0], 1, "")]
    if not no_mpi:
        jobs.append(("LAMMPS", 2, ""))
    jobs += [("gelmech:" + laws[0], 2, pol) for pol in policies]
    for law in laws[1:]:
        jobs += [("gelmech:" + law, 1, "")] + [("gelmech:" + law, 2, pol) for pol in policies]
    for label in labels:
        code = "gelmech[%s]:%s" % (label, laws[0])
        jobs += [(code, 1, "")] + [(code, 2, pol) for pol in policies]
    return jobs


def tables(results, jobs, laws, policies, benches, no_mpi, reps, steps, V0, skin, end_load, note=""):
    """The Markdown tables (per code: runs, median, spread, CPU time, load; the ratios) of a list of runs."""
    def sel(code, par, pol):
        return [r for r in results if r["code"] == code and r["par"] == par and r["policy"] == pol]

    def med(code, par, pol="", key="ns_per_particle_step"):
        v = [r[key] for r in sel(code, par, pol)]
        return statistics.median(v) if v else float("nan")

    lines = []
    out = lines.append
    out("| code | ranks/threads | OMP_WAIT_POLICY | runs (ns/particle-step, wall) | **median** | spread (max-min)/median "
        "| CPU ns/particle-step (median) | z start -> end | rebuilds | load avg 1 min (median, before runs) "
        "| other processes (cores, median) | LAMMPS breakdown (Pair / Neigh / Comm / Modify / Other, ns) |")
    out("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for code, par, pol in jobs:
        rs = sel(code, par, pol)
        if not rs:
            continue
        ns = [r["ns_per_particle_step"] for r in rs]
        runs = ", ".join("%.1f" % v for v in ns)
        br = ""
        if code == "LAMMPS":
            f = 1e9 / (rs[0]["steps"] * rs[0]["particles"])
            br = " / ".join("%.0f" % (statistics.median([r[k] for r in rs]) * f) for k in ["Pair", "Neigh", "Comm", "Modify", "Other"])
        if code == "LAMMPS":
            name = code
        elif code.startswith("gelmech["):
            name = "gelmech (%s law, %s build)" % (code.split(":")[1], code.split(":")[0][len("gelmech["):-1])
        else:
            name = "gelmech (%s law)" % code.split(":")[1]
        out("| %s | %d | %s | %s | **%.1f** | %.0f %% | %.1f | %.3f -> %.3f | %d | %.2f | %.2f | %s |" % (
            name, par, pol or "-", runs, med(code, par, pol), 100.0 * (max(ns) - min(ns)) / statistics.median(ns),
            med(code, par, pol, "cpu_ns_per_particle_step"), rs[0]["z_start"], statistics.median([r["z_end"] for r in rs]),
            statistics.median([r["rebuilds"] for r in rs]),
            statistics.median([float(r["load_before"].split()[0]) for r in rs]),
            statistics.median([r["others_cores"] for r in rs]), br))
    out("")
    g1 = "gelmech:" + laws[0]
    cpu = "cpu_ns_per_particle_step"
    out("| ratio | wall time (medians) | CPU time (medians) | target |")
    out("|---|---|---|---|")
    out("| LAMMPS 1 rank / gelmech (%s) 1 thread | **%.2f x** | %.2f x | >= 3 x |"
        % (laws[0], med("LAMMPS", 1) / med(g1, 1), med("LAMMPS", 1, "", cpu) / med(g1, 1, "", cpu)))
    for pol in policies:
        out("| gelmech (%s) speed-up 1 -> 2 threads, OMP_WAIT_POLICY %s | **%.2f x** | (CPU time 2 threads / 1 thread: "
            "%.2f) | >= 1.8 x |" % (laws[0], pol, med(g1, 1) / med(g1, 2, pol), med(g1, 2, pol, cpu) / med(g1, 1, "", cpu)))
    if not no_mpi:
        for pol in policies:
            out("| LAMMPS 2 ranks / gelmech (%s) 2 threads, OMP_WAIT_POLICY %s | %.2f x | %.2f x | |"
                % (laws[0], pol, med("LAMMPS", 2) / med(g1, 2, pol), med("LAMMPS", 2, "", cpu) / med(g1, 2, pol, cpu)))
        out("| LAMMPS speed-up 1 -> 2 ranks | %.2f x | | |" % (med("LAMMPS", 1) / med("LAMMPS", 2)))
    for law in laws[1:]:
        gl = "gelmech:" + law
        out("| LAMMPS 1 rank / gelmech (%s) 1 thread | %.2f x | %.2f x | |"
            % (law, med("LAMMPS", 1) / med(gl, 1), med("LAMMPS", 1, "", cpu) / med(gl, 1, "", cpu)))
        for pol in policies:
            out("| gelmech (%s) speed-up 1 -> 2 threads, OMP_WAIT_POLICY %s | %.2f x | | |"
                % (law, pol, med(gl, 1) / med(gl, 2, pol)))
    for label in list(benches)[1:]:
        gl = "gelmech[%s]:%s" % (label, laws[0])
        out("| LAMMPS 1 rank / gelmech (%s, %s build) 1 thread | %.2f x | %.2f x | |"
            % (laws[0], label, med("LAMMPS", 1) / med(gl, 1), med("LAMMPS", 1, "", cpu) / med(gl, 1, "", cpu)))
        for pol in policies:
            out("| gelmech (%s, %s build) speed-up 1 -> 2 threads, OMP_WAIT_POLICY %s | %.2f x | | |"
                % (laws[0], label, pol, med(gl, 1) / med(gl, 2, pol)))
    # the ratio within each repetition (both codes in the same minute of machine load)
    per_rep = []
    for rep in range(1, reps + 1):
        l1 = [r for r in sel("LAMMPS", 1, "") if r["rep"] == rep]
        g = [r for r in sel(g1, 1, "") if r["rep"] == rep]
        if l1 and g:
            per_rep.append(l1[0]["ns_per_particle_step"] / g[0]["ns_per_particle_step"])
    if per_rep:
        out("")
        out("LAMMPS 1 rank / gelmech 1 thread within each repetition: %s (median %.2f x)."
            % (", ".join("%.2f" % v for v in per_rep), statistics.median(per_rep)))
    out("")
    out("N = %d particles (free + wall), %d steps per run, %d interleaved repetitions, V0 = %g, skin = %g, dt = 0.05; "
        "load average (1/5/15 min) at start %s, at end %s. gelmech binaries: %s.%s" % (
            results[0]["particles"], steps, reps, V0, skin, results[0]["load_before"], end_load,
            ", ".join("%s%s" % (k + "=" if k else "", v) for k, v in benches.items()), note))
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(REPO, "build"), help="gelmech build directory")
    ap.add_argument("--data", default=None, help="gel data file [<build>/bench/dem/data/n20000.data]")
    ap.add_argument("--N", type=int, default=20000, help="free particles, when the data file is regenerated")
    ap.add_argument("--L", type=float, default=30.0, help="box length, when the data file is regenerated")
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--V0", type=float, default=2e-3, help="wall speed in the timed window (both codes)")
    ap.add_argument("--skin", type=float, default=0.1)
    ap.add_argument("--F0", type=float, default=0.005)
    ap.add_argument("--laws", default="seed,lammps", help="gelmech laws to time (seed: contact::seed_law; "
                    "lammps: contact::lammps_law, gel.in's model exactly)")
    ap.add_argument("--wait-policies", default="default", help="OMP_WAIT_POLICY values for gelmech's 2-thread "
                    "runs, comma-separated; 'default' = inherited, 'SPIN<n>' = GOMP_SPINCOUNT=n")
    ap.add_argument("--work", default=None, help="work directory [<build>/bench/dem/compare]")
    ap.add_argument("--lmp", default="lmp")
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--no-mpi", action="store_true", help="skip the 2-rank LAMMPS runs")
    ap.add_argument("--extra-build", action="append", default=[], metavar="LABEL=DIR",
                    help="also time the first law's bench_dem_gel of another build directory (e.g. native=build-native, "
                    "configured with -DCMAKE_CXX_FLAGS=-march=native), 1 and 2 threads, interleaved with the rest")
    ap.add_argument("--summarize", metavar="RESULTS_JSON", help="only print the tables of a finished run's "
                    "results.json (no runs)")
    ap.add_argument("--max-others", type=float, default=None, metavar="CORES", help="with --summarize: keep only "
                    "the runs during which other processes used at most CORES cores (the quiet moments of a shared "
                    "machine)")
    a = ap.parse_args()

    if a.summarize:
        with open(a.summarize) as f:
            d = json.load(f)
        g = d["args"]
        results = d["results"]
        n_all = len(results)
        note = ""
        if a.max_others is not None:
            results = [r for r in results if r["others_cores"] <= a.max_others]
            note = " Only the %d of %d runs during which other processes used <= %g cores." % (
                len(results), n_all, a.max_others)
        if not results:
            sys.exit("no runs left")
        benches = d.get("benches") or dict([("", "bench_dem_gel")] + [
            (eb.partition("=")[0], eb.partition("=")[2]) for eb in g.get("extra_build", [])])
        laws = [x for x in g["laws"].split(",") if x]
        policies = [x for x in g["wait_policies"].split(",") if x]
        jobs = make_jobs(laws, policies, g["no_mpi"], list(benches)[1:])
        print(tables(results, jobs, laws, policies, benches, g["no_mpi"], g["reps"], g["steps"], g["V0"], g["skin"],
                     results[-1]["load_after"], note))
        return

    build = os.path.abspath(a.build)
    exe_dir = os.path.join(build, "bench", "dem")
    bench = os.path.join(exe_dir, "bench_dem_gel")
    prep = os.path.join(exe_dir, "gelmech-gel-prep")
    for exe in (bench, prep):
        if not os.access(exe, os.X_OK):
            sys.exit("%s not built: cmake --build %s --target bench_dem_gel gelmech-gel-prep" % (exe, build))
    benches = {"": bench}
    for eb in a.extra_build:
        label, _, d = eb.partition("=")
        exe = os.path.join(os.path.abspath(d), "bench", "dem", "bench_dem_gel")
        if not label or not os.access(exe, os.X_OK):
            sys.exit("--extra-build %s: expected LABEL=DIR with DIR/bench/dem/bench_dem_gel built" % eb)
        benches[label] = exe
    lmp = shutil.which(a.lmp)
    if not lmp:
        sys.exit("LAMMPS (%s) not found" % a.lmp)
    data = os.path.abspath(a.data or os.path.join(exe_dir, "data", "n%d.data" % a.N))
    work = os.path.abspath(a.work or os.path.join(exe_dir, "compare"))
    os.makedirs(work, exist_ok=True)

    if not os.path.exists(data):
        os.makedirs(os.path.dirname(data), exist_ok=True)
        print("# %s is missing: running gelmech-gel-prep (N = %d, L = %g; tens of minutes)" % (data, a.N, a.L), flush=True)
        subprocess.run([prep, "-N", str(a.N), "-L", str(a.L), "-o", data], check=True)

    table = os.path.join(work, "attr_F0%g.table" % a.F0)
    write_table(table, a.F0)
    lmp_in = os.path.join(work, "gel_bench.in")
    shutil.copyfile(os.path.join(HERE, "lammps", "gel_bench.in"), lmp_in)

    env1 = dict(os.environ, OMP_NUM_THREADS="1")
    lmp_vars = ["-var", "data", data, "-var", "table", table, "-var", "nsteps", str(a.steps),
                "-var", "skin", repr(a.skin), "-var", "V0", repr(a.V0)]
    mpi = [a.mpirun, "-np", "2"]
    if os.geteuid() == 0:
        mpi.append("--allow-run-as-root")
    laws = [x for x in a.laws.split(",") if x]

    policies = [x for x in a.wait_policies.split(",") if x]
    jobs = make_jobs(laws, policies, a.no_mpi, list(benches)[1:])

    print("# data: %s\n# work: %s\n# steps %d, reps %d, V0 %g, skin %g; load average at start: %s"
          % (data, work, a.steps, a.reps, a.V0, a.skin, loadavg()), flush=True)
    results = []
    for rep in range(1, a.reps + 1):
        k = (rep - 1) % len(jobs)
        for code, par, pol in jobs[k:] + jobs[:k]:
            load0 = loadavg()
            busy0, ours0 = cpu_seconds()
            t0 = time.time()
            if code == "LAMMPS":
                log = os.path.join(work, "lmp_np%d_r%d.log" % (par, rep))
                cmd = ([lmp] if par == 1 else mpi + [lmp]) + ["-in", lmp_in, "-log", log, "-screen", "none"] + lmp_vars
                run(cmd, work, env1)
                with open(log) as f:
                    r = parse_lammps_log(f.read())
            else:
                law = code.split(":", 1)[1]
                label = code.split(":", 1)[0][len("gelmech["):-1] if code.startswith("gelmech[") else ""
                cmd = [benches[label], data, "--steps", str(a.steps), "--threads", str(par), "--reps", "1", "--law", law,
                       "--V0", repr(a.V0), "--skin", repr(a.skin)]
                env = dict(os.environ)
                if pol.startswith("SPIN"):  # libgomp's default policy with a bounded spin: GOMP_SPINCOUNT
                    env.pop("OMP_WAIT_POLICY", None)
                    env["GOMP_SPINCOUNT"] = pol[len("SPIN"):]
                elif pol and pol != "default":
                    env["OMP_WAIT_POLICY"] = pol
                out, _ = run(cmd, work, env, os.path.join(work, "gelmech%s_%s_t%d%s_r%d.log" % (label, law, par, pol, rep)))
                r = parse_gelmech(out)
            busy1, ours1 = cpu_seconds()
            wall = time.time() - t0
            r["cpu_ns_per_particle_step"] = 1e9 * r["cpu_seconds"] / (r["steps"] * r["particles"])
            r.update(code=code, par=par, policy=pol, rep=rep, load_before=load0, load_after=loadavg(),
                     others_cores=max(0.0, (busy1 - busy0) - (ours1 - ours0)) / wall, our_cores=(ours1 - ours0) / wall)
            results.append(r)
            print("  rep %d  %-15s %d %-9s %-8s: %8.1f ns/particle-step, CPU %6.1f  (%.1f s, z %.3f -> %.3f, %d rebuilds, "
                  "load %s, other processes %.2f cores)"
                  % (rep, code, par, "rank(s)" if code == "LAMMPS" else "thread(s)", pol, r["ns_per_particle_step"],
                     r["cpu_ns_per_particle_step"], r["seconds"], r["z_start"], r["z_end"], r["rebuilds"], r["load_after"],
                     r["others_cores"]), flush=True)

    text = tables(results, jobs, laws, policies, benches, a.no_mpi, a.reps, a.steps, a.V0, a.skin, loadavg())
    print()
    print(text)
    with open(os.path.join(work, "table.md"), "w") as f:
        f.write(text + "\n")
    with open(os.path.join(work, "results.json"), "w") as f:
        json.dump({"args": vars(a), "data": data, "benches": benches, "results": results}, f, indent=1)


if __name__ == "__main__":
    main()
