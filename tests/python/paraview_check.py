"""ParaView's own XDMF reader on hdisim's XDMF files (run by pvpython, ctest
Python.paraview, registered only where ParaView's pvpython is installed): a steady
solve's fields and a run's snapshots open with every array, on the slider's grid, with
the values of the CSV fields and history.csv."""
import csv
import os
import subprocess
import sys
import tempfile

from paraview.simple import XDMFReader, servermanager
from vtk.util.numpy_support import vtk_to_numpy
import numpy as np

BIN = os.environ["HDISIM_BIN"]
CONFIG = os.path.join(os.environ["HDISIM_SOURCE_DIR"], "configs", "femto_mtp.toml")
SMALL = ["--set", "grid.nx=33", "--set", "grid.ny=33", "--set", "output.plots=false"]


def cli(*args):
    subprocess.run([BIN, *args], check=True, stdout=subprocess.DEVNULL)


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


def open_xdmf(path, time=None):
    reader = XDMFReader(FileNames=[path])
    reader.UpdatePipeline(time) if time is not None else reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    arrays = {data.GetPointData().GetArrayName(i): vtk_to_numpy(data.GetPointData().GetArray(i))
              for i in range(data.GetPointData().GetNumberOfArrays())}
    return reader, data, arrays


def check(condition, what):
    if not condition:
        sys.exit("FAILED: " + what)


with tempfile.TemporaryDirectory() as tmp:
    cli("steady", CONFIG, *SMALL, "-o", os.path.join(tmp, "steady"))
    fields = read_csv(os.path.join(tmp, "steady", "steady_fields.csv"))
    _, data, arrays = open_xdmf(os.path.join(tmp, "steady", "steady_fields.xmf"))
    check(data.GetNumberOfPoints() == 33 * 33 and data.GetNumberOfCells() == 32 * 32, "steady grid")
    points = vtk_to_numpy(data.GetPoints().GetData())
    check(np.allclose(points[:, 0], fields["x_m"], rtol=5e-9, atol=0), "steady x_m")
    for name in ("p_Pa", "h_m", "contact_Pa"):
        check(name in arrays and np.allclose(arrays[name], fields[name], rtol=5e-9, atol=1e-300), "steady " + name)
    check(arrays["contact_Pa"].max() > 1e5, "the pad touches the disk")

    run = os.path.join(tmp, "run")
    cli("run", CONFIG, *SMALL, "--set", "dynamics.t_end_s=2.5e-6", "--set", "dynamics.snapshot_every_s=0.5e-6",
        "--set", "dynamics.progress=false", "-o", run)
    history = read_csv(os.path.join(run, "history.csv"))
    reader, _, _ = open_xdmf(os.path.join(run, "snapshots.xmf"))
    times = list(reader.TimestepValues)
    check(len(times) == 5, "5 snapshot times, got %d" % len(times))
    for t in times:
        _, data, arrays = open_xdmf(os.path.join(run, "snapshots.xmf"), t)
        check(data.GetNumberOfPoints() == 33 * 33, "run grid")
        check({"p_Pa", "h_m", "contact_Pa"} <= set(arrays), "run arrays " + str(sorted(arrays)))
        row = int(np.argmin(abs(history["t_s"] - t)))
        check(abs(arrays["h_m"].min() - history["fh_min_m"][row]) <= 1e-9 * history["fh_min_m"][row],
              "smallest spacing at t = %g s" % t)
print("ParaView %s read the steady fields and %d snapshots" % (servermanager.vtkSMProxyManager.GetParaViewSourceVersion(), len(times)))
