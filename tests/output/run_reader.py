#!/usr/bin/env python3
"""ctest driver of the external-reader tests: writes the fixture files, hands them to a real reader, compares.

    run_reader.py vtk    <fixture exe> <out dir>   VTK's vtkXMLPolyDataReader (check_vtk.py)
    run_reader.py lammps <fixture exe> <out dir>   LAMMPS' read_dump (read_dump.lmp, then compare_dump.py)
    run_reader.py gsd    <fixture exe> <out dir>   the gsd package's readers of GSD trajectories (check_gsd.py)

Exits 77 (ctest: skipped) when the reader is not installed. A Python script rather than a `cmake -P` one because
cmake -P can only exit with 77 from CMake 3.29 on (cmake_language(EXIT)); Debian 12 has 3.25.
"""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def python_with(module):
    """An interpreter that imports the module: this one, else the system one (Debian's python3-vtk9,
    python3-paraview and python3-gsd install into /usr/lib/python3, which a pyenv or venv python3 first on PATH
    does not see)."""
    for py in (sys.executable, "/usr/bin/python3", shutil.which("python3")):
        if py and os.path.exists(py):
            if subprocess.run([py, "-c", "import " + module], capture_output=True).returncode == 0:
                return py
    return None


def run(cmd, cwd=None):
    print("+", " ".join(cmd), flush=True)
    return subprocess.run(cmd, cwd=cwd).returncode


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("vtk", "lammps", "gsd"):
        print(__doc__)
        return 2
    reader, fixture, out = sys.argv[1:]
    if reader in ("vtk", "gsd"):
        py = python_with(reader + (".hoomd" if reader == "gsd" else ""))
        if py is None:
            package = "python3-vtk9" if reader == "vtk" else "python3-gsd"
            print(f"run_reader.py: no python3 imports {reader} (Debian: apt-get install {package}): skipped")
            return 77
    else:
        lmp = shutil.which("lmp")
        if lmp is None:
            print("run_reader.py: lmp not installed (Debian: apt-get install lammps): skipped")
            return 77
    shutil.rmtree(out, ignore_errors=True)
    if run([fixture, out]) != 0:
        print("run_reader.py: output_reader_fixture failed")
        return 1
    if reader in ("vtk", "gsd"):
        return run([py, os.path.join(HERE, f"check_{reader}.py"), os.path.join(out, reader)])
    work = os.path.join(out, "lammps")
    if run([lmp, "-in", os.path.join(HERE, "read_dump.lmp"), "-log", "lammps.log", "-screen", "none"], cwd=work) != 0:
        with open(os.path.join(work, "lammps.log")) as f:
            print(f.read())
        print("run_reader.py: lmp failed reading the dumps")
        return 1
    return run([sys.executable, os.path.join(HERE, "compare_dump.py"), work])


if __name__ == "__main__":
    sys.exit(main())
