"""tools/lib/divepilot_tools/scenario_info.py: the scenario as divepilot-sim resolves it (--check
--json), for the tools that used to read the TOML themselves: shipped scenarios give their known
values, a file built on a base gets the base's keys (its paths relative to the base), and the
loader's refusals come through as one-line ScenarioErrors.

divepilot-sim and divepilot are this build's (CTest sets DIVEPILOT_SIM, DIVEPILOT_FW), else
build/dev's."""
import math
import os
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))

from divepilot_tools.scenario_info import (ScenarioError, config_json, expect_table, resolve, sil_info,  # noqa: E402
                                           sim_path)

SIM = os.environ.get("DIVEPILOT_SIM", sim_path(os.path.join(ROOT, "build", "dev")))
FW = os.environ.get("DIVEPILOT_FW", os.path.join(ROOT, "build", "dev", "firmware", "app", "divepilot"))
SCENARIOS = os.path.join(ROOT, "sil", "scenarios")
VEHICLE = os.path.join(ROOT, "sil", "vehicles", "remus100.toml")


def write(d, name, text):
    p = os.path.join(d, name)
    os.makedirs(os.path.dirname(p), exist_ok=True)
    with open(p, "w") as f:
        f.write(text)
    return p


@unittest.skipUnless(os.access(SIM, os.X_OK) or "DIVEPILOT_SIM" in os.environ, f"no divepilot-sim at {SIM}")
@unittest.skipUnless(os.access(FW, os.X_OK) or "DIVEPILOT_FW" in os.environ, f"no divepilot at {FW}")
class ScenarioInfo(unittest.TestCase):
    def test_a_fault_scenario_resolves_with_its_fault_and_expect(self):
        doc = resolve(os.path.join(SCENARIOS, "faults", "depth-bad-crc.toml"), SIM)
        self.assertEqual(doc["scenario"]["name"], "fault-depth-bad-crc")
        self.assertEqual(doc["scenario"]["duration_s"], 150)
        self.assertEqual(doc["scenario"]["control_rate_hz"], 50)
        self.assertEqual([(f["kind"], f["node"], f["start_s"], f["end_s"]) for f in doc["faults"]],
                         [("bad_crc", "pressure", 90, 110)])
        self.assertEqual(expect_table(doc), {"faults": ["depth_stale"], "mode": "ABORT", "degraded": False,
                                             "detect_within_cycles": 15, "max_depth_margin_m": 89})
        self.assertEqual(expect_table(resolve(os.path.join(SCENARIOS, "default.toml"), SIM)), {})

    def test_sil_info_of_shipped_scenarios(self):
        info = sil_info(os.path.join(SCENARIOS, "faults", "depth-dropout.toml"), SIM, FW)
        self.assertEqual(info["name"], "fault-depth-dropout")
        self.assertEqual(info["duration_s"], 150.0)
        self.assertEqual(info["autopilot_config"], os.path.join(SCENARIOS, "remus100-default.autopilot.toml"))
        self.assertEqual(info["law"], "self_tuning_smc")
        self.assertEqual(info["max_depth_limit_m"], 100.0)
        self.assertTrue(info["description"].startswith("Fault class: depth sensor lost"), info["description"])
        b025 = sil_info(os.path.join(SCENARIOS, "cristi1990-dive-100ft-b025.toml"), SIM, FW)
        self.assertEqual((b025["name"], b025["duration_s"], b025["law"]), ("cristi1990-dive-100ft-b025", 300.0, None))
        self.assertEqual(b025["autopilot_config"], os.path.join(SCENARIOS, "cristi1990-fig4.autopilot.toml"))
        # No [autopilot] law: None (the configuration's own), as tools/sil expects.
        self.assertIsNone(sil_info(os.path.join(SCENARIOS, "yang2016-step-10-15m.toml"), SIM, FW)["law"])

    def test_keys_a_derived_file_does_not_hold_come_from_its_base(self):
        d = tempfile.mkdtemp()
        write(d, "common/ap.autopilot.toml", "[smc]\nplane_limit_rad = 0.3\n[envelope]\nmax_depth_m = 50.0\n")
        write(d, "common/base.toml", f'[scenario]\nname = "base"\nduration_s = 75.0\nseed = 1\n'
                                     f'[vehicle]\nfile = "{VEHICLE}"\n[initial]\nz_m = 3.0\n'
                                     '[autopilot]\nconfig = "ap.autopilot.toml"\nlaw = "smc"\n')
        derived = write(d, "derived.toml", '# A file with a base and nothing else.\n'
                                           '[scenario]\nbase = "common/base.toml"\nname = "derived"\n')
        info = sil_info(derived, SIM, FW)
        resolved = info.pop("autopilot_resolved")  # the whole configuration as the flight binary loaded it
        self.assertEqual(resolved["envelope"]["max_depth_m"], 50.0)
        self.assertEqual(info, {"name": "derived", "plane_limit_rad": 0.3, "max_depth_limit_m": 50.0,
                                "max_pitch_rad": math.radians(20.0),  # guidance.max_pitch_deg's default
                                "duration_s": 75.0, "autopilot_config": os.path.join(d, "common", "ap.autopilot.toml"),
                                "law": "smc", "description": "A file with a base and nothing else."})
        self.assertEqual(resolve(derived, SIM)["bases"], [os.path.join(d, "common", "base.toml")])

    def test_the_configuration_comes_from_the_flight_binary_with_its_defaults(self):
        d = tempfile.mkdtemp()
        cfg = write(d, "ap.autopilot.toml", "[smc]\nplane_limit_rad = 0.3\n")
        j = config_json(FW, cfg)
        self.assertEqual(j["smc"]["plane_limit_rad"], 0.3)           # the file's
        self.assertEqual(j["envelope"]["max_depth_m"], 100.0)        # AutopilotConfig's default
        self.assertEqual(j["autopilot"]["law"], "smc")
        self.assertEqual(j["smc"]["poles_per_s"], [0.0, -0.25, -0.27])  # Cristi1990's
        self.assertEqual(config_json(FW, cfg, "pid_cascade")["autopilot"]["law"], "pid_cascade")
        with self.assertRaisesRegex(ScenarioError, r"^[^\n]*bad\.autopilot\.toml:2: key 'smc\.plane_limit_rad' = 9: out of range; accepted 0 \.\. 1\.6 rad$"):
            config_json(FW, write(d, "bad.autopilot.toml", "[smc]\nplane_limit_rad = 9.0\n"))

    def test_refusals_are_one_line_errors(self):
        d = tempfile.mkdtemp()
        with self.assertRaisesRegex(ScenarioError, r"^.*bad\.toml:2: key 'scenario.base' = \"nope.toml\": no such file"):
            resolve(write(d, "bad.toml", '[scenario]\nbase = "nope.toml"\n'), SIM)
        no_ap = write(d, "no_ap.toml", f'[scenario]\nname = "n"\nduration_s = 1.0\nseed = 1\n'
                                       f'[vehicle]\nfile = "{VEHICLE}"\n[initial]\nz_m = 3.0\n')
        with self.assertRaisesRegex(ScenarioError, r"no_ap\.toml: \[autopilot\] config: missing"):
            sil_info(no_ap, SIM, FW)
        with self.assertRaisesRegex(ScenarioError, "no divepilot-sim there"):
            resolve(no_ap, os.path.join(d, "missing", "divepilot-sim"))


if __name__ == "__main__":
    unittest.main()
