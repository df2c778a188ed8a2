#!/usr/bin/python3
"""Unit tests of scripts/study/analysis.py on tables with known answers (python3 -m unittest)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "study"))
import analysis  # noqa: E402


class Analysis(unittest.TestCase):
    def test_linear_fit_recovers_a_line_and_its_scatter(self):
        x = [1.0, 2.0, 3.0, 4.0]
        fit = analysis.linear_fit(x, [0.5 - 2.0 * v for v in x])
        self.assertAlmostEqual(fit["slope"], -2.0, places=12)
        self.assertAlmostEqual(fit["intercept"], 0.5, places=12)
        self.assertAlmostEqual(fit["r2"], 1.0, places=12)
        self.assertAlmostEqual(fit["slope_error"], 0.0, places=12)
        # y = x + (-e, e, -e, e): the slope 1 + 2 e / sxx (sxx = 5), residuals e (-0.4, 1.2,
        # -1.2, 0.4), their variance 3.2 e^2 / 2, the slope's standard error sqrt(1.6 e^2 / 5).
        e = 0.1
        fit = analysis.linear_fit(x, [v + (e if i % 2 else -e) for i, v in enumerate(x)])
        self.assertAlmostEqual(fit["slope"], 1.0 + 0.4 * e, places=12)
        self.assertAlmostEqual(fit["slope_error"], math.sqrt(1.6 * e * e / 5.0), places=12)
        self.assertLess(fit["r2"], 1.0)

    def test_damping_derivatives_and_the_zero_crossing(self):
        t = 1.582e-4
        f = [9.0, 12.0, 18.0]
        averages = [{"Cl": 0.2 - 0.01 * v, "Cn": 0.003 * v} for v in f]
        d = analysis.damping_derivatives(f, averages, t)
        self.assertAlmostEqual(d["free_roll_hz"], 20.0, places=9)
        self.assertAlmostEqual(d["Cl"]["slope"], -0.01 / (math.pi * t), places=6)

    def test_roll_averages_over_the_last_period(self):
        table = {"CN": [9.0, 9.0, 1.0, 2.0, 3.0], "step": [1, 2, 3, 4, 5]}
        last = analysis.last_period(table, 3)
        self.assertEqual(analysis.roll_averages(last, ["CN"])["CN"], 2.0)
        with self.assertRaises(ValueError):
            analysis.last_period(table, 6)

    def test_periodic_interpolation_wraps_around(self):
        phi = [0.0, 90.0, 180.0, 270.0]
        v = [0.0, 1.0, 0.0, -1.0]
        self.assertAlmostEqual(analysis.periodic_interpolate(phi, v, 45.0), 0.5)
        self.assertAlmostEqual(analysis.periodic_interpolate(phi, v, 315.0), -0.5)
        self.assertAlmostEqual(analysis.periodic_interpolate(phi, v, 405.0), 0.5)

    def test_canard_stops_are_the_first_samples_of_a_hold_after_a_ramp(self):
        phi = [float(p) for p in range(0, 360, 10)]
        delta = [15.0 if p < 100 else max(-15.0, 15.0 - 3.0 * (p - 100)) for p in phi]
        self.assertEqual(analysis.canard_stops(phi, delta), [110.0])

    def test_overshoot_is_measured_the_way_the_statics_moved(self):
        static = {"phi_deg": [float(p) for p in range(0, 360, 10)]}
        static["CN"] = [1.0 - 0.01 * max(0.0, min(p, 100.0) - 80.0) for p in static["phi_deg"]]
        # The statics fall from 1.0 to 0.8 over the ramp 80-100 deg; the dynamic loads dip to
        # 0.7 at 110 deg and come back: an overshoot of 0.1 downwards.
        dynamic = {"phi_deg": static["phi_deg"],
                   "CN": [s - (0.1 if p == 110.0 else 0.0) for p, s in zip(static["phi_deg"], static["CN"])]}
        o = analysis.overshoot(dynamic, static, "CN", 100.0, 145.0, 20.0)
        self.assertEqual(o["direction"], -1.0)
        self.assertAlmostEqual(o["beyond"], 0.1)
        self.assertEqual(o["phi_deg"], 110.0)
        # Short of the statics instead: beyond < 0 at its largest.
        dynamic["CN"] = [s + (0.05 if 100.0 <= p <= 145.0 else 0.0) for p, s in zip(static["phi_deg"], static["CN"])]
        self.assertAlmostEqual(analysis.overshoot(dynamic, static, "CN", 100.0, 145.0, 20.0)["beyond"], -0.05)

    def test_free_roll_rate_is_revolutions_over_time(self):
        rate = 15.0
        t = [i * 1e-3 for i in range(400)]
        table = {"step": [float(i) for i in range(400)], "time": t,
                 "phi_deg": [360.0 * rate * s + 5.0 * math.sin(4 * math.pi * rate * s) for s in t],
                 "roll_rate_hz": [rate] * 400, "Cl": [0.0] * 400}
        r = analysis.free_roll_rate(table, 2)
        self.assertAlmostEqual(r["rate_hz"], rate, delta=0.05)
        self.assertAlmostEqual(r["previous_rate_hz"], rate, delta=0.1)
        with self.assertRaises(ValueError):
            analysis.free_roll_rate(table, 5)


if __name__ == "__main__":
    unittest.main()
