#!/usr/bin/python3
"""PNG plots of hdisim's CSV outputs (matplotlib, headless).

  plot.py field FILE.csv --column p_Pa --out map.png [--title T] [--label L] [--scale S] [--log] [--zoom-nonzero]
                 [--diverging]
  plot.py fields FILE.csv --map COLUMN OUT TITLE [--map ...] [the options of field]
  plot.py lines FILE.csv --x t_s --y fh_min_m [--y ...] --out hist.png [--logx]
  plot.py dynamics history.csv spectra.csv --out dynamics.png [--title T] [--fmax-kHz F]
  plot.py inplane history.csv spectra.csv --out inplane.png [--title T] [--fmax-kHz F]
  plot.py overlay --run LABEL RUN_DIR [--run ...] [RUN_DIR ...] --signal fh_min_m [--signal ...] --out cmp.png
                 [--no-spectra]
  plot.py track track.csv spectrum.csv --out track.png [--speed-m-s U] [--title T]
  plot.py modes film_coefficients.csv modes.json --out modes.png

Field files are long-format CSV (x_m, y_m, columns...) on a tensor grid, written by
hdisim's io::write_field_csv; the grid may be non-uniform, so maps use pcolormesh
on the node coordinates rather than imshow. A log colour scale with values <= 0
(spacing below zero in contact) becomes a symmetric-log scale; a uniform field
(contact pressure off contact) is drawn as such. --zoom-nonzero adds a panel zoomed on
where the field is non-zero (a contact patch a few um long at the trailing edge).

Dynamic runs write history.csv (t_s and one column per signal, SI units in the
names) and spectra.csv (f_Hz and one PSD column <signal>2_per_Hz per signal). The
`dynamics` figure follows the seed paper's Fig. 3: time histories on the left and
power spectra in dB against kHz on the right, of minimum spacing, pitch, roll,
down-track, off-track and contact force; `inplane` does the same for x, y, yaw,
friction and shear, on a logarithmic frequency axis (the in-plane suspension mode near
8 kHz and the air-bearing modes near 1 MHz both show). Values are shown in readable
units (nm, urad, mN, ms, kHz), in `lines` too (a steady history's fh_m, pitch_rad);
spectra in dB re 1 (display unit)^2/Hz. Each figure function returns the Figure;
main() saves it (tests/io/plot_units_test.py reads the axes).
"""
import argparse
import os
import sys

import matplotlib
import matplotlib.colors
import matplotlib.patches

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Display units by SI suffix: (suffix, factor, unit shown).
UNITS = [("_rad", 1e6, "µrad"), ("_m", 1e9, "nm"), ("_N", 1e3, "mN"), ("_Pa", 1e-6, "MPa"), ("_s", 1e3, "ms")]
NAMES = {
    "fh_min_m": "minimum spacing", "fh_tec_m": "spacing at trailing-edge centre",
    "fh_transducer_m": "transducer spacing", "z_m": "vertical z", "pitch_rad": "pitch", "roll_rad": "roll",
    "x_m": "down-track x", "y_m": "off-track y", "yaw_rad": "yaw", "down_track_m": "down-track",
    "off_track_m": "off-track", "air_load_N": "air load", "contact_N": "contact force",
    "adhesion_N": "adhesion force", "friction_x_N": "friction x", "friction_y_N": "friction y",
    "shear_x_N": "air shear x", "shear_y_N": "air shear y",
    "fh_m": "spacing at trailing-edge centre", "iteration_1": "iteration",
    "force_error_1": "force error", "pitch_moment_error_1": "pitch moment error",
    "roll_moment_error_1": "roll moment error", "reynolds_iterations_1": "Newton iterations",
    "step_fraction_1": "step fraction", "t_s": "time",
    "evaluation_1": "evaluation", "merit_1": "merit", "best_merit_1": "best merit so far",
}
# Scaled residuals and design merits (hdisim design): drawn as |value| on a log axis.
LOG_MAGNITUDE = ("_error_1", "merit_1")
DYNAMICS = [["fh_min_m"], ["pitch_rad"], ["roll_rad"], ["down_track_m"], ["off_track_m"], ["contact_N"]]
INPLANE = [["x_m"], ["y_m"], ["yaw_rad"], ["friction_x_N", "friction_y_N"], ["shear_x_N", "shear_y_N"]]


def fail(msg):
    sys.exit(f"plot.py: {msg}")


def read_csv(path):
    try:
        with open(path) as f:
            header = f.readline().strip().split(",")
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[0] == 0:
        fail(f"{path} has no data rows")
    if data.shape[1] != len(header):
        fail(f"{path}: {data.shape[1]} values per row for {len(header)} columns")
    return {name: data[:, k] for k, name in enumerate(header)}


def need(cols, names, path):
    missing = [n for n in names if n not in cols]
    if missing:
        fail(f"{path} has no column {', '.join(repr(m) for m in missing)} (has: {', '.join(cols)})")


def display(name):
    """(factor, unit) for a column name by its SI suffix."""
    for suffix, factor, unit in UNITS:
        if name.endswith(suffix):
            return factor, unit
    return 1.0, ""


def label(name):
    factor, unit = display(name)
    return f"{NAMES.get(name, name)} ({unit})" if unit else NAMES.get(name, name)


DB_RANGE = 100.0  # dB shown below a spectrum's peak
FMAX_DEFAULT_KHZ = 1000.0  # the seed's spectra: air-bearing modes and harmonics below 1 MHz


def decibels(psd, factor):
    """10 log10 of a PSD in display units squared per Hz, floored DB_RANGE + 20 dB below
    its peak (exact zeros otherwise go to -inf); None for a signal that never varies
    (contact force off contact)."""
    p = np.asarray(psd, dtype=float) * factor * factor
    top = p.max() if p.size else 0.0
    if not np.isfinite(top) or top <= 0:
        return None
    return 10 * np.log10(np.maximum(p, top * 10 ** (-(DB_RANGE + 20) / 10)))


def frequency_limit(spectra, fmax_khz):
    """The upper frequency shown: the option, else 1 MHz, widened to keep the minimum
    spacing's strongest peak in view with a quarter to spare (a trailing pad bouncing
    above 1 MHz must not fall off the plot), and at most the Nyquist frequency."""
    if fmax_khz:
        return fmax_khz
    f_khz = np.asarray(spectra["f_Hz"], dtype=float) * 1e-3
    limit = FMAX_DEFAULT_KHZ
    if "fh_min_m2_per_Hz" in spectra and f_khz.size > 1:
        psd = np.asarray(spectra["fh_min_m2_per_Hz"], dtype=float)[1:]
        if np.isfinite(psd).all() and psd.max() > 0:
            limit = max(limit, 100.0 * np.ceil(1.25 * f_khz[1:][np.argmax(psd)] / 100.0))
    return min(limit, float(f_khz.max()))


def history_and_spectrum(axes_row, rows, history, spectra, hist_path, spec_path, fmax_khz, runs_label=None,
                         log_frequency=False):
    """One row of the Fig. 3 layout: signal(s) against time (left) and their spectra
    (right; on a log frequency axis from the first bin with `log_frequency`)."""
    left, right = axes_row
    t_ms = history["t_s"] * 1e3
    for name in rows:
        factor, unit = display(name)
        kw = {"label": runs_label or NAMES.get(name, name)}
        left.plot(t_ms, history[name] * factor, lw=0.9, **kw)
        if spectra is not None:
            psd_name = name + "2_per_Hz"
            if psd_name not in spectra:
                fail(f"{spec_path} has no column '{psd_name}' (has: {', '.join(spectra)})")
            db = decibels(spectra[psd_name], factor)
            if db is None and not right.texts:
                right.text(0.5, 0.5, "no variation", transform=right.transAxes, ha="center", va="center",
                           color="0.4")
                right.set_yticks([])
            elif db is not None:
                f_khz = spectra["f_Hz"] * 1e-3
                keep = f_khz > 0
                right.plot(f_khz[keep], db[keep], lw=0.8, **kw)
    factor, unit = display(rows[0])
    title = " / ".join(NAMES.get(n, n) for n in rows)
    left.set_ylabel(f"{title}\n({unit})" if unit else title, fontsize=8)
    left.grid(True, alpha=0.3)
    if spectra is not None:
        right.set_ylabel(f"dB re 1 {unit}²/Hz" if unit else "dB re 1/Hz", fontsize=8)
        right.grid(True, alpha=0.3)
        fmax = frequency_limit(spectra, fmax_khz)
        positive = spectra["f_Hz"][spectra["f_Hz"] > 0] * 1e-3
        if log_frequency and positive.size:
            right.set_xscale("log")
            right.set_xlim(positive.min(), fmax)
        else:
            right.set_xlim(0, fmax)
        peaks = [float(np.max(y[x <= fmax])) for x, y in (ln.get_data() for ln in right.lines) if np.any(x <= fmax)]
        if peaks:  # DB_RANGE below the highest peak in view
            right.set_ylim(max(peaks) - DB_RANGE, max(peaks) + 5)
    if len(rows) > 1 and runs_label is None:
        left.legend(fontsize=7, loc="upper right")


def two_column_figure(layout, history_path, spectra_path, title, fmax_khz, log_frequency=False):
    history = read_csv(history_path)
    spectra = read_csv(spectra_path)
    need(history, ["t_s"] + [n for row in layout for n in row], history_path)
    need(spectra, ["f_Hz"], spectra_path)
    fig, axes = plt.subplots(len(layout), 2, figsize=(11, 1.75 * len(layout) + 1.0), dpi=110, squeeze=False,
                             sharex="col")
    for k, rows in enumerate(layout):
        history_and_spectrum(axes[k], rows, history, spectra, history_path, spectra_path, fmax_khz,
                             log_frequency=log_frequency)
    axes[-1, 0].set_xlabel("time (ms)")
    axes[-1, 1].set_xlabel("frequency (kHz)")
    axes[0, 0].set_title("time history", fontsize=9)
    axes[0, 1].set_title("power spectrum", fontsize=9)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def dynamics(args):
    return two_column_figure(DYNAMICS, args.history, args.spectra, args.title, args.fmax_kHz)


def inplane(args):
    return two_column_figure(INPLANE, args.history, args.spectra, args.title, args.fmax_kHz, log_frequency=True)


def overlay(args):
    runs = []
    named = [(lab, path) for lab, path in args.named_runs] + [(os.path.basename(os.path.normpath(d)), d) for d in args.dirs]
    if not named:
        fail("overlay needs runs: --run LABEL RUN_DIR or RUN_DIR")
    for lab, path in named:
        hist = path if path.endswith(".csv") else os.path.join(path, "history.csv")
        folder = os.path.dirname(hist)
        spec_path = os.path.join(folder, "spectra.csv")
        history = read_csv(hist)
        need(history, ["t_s"] + args.signal, hist)
        spectra = None
        if not args.no_spectra:
            spectra = read_csv(spec_path)
            need(spectra, ["f_Hz"], spec_path)
        runs.append((lab, history, spectra, hist, spec_path))
    cols = 1 if args.no_spectra else 2
    fig, axes = plt.subplots(len(args.signal), cols, figsize=(5.5 * cols, 1.9 * len(args.signal) + 1.0), dpi=110,
                             squeeze=False)
    for k, name in enumerate(args.signal):
        row = (axes[k, 0], axes[k, 1] if cols == 2 else None)
        for lab, history, spectra, hist, spec_path in runs:
            history_and_spectrum(row, [name], history, spectra, hist, spec_path, args.fmax_kHz, runs_label=lab)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("time (ms)")
    if cols == 2:
        axes[-1, 1].set_xlabel("frequency (kHz)")
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    return fig


def track(args):
    cols = read_csv(args.track)
    need(cols, ["s_m", "z_m"], args.track)
    spectrum = read_csv(args.spectrum)
    need(spectrum, ["f_Hz"], args.spectrum)
    psd_cols = [c for c in spectrum if c != "f_Hz"]
    if not psd_cols:
        fail(f"{args.spectrum} has no PSD column")
    z = cols["z_m"] * 1e9
    rms = np.sqrt(np.mean((z - z.mean()) ** 2))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), dpi=110)
    top.plot(cols["s_m"] * 1e3, z, lw=0.6)
    top.set_xlabel("down-track position (mm)")
    top.set_ylabel("disk height (nm)")
    top.set_title(f"track profile, RMS {rms:.3g} nm", fontsize=9)
    top.grid(True, alpha=0.3)
    db = decibels(spectrum[psd_cols[0]], 1e9)
    f_khz = spectrum["f_Hz"] * 1e-3
    if db is None:
        bottom.text(0.5, 0.5, "flat track", transform=bottom.transAxes, ha="center")
    else:
        keep = f_khz > 0
        bottom.plot(f_khz[keep], db[keep], lw=0.7)
        fmax = args.fmax_kHz or float(f_khz.max())
        bottom.set_xlim(0, fmax)
        peak = float(np.max(db[keep & (f_khz <= fmax)]))
        bottom.set_ylim(peak - DB_RANGE, peak + 5)
    bottom.set_xlabel("frequency (kHz)" + (f" at {args.speed_m_s:.3g} m/s" if args.speed_m_s else ""))
    bottom.set_ylabel("dB re 1 nm²/Hz")
    bottom.set_title("power spectrum", fontsize=9)
    bottom.grid(True, alpha=0.3)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    return fig


def nonzero_window(x, y, z, margin=0.25, min_cells=3):
    """Index ranges [i0, i1) x [j0, j1) around the non-zero values, widened by `margin`
    of their extent and by at least `min_cells` nodes each side; None when the field is
    zero everywhere or its non-zero part spans most of the map already."""
    jj, ii = np.nonzero(z)
    if ii.size == 0:
        return None
    if x[ii.max()] - x[ii.min()] > 0.5 * (x[-1] - x[0]) and y[jj.max()] - y[jj.min()] > 0.5 * (y[-1] - y[0]):
        return None

    def span(c, lo, hi):
        pad = margin * (c[hi] - c[lo])
        a = min(int(np.searchsorted(c, c[lo] - pad)), lo - min_cells)
        b = max(int(np.searchsorted(c, c[hi] + pad, side="right")), hi + 1 + min_cells)
        return max(0, a), min(c.size, b)

    return span(x, ii.min(), ii.max()) + span(y, jj.min(), jj.max())


def field(args, cols=None):
    if cols is None:
        cols = read_csv(args.csv)
    need(cols, ["x_m", "y_m", args.column], args.csv)
    x = np.unique(cols["x_m"])
    y = np.unique(cols["y_m"])
    if x.size * y.size != cols[args.column].size:
        fail(f"{args.csv}: {cols[args.column].size} rows are not a {x.size} x {y.size} tensor grid")
    z = cols[args.column].reshape(len(y), len(x)) * args.scale
    mm = 1e3  # mm on the axes: sliders are a millimetre long
    if args.zoom_nonzero and args.diverging:
        window = nonzero_window(x, y, np.where(np.abs(z) > 1e-2 * np.max(np.abs(z)), z, 0.0))
    else:
        window = nonzero_window(x, y, z) if args.zoom_nonzero else None
    if window:
        fig, (ax, zoom) = plt.subplots(1, 2, figsize=(11.5, 5.6), dpi=110, gridspec_kw={"width_ratios": [1.6, 1]},
                                       layout="constrained")
    else:
        fig, ax = plt.subplots(figsize=(7.0, 5.6), dpi=110)
    title = args.title
    norm = None
    lo, hi = float(np.min(z)), float(np.max(z))
    if lo == hi:
        # A uniform field (contact pressure with no contact): a readable constant map.
        pad = abs(lo) * 0.5 if lo else 1.0
        norm = matplotlib.colors.Normalize(vmin=lo - pad, vmax=hi + pad)
        title = f"{title} (uniform: {lo:.4g})" if title else f"uniform: {lo:.4g}"
    elif args.diverging:
        top = max(abs(lo), abs(hi))
        if args.log:
            norm = matplotlib.colors.SymLogNorm(linthresh=top * 1e-3, vmin=-top, vmax=top, base=10)
        else:
            norm = matplotlib.colors.Normalize(vmin=-top, vmax=top)
    elif args.log:
        positive = z[z > 0]
        if lo > 0:
            norm = matplotlib.colors.LogNorm(vmin=lo, vmax=hi)
        elif positive.size:
            # Values at or below zero (spacing below zero in contact): symmetric log,
            # linear within 1e-3 of the largest magnitude (0.02 nm for 20 nm of spacing).
            thresh = max(abs(lo), hi) * 1e-3
            norm = matplotlib.colors.SymLogNorm(linthresh=thresh, vmin=lo, vmax=hi, base=10)
        # else: nothing positive, a linear scale says it best
    if norm is None:
        norm = matplotlib.colors.Normalize(vmin=lo, vmax=hi)
    cmap = "RdBu_r" if args.diverging else args.cmap
    mesh = ax.pcolormesh(x * mm, y * mm, z, shading="nearest", cmap=cmap, norm=norm)
    ax.set_aspect("equal")
    ax.set_xlabel("x from leading edge (mm)")
    ax.set_ylabel("y from centre line, +OD (mm)")
    ax.set_title(title)
    if window:
        i0, i1, j0, j1 = window
        um = 1e6
        zoom.pcolormesh(x[i0:i1] * um, y[j0:j1] * um, z[j0:j1, i0:i1], shading="nearest", cmap=cmap, norm=norm)
        zoom.set_xlabel("x from leading edge (µm)")
        zoom.set_ylabel("y (µm)")
        zoom.set_title("zoom on the non-zero part (axes not to scale)", fontsize=9)
        ax.add_patch(matplotlib.patches.Rectangle((x[i0] * mm, y[j0] * mm), (x[i1 - 1] - x[i0]) * mm,
                                                  (y[j1 - 1] - y[j0]) * mm, fill=False, edgecolor="red", lw=1.2))
        fig.colorbar(mesh, ax=[ax, zoom], label=args.label or args.column, shrink=0.85)
    else:
        fig.colorbar(mesh, ax=ax, label=args.label or args.column, shrink=0.85)
        fig.tight_layout()
    return fig


def fields(args):
    """Several maps of one field CSV (read once), one PNG per --map COLUMN OUT TITLE."""
    cols = read_csv(args.csv)
    for column, out, title in args.maps:
        one = argparse.Namespace(**vars(args))
        one.column, one.out, one.title = column, out, title
        fig = field(one, cols)
        fig.savefig(out)
        plt.close(fig)
    return None


def lines(args):
    cols = read_csv(args.csv)
    need(cols, [args.x] + args.y, args.csv)
    fig, axes = plt.subplots(len(args.y), 1, figsize=(7.5, 2.2 + 1.6 * len(args.y)), dpi=110, sharex=True,
                             squeeze=False)
    x_factor, _ = display(args.x)
    for ax, name in zip(axes[:, 0], args.y):
        factor, unit = display(name)
        values = cols[name] * factor
        text = NAMES.get(name, name)
        if name.endswith(LOG_MAGNITUDE) and np.any(values != 0):
            values = np.abs(values)
            ax.set_yscale("log")
            text = f"|{text}|"
        ax.plot(cols[args.x] * x_factor, values, lw=1.2, marker="." if len(values) < 50 else None)
        ax.set_ylabel(f"{text} ({unit})" if unit else text, fontsize=8)
        ax.grid(True, alpha=0.3)
        if args.logx:
            ax.set_xscale("log")
    axes[-1, 0].set_xlabel(label(args.x))
    axes[0, 0].set_title(args.title)
    fig.tight_layout()
    return fig


def modes(args):
    """hdisim modes: the film's stiffness (top) and damping (middle) against frequency
    for z, pitch and roll about the mass centre, with the modes' frequencies marked, and
    the modes' damping ratios against frequency (bottom)."""
    import json
    cols = read_csv(args.film)
    with open(args.modes) as fh:
        result = json.load(fh)
    f = cols["f_Hz"]
    fig = plt.figure(figsize=(12, 8.5), dpi=110)
    grid = fig.add_gridspec(3, 3)
    diag = [("z", "K_z_z_N_m", "N/m", "C_z_z_N_s_m", "N s/m"),
            ("pitch", "K_pitch_pitch_N_m_rad", "N m/rad", "C_pitch_pitch_N_m_s_rad", "N m s/rad"),
            ("roll", "K_roll_roll_N_m_rad", "N m/rad", "C_roll_roll_N_m_s_rad", "N m s/rad")]
    mode_f = [m["frequency_Hz"] for m in result["modes"]]
    for k, (dof, kc, ku, cc, cu) in enumerate(diag):
        for row, (col, unit, what) in enumerate(((kc, ku, "stiffness"), (cc, cu, "damping"))):
            ax = fig.add_subplot(grid[row, k])
            if col in cols:
                ax.plot(f, cols[col], lw=1.4)
                if row == 1:
                    c = np.asarray(cols[col])
                    lin = max(np.min(np.abs(c[c != 0])) if np.any(c != 0) else 1e-30, 1e-6 * np.max(np.abs(c)))
                    ax.set_yscale("symlog", linthresh=lin)
                    ax.axhline(0, color="k", lw=0.6)
            for fm in mode_f:
                ax.axvline(fm, color="tab:red", lw=0.7, alpha=0.5)
            ax.set_xscale("log")
            ax.grid(True, which="both", alpha=0.25)
            ax.set_title(f"film {what}, {dof} ({unit})", fontsize=9)
            if row == 1:
                ax.set_xlabel("frequency (Hz)")
    ax = fig.add_subplot(grid[2, :])
    last_f, stack = None, 0
    for m in sorted(result["modes"], key=lambda m: m["frequency_Hz"]):
        colour = "tab:grey" if m.get("neutral") else ("tab:blue" if m["stable"] else "tab:red")
        ax.scatter([m["frequency_Hz"]], [m["damping_ratio"]], color=colour, s=30, zorder=3)
        # Names of modes within a factor 2 in frequency (a label spans about that on the log
        # axis) are stacked, not overprinted.
        near = last_f is not None and m["frequency_Hz"] < 2.0 * last_f
        stack = stack + 1 if near else 0
        last_f = m["frequency_Hz"]
        ax.annotate(m["name"], (m["frequency_Hz"], m["damping_ratio"]), textcoords="offset points",
                    xytext=(4, 4 - 11 * stack), fontsize=8)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xscale("log")
    lo, hi = result["band_Hz"]
    ax.set_xlim(lo, hi)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("damping ratio")
    ax.grid(True, which="both", alpha=0.25)
    ax.set_title(result["verdict"], fontsize=9)
    fig.suptitle(f"modes about the {result['state']} state: fh_min {result['fh_min_m'] * 1e9:.3f} nm")
    fig.tight_layout()
    return fig


def parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    def map_options(q):
        q.add_argument("csv")
        q.add_argument("--label", default="")
        q.add_argument("--cmap", default="viridis")
        q.add_argument("--diverging", action="store_true", help="signed field: colours symmetric about zero")
        q.add_argument("--scale", type=float, default=1.0, help="multiply values (1e9: m -> nm)")
        q.add_argument("--log", action="store_true", help="logarithmic colour scale (symmetric-log with values <= 0)")
        q.add_argument("--zoom-nonzero", dest="zoom_nonzero", action="store_true",
                       help="add a panel zoomed on where the field is non-zero (a contact patch)")

    f = sub.add_parser("field")
    map_options(f)
    f.add_argument("--column", required=True)
    f.add_argument("--out", required=True)
    f.add_argument("--title", default="")
    f.set_defaults(run=field)
    fs = sub.add_parser("fields", help="several maps of one field CSV, read once")
    map_options(fs)
    fs.add_argument("--map", dest="maps", nargs=3, action="append", required=True, metavar=("COLUMN", "OUT", "TITLE"))
    fs.set_defaults(run=fields)
    ln = sub.add_parser("lines")
    ln.add_argument("csv")
    ln.add_argument("--x", required=True)
    ln.add_argument("--y", action="append", required=True)
    ln.add_argument("--out", required=True)
    ln.add_argument("--title", default="")
    ln.add_argument("--logx", action="store_true")
    ln.set_defaults(run=lines)
    for name, run in (("dynamics", dynamics), ("inplane", inplane)):
        d = sub.add_parser(name)
        d.add_argument("history")
        d.add_argument("spectra")
        d.add_argument("--out", required=True)
        d.add_argument("--title", default="")
        d.add_argument("--fmax-kHz", dest="fmax_kHz", type=float, default=0.0, help="upper frequency shown")
        d.set_defaults(run=run)
    o = sub.add_parser("overlay")
    o.add_argument("dirs", nargs="*", help="RUN_DIR (holding history.csv, spectra.csv) or a history CSV, labelled by name")
    o.add_argument("--run", dest="named_runs", nargs=2, action="append", default=[], metavar=("LABEL", "RUN_DIR"),
                   help="a run and its legend label")
    o.add_argument("--signal", action="append", required=True, help="history column, e.g. off_track_m")
    o.add_argument("--out", required=True)
    o.add_argument("--title", default="")
    o.add_argument("--fmax-kHz", dest="fmax_kHz", type=float, default=0.0)
    o.add_argument("--no-spectra", action="store_true", help="time histories only")
    o.set_defaults(run=overlay)
    t = sub.add_parser("track")
    t.add_argument("track", help="CSV with s_m, z_m")
    t.add_argument("spectrum", help="CSV with f_Hz and one PSD column (m^2/Hz)")
    t.add_argument("--out", required=True)
    t.add_argument("--title", default="")
    t.add_argument("--speed-m-s", dest="speed_m_s", type=float, default=0.0)
    t.add_argument("--fmax-kHz", dest="fmax_kHz", type=float, default=0.0)
    t.set_defaults(run=track)
    m = sub.add_parser("modes")
    m.add_argument("film", help="film_coefficients.csv")
    m.add_argument("modes", help="modes.json")
    m.add_argument("--out", required=True)
    m.set_defaults(run=modes)
    return p


def main():
    args = parser().parse_args()
    fig = args.run(args)
    if fig is not None:  # "fields" saves its own
        fig.savefig(args.out)


if __name__ == "__main__":
    main()
