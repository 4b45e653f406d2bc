"""tools/metrics on a synthetic run directory whose figures are known in closed form.

The autopilot boots into IDLE, is armed at 1 s and flies DEPTH from 2 s: depth legs 2 -> 10 -> 25 m
(at 2 s and 150 s), each a first-order response with tau = 5 s (2 % settling at tau ln 50 =
19.56 s, 10-90 % rise tau ln 9 = 10.99 s, no overshoot); the rows before DEPTH are no leg. The
plane command is a 0.2 rad, 0.25 Hz sine (total variation 4 A f = 0.2 rad/s). attitude_stale is
raised twice (200-210 s, 220-230 s); depth_stale at 250 s aborts the flight (ABORT to the end,
set point 0, so no third leg) and stays active. Max depth 25 m against a 30 m limit."""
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
from divepilot_tools.run_metrics import LEG_KEYS, compute, format_table  # noqa: E402

TAU, DT = 5.0, 0.02
T_DEPTH, T_ABORT = 2.0, 250.0
LEGS = [(T_DEPTH, 10.0), (150.0, 25.0)]  # (start time, set point); start depth 2 m


def _mode(x: float) -> str:
    return "IDLE" if x < 1.0 else "ARMED" if x < T_DEPTH else "DEPTH" if x < T_ABORT else "ABORT"


def reference_gap(x: float) -> float:
    """z - zr of the run with a reference column: 0.25 m at most in DEPTH, 5 m outside it."""
    return 0.25 * math.sin(0.1 * x) if _mode(x) == "DEPTH" else 5.0


def write_run(d: str, safety_columns: bool = True, reference: bool = False) -> None:
    t = np.arange(0.0, 300.0, DT)
    sp = np.where(t < 150.0, 10.0, 25.0)
    sp = np.where(t >= T_ABORT, 0.0, sp)
    depth = np.full_like(t, 2.0)
    for (t0, target), nxt in zip(LEGS, [150.0, 1e9]):
        m = (t >= t0) & (t < nxt)
        start = 2.0 if t0 == T_DEPTH else depth[np.argmax(t >= t0) - 1]
        depth[m] = target + (start - target) * np.exp(-(t[m] - t0) / TAU)
    plane = 0.2 * np.sin(2 * math.pi * 0.25 * t)
    mode = [_mode(x) for x in t]
    faults = []
    for x in t:
        names = []
        if 200.0 <= x < 210.0 or 220.0 <= x < 230.0:
            names.append("attitude_stale")
        if x >= T_ABORT:
            names.insert(0, "depth_stale")
        faults.append("|".join(names))
    cause = ["none"] * len(t)
    cause_fault = [""] * len(t)
    previous = [mode[0]] + mode[:-1]
    previous[0] = "BOOT"  # the core boots into IDLE in cycle 0
    cause[0] = "boot_complete"
    for i in range(1, len(t)):
        if mode[i] != mode[i - 1]:
            cause[i] = "fault" if mode[i] == "ABORT" else "request"
            cause_fault[i] = "depth_stale" if mode[i] == "ABORT" else ""
    with open(os.path.join(d, "firmware.csv"), "w") as f:
        extra = ",previous_mode,cause,cause_fault,max_depth_limit_m" if safety_columns else ""
        extra += ",depth_reference_m" if reference else ""
        f.write("time_s,cycle,mode,faults,depth_m,pitch_rad,depth_setpoint_m,plane_cmd_rad,overrun,missed_frames"
                f"{extra}\n")
        for i in range(len(t)):
            extra = f",{previous[i]},{cause[i]},{cause_fault[i]},30" if safety_columns else ""
            extra += f",{depth[i] - reference_gap(t[i]):.9f}" if reference else ""
            f.write(f"{t[i]:.3f},{i},{mode[i]},{faults[i]},{depth[i] + 0.01:.6f},0.0,{sp[i]:.3f},"
                    f"{plane[i]:.9f},{1 if i == 100 else 0},{2 if i == 7 else 0}{extra}\n")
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

    def test_legs_start_when_depth_mode_starts_and_end_at_the_abort(self):
        legs = self.m["legs"]
        self.assertAlmostEqual(legs[0]["start_time_s"], T_DEPTH, delta=1e-9)
        self.assertAlmostEqual(legs[1]["start_time_s"], 150.0, delta=1e-9)
        self.assertAlmostEqual(legs[1]["end_time_s"], T_ABORT - DT, delta=1e-9)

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

    def test_reference_error_is_null_without_the_reference_column(self):
        self.assertIsNone(self.m["overall"]["max_reference_error_m"])

    def test_reference_error_is_the_largest_gap_in_depth_mode(self):
        d = tempfile.mkdtemp()
        write_run(d, reference=True)
        m = compute(load_run(d))
        # max of 0.25 |sin(0.1 t)| over 2 .. 250 s: 0.25 at t = 5 pi k; outside DEPTH the 5 m is not counted
        self.assertAlmostEqual(m["overall"]["max_reference_error_m"], 0.25, delta=1e-6)

    def test_counts_and_speed(self):
        self.assertEqual(self.m["cycles"], 15000)
        self.assertEqual(self.m["overruns"], 1)
        self.assertEqual(self.m["missed_sensor_frames"], 2)
        self.assertAlmostEqual(self.m["sim_speed_x"], (300.0 - DT) / 3.0, delta=1e-6)

    def test_mode_changes_have_time_from_to_and_cause(self):
        self.assertEqual(self.m["mode_changes"], [
            {"t_s": 0.0, "from": "BOOT", "to": "IDLE", "cause": "boot_complete", "cause_fault": None},
            {"t_s": 1.0, "from": "IDLE", "to": "ARMED", "cause": "request", "cause_fault": None},
            {"t_s": 2.0, "from": "ARMED", "to": "DEPTH", "cause": "request", "cause_fault": None},
            {"t_s": 250.0, "from": "DEPTH", "to": "ABORT", "cause": "fault", "cause_fault": "depth_stale"},
        ])

    def test_faults_have_first_raise_last_clear_and_count(self):
        self.assertEqual(self.m["faults"], [
            {"name": "attitude_stale", "first_raised_s": 200.0, "cleared_s": 230.0, "times_raised": 2},
            {"name": "depth_stale", "first_raised_s": 250.0, "cleared_s": None, "times_raised": 1},
        ])

    def test_max_depth_limit_from_the_log_beside_the_truth(self):
        self.assertAlmostEqual(self.m["max_depth_m"], 25.0, delta=1e-6)
        self.assertEqual(self.m["max_depth_limit_m"], 30.0)
        self.assertAlmostEqual(self.m["max_depth_margin_m"], 5.0, delta=1e-6)
        self.assertEqual(self.m["overall"]["max_depth_limit_m"], 30.0)

    def test_table_lists_the_limit_the_changes_and_the_faults(self):
        table = format_table(self.m)
        self.assertIn("max depth 25.00 m of limit 30.00 m (margin 5.00 m)", table)
        self.assertIn("mode DEPTH -> ABORT (fault depth_stale)", table)
        self.assertIn("fault attitude_stale", table)
        self.assertIn("raised 2x, cleared 230.00 s", table)
        self.assertIn("still active", table)

    def test_cli_writes_metrics_json_and_prints_table(self):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "metrics"), self.dir],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("overall", r.stdout)
        with open(os.path.join(self.dir, "metrics.json")) as f:
            self.assertEqual(json.load(f)["cycles"], 15000)

    def test_an_old_log_takes_the_limit_from_the_runs_autopilot_toml(self):
        d = tempfile.mkdtemp()
        write_run(d, safety_columns=False)
        with open(os.path.join(d, "autopilot.toml"), "w") as f:
            f.write("[envelope]\nmax_depth_m = 40.0\n")
        m = compute(load_run(d))
        self.assertEqual(m["max_depth_limit_m"], 40.0)
        self.assertAlmostEqual(m["max_depth_margin_m"], 15.0, delta=1e-6)
        self.assertIsNone(m["mode_changes"][0]["cause"])  # no cause column: unknown, not guessed
        self.assertEqual(m["mode_changes"][0]["from"], "IDLE")  # row 0: no row before, no previous_mode
        os.remove(os.path.join(d, "autopilot.toml"))
        self.assertIsNone(compute(load_run(d))["max_depth_limit_m"])

    def test_cli_names_a_directory_that_is_not_a_run(self):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "metrics"), tempfile.mkdtemp()],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("no firmware.csv", r.stderr)


if __name__ == "__main__":
    unittest.main()
