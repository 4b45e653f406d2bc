"""The fault campaign's evaluation (tools/lib/divepilot_tools/fault_campaign.py) on synthetic runs:
each [expect] key passes on a run that meets it and fails, named, on one that does not."""
import json
import os
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))

from divepilot_tools.fault_campaign import (CampaignError, ScenarioInfo, cycles, evaluate, format_table,  # noqa: E402
                                            read_scenario, summary)

MODES = [{"t_s": 0.0, "from": "BOOT", "to": "IDLE", "cause": "boot_complete", "cause_fault": None},
         {"t_s": 0.02, "from": "IDLE", "to": "ARMED", "cause": "request", "cause_fault": None},
         {"t_s": 0.1, "from": "ARMED", "to": "DEPTH", "cause": "request", "cause_fault": None}]


def write_run(faults, changes, max_depth=10.0, limit=100.0, degraded_from=None, altitude=lambda t: 20.0,
              duration=150.0, dt=0.02):
    """A run directory: metrics.json, and firmware.csv / truth.csv sampled every dt."""
    d = tempfile.mkdtemp()
    metrics = {"faults": faults, "mode_changes": MODES + changes, "max_depth_m": max_depth,
               "max_depth_limit_m": limit, "max_depth_margin_m": limit - max_depth}
    with open(os.path.join(d, "metrics.json"), "w") as f:
        json.dump(metrics, f)
    all_changes = MODES + changes
    n = int(round(duration / dt))
    with open(os.path.join(d, "firmware.csv"), "w") as fw, open(os.path.join(d, "truth.csv"), "w") as tr:
        fw.write("time_s,cycle,mode,faults,degraded\n")
        tr.write("time_s,depth_m,altitude_m\n")
        for k in range(n):
            t = round(k * dt, 6)
            mode = [c["to"] for c in all_changes if c["t_s"] <= t + 1e-9][-1]
            deg = 1 if degraded_from is not None and t >= degraded_from else 0
            fw.write(f"{t},{k},{mode},,{deg}\n")
            tr.write(f"{t},10.0,{altitude(t)}\n")
    return d


def info(expect, faults=({"kind": "sensor_dropout", "start_s": 90.0},), rate=50.0):
    return ScenarioInfo(path="x.toml", name="x", control_rate_hz=rate, duration_s=150.0, faults=list(faults),
                        expect=expect)


def fault(name, t, cleared=None):
    return {"name": name, "first_raised_s": t, "cleared_s": cleared, "times_raised": 1}


ABORT_AT_90_22 = [{"t_s": 90.22, "from": "DEPTH", "to": "ABORT", "cause": "fault", "cause_fault": "depth_stale"}]


class Latency(unittest.TestCase):
    def test_cycles_round_at_the_control_period(self):
        self.assertEqual(cycles(90.22 - 90.0, 0.02), 11)  # 0.22 s / 20 ms
        self.assertEqual(cycles(0.0, 0.02), 0)
        self.assertEqual(cycles(1.52, 0.02), 76)
        self.assertEqual(cycles(0.22, 0.01), 22)          # a 100 Hz scenario counts its own cycles


class DepthDropout(unittest.TestCase):
    EXPECT = {"faults": ["depth_stale"], "mode": "ABORT", "degraded": False, "detect_within_cycles": 15,
              "max_depth_margin_m": 89.0}

    def test_meeting_every_expectation_passes(self):
        e = evaluate(info(self.EXPECT), write_run([fault("depth_stale", 90.22)], ABORT_AT_90_22))
        self.assertEqual(e["verdict"], "PASS", e["checks"])
        self.assertEqual(e["failed"], [])
        m = e["measured"]
        self.assertEqual(m["first_detection"], {"fault": "depth_stale", "t_s": 90.22, "latency_cycles": 11})
        self.assertEqual(m["mode_reached"]["mode"], "ABORT")
        self.assertEqual(m["mode_reached"]["t_s"], 90.22)
        self.assertEqual(m["mode_reached"]["cause_fault"], "depth_stale")
        self.assertAlmostEqual(m["max_depth_margin_m"], 90.0)

    def test_missing_fault_is_named(self):
        e = evaluate(info(self.EXPECT), write_run([fault("depth_jump", 90.0)], ABORT_AT_90_22))
        self.assertEqual(e["verdict"], "FAIL")
        self.assertIn("faults", e["failed"])
        self.assertIn("detect_within_cycles", e["failed"])
        detail = {c["name"]: c["detail"] for c in e["checks"]}
        self.assertEqual(detail["faults"], "not raised: depth_stale")

    def test_late_detection_fails_with_the_latency(self):
        e = evaluate(info(self.EXPECT), write_run([fault("depth_stale", 90.32)], ABORT_AT_90_22))
        self.assertEqual(e["failed"], ["detect_within_cycles"])
        self.assertEqual([c["detail"] for c in e["checks"] if not c["ok"]],
                         ["depth_stale after 16 cycles (limit 15)"])

    def test_a_fault_raised_before_the_fault_start_does_not_count(self):
        e = evaluate(info(self.EXPECT), write_run([fault("depth_stale", 50.0)], ABORT_AT_90_22))
        self.assertIn("faults", e["failed"])

    def test_no_abort_fails_the_mode(self):
        e = evaluate(info(self.EXPECT), write_run([fault("depth_stale", 90.22)], []))
        self.assertEqual(e["failed"], ["mode"])
        self.assertIn("expected ABORT", e["checks"][[c["name"] for c in e["checks"]].index("mode")]["detail"])

    def test_surface_instead_of_abort_fails_the_mode(self):
        surface = [{"t_s": 90.22, "from": "DEPTH", "to": "SURFACE", "cause": "fault", "cause_fault": "depth_stale"}]
        e = evaluate(info(self.EXPECT), write_run([fault("depth_stale", 90.22)], surface))
        self.assertEqual(e["failed"], ["mode"])

    def test_degraded_flag_against_false(self):
        e = evaluate(info(self.EXPECT), write_run([fault("depth_stale", 90.22)], ABORT_AT_90_22, degraded_from=95.0))
        self.assertEqual(e["failed"], ["degraded"])

    def test_too_deep_fails_the_margin(self):
        e = evaluate(info(self.EXPECT), write_run([fault("depth_stale", 90.22)], ABORT_AT_90_22, max_depth=11.5))
        self.assertEqual(e["failed"], ["max_depth_margin_m"])
        self.assertIn("margin 88.500 m", e["checks"][-1]["detail"])

    def test_failed_run_fails_with_run(self):
        e = evaluate(info(self.EXPECT), tempfile.mkdtemp(), run_status=1)
        self.assertEqual((e["verdict"], e["failed"]), ("FAIL", ["run"]))

    def test_no_expect_table_fails(self):
        e = evaluate(info({}), write_run([fault("depth_stale", 90.22)], ABORT_AT_90_22))
        self.assertEqual(e["failed"], ["expect"])


class StayingAndDegrading(unittest.TestCase):
    def test_gyro_loss_degraded_and_depth_kept(self):
        ex = {"faults": ["attitude_stale"], "mode": "DEPTH", "degraded": True, "detect_within_cycles": 7}
        ok = evaluate(info(ex, [{"kind": "sensor_dropout", "start_s": 100.0}]),
                      write_run([fault("attitude_stale", 100.12)], [], degraded_from=100.12))
        self.assertEqual(ok["verdict"], "PASS", ok["checks"])
        self.assertEqual(ok["measured"]["degraded_s"], 100.12)
        self.assertTrue(ok["measured"]["mode_reached"]["kept"])
        not_degraded = evaluate(info(ex, [{"kind": "sensor_dropout", "start_s": 100.0}]),
                                write_run([fault("attitude_stale", 100.12)], []))
        self.assertEqual(not_degraded["failed"], ["degraded"])

    def test_an_abort_fails_a_depth_expectation(self):
        ex = {"mode": "DEPTH"}
        e = evaluate(info(ex), write_run([fault("attitude_stale", 90.22)], ABORT_AT_90_22))
        self.assertEqual(e["failed"], ["mode"])

    def test_a_mission_leg_change_does_not_fail_depth(self):
        legs = [{"t_s": 100.0, "from": "DEPTH", "to": "PITCH", "cause": "request", "cause_fault": None},
                {"t_s": 108.0, "from": "PITCH", "to": "DEPTH", "cause": "request", "cause_fault": None}]
        e = evaluate(info({"mode": "DEPTH"}), write_run([], legs))
        self.assertEqual(e["verdict"], "PASS", e["checks"])

    def test_no_faults(self):
        self.assertEqual(evaluate(info({"no_faults": True}), write_run([], []))["verdict"], "PASS")
        e = evaluate(info({"no_faults": True}), write_run([fault("device_emergency", 90.08)], []))
        self.assertEqual(e["failed"], ["no_faults"])
        self.assertEqual(e["checks"][0]["detail"], "raised: device_emergency")


class Provocations(unittest.TestCase):
    def test_latency_counts_from_the_scenario_start_without_a_fault(self):
        ex = {"faults": ["max_depth"], "mode": "ABORT", "max_depth_margin_m": 0.5, "detect_within_cycles": 4400}
        abort = [{"t_s": 87.6, "from": "PITCH", "to": "ABORT", "cause": "fault", "cause_fault": "max_depth"}]
        e = evaluate(info(ex, []), write_run([fault("max_depth", 87.6)], abort, max_depth=98.87, duration=120.0))
        self.assertEqual(e["verdict"], "PASS", e["checks"])
        self.assertEqual(e["measured"]["first_detection"]["latency_cycles"], 4380)
        deep = evaluate(info(ex, []), write_run([fault("max_depth", 87.6)], abort, max_depth=99.6, duration=120.0))
        self.assertEqual(deep["failed"], ["max_depth_margin_m"])
        self.assertIn("max 99.600 of 100.0 m; required >= 0.5 m", deep["checks"][-1]["detail"])

    def test_min_altitude_after_the_reference(self):
        ex = {"faults": ["min_altitude"], "min_altitude_m": 2.5}
        dip = lambda t: 1.96 if 150.0 <= t < 151.0 else 5.0
        e = evaluate(info(ex, []), write_run([fault("min_altitude", 147.0)], [], altitude=dip, duration=180.0))
        self.assertEqual(e["failed"], ["min_altitude_m"])
        self.assertAlmostEqual(e["measured"]["min_altitude_m"], 1.96)
        self.assertEqual(e["measured"]["min_altitude_t_s"], 150.0)


class Report(unittest.TestCase):
    def test_table_names_the_failed_expectation(self):
        ex = DepthDropout.EXPECT
        good = evaluate(info(ex), write_run([fault("depth_stale", 90.22)], ABORT_AT_90_22))
        bad = evaluate(info(ex), write_run([fault("depth_stale", 90.22)], []))
        text = format_table([good, bad])
        self.assertIn("depth_stale @ 90.22 s, 11", text)
        self.assertIn("ABORT @ 90.22 s, depth_stale", text)
        self.assertIn("sensor_dropout @ 90 s", text)
        self.assertIn("10.00 / 100 / 90.00", text)
        self.assertIn("FAIL: mode (DEPTH (expected ABORT))", text)
        s = summary([good, bad])
        self.assertEqual((s["passed"], s["failed"]), (1, 1))
        self.assertAlmostEqual(s["worst_max_depth_margin"]["margin_m"], 90.0)


# read_scenario() asks divepilot-sim (--check --json): CTest passes this build's in DIVEPILOT_SIM.
SIM = os.environ.get("DIVEPILOT_SIM", os.path.join(ROOT, "build", "dev", "sil", "app", "divepilot-sim"))
MINIMAL = (f'[scenario]\nname = "s"\nduration_s = 50.0\nseed = 1\n'
           f'[vehicle]\nfile = "{os.path.join(ROOT, "sil", "vehicles", "remus100.toml")}"\n[initial]\nz_m = 10.0\n')


@unittest.skipUnless(os.access(SIM, os.X_OK) or "DIVEPILOT_SIM" in os.environ, f"no divepilot-sim at {SIM} (set DIVEPILOT_SIM)")
class ReadScenario(unittest.TestCase):
    def write(self, text, name="s.toml", d=None):
        d = d or tempfile.mkdtemp()
        p = os.path.join(d, name)
        with open(p, "w") as f:
            f.write(text)
        return p

    def test_reads_rate_faults_and_expect(self):
        i = read_scenario(self.write(MINIMAL.replace("seed = 1\n", "seed = 1\ncontrol_rate_hz = 100.0\n")
                                     + '[[fault]]\nkind = "servo_jam"\nstart_s = 30.0\n'
                                     '[[fault]]\nkind = "emcy"\nnode = "thruster"\nerror_code = 1\nstart_s = 20.0\n'
                                     'duration_s = 5.0\n[expect]\nmode = "ABORT"\n'), SIM)
        self.assertEqual((i.name, i.period_s, i.t_ref, i.first_fault["kind"]), ("s", 0.01, 20.0, "emcy"))
        self.assertEqual(i.duration_s, 50.0)
        self.assertEqual(i.expect, {"mode": "ABORT"})
        self.assertEqual((i.first_fault["end_s"], i.faults[0]["end_s"]), (25.0, None))  # None: to the end

    def test_keys_from_a_base_file(self):
        d = tempfile.mkdtemp()
        self.write(MINIMAL + '[[fault]]\nkind = "servo_jam"\nstart_s = 30.0\n'
                   '[expect]\nfaults = ["servo_jammed"]\ndetect_within_cycles = 100\n', "base.toml", d)
        i = read_scenario(self.write('[scenario]\nbase = "base.toml"\n[expect]\nmode = "ABORT"\n', "d.toml", d), SIM)
        self.assertEqual(i.name, "d")
        self.assertEqual(i.t_ref, 30.0)
        self.assertEqual(i.expect, {"faults": ["servo_jammed"], "detect_within_cycles": 100, "mode": "ABORT"})
        e = evaluate(i, tempfile.mkdtemp(), run_status=1)
        self.assertEqual(e["fault"], {"kind": "servo_jam", "start_s": 30.0, "end_s": None})

    def test_what_the_loader_rejects_is_a_usage_error(self):
        with self.assertRaisesRegex(CampaignError, "key 'expect.max_depth_m' = 3: unknown key; accepted the keys of \\[expect\\]: "):
            read_scenario(self.write(MINIMAL + '[expect]\nmax_depth_m = 3.0\n'), SIM)
        with self.assertRaisesRegex(CampaignError, "'expect.mode' = \"abort\": not one of the accepted values; accepted \"DEPTH\""):
            read_scenario(self.write(MINIMAL + '[expect]\nmode = "abort"\n'), SIM)
        with self.assertRaisesRegex(CampaignError, "TOML syntax error"):
            read_scenario(self.write('[scenario\n'), SIM)
        with self.assertRaisesRegex(CampaignError, "key 'scenario.base' = \"nope.toml\": no such file"):
            read_scenario(self.write('[scenario]\nbase = "nope.toml"\n'), SIM)


if __name__ == "__main__":
    unittest.main()
