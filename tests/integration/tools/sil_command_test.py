"""tools/sil end to end on a short mission: the run directory has every file, metrics.json has
every key of the tools' contract with plausible values, and bad input fails before anything starts.

Usage: sil_command_test.py BUILD_DIR {can|memory}"""
import json
import os
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))))
SIL = os.path.join(ROOT, "tools", "sil")
BUILD, BUS = sys.argv[1], sys.argv[2]
LEG_KEYS = ["settling_time_s", "settling_time_0p1m_s", "overshoot_pct", "rise_time_s", "rms_depth_error_m",
            "max_depth_m", "max_abs_pitch_rad", "max_abs_plane_rad", "plane_total_variation_rad_per_s",
            "plane_saturated_fraction"]
TOP_KEYS = ["legs", "overall", "cycles", "overruns", "missed_sensor_frames", "sim_speed_x", "faults", "mode_changes",
            "max_depth_m", "max_depth_limit_m", "max_depth_margin_m"]


def sil(*args):
    return subprocess.run([SIL, "--build-dir", BUILD, *args], capture_output=True, text=True)


class SilCommand(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = os.path.join(tempfile.mkdtemp(), "run")
        # The first leg of the default mission (2 m -> 10 m), long enough to settle.
        cls.r = sil(os.path.join(ROOT, "sil", "scenarios", "default.toml"), "--duration", "100",
                    "--bus", BUS, "--out", cls.out)

    def test_run_succeeds_and_prints_the_table(self):
        self.assertEqual(self.r.returncode, 0, self.r.stderr[-3000:])
        self.assertIn("settle 2% s", self.r.stdout)
        self.assertIn("overall", self.r.stdout)

    def test_run_directory_holds_every_file(self):
        expected = ["firmware.csv", "truth.csv", "run.json", "metrics.json", "plot.png", "autopilot.toml",
                    "scenario.toml", "scenario.json"] + (["bus.log", "processes.json"] if BUS == "can" else [])
        for name in expected:
            self.assertTrue(os.path.exists(os.path.join(self.out, name)), name)
        # The scenario as the simulator resolved it (what a file built on a base flew with).
        with open(os.path.join(self.out, "scenario.json")) as f:
            resolved = json.load(f)
        self.assertEqual(resolved["scenario"]["name"], "default")
        self.assertEqual(resolved["environment"]["waves"]["significant_height_m"], 0.5)
        self.assertTrue(resolved["autopilot"]["config"].endswith("remus100-default.autopilot.toml"))

    def test_metrics_keys_and_plausible_values(self):
        with open(os.path.join(self.out, "metrics.json")) as f:
            m = json.load(f)
        for k in TOP_KEYS:
            self.assertIn(k, m)
        self.assertEqual(len(m["legs"]), 1)
        leg = m["legs"][0]
        for k in LEG_KEYS:
            self.assertIn(k, leg)
        self.assertAlmostEqual(leg["depth_setpoint_m"], 10.0)
        self.assertIsNotNone(leg["settling_time_s"])
        self.assertLess(leg["settling_time_s"], 95.0)
        self.assertLess(leg["overshoot_pct"], 10.0)
        self.assertLess(abs(m["overall"]["max_depth_m"] - 10.0), 1.0)
        self.assertLess(m["overall"]["max_abs_pitch_rad"], 0.5)
        self.assertGreaterEqual(m["overall"]["plane_saturated_fraction"], 0.0)
        self.assertEqual(m["cycles"], 5000)
        self.assertEqual(m["missed_sensor_frames"], 0)
        # Simulated over wall time: positive, and no claim beyond that (on a loaded machine a
        # lockstep run over UML was measured at 0.66x real time; speed is a benchmark's figure).
        self.assertGreater(m["sim_speed_x"], 0.0)
        # The scenario's config starts IDLE; the mission computer's request makes it DEPTH.
        self.assertEqual(m["mode_changes"][-1]["to"], "DEPTH")
        for c in m["mode_changes"]:
            self.assertEqual(set(c), {"t_s", "from", "to", "cause", "cause_fault"})
        self.assertEqual(m["max_depth_limit_m"], 100.0)  # the config's [envelope] max_depth_m
        self.assertAlmostEqual(m["max_depth_margin_m"], 100.0 - m["max_depth_m"], places=9)
        for f in m["faults"]:
            self.assertEqual(set(f), {"name", "first_raised_s", "cleared_s", "times_raised"})
        if BUS == "can":
            with open(os.path.join(self.out, "bus.log")) as f:
                head = f.readline()
            self.assertRegex(head, r"^\(\d+\.\d+\) vcan0 [0-9A-F]{3}#")  # candump -l format

    def test_bad_scenario_fails_before_anything_starts(self):
        d = tempfile.mkdtemp()
        bad = os.path.join(d, "bad.toml")
        with open(os.path.join(ROOT, "sil", "scenarios", "default.toml")) as f:
            text = f.read().replace("duration_s = 360.0", "duration_s = -5.0")
        text = text.replace('config = "remus100-default.autopilot.toml"',
                            f'config = "{os.path.join(ROOT, "sil", "scenarios", "remus100-default.autopilot.toml")}"')
        text = text.replace('file = "../vehicles/remus100.toml"', f'file = "{os.path.join(ROOT, "sil", "vehicles", "remus100.toml")}"')
        with open(bad, "w") as f:
            f.write(text)
        out = os.path.join(d, "run")
        r = sil(bad, "--bus", BUS, "--out", out)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("duration_s", r.stderr)
        self.assertIn("bad.toml:", r.stderr)
        self.assertFalse(os.path.exists(out))

    @unittest.skipUnless(BUS == "can", "two processes only over CAN")
    def test_a_crashing_autopilot_stops_the_run_and_is_named(self):
        # A stand-in divepilot that validates like the real one and then dies at once.
        fake = tempfile.mkdtemp()
        os.makedirs(os.path.join(fake, "sil", "app"))
        os.makedirs(os.path.join(fake, "firmware", "app"))
        os.symlink(os.path.join(os.path.abspath(BUILD), "sil", "app", "divepilot-sim"),
                   os.path.join(fake, "sil", "app", "divepilot-sim"))
        fw = os.path.join(fake, "firmware", "app", "divepilot")
        with open(fw, "w") as f:
            real = os.path.join(os.path.abspath(BUILD), "firmware", "app", "divepilot")
            f.write(f'#!/bin/sh\ncase " $* " in *" --check "*|*" --list-laws "*) exec "{real}" "$@";; esac\n'
                    'echo "divepilot: simulated crash" >&2\nexit 5\n')
        os.chmod(fw, 0o755)
        out = os.path.join(fake, "run")
        r = subprocess.run([SIL, "--build-dir", fake, os.path.join(ROOT, "sil", "scenarios", "default.toml"),
                            "--duration", "20", "--out", out], capture_output=True, text=True, timeout=1200)
        self.assertEqual(r.returncode, 1, r.stderr[-2000:])
        self.assertIn("divepilot exited with status 5 before it was ready; stopping the run", r.stderr)
        self.assertIn("the run failed (divepilot exited with status 5 before it was ready)", r.stderr)
        with open(os.path.join(out, "processes.json")) as f:
            statuses = json.load(f)
        self.assertEqual(statuses["divepilot"], 5)
        self.assertNotEqual(statuses["divepilot-sim"], 0)  # stopped, not completed
        self.assertTrue(os.path.exists(os.path.join(out, "run.json")))  # logs kept
        with open(os.path.join(out, "divepilot.stderr")) as f:
            self.assertIn("simulated crash", f.read())

    def fake_build(self, sim_script: str, fw_script: str) -> str:
        """A build folder whose binaries are shell wrappers around this build's real ones; the
        wrappers pass --check and --list-laws straight through (tools/sil validates the inputs and
        the law first)."""
        fake = tempfile.mkdtemp()
        for rel, body in ((os.path.join("sil", "app", "divepilot-sim"), sim_script),
                          (os.path.join("firmware", "app", "divepilot"), fw_script)):
            os.makedirs(os.path.dirname(os.path.join(fake, rel)), exist_ok=True)
            real = os.path.join(os.path.abspath(BUILD), rel)
            with open(os.path.join(fake, rel), "w") as f:
                f.write(f'#!/bin/sh\ncase " $* " in *" --check "*|*" --list-laws "*) exec "{real}" "$@";; esac\n'
                        + body.replace("REAL", f'"{real}"') + "\n")
            os.chmod(os.path.join(fake, rel), 0o755)
        return fake

    @unittest.skipUnless(BUS == "can", "the start-up handshake is over CAN only")
    def test_slow_starts_still_connect_and_the_start_wait_runs_from_both_ready(self):
        # The simulator takes 15 s to start (the harness used to give up guessing after about
        # 10 s) and allows the autopilot only 3 s for its first SYNC; the autopilot takes 8 s to
        # start. The run completes only if each process is started once the one before it is
        # ready and the 3 s count from the moment both are.
        fake = self.fake_build('sleep 15; exec REAL "$@" --start-wait 3', 'sleep 8; exec REAL "$@"')
        out = os.path.join(fake, "run")
        r = subprocess.run([SIL, "--build-dir", fake, os.path.join(ROOT, "sil", "scenarios", "default.toml"),
                            "--duration", "10", "--out", out, "--no-plot"], capture_output=True, text=True,
                           timeout=1200)
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        with open(os.path.join(out, "processes.json")) as f:
            self.assertEqual(json.load(f), {"divepilot-sim": 0, "divepilot": 0, "failure": None})
        with open(os.path.join(out, "metrics.json")) as f:
            self.assertEqual(json.load(f)["cycles"], 500)
        with open(os.path.join(out, "bus.log")) as f:
            syncs = sum(1 for line in f if " 080#" in line)
        self.assertEqual(syncs, 500)  # candump was ready before the first SYNC and saw the last

    @unittest.skipUnless(BUS == "can", "the start-up handshake is over CAN only")
    def test_an_autopilot_that_never_becomes_ready_is_named_within_the_timeout(self):
        fake = self.fake_build('exec REAL "$@"', 'exec sleep 1000')
        out = os.path.join(fake, "run")
        t0 = time.monotonic()
        r = subprocess.run([SIL, "--build-dir", fake, os.path.join(ROOT, "sil", "scenarios", "default.toml"),
                            "--duration", "10", "--out", out, "--ready-timeout", "5"], capture_output=True,
                           text=True, timeout=1200)
        wall = time.monotonic() - t0
        self.assertEqual(r.returncode, 1, r.stderr[-2000:])
        self.assertIn("divepilot was not ready within 5 s (--ready-timeout); stopping the run", r.stderr)
        with open(os.path.join(out, "processes.json")) as f:
            statuses = json.load(f)
        self.assertEqual(statuses["failure"], "divepilot was not ready within 5 s (--ready-timeout)")
        self.assertEqual(statuses["divepilot"], 143)  # stopped with SIGTERM by the harness
        # Functional bound, not a timing claim: it gave up on its 5 s, not on the 1000 s sleep
        # or the 1800 s run limit (the rest is the guest's boot and the simulator's start).
        self.assertLess(wall, 900.0)

    def test_bad_ready_timeout_is_one_line_and_exit_2(self):
        for bad in ("nan", "0", "-1", "inf"):
            r = sil("--ready-timeout", bad, "--bus", BUS)
            self.assertEqual(r.returncode, 2, (bad, r.stderr))
            self.assertEqual(r.stderr.strip().count("\n"), 0, r.stderr)
            self.assertIn("--ready-timeout", r.stderr)

    def test_an_out_that_is_a_file_or_cannot_be_made_is_one_line_and_exit_2(self):
        d = tempfile.mkdtemp()
        a_file = os.path.join(d, "a-file")
        with open(a_file, "w") as f:
            f.write("keep me\n")
        for out in (a_file, os.path.join(a_file, "run")):
            r = sil("--out", out, "--bus", BUS, "--no-plot")
            self.assertEqual(r.returncode, 2, (out, r.stderr))
            self.assertEqual(r.stderr.strip().count("\n"), 0, r.stderr)
            self.assertIn("--out", r.stderr)
            self.assertNotIn("Traceback", r.stderr)
        with open(a_file) as f:
            self.assertEqual(f.read(), "keep me\n")  # nothing lost

    def test_a_silenced_sensor_aborts_without_stalling_the_lockstep(self):
        # The pressure sensor stops at 90 s: ten simulated seconds (500 cycles) with a device that
        # never answers. Over CAN, without the simulator's lockstep marker, divepilot would wait
        # app.lockstep_wait_s (2 s) each cycle, 1000 s in all; with it the run takes seconds.
        out = os.path.join(tempfile.mkdtemp(), "run")
        t0 = time.monotonic()
        r = sil(os.path.join(ROOT, "sil", "scenarios", "faults", "depth-dropout.toml"), "--duration", "100",
                "--bus", BUS, "--out", out, "--no-plot")
        wall = time.monotonic() - t0
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        self.assertLess(wall, 600.0)  # far below the 1000 s a stalled lockstep would take
        with open(os.path.join(out, "metrics.json")) as f:
            m = json.load(f)
        aborts = [c for c in m["mode_changes"] if c["to"] == "ABORT"]
        self.assertEqual(len(aborts), 1, m["mode_changes"])
        self.assertEqual(aborts[0]["cause_fault"], "depth_stale")
        # The last frame answered SYNC 4499 (89.98 s); stale after 0.2 s, raised one cycle later.
        self.assertAlmostEqual(aborts[0]["t_s"], 90.22, places=6)

    @unittest.skipUnless(BUS == "memory", "30 simulated minutes take seconds on the memory bus only")
    def test_thirty_minutes_of_the_default_scenario_raise_no_fault(self):
        # No false alarm on the nominal noisy signals of the default scenario (sensor noise,
        # gyro bias walk, Hs 0.5 m waves) over a 30-minute lockstep run.
        out = os.path.join(tempfile.mkdtemp(), "run")
        r = sil(os.path.join(ROOT, "sil", "scenarios", "default.toml"), "--duration", "1800", "--bus", BUS,
                "--out", out, "--no-plot")
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        with open(os.path.join(out, "metrics.json")) as f:
            m = json.load(f)
        self.assertEqual(m["cycles"], 90000)
        self.assertEqual(m["faults"], [])
        self.assertEqual([c["to"] for c in m["mode_changes"]], ["IDLE", "ARMED", "DEPTH"])

    def test_list_names_the_shipped_scenarios_and_laws(self):
        r = sil("--list")
        self.assertEqual(r.returncode, 0)
        for name in ["default.toml", "cristi1990-dive-100ft.toml", "cristi1990-dive-100ft-b600.toml",
                     "yang2016-step-10-15m.toml", "self_tuning_smc", "pid_cascade"]:
            self.assertIn(name, r.stdout)
        # The laws come from the flight binary's table, line for line.
        laws = subprocess.run([os.path.join(BUILD, "firmware", "app", "divepilot"), "--list-laws"],
                              capture_output=True, text=True).stdout.splitlines()
        self.assertEqual(len(laws), 8)
        for line in laws:
            self.assertIn(line, r.stdout)

    def test_an_unknown_law_is_one_line_and_exit_2_under_either_option_name(self):
        for opt in ("--law", "--controller"):
            r = sil("--law" if opt == "--law" else "--controller", "bogus", "--bus", BUS)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertEqual(r.stderr.strip(), "sil: --law: value 'bogus' (accepted: smc, adaptive_smc, "
                             "self_tuning_smc, pid_cascade, sosm_rhnn, csmc, inverse_servo, ismc)")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
