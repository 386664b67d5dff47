"""Shared set-up of the Python module's tests (ctest runs each file as Python.<name>,
python/CMakeLists.txt): this build's CLI ($HDISIM_BIN) and source tree
($HDISIM_SOURCE_DIR), the small grids the comparisons run on."""
import csv
import json
import os
import subprocess

import numpy as np
import pytest

SOURCE = os.environ.get("HDISIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("HDISIM_BIN", os.path.join(SOURCE, "build", "bin", "hdisim"))
CONFIG = os.path.join(SOURCE, "configs", "femto_mtp.toml")
# 33 x 33 and 100 steps of 25 ns: each solve takes well under a second.
SMALL = {"grid.nx": 33, "grid.ny": 33, "output.plots": False}
RUN_100 = dict(SMALL, **{"dynamics.t_end_s": 2.5e-6})


def cli(*args, check=True):
    """Runs this build's hdisim; returns the CompletedProcess (text)."""
    r = subprocess.run([BIN, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"hdisim {' '.join(args)} exited {r.returncode}:\n{r.stderr}")
    return r


def set_args(overrides):
    """--set arguments for a dict of overrides, the values as Python writes them."""
    out = []
    for k, v in overrides.items():
        out += ["--set", f"{k}={str(v).lower() if isinstance(v, bool) else repr(v)}"]
    return out


def read_json(path):
    with open(path) as f:
        return json.load(f)


def read_csv(path):
    """{column: float array} of a CSV with a header row."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[k]) for r in rows[1:]]) for k, name in enumerate(rows[0])}


def without(d, *keys):
    """`d` without the wall-clock figures that differ between any two solves."""
    return {k: v for k, v in d.items() if k not in keys}


@pytest.fixture(scope="session")
def hdisim_module():
    import hdisim
    return hdisim
