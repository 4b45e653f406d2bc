"""Step metrics against closed-form responses a reader can check by hand."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools", "lib"))
from divepilot_tools.step_metrics import (depth_legs, legs, saturated_fraction, step_figures,  # noqa: E402
                                          total_variation_per_second)


class FirstOrderStep(unittest.TestCase):
    # y = start + step (1 - exp(-t/tau)): 2 % settling at tau ln 50, 10-90 % rise tau ln 9.
    tau, start, target = 4.0, 10.0, 25.0
    t = np.arange(0.0, 80.0, 0.001)
    y = start + (target - start) * (1.0 - np.exp(-t / tau))

    def test_settling_rise_and_overshoot(self):
        f = step_figures(self.t, self.y, self.start, self.target)
        self.assertAlmostEqual(f.settling_time_s, self.tau * math.log(50.0), delta=2e-3)
        self.assertAlmostEqual(f.rise_time_s, self.tau * math.log(9.0), delta=1e-5)
        self.assertEqual(f.overshoot_pct, 0.0)

    def test_absolute_band(self):
        # |error| = 15 exp(-t/tau) <= 0.1  =>  t = tau ln 150
        f = step_figures(self.t, self.y, self.start, self.target, band_abs=0.1)
        self.assertAlmostEqual(f.settling_time_abs_s, self.tau * math.log(150.0), delta=2e-3)

    def test_downward_step_is_symmetric(self):
        y = self.start - (self.y - self.start)
        f = step_figures(self.t, y, self.start, 2 * self.start - self.target)
        self.assertAlmostEqual(f.settling_time_s, self.tau * math.log(50.0), delta=2e-3)
        self.assertEqual(f.overshoot_pct, 0.0)


class SecondOrderStep(unittest.TestCase):
    def test_overshoot_matches_exp_of_minus_zeta_pi(self):
        zeta, wn = 0.5, 0.8
        wd = wn * math.sqrt(1 - zeta**2)
        t = np.arange(0.0, 60.0, 0.0005)
        y = 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t))
        f = step_figures(t, 5.0 + 5.0 * y, 5.0, 10.0)
        self.assertAlmostEqual(f.overshoot_pct, 100 * math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2)), delta=1e-3)

    def test_never_settling_gives_none(self):
        t = np.linspace(0.0, 10.0, 1001)
        f = step_figures(t, 1.0 + 0.5 * np.sin(t), 0.0, 1.0)
        self.assertIsNone(f.settling_time_s)
        self.assertIsNone(f.rms_error_after_settling)


class PlaneActivity(unittest.TestCase):
    def test_total_variation_of_a_sine_is_four_amplitudes_per_period(self):
        a, w = 0.2, 2 * math.pi * 0.5  # 0.5 Hz
        t = np.linspace(0.0, 20.0, 200001)
        self.assertAlmostEqual(total_variation_per_second(t, a * np.sin(w * t)), 4 * a * 0.5, delta=1e-4)

    def test_a_leg_starting_within_the_band_is_a_hold_not_a_tiny_step(self):
        # Started 1.5e-7 m off the set point (drift since it was given), then 0.05 m of wave motion:
        # no overshoot in percent of 1.5e-7 m, and settled at once in the 0.1 m band.
        t = np.arange(0.0, 100.0, 0.02)
        y = 10.0 + 1.5e-7 + 0.05 * np.sin(0.5 * t)
        f = step_figures(t, y, 10.0 + 1.5e-7, 10.0)
        self.assertEqual(f.overshoot_pct, 0.0)
        self.assertEqual(f.settling_time_s, 0.0)
        self.assertIsNone(f.rise_time_s)

    def test_saturated_fraction(self):
        u = np.array([0.4, -0.4, 0.1, 0.0, 0.39999999])
        self.assertAlmostEqual(saturated_fraction(u, 0.4), 3 / 5)


class Legs(unittest.TestCase):
    def test_constant_setpoint_runs(self):
        sp = np.array([10, 10, 10, 25, 25, 15, 15, 15], dtype=float)
        self.assertEqual(legs(np.arange(8.0), sp), [(0, 3), (3, 5), (5, 8)])

    def test_depth_legs_are_only_the_rows_flown_in_depth(self):
        # IDLE, ARMED before (set point already 10), a PITCH interlude, SURFACE at the end.
        sp = np.array([10, 10, 10, 10, 10, 10, 25, 25, 25, 25, 0, 0], dtype=float)
        modes = ["IDLE", "ARMED", "DEPTH", "DEPTH", "PITCH", "DEPTH", "DEPTH", "DEPTH", "DEPTH", "DEPTH",
                 "SURFACE", "SURFACE"]
        # (2, 4) before the PITCH row; the single DEPTH row at 5 is too short to be a leg.
        self.assertEqual(depth_legs(np.arange(12.0), sp, modes), [(2, 4), (6, 10)])
        self.assertEqual(depth_legs(np.arange(12.0), sp, None), legs(np.arange(12.0), sp))


if __name__ == "__main__":
    unittest.main()
