"""tools/sine-fit on synthetic run directories whose answer is known in closed form.

The set point is 10 m + 2 m sin(w (t - 30 s)), w = 2 pi / 60 s, sampled every 2 s from 30 s to
210 s and held (as suite/sine-2m-60s.toml); the reference the law is given is the exact sine
delayed by 3 s at 0.95 of its amplitude; the true depth (truth.csv) is the exact sine delayed by
5 s at 0.9 of its amplitude, 0.05 m deep of it. So the depth against the reference has amplitude
ratio 0.9 / 0.95 = 0.947, lag 2 s and offset 0.05 m, every figure exact up to the fit's
arithmetic on whole periods. Bad input is one line on stderr and exit 2."""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")
sys.path.insert(0, os.path.join(TOOLS, "lib"))
from divepilot_tools.run_directory import RunDirectoryError, load_run  # noqa: E402
from divepilot_tools.sine_fit import analyse, fit  # noqa: E402

W = 2.0 * math.pi / 60.0
DT = 0.02


def sine(t, delay, gain, offset=0.0):
    return np.where((t >= 30.0 + delay) & (t <= 210.0 + delay),
                    10.0 + offset + 2.0 * gain * np.sin(W * (t - 30.0 - delay)), 10.0 + offset)


def write_run(d: str, truth: bool = True) -> None:
    t = np.round(np.arange(0.0, 240.0, DT), 6)
    held = np.clip(np.floor((t - 30.0) / 2.0 + 1e-9) * 2.0 + 30.0, 30.0, 210.0)
    sp = np.where(t < 30.0, 10.0, 10.0 + 2.0 * np.sin(W * (held - 30.0)))
    sp = np.where(t < 0.1, 0.0, sp)  # nothing flown before DEPTH
    mode = ["IDLE" if x < 0.1 else "DEPTH" for x in t]
    ref = sine(t, 3.0, 0.95)
    depth = sine(t, 5.0, 0.9, 0.05)
    with open(os.path.join(d, "firmware.csv"), "w") as f:
        f.write("time_s,mode,depth_m,depth_setpoint_m,depth_reference_m\n")
        for i in range(len(t)):
            # firmware.csv's depth is off by 1 m: the tool must prefer the truth where it has one
            f.write(f"{t[i]:.2f},{mode[i]},{depth[i] + 1.0:.6f},{sp[i]:.6f},{ref[i]:.6f}\n")
    if truth:
        with open(os.path.join(d, "truth.csv"), "w") as f:
            f.write("time_s,depth_m\n")
            for i in range(len(t)):
                f.write(f"{t[i]:.2f},{depth[i]:.6f}\n")


def run_cli(*args):
    return subprocess.run([sys.executable, os.path.join(TOOLS, "sine-fit"), *args], capture_output=True, text=True)


class SineFit(unittest.TestCase):
    def mkdtemp(self) -> str:
        d = tempfile.mkdtemp(prefix="divepilot-sine-fit-")
        self.addCleanup(shutil.rmtree, d, True)
        return d

    def setUp(self):
        self.dir = self.mkdtemp()
        write_run(self.dir)

    def test_a_pure_sinusoid_is_fitted_exactly(self):
        t = np.arange(0.0, 120.0, DT)
        f = fit(t, 3.0 + 0.7 * np.cos(W * t + 0.4), 60.0)
        self.assertAlmostEqual(f["mean"], 3.0, places=9)
        self.assertAlmostEqual(f["amplitude"], 0.7, places=9)
        self.assertAlmostEqual(f["phase_rad"], 0.4, places=9)
        self.assertLess(f["residual_rms"], 1e-9)

    def test_the_default_window_is_whole_periods_after_the_transient(self):
        r = analyse(load_run(self.dir), 60.0)
        # the set point first moves at 32 s and last at 210 s: two periods, 90 .. 210 s
        self.assertAlmostEqual(r["from_s"], 90.0, places=6)
        self.assertAlmostEqual(r["to_s"], 210.0, places=6)

    def test_ratio_lag_and_offset_against_the_reference(self):
        r = analyse(load_run(self.dir), 60.0, 100.0, 160.0)  # inside every delayed sine
        c = r["vs_reference"]
        self.assertAlmostEqual(c["amplitude_ratio"], 0.9 / 0.95, places=4)
        self.assertAlmostEqual(c["lag_s"], 2.0, places=2)
        self.assertAlmostEqual(c["mean_offset_m"], 0.05, places=4)
        self.assertAlmostEqual(r["depth"]["amplitude"], 1.8, places=4)

    def test_against_the_held_set_point(self):
        # holding every 2 s puts the set point 1 s behind the sine on average, at sinc(w) amplitude
        r = analyse(load_run(self.dir), 60.0, 90.0, 210.0)
        c = r["vs_setpoint"]
        self.assertAlmostEqual(c["lag_s"], 5.0 - 1.0, delta=0.02)
        self.assertAlmostEqual(r["setpoint"]["amplitude"], 2.0 * math.sin(W) / W, delta=0.002)

    def test_without_truth_the_autopilots_depth_is_used(self):
        d = self.mkdtemp()
        write_run(d, truth=False)
        r = analyse(load_run(d), 60.0, 100.0, 160.0)
        self.assertAlmostEqual(r["vs_reference"]["mean_offset_m"], 1.05, places=4)

    def test_cli_prints_the_tables_and_the_json(self):
        r = run_cli(self.dir, "--period", "60")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("| reference |", r.stdout)
        r = run_cli(self.dir, "--period", "60", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertAlmostEqual(json.loads(r.stdout)["to_s"], 210.0, places=6)

    def test_a_flat_reference_has_no_ratio_or_lag_and_the_json_stays_json(self):
        # --from/--to inside the first 30 s: the set point and the reference are still flat there
        r = run_cli(self.dir, "--period", "10", "--from", "2", "--to", "28", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        doc = json.loads(r.stdout)  # strict: NaN would not parse as standard JSON here
        self.assertIsNone(doc["vs_reference"]["amplitude_ratio"])
        self.assertIsNone(doc["vs_setpoint"]["lag_s"])
        self.assertNotIn("NaN", r.stdout)
        r = run_cli(self.dir, "--period", "10", "--from", "2", "--to", "28")
        self.assertIn("no sinusoid", r.stdout)

    def test_a_reference_column_of_nan_is_left_out(self):
        d = self.mkdtemp()
        write_run(d)
        path = os.path.join(d, "firmware.csv")
        with open(path) as f:
            rows = [line.rstrip("\n").split(",") for line in f]
        with open(path, "w") as f:
            f.write(",".join(rows[0]) + "\n")
            for row in rows[1:]:
                f.write(",".join(row[:4] + ["nan"]) + "\n")
        r = analyse(load_run(d), 60.0)
        self.assertNotIn("reference", r)
        self.assertIn("vs_setpoint", r)

    def assert_bad(self, args, text):
        r = run_cli(*args)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn(text, lines[0])

    def test_bad_input_is_one_line_and_exit_2(self):
        empty = self.mkdtemp()
        binary = self.mkdtemp()
        with open(os.path.join(binary, "firmware.csv"), "wb") as f:
            f.write(bytes(range(256)) * 4)
        a_file = os.path.join(self.dir, "firmware.csv")
        flat = self.mkdtemp()
        with open(os.path.join(flat, "firmware.csv"), "w") as f:
            f.write("time_s,mode,depth_m,depth_setpoint_m\n" + "".join(f"{k * DT:.2f},DEPTH,10,10\n" for k in range(100)))
        empty_csv = self.mkdtemp()
        open(os.path.join(empty_csv, "firmware.csv"), "w").close()
        header_only = self.mkdtemp()
        with open(os.path.join(header_only, "firmware.csv"), "w") as f:
            f.write("time_s,mode,depth_m,depth_setpoint_m\n")
        bad_json, list_json, dir_json = self.mkdtemp(), self.mkdtemp(), self.mkdtemp()
        for d, text in ((bad_json, "{not json"), (list_json, "[]")):
            write_run(d)
            with open(os.path.join(d, "run.json"), "w") as f:
                f.write(text)
        write_run(dir_json)
        os.mkdir(os.path.join(dir_json, "run.json"))
        cases = [
            ([empty, "--period", "60"], "no firmware.csv"),
            ([a_file, "--period", "60"], "not a run directory"),
            ([binary, "--period", "60"], "not a CSV text file"),
            ([empty_csv, "--period", "60"], "empty file"),
            ([flat, "--period", "60"], "never changes"),
            ([self.dir], "--period"),
            ([self.dir, "--period", "nan"], "out of range"),
            ([self.dir, "--period", "inf"], "out of range"),
            ([self.dir, "--period", "-60"], "out of range"),
            ([self.dir, "--period", "0"], "out of range"),
            ([self.dir, "--period", "sixty"], "not a number"),
            ([self.dir, "--period", "60", "--from", "100", "--to", "50"], "empty"),
            ([self.dir, "--period", "60", "--from", "100", "--to", "500"], "beyond the run"),
            ([self.dir, "--period", "60", "--from", "100", "--to", "130"], "shorter than one period"),
            ([self.dir, "--period", "150", "--json"], "less than 1.5 periods"),
            ([self.dir, "--period", "0.02"], "samples of 0.02 s"),
            ([self.dir, "--period", "1e-9"], "out of range for this run"),
            ([header_only, "--period", "60", "--from", "0", "--to", "100"], "fewer than 2 rows"),
            ([bad_json, "--period", "60"], "not JSON"),
            ([list_json, "--period", "60"], "not a JSON object"),
            ([dir_json, "--period", "60"], "cannot read"),
        ]
        for args, text in cases:
            with self.subTest(args=args):
                self.assert_bad(args, text)


if __name__ == "__main__":
    unittest.main()
