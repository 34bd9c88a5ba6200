#!/usr/bin/python3
"""Self instruction counts (Ir) of a callgrind profile per gelmech source function, inlined code included.

The DEM kernel is one inlined loop nest per OpenMP region: callgrind's per-symbol view only says
"compute_forces", and its per-line view names the innermost file (an Eigen or SSE header) of each instruction.
This script asks the debug information for the whole inline chain of every instruction address (addr2line -i)
and charges the instruction to the innermost frame that lies in gelmech's own headers (include/gelmech/...),
so Eigen's cross product inside the tangential piece counts as cundall_strack::apply. A function with several
OpenMP regions (compute_forces: the pair loop, then the gather) is split by region: "compute_forces #1", "#2".
Instructions outside gelmech (libgomp, libc, libm) are listed by library and symbol.

Record with instruction-level data, on a -g build, preferably non-PIE (-fno-pie -no-pie: absolute addresses):
    valgrind --tool=callgrind --instr-atstart=no --dump-instr=yes --compress-strings=no --compress-pos=no \\
             --callgrind-out-file=cg.out <program> ...
    callgrind_by_source.py cg.out --binary <program> [--top 30] [--per UNITS]
--per divides every count by UNITS (e.g. steps x particles: instructions per particle-step). Standard library
and binutils' addr2line only."""
import argparse
import collections
import os
import re
import subprocess



def short_name(fn):
    """gelmech::contact::tangential::cundall_strack<double, seed_convention>::apply<true>(...) -> cundall_strack::apply"""
    s = fn.split("(")[0] if "(" in fn and not fn.startswith("operator") else fn
    depth, out = 0, []
    for ch in s:  # drop template arguments
        if ch == "<":
            depth += 1
        elif ch == ">":
            depth -= 1
        elif depth == 0:
            out.append(ch)
    parts = [p for p in "".join(out).split("::") if p]
    return "::".join(parts[-2:]) if len(parts) >= 2 else (parts[0] if parts else fn)


_sources = {}


def omp_region(path, line, function):
    """Index (1-based) of the last `GELMECH_OMP(` pragma between the definition of `function` and `line`."""
    if path not in _sources:
        try:
            with open(path, errors="replace") as f:
                _sources[path] = f.read().split("\n")
        except OSError:
            _sources[path] = []
    text = _sources[path]
    name = function.split("::")[-1]
    define = re.compile(r"\b%s\s*\([^;]*\)\s*(?:const\s*)?(?:noexcept\s*)?\{\s*$" % re.escape(name))
    start = next((i for i in range(min(line, len(text)), 0, -1) if define.search(text[i - 1])), None)
    if start is None:
        return 0
    return sum(1 for i in range(start, line + 1) if "GELMECH_OMP(" in text[i - 1])


def parse_profile(path):
    """(cost per (object, address), cost per (object, symbol), total) from a callgrind file with --dump-instr=yes."""
    by_addr = collections.Counter()
    by_sym = collections.Counter()
    ob = fn = None
    skip_next = False
    total = 0
    with open(path, errors="replace") as f:
        for raw in f:
            line = raw.rstrip("\n")
            if not line:
                continue
            if line.startswith("ob="):
                ob = line[3:].strip()
            elif line.startswith("fn="):
                fn = line[3:].strip()
            elif line.startswith("calls="):
                skip_next = True  # the next cost line is the call's inclusive cost
            elif line.startswith("0x") or line[0].isdigit():
                if skip_next:
                    skip_next = False
                    continue
                parts = line.split()
                if len(parts) < 3 or not parts[0].startswith("0x"):
                    continue
                n = int(parts[-1])
                by_addr[(ob, int(parts[0], 16))] += n
                by_sym[(ob, fn)] += n
                total += n
    return by_addr, by_sym, total


def inline_chains(binary, addrs):
    """address -> [(function, file, line)] innermost first, from addr2line -a -i -f -C."""
    if not addrs:
        return {}
    inp = "\n".join("0x%x" % a for a in addrs) + "\n"
    out = subprocess.run(["addr2line", "-a", "-i", "-f", "-C", "-e", binary], input=inp, capture_output=True,
                         text=True, check=True).stdout.split("\n")
    chains, cur, i = {}, None, 0
    while i < len(out):
        t = out[i]
        if re.fullmatch(r"0x[0-9a-f]+", t):
            cur = int(t, 16)
            chains[cur] = []
            i += 1
            continue
        if cur is not None and i + 1 < len(out):
            loc = out[i + 1]
            m = re.match(r"(.*):(\d+|\?)", loc)
            path, ln = (m.group(1), int(m.group(2)) if m.group(2).isdigit() else 0) if m else (loc, 0)
            chains[cur].append((t, path, ln))
            i += 2
        else:
            i += 1
    return chains


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("profile")
    ap.add_argument("--binary", required=True, help="the profiled executable (with debug information)")
    ap.add_argument("--top", type=int, default=30)
    ap.add_argument("--per", type=float, default=0, help="divide counts by this (e.g. steps x particles)")
    a = ap.parse_args()

    by_addr, by_sym, total = parse_profile(a.profile)
    exe = os.path.realpath(a.binary)
    ours = [addr for (ob, addr) in by_addr if ob and os.path.realpath(ob) == exe]
    chains = inline_chains(exe, ours)
    by_piece = collections.Counter()
    for (ob, addr), n in by_addr.items():
        label = None
        if ob and os.path.realpath(ob) == exe:
            for fn, path, ln in chains.get(addr, []):
                if "include/gelmech/" in path:
                    src = path.split("include/gelmech/")[1]
                    name = short_name(fn)
                    k = omp_region(path, ln, name) if "compute_forces" in name else 0
                    label = "%s  (%s)" % (name + (" #%d" % k if k else ""), src)
                    break
            if label is None:
                fr = chains.get(addr)
                label = "%s  (%s)" % (short_name(fr[-1][0]) if fr else "?", "other code of the program")
        else:
            label = "%s  (%s)" % ("*", os.path.basename(ob or "?"))
        by_piece[label] += n

    scale = a.per if a.per > 0 else 1.0
    unit = "Ir per unit" if a.per > 0 else "Ir"
    print("total Ir in the profile: %.4g%s\n" % (total, " = %.1f per unit" % (total / a.per) if a.per > 0 else ""))
    print("| share | %s | gelmech function (innermost gelmech frame of the inline chain) |" % unit)
    print("|---:|---:|---|")
    for label, n in by_piece.most_common(a.top):
        print("| %5.1f %% | %.4g | %s |" % (100.0 * n / total, n / scale, label))
    print()
    print("| share | %s | symbol (callgrind's own view) |" % unit)
    print("|---:|---:|---|")
    for (ob, fn), n in by_sym.most_common(min(a.top, 15)):
        print("| %5.1f %% | %.4g | %s (%s) |" % (100.0 * n / total, n / scale, short_name(fn or "?"), os.path.basename(ob or "?")))


if __name__ == "__main__":
    main()
