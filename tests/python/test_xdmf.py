"""The XDMF files beside the HDF5 fields, read back with meshio as ParaView reads them:
steady's against its CSV fields, a run's snapshots against their HDF5 files and
history.csv."""
import h5py
import meshio
import numpy as np
import pytest

from conftest import CONFIG, RUN_100, SMALL, cli, read_csv, set_args


def test_steady_xdmf_shows_the_csv_fields(tmp_path):
    cli("steady", CONFIG, *set_args(SMALL), "-o", str(tmp_path))
    csv = read_csv(tmp_path / "steady_fields.csv")
    mesh = meshio.read(tmp_path / "steady_fields.xmf")
    assert mesh.points.shape == (33 * 33, 2)
    np.testing.assert_allclose(mesh.points[:, 0], csv["x_m"], rtol=5e-9, atol=0)
    np.testing.assert_allclose(mesh.points[:, 1], csv["y_m"], rtol=5e-9, atol=1e-15)
    assert [c.type for c in mesh.cells] == ["quad"] and len(mesh.cells[0].data) == 32 * 32
    quads = mesh.cells[0].data
    assert quads.min() == 0 and quads.max() == 33 * 33 - 1
    for name in ("p_Pa", "h_m", "contact_Pa", "depth_m", "p_gauge_Pa"):
        np.testing.assert_allclose(mesh.point_data[name].ravel(), csv[name], rtol=5e-9, atol=1e-300, err_msg=name)
    assert mesh.point_data["contact_Pa"].max() > 1e5  # the pad touches the disk


def test_pressure_writes_its_xdmf(tmp_path):
    cli("pressure", CONFIG, *set_args(SMALL), "--set", "attitude.fh_m=15e-9", "-o", str(tmp_path))
    csv = read_csv(tmp_path / "pressure_fields.csv")
    mesh = meshio.read(tmp_path / "pressure_fields.xmf")
    np.testing.assert_allclose(mesh.point_data["p_Pa"].ravel(), csv["p_Pa"], rtol=5e-9)


def test_run_snapshots_xdmf_is_a_time_series(tmp_path):
    over = dict(RUN_100, **{"dynamics.snapshot_every_s": 0.5e-6})  # every 20 steps
    cli("run", CONFIG, *set_args(over), "-o", str(tmp_path))
    history = read_csv(tmp_path / "history.csv")
    with meshio.xdmf.TimeSeriesReader(tmp_path / "snapshots.xmf") as reader:
        points, cells = reader.read_points_cells()
        assert points.shape == (33 * 33, 2) and cells[0].type == "quad"
        assert reader.num_steps == 5
        for k in range(reader.num_steps):
            t, data, _ = reader.read_data(k)
            step = 20 * (k + 1)
            with h5py.File(tmp_path / "snapshots" / f"snapshot_{step:09d}.h5") as f:
                assert t == f.attrs["t_s"]
                for name in ("p_Pa", "h_m", "contact_Pa"):
                    assert np.array_equal(data[name], f[name][()]), name
                np.testing.assert_allclose(points[:33, 0], f["x_m"][()], rtol=0, atol=0)
            row = int(np.argmin(abs(history["t_s"] - t)))
            assert abs(history["t_s"][row] - t) < 1e-12
            # The snapshot's smallest spacing is the history's fh_min_m at that step
            # (12 digits in the CSV).
            assert data["h_m"].min() == pytest.approx(history["fh_min_m"][row], rel=1e-9)
            assert data["contact_Pa"].max() >= 0
