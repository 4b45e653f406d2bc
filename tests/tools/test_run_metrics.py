"""tools/metrics on a synthetic run directory whose figures are known in closed form.

Depth legs 2 -> 10 -> 25 m, each a first-order response with tau = 5 s (2 % settling at
tau ln 50 = 19.56 s, 10-90 % rise tau ln 9 = 10.99 s, no overshoot); the plane command is a
0.2 rad, 0.25 Hz sine (total variation 4 A f = 0.2 rad/s); two modes and one fault onset."""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")
sys.path.insert(0, os.path.join(TOOLS, "lib"))
from divepilot_tools.run_directory import load_run  # noqa: E402
from divepilot_tools.run_metrics import LEG_KEYS, compute  # noqa: E402

TAU, DT = 5.0, 0.02
LEGS = [(0.0, 10.0), (150.0, 25.0)]  # (start time, set point); start depth 2 m


def write_run(d: str) -> None:
    t = np.arange(0.0, 300.0, DT)
    sp = np.where(t < 150.0, 10.0, 25.0)
    depth = np.empty_like(t)
    z0 = 2.0
    for (t0, target), nxt in zip(LEGS, [150.0, 1e9]):
        m = (t >= t0) & (t < nxt)
        start = z0 if t0 == 0.0 else depth[np.argmax(t >= t0) - 1]
        depth[m] = target + (start - target) * np.exp(-(t[m] - t0) / TAU)
    plane = 0.2 * np.sin(2 * math.pi * 0.25 * t)
    mode = ["IDLE" if x < 1.0 else "MISSION" for x in t]
    faults = ["gyro_stale" if 200.0 <= x < 210.0 else "" for x in t]
    with open(os.path.join(d, "firmware.csv"), "w") as f:
        f.write("time_s,cycle,mode,faults,depth_m,pitch_rad,depth_setpoint_m,plane_cmd_rad,overrun,missed_frames\n")
        for i in range(len(t)):
            f.write(f"{t[i]:.3f},{i},{mode[i]},{faults[i]},{depth[i] + 0.01:.6f},0.0,{sp[i]:.3f},"
                    f"{plane[i]:.9f},{1 if i == 100 else 0},{2 if i == 7 else 0}\n")
    with open(os.path.join(d, "truth.csv"), "w") as f:
        f.write("time_s,depth_m,pitch_rad,plane_rad\n")
        for i in range(len(t)):
            f.write(f"{t[i]:.3f},{depth[i]:.9f},{0.1 * math.sin(t[i]):.9f},{plane[i]:.9f}\n")
    with open(os.path.join(d, "run.json"), "w") as f:
        json.dump({"name": "synthetic", "wall_time_s": 3.0, "plane_limit_rad": 0.4}, f)


class RunMetrics(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp()
        write_run(cls.dir)
        cls.m = compute(load_run(cls.dir))

    def test_every_leg_has_every_key(self):
        self.assertEqual(len(self.m["legs"]), 2)
        for leg in self.m["legs"]:
            for k in LEG_KEYS:
                self.assertIn(k, leg)

    def test_first_order_legs_match_closed_form(self):
        for leg in self.m["legs"]:
            self.assertAlmostEqual(leg["settling_time_s"], TAU * math.log(50), delta=DT)
            self.assertAlmostEqual(leg["rise_time_s"], TAU * math.log(9), delta=DT)
            self.assertLess(leg["overshoot_pct"], 1e-6)
            step = abs(leg["depth_setpoint_m"] - leg["depth_from_m"])
            self.assertAlmostEqual(leg["settling_time_0p1m_s"], TAU * math.log(step / 0.1), delta=DT)
        self.assertAlmostEqual(self.m["legs"][0]["depth_from_m"], 2.0, places=6)

    def test_truth_not_sensor_depth_is_used(self):
        self.assertAlmostEqual(self.m["overall"]["max_depth_m"], 25.0, delta=1e-6)

    def test_plane_activity(self):
        o = self.m["overall"]
        self.assertAlmostEqual(o["plane_total_variation_rad_per_s"], 4 * 0.2 * 0.25, delta=2e-3)
        self.assertEqual(o["plane_saturated_fraction"], 0.0)
        self.assertAlmostEqual(o["max_abs_plane_rad"], 0.2, delta=1e-6)
        self.assertAlmostEqual(o["max_abs_pitch_rad"], 0.1, delta=1e-4)

    def test_counts_events_and_speed(self):
        self.assertEqual(self.m["cycles"], 15000)
        self.assertEqual(self.m["overruns"], 1)
        self.assertEqual(self.m["missed_sensor_frames"], 2)
        self.assertAlmostEqual(self.m["sim_speed_x"], (300.0 - DT) / 3.0, delta=1e-6)
        self.assertEqual([c["mode"] for c in self.m["mode_changes"]], ["IDLE", "MISSION"])
        self.assertAlmostEqual(self.m["mode_changes"][1]["time_s"], 1.0, delta=DT)
        self.assertEqual(self.m["faults"], [{"name": "gyro_stale", "time_s": 200.0}])

    def test_cli_writes_metrics_json_and_prints_table(self):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "metrics"), self.dir],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("overall", r.stdout)
        with open(os.path.join(self.dir, "metrics.json")) as f:
            self.assertEqual(json.load(f)["cycles"], 15000)

    def test_cli_names_a_directory_that_is_not_a_run(self):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "metrics"), tempfile.mkdtemp()],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("no firmware.csv", r.stderr)


if __name__ == "__main__":
    unittest.main()
