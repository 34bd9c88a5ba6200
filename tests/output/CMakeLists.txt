# Output writers (gelmech::io: atomic files, CSV, LAMMPS dump, VTK).
gelmech_add_test(output SOURCES test_atomic_file.cpp test_csv.cpp test_lammps_dump.cpp test_vtk.cpp LABELS output)
