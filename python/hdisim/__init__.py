"""hdisim from Python: the head-disk interface simulator's solves as library calls.

    import hdisim
    case = hdisim.load("configs/femto_mtp.toml", set={"grid.nx": 65, "grid.ny": 65})
    s = case.steady()               # steady.json's fields as attributes
    s.fh_min_m, s.pitch_rad         # floats, SI units (the unit ends the name)
    s.fields["p_Pa"]                # a (ny, nx) NumPy array, no copy; s.x_m, s.y_m the nodes
    p = case.pressure(fh_m=12e-9)   # the air bearing at a fixed attitude
    m = case.modes()                # modes.json's fields
    r = case.run(t_end_s=20e-6)     # history.csv's columns: r.history["fh_min_m"]

The functions are those of the CLI's commands (`hdisim steady`, `pressure`, `modes`,
`run`), called in this process: the result objects carry the same fields as the
JSON files the commands write (steady.json, pressure.json, modes.json,
summary.json), to the last digit, and no files are written except a run's
history.csv and checkpoint.h5 (into `output_dir`, or a temporary folder).

Errors: ConfigError (a config that does not load: the CLI's message, file, line,
column, key), RunFailure (a solve that failed: its cause and diagnostics),
PluginError. Threads: every solve releases the GIL, so a thread pool solves cases in
parallel (each solve also uses [solver] threads of its own). docs/python.md has a
worked example.
"""
import os as _os
import tempfile as _tempfile

from . import _hdisim
from ._hdisim import ConfigError, Fields, PluginError, RunFailure, __version__
from ._plugin_dir import PLUGIN_DIR_RELATIVE as _PLUGIN_DIR_RELATIVE

__all__ = ["load", "plugins", "Case", "Result", "RunResult", "Fields", "ConfigError", "RunFailure", "PluginError"]

#: The built-in plugins' folder: beside this package in the build tree and installed
#: (the CLI finds it beside its executable). $HDISIM_PLUGIN_PATH is searched after it.
BUILTIN_PLUGIN_DIR = _os.path.normpath(_os.path.join(_os.path.dirname(_os.path.realpath(__file__)), _PLUGIN_DIR_RELATIVE))


def _paths(plugin_path):
    if isinstance(plugin_path, (str, _os.PathLike)):
        plugin_path = [plugin_path]
    return [_os.fspath(p) for p in plugin_path]


def load(path, set=None, plugin_path=()):
    """Load the run config `path` (TOML) and return a Case.

    set: {"section.key": value} overrides, as the CLI's --set section.key=value
        (numbers, bools, strings, lists): set={"grid.nx": 129, "slip.model": "first_order"}.
    plugin_path: further plugin folders (the CLI's --plugin-path), after the built-in
        folder and $HDISIM_PLUGIN_PATH.

    Raises ConfigError with the CLI's message ("file:line:col: error: ..."), and its
    file, line, column and key, for a config that does not load.
    """
    return Case(_hdisim._Case(_os.fspath(path), dict(set or {}), _paths(plugin_path), BUILTIN_PLUGIN_DIR))


def plugins(plugin_path=()):
    """The plugins `hdisim plugins` lists, as dicts: kind, name, version, description,
    library and parameters (each: name, type, unit, required, default, default_text,
    range, choices, description). Searched as load() searches."""
    return _hdisim.plugins(BUILTIN_PLUGIN_DIR, _paths(plugin_path))


class Result:
    """A command's result object: the fields of its JSON file as attributes and items.

    kind: "pressure", "steady", "modes" or "run".
    data: the JSON object as a dict (the file's key order; exact floats).
    fields: the solved fields (hdisim.Fields) for pressure and steady, else None.
    x_m, y_m, pressure_Pa, spacing_m, contact_pressure_Pa: shortcuts to the node
    coordinates and to fields["p_Pa"], ["h_m"], ["contact_Pa"] (None when absent).
    """

    def __init__(self, kind, data, fields=None):
        self.kind = kind
        self.data = data
        self.fields = fields

    def __getattr__(self, name):
        data = self.__dict__.get("data", {})
        if name in data:
            return data[name]
        raise AttributeError(f"{self.__dict__.get('kind', '')} result has no field '{name}' "
                             f"(fields: {', '.join(data)})")

    def __getitem__(self, key):
        return self.data[key]

    def __contains__(self, key):
        return key in self.data

    def keys(self):
        """The JSON's keys."""
        return self.data.keys()

    def to_dict(self):
        """The JSON object as a dict (the same as .data)."""
        return self.data

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.data))

    def _field(self, name):
        return self.fields[name] if self.fields is not None and name in self.fields else None

    @property
    def x_m(self):
        """Node x coordinates (m), shape (nx,); None without fields."""
        return None if self.fields is None else self.fields.x_m

    @property
    def y_m(self):
        """Node y coordinates (m), shape (ny,); None without fields."""
        return None if self.fields is None else self.fields.y_m

    @property
    def pressure_Pa(self):
        """Air-bearing pressure (Pa, absolute), (ny, nx): fields["p_Pa"]."""
        return self._field("p_Pa")

    @property
    def spacing_m(self):
        """Local spacing h (m), (ny, nx): fields["h_m"]."""
        return self._field("h_m")

    @property
    def contact_pressure_Pa(self):
        """Contact pressure (Pa), (ny, nx): fields["contact_Pa"]; None without a contact model."""
        return self._field("contact_Pa")

    def __repr__(self):
        def short(v):
            if isinstance(v, dict):
                return "{...}"
            if isinstance(v, list) and len(v) > 3:
                return f"[{len(v)} items]"
            return repr(v)
        items = ", ".join(f"{k}={short(v)}" for k, v in self.data.items())
        return f"hdisim.Result({self.kind!r}, {items})"


class RunResult(Result):
    """A dynamic run: summary.json's fields (completed, interrupted, t_s, steps,
    settings, signals: each signal's statistics, ...) as attributes, and

    history: history.csv's columns, {name: 1-D NumPy array} (the values as the CSV
        prints them, 12 significant digits), or a pandas DataFrame (as_dataframe=True);
    output_dir: the folder of history.csv, checkpoint.h5 and spectra.csv (None when
        the run went to a temporary folder, removed afterwards);
    stopped_by_callback: the callback returned False.
    """

    def __init__(self, data, history, output_dir, stopped_by_callback):
        super().__init__("run", data)
        self.history = history
        self.output_dir = output_dir
        self.stopped_by_callback = stopped_by_callback


class Case:
    """A loaded config (hdisim.load). Each solve builds its own case from it (the
    plugins, the grid, the solver), so a Case can be solved any number of times, with
    further overrides, and from several threads at once.

    Every method takes set={"section.key": value}: overrides for that call only, after
    the ones given to load().
    """

    def __init__(self, impl):
        self._impl = impl

    @property
    def path(self):
        """The config file."""
        return self._impl.file

    @property
    def overrides(self):
        """The load's overrides as "section.key=value" strings."""
        return list(self._impl.overrides)

    def pressure(self, fh_m=None, pitch_rad=None, roll_rad=None, set=None):
        """`hdisim pressure`: the air bearing at a fixed attitude ([attitude], or
        fh_m, pitch_rad, roll_rad given here). Returns a Result with pressure.json's
        fields (load_N, center_of_pressure_m, fh_min_m, ...) and the fields."""
        s = dict(set or {})
        for key, value in (("fh_m", fh_m), ("pitch_rad", pitch_rad), ("roll_rad", roll_rad)):
            if value is not None:
                s["attitude." + key] = value
        data, fields = self._impl.pressure(s)
        return Result("pressure", data, fields)

    def steady(self, set=None):
        """`hdisim steady`: the flying attitude that balances the suspension's load.
        Returns a Result with steady.json's fields (fh_tec_m, fh_min_m, pitch_rad,
        roll_rad, air_load_N, air_bearing_stiffness, ...) and the fields there.
        Raises RunFailure ("steady_not_converged", "physically_invalid")."""
        data, fields = self._impl.steady(dict(set or {}))
        return Result("steady", data, fields)

    def modes(self, set=None):
        """`hdisim modes`: the modes about the steady state (or [attitude]), their
        damping and the stability verdict. Returns a Result with modes.json's fields."""
        return Result("modes", self._impl.modes(dict(set or {})))

    def run(self, t_end_s=None, dt_s=None, callback=None, every=1, output_dir=None, resume=False,
            as_dataframe=False, set=None):
        """`hdisim run`: the dynamic run of [dynamics] (t_end_s, dt_s override it).

        callback(info) is called every `every` steps with a dict (step, t_s,
        fh_min_m, fh_tec_m, pitch_rad, roll_rad, air_load_N, contact_N); returning
        False stops the run after that step. Ctrl-C (KeyboardInterrupt) stops it the
        same way, then raises; an exception in the callback too. A stopped run
        writes its checkpoint: with output_dir given, run(..., output_dir=same,
        resume=True) continues it (with a longer t_end_s, or the same to finish).

        output_dir: where history.csv, checkpoint.h5, spectra.csv (and snapshots,
            [dynamics] snapshot_every_s) go; None: a temporary folder, removed after.
        as_dataframe: the history as a pandas DataFrame (needs pandas).
        Returns a RunResult; raises RunFailure when the run diverges or leaves the
        models' validity (its history so far stays in output_dir).
        """
        s = dict(set or {})
        if t_end_s is not None:
            s["dynamics.t_end_s"] = t_end_s
        if dt_s is not None:
            s["dynamics.dt_s"] = dt_s
        if as_dataframe:
            try:
                import pandas
            except ImportError:
                raise ImportError("run(as_dataframe=True) needs pandas (apt install python3-pandas)") from None
        if output_dir is None:
            if resume:
                raise ValueError("run(resume=True) needs the output_dir of the run to continue")
            with _tempfile.TemporaryDirectory(prefix="hdisim_run_") as tmp:
                data, history, stopped = self._impl.run(s, tmp, False, callback, every, "")
        else:
            hint = f"case.run(output_dir={_os.fspath(output_dir)!r}, resume=True)"
            data, history, stopped = self._impl.run(s, _os.fspath(output_dir), resume, callback, every, hint)
        if as_dataframe:
            history = pandas.DataFrame(history)
        return RunResult(data, history, None if output_dir is None else _os.fspath(output_dir), stopped)

    def __repr__(self):
        return f"hdisim.Case({self.path!r}, overrides={self.overrides!r})"
