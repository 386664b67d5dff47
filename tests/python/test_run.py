"""Dynamic runs from Python against `hdisim run`, the callback's stop, Ctrl-C, resumes."""
import os
import signal
import threading
import time

import numpy as np
import pytest

from conftest import CONFIG, RUN_100, SMALL, cli, read_csv, read_json, set_args, without

WALL = ("wall_s", "wall_per_step_s")


def test_100_steps_equal_cli_history(hdisim_module, tmp_path):
    cli("run", CONFIG, *set_args(RUN_100), "-o", str(tmp_path / "cli"))
    expected = read_csv(tmp_path / "cli" / "history.csv")
    r = hdisim_module.load(CONFIG, set=SMALL).run(t_end_s=2.5e-6)
    assert r.completed and not r.interrupted and r.output_dir is None
    assert list(r.history) == list(expected)
    assert len(r.history["t_s"]) == 101
    for name, column in expected.items():  # as the CSV prints them (12 digits), exactly
        assert np.array_equal(r.history[name], column), name
    summary = read_json(tmp_path / "cli" / "summary.json")
    assert without(r.data, *WALL) == without(summary, *WALL)
    assert r.steps == 100 and r.signals["fh_min_m"]["mean"] == summary["signals"]["fh_min_m"]["mean"]


def test_callback_every_n_steps_stops_and_the_checkpoint_resumes(hdisim_module, tmp_path):
    case = hdisim_module.load(CONFIG, set=SMALL)
    full = case.run(t_end_s=2.5e-6)
    seen = []

    def stop_at_40(info):
        seen.append(info["step"])
        return info["step"] < 40

    out = tmp_path / "run"
    r = case.run(t_end_s=2.5e-6, callback=stop_at_40, every=10, output_dir=out)
    assert seen == [10, 20, 30, 40]
    assert r.interrupted and not r.completed and r.stopped_by_callback
    assert r.steps == 40 and len(r.history["t_s"]) == 41
    assert "resume=True" in r.resume
    assert os.path.isfile(out / "checkpoint.h5") and os.path.isfile(out / "history.csv")
    # The first 40 steps are the uninterrupted run's.
    for name in ("t_s", "fh_min_m", "pitch_rad", "contact_N"):
        assert np.array_equal(r.history[name], full.history[name][:41]), name
    done = case.run(t_end_s=2.5e-6, output_dir=out, resume=True)
    assert done.completed and done.resumed_at_s == pytest.approx(40 * 2.5e-8, rel=1e-12)
    assert len(done.history["t_s"]) == 101
    # Resumed off a restart point: within the solver's tolerance of the uninterrupted run.
    np.testing.assert_allclose(done.history["fh_min_m"], full.history["fh_min_m"], rtol=1e-6, atol=1e-15)
    np.testing.assert_allclose(done.history["z_m"], full.history["z_m"], rtol=1e-6, atol=1e-15)


def test_callback_exception_stops_the_run_and_is_raised(hdisim_module, tmp_path):
    def fail(info):
        raise ValueError(f"stop at {info['step']}")

    with pytest.raises(ValueError, match="stop at 5"):
        hdisim_module.load(CONFIG, set=SMALL).run(t_end_s=2.5e-6, callback=fail, every=5, output_dir=tmp_path)
    assert os.path.isfile(tmp_path / "checkpoint.h5")


def test_keyboard_interrupt_stops_cleanly_with_a_resumable_checkpoint(hdisim_module, tmp_path):
    # SIGINT while the run is in C++ (no callback): Python's handler sets its flag, the
    # run's signal check raises KeyboardInterrupt after the step, with a checkpoint.
    case = hdisim_module.load(CONFIG, set=SMALL)
    t_end = 40e-6  # 1600 steps: many seconds, far more than the 1.5 s before the signal
    timer = threading.Timer(1.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        case.run(t_end_s=t_end, output_dir=tmp_path)
    timer.join()
    assert time.monotonic() - start < 30
    rows = len(read_csv(tmp_path / "history.csv")["t_s"])
    assert 2 <= rows < 1601
    # The checkpoint continues the run; stop it again by the callback soon after.
    r = case.run(t_end_s=t_end, output_dir=tmp_path, resume=True, callback=lambda info: False, every=1)
    assert r.resumed_at_s > 0 and r.interrupted and r.stopped_by_callback
    assert len(r.history["t_s"]) == rows + 1
    assert np.all(np.diff(r.history["t_s"]) > 0)


def test_history_as_dataframe_needs_pandas(hdisim_module):
    case = hdisim_module.load(CONFIG, set=SMALL)
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            case.run(t_end_s=2.5e-7, as_dataframe=True)
        return
    r = case.run(t_end_s=2.5e-7, as_dataframe=True)
    assert list(r.history.columns)[0] == "t_s" and len(r.history) == 11


def test_resume_needs_output_dir(hdisim_module):
    with pytest.raises(ValueError, match="output_dir"):
        hdisim_module.load(CONFIG, set=SMALL).run(resume=True)
