"""The solves release the GIL: a thread pool runs cases at once, with the results of
running them one after the other."""
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from conftest import CONFIG, SMALL

SKEWS = (-8.0, 6.0)


def steady(hdisim, skew):
    return hdisim.load(CONFIG, set=dict(SMALL, **{"disk.skew_deg": skew})).steady()


def run(hdisim, skew, out):
    case = hdisim.load(CONFIG, set=dict(SMALL, **{"disk.skew_deg": skew, "dynamics.snapshot_every_s": 0.5e-6}))
    return case.run(t_end_s=1.25e-6, output_dir=out)  # checkpoints and snapshots: HDF5 from two threads


def test_two_threads_equal_serial(hdisim_module, tmp_path):
    serial_steady = [steady(hdisim_module, s) for s in SKEWS]
    serial_run = [run(hdisim_module, s, tmp_path / f"serial_{k}") for k, s in enumerate(SKEWS)]
    with ThreadPoolExecutor(2) as pool:
        par_steady = list(pool.map(lambda s: steady(hdisim_module, s), SKEWS))
        par_run = list(pool.map(lambda ks: run(hdisim_module, ks[1], tmp_path / f"par_{ks[0]}"), enumerate(SKEWS)))
    for a, b in zip(serial_steady, par_steady):
        assert a.fh_min_m == b.fh_min_m and a.pitch_rad == b.pitch_rad and a.roll_rad == b.roll_rad
        assert np.array_equal(a.fields["p_Pa"], b.fields["p_Pa"])
    assert serial_steady[0].roll_rad != serial_steady[1].roll_rad  # two different cases
    for a, b in zip(serial_run, par_run):
        for name in a.history:
            if name != "t_s":
                assert np.array_equal(a.history[name], b.history[name]), name
    assert (tmp_path / "par_1" / "snapshots.xmf").is_file()


def test_python_runs_while_a_case_solves(hdisim_module):
    # With the GIL held through the solve this thread would not run at all meanwhile.
    case = hdisim_module.load(CONFIG, set=SMALL)
    done = threading.Event()
    result = []

    def solve():
        result.append(case.run(t_end_s=5e-6))
        done.set()

    t = threading.Thread(target=solve)
    start = time.monotonic()
    t.start()
    spins = 0
    while not done.is_set():
        spins += 1
    t.join()
    assert result and result[0].completed
    assert time.monotonic() - start > 0.2 and spins > 100000
