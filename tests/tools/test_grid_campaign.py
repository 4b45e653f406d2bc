"""The campaign's grid, argument parsing and report (tools/lib/divepilot_tools/grid_campaign.py),
and the run measures it compares laws by (run_metrics.py), on inputs with known answers."""
import math
import os
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))

from divepilot_tools import grid_campaign as gc  # noqa: E402
from divepilot_tools.run_metrics import plane_energy, plane_travel, settling_ratio, steady_error  # noqa: E402


class Seeds(unittest.TestCase):
    def test_ranges_lists_and_mixes(self):
        self.assertEqual(gc.parse_seeds("1-5"), [1, 2, 3, 4, 5])
        self.assertEqual(gc.parse_seeds("7"), [7])
        self.assertEqual(gc.parse_seeds("3,1,3"), [1, 3])
        self.assertEqual(gc.parse_seeds("1-3,9"), [1, 2, 3, 9])

    def test_the_scenarios_own_seed(self):
        self.assertEqual(gc.parse_seeds("scenario"), [None])
        self.assertEqual(gc.Job(0, "/a.toml", "a", "scenario", None).run_dir("/o"), "/o/runs/a/scenario-seedown")

    def test_bad_seeds_are_named(self):
        for text, why in (("", "empty"), ("5-1", "ascending"), ("x", "is not N or N-M"), ("1.5", "is not N or N-M"),
                          ("-1", "is not N or N-M"), ("inf", "is not N or N-M"), ("1-20000", "at most 10000"),
                          ("99999999999", "is not N or N-M")):
            with self.subTest(text=text), self.assertRaises(gc.CampaignError) as c:
                gc.parse_seeds(text)
            self.assertIn(why, str(c.exception))


class Laws(unittest.TestCase):
    KNOWN = ["smc", "adaptive_smc", "self_tuning_smc", "pid_cascade"]

    def test_the_baseline_is_always_flown_and_each_law_once(self):
        self.assertEqual(gc.parse_laws("smc", self.KNOWN, "pid_cascade"), ["smc", "pid_cascade"])
        self.assertEqual(gc.parse_laws("pid_cascade,smc,smc", self.KNOWN, "pid_cascade"), ["pid_cascade", "smc"])

    def test_the_scenarios_own_law_flies_alone(self):
        self.assertEqual(gc.parse_laws("scenario", self.KNOWN, "pid_cascade"), ["scenario"])

    def test_unknown_and_empty_laws_are_refused(self):
        with self.assertRaisesRegex(gc.CampaignError, "'pid' is not a law of this build"):
            gc.parse_laws("smc,pid", self.KNOWN, "pid_cascade")
        with self.assertRaisesRegex(gc.CampaignError, "empty"):
            gc.parse_laws(" , ", self.KNOWN, "pid_cascade")


class Grid(unittest.TestCase):
    def test_the_grid_is_scenario_then_law_then_seed_and_numbered(self):
        jobs = gc.grid([("/a.toml", "a"), ("/b.toml", "b")], ["smc", "pid_cascade"], [1, 2])
        self.assertEqual(len(jobs), 8)
        self.assertEqual([j.index for j in jobs], list(range(8)))
        self.assertEqual((jobs[5].name, jobs[5].law, jobs[5].seed), ("b", "smc", 2))
        self.assertEqual(jobs[5].run_dir("/o"), "/o/runs/b/smc-seed2")

    def test_a_folder_gives_its_scenarios_but_not_configurations_or_its_base(self):
        d = tempfile.mkdtemp()
        for name in ("b.toml", "a.toml", "x.autopilot.toml", "base.toml", "notes.md"):
            open(os.path.join(d, name), "w").close()
        self.assertEqual([os.path.basename(f) for f in gc.scenario_files([d], d)], ["a.toml", "b.toml"])
        with self.assertRaisesRegex(gc.CampaignError, "no such scenario file"):
            gc.scenario_files([os.path.join(d, "none.toml")], d)


def entry(scenario, law, seed, **overall):
    return {"scenario": scenario, "law": law, "seed": seed, "status": 0, "overall": overall}


class Report(unittest.TestCase):
    def test_mean_and_sample_sd_over_seeds_and_the_best_in_bold(self):
        entries = [entry("s", "smc", 1, steady_error_max_m=1.0), entry("s", "smc", 2, steady_error_max_m=3.0),
                   entry("s", "pid_cascade", 1, steady_error_max_m=0.5),
                   entry("s", "pid_cascade", 2, steady_error_max_m=0.5)]
        t = gc.aggregate(entries)
        self.assertEqual(t["s"]["smc"]["steady_error_max_m"]["mean"], 2.0)
        self.assertAlmostEqual(t["s"]["smc"]["steady_error_max_m"]["sd"], math.sqrt(2.0), places=15)
        md = gc.format_markdown(t, ["smc", "pid_cascade"], [1, 2], {}, {})
        self.assertIn("| s | 2.000 ± 1.414 | **0.500 ± 0.000** |", md)

    def test_a_run_that_never_settled_is_never_best(self):
        entries = [entry("s", "smc", 1, settling_time_s=None), entry("s", "pid_cascade", 1, settling_time_s=80.0),
                   {"scenario": "s", "law": "adaptive_smc", "seed": 1, "status": 1, "overall": None}]
        t = gc.aggregate(entries)
        md = gc.format_markdown(t, ["smc", "pid_cascade", "adaptive_smc"], [1], {}, {})
        row = [line for line in md.splitlines() if line.startswith("| smc |")][0]
        self.assertIn("| never |", row)
        self.assertIn("**80.0**", md)
        self.assertIn("adaptive_smc (1 runs failed)", md)


class HoldsHaveNoSettlingRatio(unittest.TestCase):
    def test_a_hold_shows_no_ratio_and_a_step_that_never_settled_shows_never(self):
        entries = [entry("hold", "smc", 1, settling_to_limit_ratio=None, step_legs=0),
                   entry("step", "smc", 1, settling_to_limit_ratio=None, step_legs=1)]
        t = gc.aggregate(entries)
        md = gc.format_markdown(t, ["smc"], [1], {}, {})
        self.assertEqual(t["hold"]["smc"]["settling_to_limit_ratio"]["n"], 0)
        def ratio_cell(section):
            row = md[md.index(section):].split("\n")[4]
            return row.split("|")[4].strip()  # | law | steady err | settle | settle/limit | ...
        self.assertEqual(ratio_cell("## hold"), "-")
        self.assertEqual(ratio_cell("## step"), "never")


class Measures(unittest.TestCase):
    def test_steady_error_uses_the_last_30_s(self):
        t = np.arange(0.0, 100.0, 0.5)
        depth = np.where(t < 69.0, 0.0, 10.2)  # off by 0.2 m over the last 30 s (69.5 .. 99.5 s)
        e = steady_error(t, depth, np.full_like(t, 10.0))
        self.assertAlmostEqual(e["steady_error_mean_m"], 0.2, places=12)
        self.assertAlmostEqual(e["steady_error_max_m"], 0.2, places=12)

    def test_plane_travel_and_energy_in_closed_form(self):
        t = np.linspace(0.0, 10.0, 10001)
        self.assertAlmostEqual(plane_travel(0.1 * np.sin(2 * math.pi * t)), 4 * 0.1 * 10, places=6)  # 4 A f T
        self.assertAlmostEqual(plane_energy(t, np.full_like(t, 0.2)), 0.2 ** 2 * 10.0, places=12)

    def test_settling_ratio_against_the_physical_limit(self):
        # 30 m at 1.5 m/s and 20 deg: 30 / (1.5 sin 20 deg) + 10 s = 68.48 s.
        limit = 30.0 / (1.5 * math.sin(math.radians(20.0))) + 10.0
        self.assertAlmostEqual(settling_ratio(limit, 30.0, 1.5, math.radians(20.0)), 1.0, places=12)
        self.assertAlmostEqual(settling_ratio(2 * limit, -30.0, 1.5, math.radians(20.0)), 2.0, places=12)
        self.assertIsNone(settling_ratio(None, 30.0, 1.5, 0.35))   # never settled
        self.assertIsNone(settling_ratio(50.0, 30.0, None, 0.35))  # speed unknown
        self.assertIsNone(settling_ratio(50.0, 0.0, 1.5, 0.35))    # a hold, not a step


if __name__ == "__main__":
    unittest.main()
