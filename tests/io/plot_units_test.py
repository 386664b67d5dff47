#!/usr/bin/python3
"""What tools/plot.py's figures show: axes in display units (nm, urad, mN, ms, kHz),
scaled errors on a log axis, the in-plane spectra on a log frequency axis, and a zoom
on a contact patch that is a sliver on the whole slider.

  plot_units_test.py TOOLS_DIR      (ctest: PlotUnits.FiguresShowReadableUnitsAndTheContactPatch)
"""
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../tools"))
import plot  # noqa: E402

HISTORY = ["fh_min_m", "fh_tec_m", "fh_transducer_m", "z_m", "pitch_rad", "roll_rad", "x_m", "y_m", "yaw_rad",
           "down_track_m", "off_track_m", "air_load_N", "contact_N", "adhesion_N", "friction_x_N", "friction_y_N",
           "shear_x_N", "shear_y_N"]


def write_csv(path, columns):
    names = list(columns)
    data = np.column_stack([np.asarray(columns[n], dtype=float) for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.9g")


def figure(*argv):
    args = plot.parser().parse_args(list(argv) + ["--out", "unused.png"])
    return args.run(args)


class PlotUnits(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = lambda name: os.path.join(self.dir.name, name)

    def tearDown(self):
        self.dir.cleanup()

    def test_steady_history_in_nm_and_urad_with_errors_on_a_log_axis(self):
        write_csv(self.path("h.csv"), {"iteration_1": [0, 1, 2], "fh_m": [10e-9, 4e-9, 2.5e-9],
                                       "pitch_rad": [1e-4, 1.1e-4, 1.12e-4], "roll_rad": [0, -1e-6, -2e-6],
                                       "force_error_1": [0.5, -1e-3, 1e-7]})
        fig = figure("lines", self.path("h.csv"), "--x", "iteration_1", "--y", "fh_m", "--y", "pitch_rad",
                     "--y", "roll_rad", "--y", "force_error_1")
        fh, pitch, roll, err = fig.axes
        self.assertEqual(fh.get_ylabel(), "spacing at trailing-edge centre (nm)")
        self.assertEqual(pitch.get_ylabel(), "pitch (µrad)")
        self.assertEqual(roll.get_ylabel(), "roll (µrad)")
        self.assertEqual(err.get_ylabel(), "|force error|")
        self.assertEqual(err.get_yscale(), "log")
        self.assertEqual(err.get_xlabel(), "iteration")
        np.testing.assert_allclose(fh.lines[0].get_ydata(), [10.0, 4.0, 2.5], rtol=1e-12)
        np.testing.assert_allclose(pitch.lines[0].get_ydata(), [100.0, 110.0, 112.0], rtol=1e-12)
        np.testing.assert_allclose(err.lines[0].get_ydata(), [0.5, 1e-3, 1e-7], rtol=1e-12)

    def write_run(self):
        n, dt = 4000, 1e-7
        t = np.arange(n) * dt
        columns = {"t_s": t}
        for k, name in enumerate(HISTORY):
            columns[name] = 1e-9 * (1 + k) * np.sin(2 * np.pi * 8e3 * t) + 1e-10 * np.sin(2 * np.pi * 500e3 * t)
        write_csv(self.path("history.csv"), columns)
        f = np.arange(n // 2 + 1) / (n * dt)
        spectra = {"f_Hz": f}
        for name in HISTORY:
            spectra[name + "2_per_Hz"] = 1e-20 / (1 + (f / 8e3) ** 2)
        write_csv(self.path("spectra.csv"), spectra)
        return f

    def test_in_plane_spectra_on_a_log_frequency_axis_in_khz(self):
        f = self.write_run()
        fig = figure("inplane", self.path("history.csv"), self.path("spectra.csv"))
        lefts, rights = fig.axes[0::2], fig.axes[1::2]
        self.assertEqual([a.get_xscale() for a in rights], ["log"] * 5)
        lo, hi = rights[0].get_xlim()
        self.assertAlmostEqual(lo, f[1] * 1e-3, places=9)  # the first bin, 2.5 kHz: the 8 kHz mode shows
        self.assertAlmostEqual(hi, 1000.0, places=9)
        self.assertEqual(rights[-1].get_xlabel(), "frequency (kHz)")
        self.assertEqual([a.get_ylabel() for a in lefts],
                         ["down-track x\n(nm)", "off-track y\n(nm)", "yaw\n(µrad)", "friction x / friction y\n(mN)",
                          "air shear x / air shear y\n(mN)"])
        self.assertEqual(lefts[-1].get_xlabel(), "time (ms)")
        # The vertical figure keeps its linear axis (the air-bearing modes near 1 MHz).
        dynamics = figure("dynamics", self.path("history.csv"), self.path("spectra.csv"))
        self.assertEqual(dynamics.axes[1].get_xscale(), "linear")
        self.assertEqual(dynamics.axes[10].get_ylabel(), "contact force\n(mN)")

    def test_the_vertical_spectra_keep_the_minimum_spacings_peak_in_view(self):
        f = self.write_run()
        for peak_Hz, shown_kHz in ((500e3, 1000.0), (1.16e6, 1500.0), (4.9e6, 5000.0)):
            spectra = {"f_Hz": f}
            for name in HISTORY:  # a pad bouncing at peak_Hz: above 1 MHz it must stay on the plot
                spectra[name + "2_per_Hz"] = 1e-20 / (1 + (f / 8e3) ** 2) + 1e-18 * (np.abs(f - peak_Hz) < 3e3)
            write_csv(self.path("spectra.csv"), spectra)
            fig = figure("dynamics", self.path("history.csv"), self.path("spectra.csv"))
            self.assertAlmostEqual(fig.axes[1].get_xlim()[1], shown_kHz, places=6, msg=f"peak at {peak_Hz} Hz")

    def write_field(self, patch):
        x = np.linspace(0, 0.85e-3, 171)           # 5 um spacing
        y = np.linspace(-0.35e-3, 0.35e-3, 141)
        X, Y = np.meshgrid(x, y)
        p = np.where(patch(X, Y), 20e6, 0.0)
        write_csv(self.path("f.csv"), {"x_m": X.ravel(), "y_m": Y.ravel(), "contact_Pa": p.ravel()})

    def test_contact_map_zooms_on_the_patch(self):
        # 10 um x 100 um at the trailing edge: 3 x 21 nodes of 171 x 141.
        self.write_field(lambda X, Y: (X > 0.8225e-3) & (X < 0.8375e-3) & (np.abs(Y) < 0.0525e-3))
        fig = figure("field", self.path("f.csv"), "--column", "contact_Pa", "--scale", "1e-6", "--zoom-nonzero")
        whole, zoom = fig.axes[0], fig.axes[1]
        self.assertEqual(zoom.get_xlabel(), "x from leading edge (µm)")
        # The window: the patch widened by a quarter of its extent and at least 3 nodes
        # (here 810-850 um: nodes 162-170), drawn to half a cell beyond its end nodes.
        x0, x1 = zoom.get_xlim()
        self.assertAlmostEqual(x0, 807.5, places=6)
        self.assertAlmostEqual(x1, 852.5, places=6)
        y0, y1 = zoom.get_ylim()
        self.assertLess(y0, -50.0)
        self.assertGreater(y0, -80.0)
        self.assertGreater(y1, 50.0)
        self.assertLess(y1, 80.0)
        self.assertEqual(len(whole.patches), 1)  # the window, outlined on the whole slider
        self.assertEqual(whole.get_xlabel(), "x from leading edge (mm)")

    def test_no_zoom_without_contact_or_for_a_field_over_the_slider(self):
        self.write_field(lambda X, Y: X < 0)
        fig = figure("field", self.path("f.csv"), "--column", "contact_Pa", "--zoom-nonzero")
        self.assertEqual(len(fig.axes), 2)  # the map and its colour bar
        self.assertIn("uniform: 0", fig.axes[0].get_title())
        self.write_field(lambda X, Y: X > 0.1e-3)
        self.assertEqual(len(figure("field", self.path("f.csv"), "--column", "contact_Pa", "--zoom-nonzero").axes), 2)


if __name__ == "__main__":
    unittest.main(verbosity=2)
