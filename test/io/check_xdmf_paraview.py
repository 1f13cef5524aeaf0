"""Checks with ParaView that a TriMPS particles.xdmf (2D or 3D) opens as a time series, through each
of ParaView's XDMF readers and through OpenDataFile (what the GUI and scripts use by default).
Run by pvpython: pvpython check_xdmf_paraview.py <absolute path of particles.xdmf> <expected.json>
expected.json (written by write_io_samples) lists the times and, in row order, ids, pressures,
points and velocities that each snapshot must hold."""
import json
import os
import sys

from paraview import servermanager
from paraview import simple
from vtk.numpy_interface import dataset_adapter

POINT_ARRAYS = ["pressure", "velocity", "number_density", "kind", "free_surface", "id"]


def open_with(reader_name, path):
    if reader_name == "OpenDataFile":
        return simple.OpenDataFile(path)
    if reader_name == "XDMFReader":
        return simple.XDMFReader(FileNames=[path])
    return getattr(simple, reader_name)(FileName=[path])


def unstructured_grid(data):
    # The Xdmf3 "S" and Xdmf2 readers return the grid itself; others may wrap it in a block.
    while data is not None and data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    return data


def check_reader(reader_name, path, expected, failures):
    def fail(message):
        failures.append(f"{reader_name}: {message}")

    reader = open_with(reader_name, path)
    if reader is None:
        fail("could not open the file")
        return
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    expected_times = [s["time"] for s in expected["snapshots"]]
    if times != expected_times:
        fail(f"time steps {times} != {expected_times}")
        return
    n = expected["particle_count"]
    for snapshot in expected["snapshots"]:
        t = snapshot["time"]
        reader.UpdatePipeline(t)
        grid = unstructured_grid(servermanager.Fetch(reader))
        if grid is None:
            fail(f"t={t}: no data")
            continue
        if grid.GetNumberOfPoints() != n or grid.GetNumberOfCells() != n:
            fail(f"t={t}: {grid.GetNumberOfPoints()} points, {grid.GetNumberOfCells()} cells, expected {n} of each")
            continue
        point_data = grid.GetPointData()
        present = sorted(point_data.GetArrayName(i) for i in range(point_data.GetNumberOfArrays()))
        if present != sorted(POINT_ARRAYS):
            fail(f"t={t}: point arrays {present} != {sorted(POINT_ARRAYS)}")
            continue
        wrapped = dataset_adapter.WrapDataObject(grid)
        arrays = wrapped.PointData
        if [float(p) for p in arrays["pressure"]] != snapshot["pressure"]:
            fail(f"t={t}: pressure {list(arrays['pressure'])} != {snapshot['pressure']}")
        if [int(i) for i in arrays["id"]] != snapshot["id"]:
            fail(f"t={t}: id {list(arrays['id'])} != {snapshot['id']}")
        dimension = expected.get("dimension", 2)
        # ParaView's points have three coordinates: a 2D file's z must read 0.
        points = [[float(c) for c in point[:dimension]] for point in wrapped.Points]
        if points != snapshot["points"] or (dimension == 2 and any(float(z) != 0.0 for _, _, z in wrapped.Points)):
            fail(f"t={t}: points differ from {snapshot['points']}")
        velocity = arrays["velocity"]
        # Xdmf3 keeps the stored components; the Xdmf2 reader pads 2D vectors to 3 with z = 0.
        components = velocity.shape[1]
        if components not in (dimension, 3):
            fail(f"t={t}: velocity has {components} components")
        elif [[float(c) for c in row[:dimension]] for row in velocity] != snapshot["velocity"] or (
                dimension == 2 and components == 3 and any(float(w) != 0.0 for w in velocity[:, 2])):
            fail(f"t={t}: velocity differs from {snapshot['velocity']}")
    print(f"{reader_name} ({reader.GetXMLName()}): {len(times)} time steps read")
    simple.Delete(reader)


def main(path, expected_path):
    if not os.path.isabs(path):
        sys.exit(f"give the .xdmf as an absolute path, got {path}")
    with open(expected_path) as f:
        expected = json.load(f)
    failures = []
    for reader_name in ["OpenDataFile", "Xdmf3ReaderS", "Xdmf3ReaderT", "XDMFReader"]:
        try:
            check_reader(reader_name, path, expected, failures)
        except Exception as error:  # a reader that raises is a failure of that reader, not of the script
            failures.append(f"{reader_name}: {type(error).__name__}: {error}")
    for failure in failures:
        print("FAIL:", failure)
    print("checked", path, "-", "ok" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
