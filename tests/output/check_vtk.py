#!/usr/bin/env python3
"""Reads gelmech's .vtp and .pvd files (particles and a contact network) with VTK's own vtkXMLPolyDataReader and compares every value exactly
with the CSV written beside them by output_reader_fixture (the same numbers at max_digits10 digits).

    check_vtk.py <dir>     (the fixture's vtk/ directory)

With ParaView's Python (python3-paraview) the .pvd is also opened by ParaView's PVDReader; without it the
collection is checked as XML and each of its files read by VTK. Exit 0 = all equal, 1 = a mismatch,
77 = VTK's Python module is not installed (ctest reports a skip).
"""
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

try:
    import vtk
except ImportError:
    print("check_vtk.py: python module vtk not found (Debian: apt-get install python3-vtk9)")
    sys.exit(77)

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def expected_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_polydata(path):
    """vtkXMLPolyDataReader output; errors and warnings VTK reports count as failures."""
    reader = vtk.vtkXMLPolyDataReader()
    messages = []

    def on_message(obj, event):
        messages.append(event)

    reader.AddObserver("ErrorEvent", on_message)
    reader.AddObserver("WarningEvent", on_message)
    reader.GetExecutive().AddObserver("ErrorEvent", on_message)
    check(reader.CanReadFile(path), f"{path}: vtkXMLPolyDataReader cannot read it")
    reader.SetFileName(path)
    reader.Update()
    check(not messages, f"{path}: VTK reported {messages}")
    return reader.GetOutput()


def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


def check_particles(vtp, csv_path, time=None):
    rows = expected_rows(csv_path)
    pd = read_polydata(vtp)
    n = len(rows)
    name = os.path.basename(vtp)
    check(pd.GetNumberOfPoints() == n, f"{name}: {pd.GetNumberOfPoints()} points, expected {n}")
    check(pd.GetNumberOfVerts() == n, f"{name}: {pd.GetNumberOfVerts()} vertex cells, expected {n}")
    check(pd.GetNumberOfCells() == n, f"{name}: {pd.GetNumberOfCells()} cells, expected {n}")
    point_data = pd.GetPointData()
    arrays = {point_data.GetArrayName(k) for k in range(point_data.GetNumberOfArrays())}
    want = {"radius", "velocity", "coordination", "id", "group", "stress_zz", "cluster"}
    check(arrays == want, f"{name}: point arrays {sorted(arrays)}, expected {sorted(want)}")
    if arrays != want:
        return
    radius, velocity = point_data.GetArray("radius"), point_data.GetArray("velocity")
    coordination, ids, group = point_data.GetArray("coordination"), point_data.GetArray("id"), point_data.GetArray("group")
    check(velocity.GetNumberOfComponents() == 3, f"{name}: velocity has {velocity.GetNumberOfComponents()} components")
    check(coordination.GetDataType() == vtk.VTK_INT, f"{name}: coordination is {coordination.GetDataTypeAsString()}, not int")
    check(ids.GetDataTypeSize() == 8 and ids.GetDataType() in (vtk.VTK_LONG, vtk.VTK_LONG_LONG, vtk.VTK_ID_TYPE),
          f"{name}: id is {ids.GetDataTypeAsString()}, not a 64-bit integer")
    for i, r in enumerate(rows):
        x = pd.GetPoint(i)  # Float32 points come back as the exact double of the float
        for k, c in enumerate("xyz"):
            check(x[k] == float(r[c]), f"{name}: point {i} {c} = {x[k]!r}, expected {r[c]}")
        v = velocity.GetTuple3(i)
        for k, c in enumerate(("vx", "vy", "vz")):
            check(v[k] == float(r[c]), f"{name}: point {i} {c} = {v[k]!r}, expected {r[c]}")
        check(radius.GetValue(i) == float(r["radius"]), f"{name}: point {i} radius = {radius.GetValue(i)!r}, expected {r['radius']}")
        check(coordination.GetValue(i) == int(r["coordination"]),
              f"{name}: point {i} coordination = {coordination.GetValue(i)}, expected {r['coordination']}")
        check(ids.GetValue(i) == int(r["id"]), f"{name}: point {i} id = {ids.GetValue(i)}, expected {r['id']}")
        check(group.GetValue(i) == int(r["group"]), f"{name}: point {i} group = {group.GetValue(i)}, expected {r['group']}")
        for extra in ("stress_zz", "cluster"):
            got = point_data.GetArray(extra).GetValue(i)
            check(same(got, float(r[extra])), f"{name}: point {i} {extra} = {got!r}, expected {r[extra]}")
    if time is not None:
        tv = pd.GetFieldData().GetArray("TimeValue")
        check(tv is not None and tv.GetValue(0) == time, f"{name}: TimeValue missing or not {time}")


def check_contacts(vtp, csv_path, time):
    """The contact network: line c joins point 2c (x_i) and 2c + 1 (x_i + branch, one double addition), with the
    cell arrays normal_force, tangential_force, overlap, id_i, id_j."""
    rows = expected_rows(csv_path)
    pd = read_polydata(vtp)
    n = len(rows)
    name = os.path.basename(vtp)
    check(pd.GetNumberOfPoints() == 2 * n, f"{name}: {pd.GetNumberOfPoints()} points, expected {2 * n}")
    check(pd.GetNumberOfLines() == n and pd.GetNumberOfCells() == n, f"{name}: {pd.GetNumberOfLines()} lines")
    cd = pd.GetCellData()
    arrays = {cd.GetArrayName(k) for k in range(cd.GetNumberOfArrays())}
    want = {"normal_force", "tangential_force", "overlap", "id_i", "id_j"}
    check(arrays == want, f"{name}: cell arrays {sorted(arrays)}, expected {sorted(want)}")
    if arrays != want or pd.GetNumberOfCells() != n:
        return
    for c, r in enumerate(rows):
        ids = vtk.vtkIdList()
        pd.GetCellPoints(c, ids)
        check(ids.GetNumberOfIds() == 2, f"{name}: line {c} has {ids.GetNumberOfIds()} points")
        if ids.GetNumberOfIds() != 2:
            continue
        a, b = pd.GetPoint(ids.GetId(0)), pd.GetPoint(ids.GetId(1))
        for k, col in enumerate("xyz"):
            xi = float(r[col + "i"])
            check(a[k] == xi, f"{name}: line {c} start {col} = {a[k]!r}, expected {xi!r}")
            xj = xi + float(r["b" + col])
            check(b[k] == xj, f"{name}: line {c} end {col} = {b[k]!r}, expected {xj!r}")
        for key in ("normal_force", "tangential_force", "overlap"):
            got = cd.GetArray(key).GetValue(c)
            check(got == float(r[key]), f"{name}: line {c} {key} = {got!r}, expected {r[key]}")
        for key in ("id_i", "id_j"):
            got = cd.GetArray(key).GetValue(c)
            check(got == int(r[key]), f"{name}: line {c} {key} = {got}, expected {r[key]}")
    tv = pd.GetFieldData().GetArray("TimeValue")
    check(tv is not None and tv.GetValue(0) == time, f"{name}: TimeValue missing or not {time}")


def check_series(directory):
    pvd = os.path.join(directory, "series.pvd")
    root = ET.parse(pvd).getroot()
    check(root.tag == "VTKFile" and root.get("type") == "Collection", "series.pvd: not a VTK Collection")
    datasets = root.findall("./Collection/DataSet")
    times = [float(d.get("timestep")) for d in datasets]
    check(times == [0.0, 0.125, 0.25], f"series.pvd: times {times}")
    for k, d in enumerate(datasets):
        check_particles(os.path.join(directory, d.get("file")), os.path.join(directory, f"series_{k}.csv"), times[k])
    try:
        from paraview import simple  # ParaView's reader of collections, when ParaView's Python is installed
    except ImportError:
        print("check_vtk.py: paraview.simple not available; series.pvd checked as XML and by vtkXMLPolyDataReader")
        return
    reader = simple.PVDReader(FileName=pvd)
    check(list(reader.TimestepValues) == [0.0, 0.125, 0.25], f"PVDReader: times {list(reader.TimestepValues)}")
    for k, t in enumerate([0.0, 0.125, 0.25]):
        reader.UpdatePipeline(t)
        n = reader.GetDataInformation().GetNumberOfPoints()
        check(n == 7 + k, f"PVDReader: {n} points at t = {t}, expected {7 + k}")
    print("check_vtk.py: series.pvd also read by ParaView's PVDReader")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    d = sys.argv[1]
    print(f"check_vtk.py: VTK {vtk.vtkVersion.GetVTKVersion()}")
    check_particles(os.path.join(d, "particles.vtp"), os.path.join(d, "particles.csv"), 1.5)
    check_particles(os.path.join(d, "particles_float.vtp"), os.path.join(d, "particles_float.csv"), 1.5)
    empty = read_polydata(os.path.join(d, "empty.vtp"))
    check(empty.GetNumberOfPoints() == 0, "empty.vtp: points present")
    check_contacts(os.path.join(d, "contacts.vtp"), os.path.join(d, "contacts.csv"), 2.5)
    check_series(d)
    for f in failures[:50]:
        print("MISMATCH", f)
    if failures:
        print(f"check_vtk.py: {len(failures)} mismatches")
        return 1
    print("check_vtk.py: all values equal")
    return 0


if __name__ == "__main__":
    sys.exit(main())
