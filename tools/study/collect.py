#!/usr/bin/python3
"""Results of an hdisim study, or of runs made by hand: a table and overlay figures.

  collect.py study DIR/cases.json
  collect.py compare --out DIR --result summary.json [--metric PATH]... [--signal NAME]...
                     [--label NAME]... -- RUN_DIR...

`hdisim study` and `hdisim compare` call this; it writes DIR/results.csv (one row per
case: its axis values, its status and each metric, SI units in the column names as
in the result files), prints it as a Markdown table, and draws into DIR:
  metrics.png    each numeric metric against the first axis (one line per value of
                 the other axes) or, for compare, against the runs
  histories.png  the cases' history.csv signals overlaid against time (`run` cases)
  spectra.png    their spectra.csv power spectral densities overlaid (`run` cases)
A metric is a path into the case's result file: names joined by '.', [n] for list
entries (fh_min_m, signals.off_track_m.peak_to_peak, signals.x_m.peaks[0].f_Hz).
Exit code 1 when a finished case lacks a metric (the rest is still written).
"""
import argparse
import csv
import difflib
import json
import math
import os
import re
import sys

PROG = "hdisim"
STEP = re.compile(r"\.?([A-Za-z_][A-Za-z0-9_]*)|\[([0-9]+)\]")
# How a signal is drawn: the column's unit suffix picks a readable scale.
SCALES = {"_m": (1e9, "nm"), "_N": (1e3, "mN"), "_rad": (1e6, "urad"), "_s": (1.0, "s"), "_Hz": (1.0, "Hz")}


class MetricError(Exception):
    pass


def metric(document, path, file_name):
    """The value at `path` in `document`; MetricError saying what is there instead."""
    node, walked, pos = document, "", 0
    while pos < len(path):
        m = STEP.match(path, pos)
        if not m or m.end() == pos:
            raise MetricError(f"'{path}' is not a metric path")
        pos = m.end()
        name, index = m.group(1), m.group(2)
        if name is not None:
            if not isinstance(node, dict):
                raise MetricError(f"{file_name} has no '{path}': {walked or 'the file'} is {kind(node)}, not an object")
            if name not in node:
                near = difflib.get_close_matches(name, list(node), n=1)
                hint = f"; did you mean '{near[0]}'?" if near else ""
                where = f"'{walked}'" if walked else "the file"
                raise MetricError(f"{file_name} has no '{path}' ({where} has no key '{name}'{hint} "
                                  f"keys: {', '.join(node) or '(none)'})")
            node = node[name]
            walked += ("." if walked else "") + name
        else:
            k = int(index)
            if not isinstance(node, list):
                raise MetricError(f"{file_name} has no '{path}': '{walked}' is {kind(node)}, not a list")
            if k >= len(node):
                raise MetricError(f"{file_name} has no '{path}': '{walked}' has {entries(len(node))}")
            node = node[k]
            walked += f"[{k}]"
    if isinstance(node, (dict, list)):
        what = f"keys: {', '.join(node)}" if isinstance(node, dict) else entries(len(node))
        raise MetricError(f"{file_name}: '{path}' is {kind(node)} ({what}), not a value: name one of its entries")
    return node


def entries(n):
    return f"{n} entry" if n == 1 else f"{n} entries"


def kind(node):
    return {dict: "an object", list: "a list", str: "a string", bool: "a boolean"}.get(type(node), "a number")


def cell(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def shown(v):
    if isinstance(v, float):
        return f"{v:.6g}"
    return cell(v)


def number(text):
    try:
        x = float(text)
        return x if math.isfinite(x) else None
    except (TypeError, ValueError):
        return None


def read_status(case_dir, result):
    try:
        with open(os.path.join(case_dir, "status")) as f:
            word = f.read().split()
    except OSError:
        word = []
    if word and word[0] == "failed":
        return "failed"
    if word and word[0] == "running":
        return "not run"
    return "ok" if os.path.exists(os.path.join(case_dir, result)) else "not run"


def collect_rows(runs, result, metrics):
    """runs: [(name, folder)]; fills each run's status and metrics, returns the errors."""
    errors = []
    for run in runs:
        run["status"] = read_status(run["dir"], result)
        run["metrics"] = {}
        if run["status"] != "ok":
            continue
        path = os.path.join(run["dir"], result)
        try:
            with open(path) as f:
                document = json.load(f)
        except (OSError, ValueError) as e:
            errors.append(f"case {run['name']}: cannot read {path}: {e}")
            continue
        for m in metrics:
            try:
                run["metrics"][m] = metric(document, m, result)
            except MetricError as e:
                errors.append(f"case {run['name']}: {e}")
    return errors


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def write_table(out_dir, runs, key_columns, metrics, changes=False):
    """results.csv, and the same as a Markdown table on stdout; with `changes`, each
    number also shows its change from the row before (a convergence study's figure)."""
    header = key_columns + ["status"] + metrics
    with open(os.path.join(out_dir, "results.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        for r in runs:
            w.writerow(r["keys"] + [r["status"]] + [cell(r["metrics"].get(m)) for m in metrics])
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    previous = None
    for r in runs:
        cells = []
        for m in metrics:
            v = r["metrics"].get(m)
            text = shown(v)
            before = previous["metrics"].get(m) if previous else None
            if changes and is_number(v) and is_number(before) and before != 0 and m not in ("iterations", "wall_s"):
                text += f" ({(v - before) / abs(before) * 100:+.2f} %)"
            cells.append(text)
        print("| " + " | ".join(r["keys"] + [r["status"]] + cells) + " |")
        previous = r if r["status"] == "ok" else previous


_PYPLOT = []


def pyplot():
    if not _PYPLOT:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            _PYPLOT.append(plt)
        except ImportError:
            print(f"{PROG}: warning: no figures (python3-matplotlib is not installed)", file=sys.stderr)
            _PYPLOT.append(None)
    return _PYPLOT[0]


def draw_metrics(out_dir, runs, metrics, x_name, x_of, series_of, tick_of):
    """One panel per numeric metric, y against x_of(run) (tick_of(run) names it when
    the values are not numbers), one line per series_of(run)."""
    numeric = [m for m in metrics if any(is_number(r["metrics"].get(m)) for r in runs)]
    ok = [r for r in runs if r["status"] == "ok"]
    if not numeric or not ok:
        return
    plt = pyplot()
    if plt is None:
        return
    xs = [x_of(r) for r in ok]
    categorical = any(number(x) is None for x in xs)
    ticks = list(dict.fromkeys(xs))
    tick_names = [next(tick_of(r) for r in ok if x_of(r) == t) for t in ticks]
    fig, axes = plt.subplots(len(numeric), 1, figsize=(7.5, 1.8 + 1.7 * len(numeric)), dpi=110, sharex=True,
                             squeeze=False)
    for ax, m in zip(axes[:, 0], numeric):
        series = {}
        scale, label = scaled(m)
        for r in ok:
            y = r["metrics"].get(m)
            if is_number(y):
                x = ticks.index(x_of(r)) if categorical else number(x_of(r))
                series.setdefault(series_of(r), []).append((x, y * scale))
        for name, points in series.items():
            points.sort()
            ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", lw=1.2, label=name or None)
        ax.set_ylabel(label, fontsize=8)
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.grid(True, alpha=0.3)
        if len(series) > 1:
            ax.legend(fontsize=7)
    if categorical:
        axes[-1, 0].set_xticks(range(len(ticks)))
        axes[-1, 0].set_xticklabels(tick_names, rotation=20, ha="right", fontsize=8)
    axes[-1, 0].set_xlabel(x_name)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "metrics.png"))
    plt.close(fig)


def read_columns(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    cols = {name: [] for name in header}
    for row in body:
        for name, v in zip(header, row):
            cols[name].append(float(v))
    return cols


def scaled(name):
    """(scale, axis label) of a column or metric path: fh_min_m -> (1e9, "fh_min (nm)")."""
    for suffix, (scale, unit) in SCALES.items():
        if name.endswith(suffix):
            return scale, f"{name[:-len(suffix)]} ({unit})"
    # A statistic of a signal (signals.fh_min_m.peak_to_peak) has the signal's unit.
    names = re.findall(r"[A-Za-z_][A-Za-z0-9_]*", name)
    for part in reversed(names[:-1]):
        for suffix, (scale, unit) in SCALES.items():
            if part.endswith(suffix):
                return scale, f"{name} ({unit})"
    return 1.0, name


def draw_overlays(out_dir, runs, signals):
    """histories.png and spectra.png of the runs that have history.csv / spectra.csv."""
    for file_name, x_name, figure, column_of in (
            ("history.csv", "t_s", "histories.png", lambda s: s),
            ("spectra.csv", "f_Hz", "spectra.png", lambda s: s + "2_per_Hz")):
        tables = []
        for r in runs:
            path = os.path.join(r["dir"], file_name)
            if r["status"] == "ok" and os.path.exists(path):
                try:
                    tables.append((r["name"], read_columns(path)))
                except (OSError, ValueError) as e:
                    print(f"{PROG}: warning: {path} unreadable ({e}); left out of {figure}", file=sys.stderr)
        drawn = [s for s in signals if any(column_of(s) in t and x_name in t for _, t in tables)]
        if not drawn:
            continue
        plt = pyplot()
        if plt is None:
            return
        fig, axes = plt.subplots(len(drawn), 1, figsize=(7.5, 1.8 + 1.8 * len(drawn)), dpi=110, sharex=True,
                                 squeeze=False)
        for ax, s in zip(axes[:, 0], drawn):
            for name, t in tables:
                if column_of(s) in t and x_name in t:
                    if figure == "spectra.png":
                        ax.loglog(t[x_name][1:], t[column_of(s)][1:], lw=1.0, label=name)
                    else:
                        scale, _ = scaled(s)
                        ax.plot([v * 1e3 for v in t[x_name]], [v * scale for v in t[s]], lw=1.0, label=name)
            if figure == "spectra.png":
                ax.set_ylabel(f"{s} PSD\n({s.rsplit('_', 1)[-1]}^2/Hz)", fontsize=8)
            else:
                ax.set_ylabel(scaled(s)[1], fontsize=8)
            ax.grid(True, alpha=0.3, which="both")
        axes[0, 0].legend(fontsize=7)
        axes[-1, 0].set_xlabel("frequency (Hz)" if figure == "spectra.png" else "time (ms)")
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, figure))
        plt.close(fig)


def study(args):
    with open(args.manifest) as f:
        m = json.load(f)
    out_dir = os.path.dirname(os.path.abspath(args.manifest))
    axes = m["axes"]
    runs = [{"name": c["id"], "dir": os.path.join(out_dir, "cases", c["id"]), "keys": [c["id"]] + c["values"],
             "values": c["values"], "labels": c["labels"]} for c in m["cases"]]
    errors = collect_rows(runs, m["result"], m["metrics"])
    write_table(out_dir, runs, ["case"] + [a["column"] for a in axes], m["metrics"], changes=len(axes) == 1)
    draw_metrics(out_dir, runs, m["metrics"], axes[0]["column"], lambda r: r["values"][0],
                 lambda r: "-".join(r["labels"][1:]), lambda r: r["labels"][0])
    draw_overlays(out_dir, runs, m["plot_signals"])
    return report(errors, out_dir)


def compare(args):
    if args.label and len(args.label) != len(args.runs):
        sys.exit(f"{PROG} compare: error: {len(args.label)} labels for {len(args.runs)} runs")
    labels = args.label or [os.path.basename(os.path.normpath(d)) for d in args.runs]
    runs = [{"name": n, "dir": d, "keys": [n, d]} for n, d in zip(labels, args.runs)]
    os.makedirs(args.out, exist_ok=True)
    errors = collect_rows(runs, args.result, args.metric)
    write_table(args.out, runs, ["run", "folder"], args.metric)
    draw_metrics(args.out, runs, args.metric, "run", lambda r: r["name"], lambda r: "", lambda r: r["name"])
    draw_overlays(args.out, runs, args.signal)
    return report(errors, args.out)


def report(errors, out_dir):
    for e in errors:
        print(f"{PROG}: error: {e}", file=sys.stderr)
    print(f"wrote {os.path.join(out_dir, 'results.csv')}")
    return 1 if errors else 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="mode", required=True)
    s = sub.add_parser("study")
    s.add_argument("--wait-for-go", action="store_true",
                   help="import the plotting library, then wait for a line 'go' on stdin (hdisim study "
                        "starts this script with its engine); end quietly on anything else")
    s.add_argument("manifest")
    c = sub.add_parser("compare")
    c.add_argument("--out", required=True)
    c.add_argument("--result", required=True)
    c.add_argument("--metric", action="append", default=[])
    c.add_argument("--signal", action="append", default=[])
    c.add_argument("--label", action="append", default=[])
    c.add_argument("runs", nargs="+")
    a = p.parse_args()
    if a.mode == "study" and a.wait_for_go:
        pyplot()  # the import is most of this script's time: done while the cases run
        if sys.stdin.readline().strip() != "go":
            sys.exit(0)
    sys.exit(study(a) if a.mode == "study" else compare(a))


if __name__ == "__main__":
    main()
