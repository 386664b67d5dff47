"""Steady, pressure and modes from Python against the CLI's JSON and field files."""
import os

import numpy as np

from conftest import CONFIG, SMALL, cli, read_csv, read_json, set_args, without

WALL = ("wall_s",)


def test_steady_equals_cli_steady_json(hdisim_module, tmp_path):
    cli("steady", CONFIG, *set_args(SMALL), "-o", str(tmp_path))
    expected = read_json(tmp_path / "steady.json")
    got = hdisim_module.load(CONFIG, set=SMALL).steady()
    assert got.converged
    # Every field, every digit: the same solve in the same library.
    assert without(got.data, *WALL) == without(expected, *WALL)
    assert got.fh_min_m == expected["fh_min_m"] and got["pitch_rad"] == expected["pitch_rad"]


def test_steady_fields_equal_cli_csv_without_copy(hdisim_module, tmp_path):
    cli("steady", CONFIG, *set_args(SMALL), "-o", str(tmp_path))
    csv = read_csv(tmp_path / "steady_fields.csv")
    r = hdisim_module.load(CONFIG, set=SMALL).steady()
    f = r.fields
    assert f.names() == [n for n in csv if n not in ("x_m", "y_m")]
    assert f["p_Pa"].shape == (33, 33) and r.x_m.shape == (33,) and r.y_m.shape == (33,)
    x, y = np.meshgrid(r.x_m, r.y_m)
    np.testing.assert_allclose(x.ravel(), csv["x_m"], rtol=1e-8, atol=0)
    np.testing.assert_allclose(y.ravel(), csv["y_m"], rtol=1e-8, atol=1e-15)
    for name in f.names():  # the CSV prints 9 significant digits
        np.testing.assert_allclose(f[name].ravel(), csv[name], rtol=5e-9, atol=1e-300, err_msg=name)
    assert r.pressure_Pa is not None and np.array_equal(r.pressure_Pa, f["p_Pa"])
    assert np.array_equal(r.spacing_m, f["h_m"]) and np.array_equal(r.contact_pressure_Pa, f["contact_Pa"])
    # Views of the C++ storage, read-only, keeping it alive.
    a = f["p_Pa"]
    assert not a.flags.owndata and not a.flags.writeable
    assert np.shares_memory(a, f["p_Pa"])
    del f, r
    assert np.isfinite(a).all() and a.max() > 1e5


def test_pressure_equals_cli_pressure_json(hdisim_module, tmp_path):
    at = {"attitude.fh_m": 12e-9, "attitude.pitch_rad": 120e-6}
    cli("pressure", CONFIG, *set_args(dict(SMALL, **at)), "-o", str(tmp_path))
    expected = read_json(tmp_path / "pressure.json")
    got = hdisim_module.load(CONFIG, set=SMALL).pressure(fh_m=12e-9, pitch_rad=120e-6)
    assert without(got.data, *WALL) == without(expected, *WALL)
    assert got.attitude == {"fh_m": 12e-9, "pitch_rad": 120e-6, "roll_rad": expected["attitude"]["roll_rad"]}
    assert got.load_N > 0.01


def test_modes_equals_cli_modes_json(hdisim_module, tmp_path):
    cli("modes", CONFIG, *set_args(SMALL), "-o", str(tmp_path))
    expected = read_json(tmp_path / "modes.json")
    got = hdisim_module.load(CONFIG, set=SMALL).modes()
    # The wall times of its parts differ between any two solves; all else is equal.
    timing = ("steady_s", "linearise_s", "modes_s", "snap_in_s")
    got_film, expected_film = got.data["film_model"], expected["film_model"]
    assert without(got.data, *timing, "film_model") == without(expected, *timing, "film_model")
    assert without(got_film, "build_s") == without(expected_film, "build_s")
    assert len(got.modes) >= 3


def test_plugins_as_the_cli_lists_them(hdisim_module):
    listed = cli("plugins").stdout
    plugins = hdisim_module.plugins()
    assert len(plugins) >= 10
    for p in plugins:
        assert f"{p['kind']} {p['name']} {p['version']}" in listed
        assert os.path.isfile(p["library"])
        for q in p["parameters"]:
            assert f"    {q['name']} ({q['type']}, {q['unit']}) " in listed
    fk = next(p for p in plugins if p["kind"] == "slip" and p["name"] == "fukui_kaneko")
    assert fk["description"] and isinstance(fk["parameters"], list)
