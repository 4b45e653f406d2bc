"""tools/campaign end to end on a 2-scenario x 2-law x 2-seed grid with this build's binaries:
every run flies and is reported, the report marks the best law per column, a job printed by
--emit-jobs runs as printed and reproduces its run of the grid, --report remakes the report from
the files, and bad input is one line and exit 2 before anything flies.

Usage: campaign_command_test.py BUILD_DIR"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))))
CAMPAIGN = os.path.join(ROOT, "tools", "campaign")
FAULT_CAMPAIGN = os.path.join(ROOT, "tools", "fault-campaign")
BUILD = sys.argv[1]
SCENARIOS = [os.path.join(ROOT, "sil", "scenarios", "default.toml"),
             os.path.join(ROOT, "sil", "scenarios", "yang2016-step-10-15m.toml")]
GRID = [*SCENARIOS, "--law", "smc,pid_cascade", "--seeds", "1-2", "--duration", "60", "--build-dir", BUILD]


def campaign(*args):
    return subprocess.run([CAMPAIGN, *args], capture_output=True, text=True, timeout=1800)


class CampaignCommand(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.out = os.path.join(cls.tmp, "grid")
        cls.r = campaign(*GRID, "-j", "2", "--out", cls.out)
        with open(os.path.join(cls.out, "campaign.json")) as f:
            cls.doc = json.load(f)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_run_of_the_grid_flies(self):
        self.assertEqual(self.r.returncode, 0, self.r.stderr[-3000:])
        runs = self.doc["runs"]
        self.assertEqual(len(runs), 2 * 2 * 2)
        self.assertEqual({(e["scenario"], e["law"], e["seed"]) for e in runs},
                         {(s, law, seed) for s in ("default", "yang2016-step-10-15m")
                          for law in ("smc", "pid_cascade") for seed in (1, 2)})
        for e in runs:
            self.assertEqual(e["status"], 0, e)
            self.assertTrue(os.path.exists(os.path.join(self.out, e["run_dir"], "metrics.json")))
            self.assertIn("steady_error_max_m", e["overall"])
        self.assertIn("[8/8]", self.r.stderr)  # progress
        self.assertIn("ETA", self.r.stderr)

    def test_the_seeds_differ_and_the_aggregate_is_their_mean(self):
        runs = [e for e in self.doc["runs"] if e["scenario"] == "yang2016-step-10-15m" and e["law"] == "smc"]
        a, b = (e["overall"]["plane_energy_rad2_s"] for e in sorted(runs, key=lambda e: e["seed"]))
        self.assertNotEqual(a, b)  # different seeds: different waves and noise
        agg = self.doc["aggregate"]["yang2016-step-10-15m"]["smc"]["plane_energy_rad2_s"]
        self.assertAlmostEqual(agg["mean"], (a + b) / 2, places=12)
        self.assertAlmostEqual(agg["sd"], abs(a - b) / 2 ** 0.5, places=12)

    def test_the_report_has_the_summary_and_a_table_per_scenario_with_the_best_in_bold(self):
        with open(os.path.join(self.out, "campaign.md")) as f:
            md = f.read()
        self.assertIn("| scenario | smc | pid_cascade |", md)
        self.assertIn("## default", md)
        self.assertIn("## yang2016-step-10-15m", md)
        self.assertIn("**", md)
        for name in ("default.png", "yang2016-step-10-15m.png"):
            self.assertGreater(os.path.getsize(os.path.join(self.out, name)), 10000, name)

    def test_the_reports_one_run_again_line_is_a_sil_command_that_flies_the_same_run(self):
        import re
        import shlex
        with open(os.path.join(self.out, "campaign.md")) as f:
            md = f.read()
        lines = re.findall(r"^One run again: `(.*)`$", md, flags=re.M)
        self.assertEqual(len(lines), 2)  # one per scenario
        argv = shlex.split(lines[-1])
        self.assertTrue(argv[0].endswith(os.path.join("tools", "sil")), argv[0])
        run_dir = argv[argv.index("--out") + 1]
        with open(os.path.join(run_dir, "metrics.json")) as f:
            before = json.load(f)["overall"]
        r = subprocess.run(argv, capture_output=True, text=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        with open(os.path.join(run_dir, "metrics.json")) as f:
            self.assertEqual(json.load(f)["overall"], before)
        self.assertTrue(all(e["sil_command"] for e in self.doc["runs"]))

    def test_a_job_printed_by_emit_jobs_runs_as_printed_and_flies_the_same_run(self):
        out2 = os.path.join(self.tmp, "spread")
        r = campaign(*GRID, "--out", out2, "--emit-jobs")
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        self.assertEqual(len(lines), 8)
        self.assertTrue(all(line.endswith(f"--job-index {i}") for i, line in enumerate(lines)))
        job = subprocess.run(lines[5], shell=True, capture_output=True, text=True, timeout=1800)
        self.assertEqual(job.returncode, 0, job.stderr)
        entry = self.doc["runs"][5]
        with open(os.path.join(out2, entry["run_dir"], "metrics.json")) as f:
            again = json.load(f)["overall"]
        self.assertEqual(again, entry["overall"])  # lockstep, same seed: the same run, to the bit

    def test_report_remakes_the_report_from_the_run_directories(self):
        with open(os.path.join(self.out, "campaign.md")) as f:
            before = f.read()
        r = campaign(*GRID, "--out", self.out, "--report", "--no-plot")
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        with open(os.path.join(self.out, "campaign.md")) as f:
            self.assertEqual(f.read(), before)

    def test_a_fault_scenario_flown_as_it_is_has_its_expect_checked(self):
        out3 = os.path.join(self.tmp, "faults")
        r = campaign(os.path.join(ROOT, "sil", "scenarios", "faults", "servo-jam.toml"), "--law", "scenario",
                     "--seeds", "scenario", "--build-dir", BUILD, "--out", out3, "--no-plot")
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        with open(os.path.join(out3, "campaign.json")) as f:
            runs = json.load(f)["runs"]
        self.assertEqual([(e["law"], e["seed"], e["verdict"]) for e in runs], [("scenario", None, "PASS")])

    def test_the_fault_campaign_is_tools_campaign_with_each_scenarios_own_law_and_seed(self):
        out4 = os.path.join(self.tmp, "fault-campaign")
        r = subprocess.run([FAULT_CAMPAIGN, os.path.join(ROOT, "sil", "scenarios", "faults", "servo-jam.toml"),
                            "--build-dir", BUILD, "--out", out4], capture_output=True, text=True, timeout=1800)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        with open(os.path.join(out4, "campaign.json")) as f:
            runs = json.load(f)["runs"]
        self.assertEqual([(e["law"], e["seed"], e["verdict"]) for e in runs], [("scenario", None, "PASS")])
        self.assertEqual(runs[0]["check"]["measured"]["first_detection"]["fault"], "servo_jammed")
        with open(os.path.join(out4, "campaign.md")) as f:
            md = f.read()
        self.assertIn("## Checks against [expect] (memory bus)", md)
        self.assertIn("| servo-jam ", md)
        self.assertIn("1 of 1 runs pass their [expect].", md)
        self.assertFalse([p for p in os.listdir(out4) if p.endswith(".png")])  # --no-plot

    def test_a_fault_scenario_without_expect_fails_the_fault_campaign(self):
        d = tempfile.mkdtemp(dir=self.tmp)
        bare = os.path.join(d, "bare.toml")
        with open(bare, "w") as f:
            f.write(f'[scenario]\nbase = "{os.path.join(ROOT, "sil", "scenarios", "default.toml")}"\n'
                    'name = "bare"\nduration_s = 10.0\n')
        r = subprocess.run([FAULT_CAMPAIGN, bare, "--build-dir", BUILD, "--out", os.path.join(d, "o")],
                           capture_output=True, text=True, timeout=600)
        self.assertEqual(r.returncode, 1, r.stderr[-2000:])
        with open(os.path.join(d, "o", "campaign.json")) as f:
            run = json.load(f)["runs"][0]
        self.assertEqual(run["verdict"], "FAIL")
        self.assertEqual(run["failed"], ["expect"])
        # tools/campaign without --require-expect flies it as a plain scenario: no verdict.
        r = campaign(bare, "--law", "scenario", "--seeds", "scenario", "--build-dir", BUILD, "--no-plot",
                     "--out", os.path.join(d, "p"))
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])

    def test_the_fault_campaigns_bad_input_is_one_line_and_exit_2(self):
        cases = {
            "a law": (["--law", "smc"], "--law: not an option of the fault campaign"),
            "seeds": (["--seeds=1-3"], "--seeds: not an option of the fault campaign"),
            "unknown option": (["--fast"], "--fast: unknown option"),
            "out without a folder": (["--out"], "--out: needs a folder"),
            "word jobs": (["-j", "many", "--build-dir", BUILD], "-j: 'many' is not an integer"),
            "missing file": ([os.path.join(self.tmp, "none.toml"), "--build-dir", BUILD], "no such scenario file"),
        }
        for what, (args, text) in cases.items():
            with self.subTest(what):
                r = subprocess.run([FAULT_CAMPAIGN, *args], capture_output=True, text=True, timeout=600)
                self.assertEqual(r.returncode, 2, f"{what}: {r.stdout[-500:]} {r.stderr[-500:]}")
                lines = r.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, f"{what}: {r.stderr}")
                self.assertIn(text, lines[0], what)
        h = subprocess.run([FAULT_CAMPAIGN, "--help"], capture_output=True, text=True, timeout=60)
        self.assertEqual(h.returncode, 0)
        self.assertIn("--law scenario --seeds scenario", h.stdout)

    def test_bad_input_is_one_line_and_exit_2(self):
        d = tempfile.mkdtemp(dir=self.tmp)
        empty_dir = os.path.join(d, "empty")
        os.mkdir(empty_dir)
        binary = os.path.join(d, "binary.toml")
        with open(binary, "wb") as f:
            f.write(b"\x00\x01\x02")
        empty = os.path.join(d, "empty.toml")
        open(empty, "w").close()
        one = [SCENARIOS[0], "--build-dir", BUILD, "--out", os.path.join(d, "o")]
        cases = {
            "empty seeds": ([*one, "--seeds", ""], "--seeds: empty"),
            "reversed seeds": ([*one, "--seeds", "5-1"], "not an ascending range"),
            "word seeds": ([*one, "--seeds", "two"], "is not N or N-M"),
            "nan seeds": ([*one, "--seeds", "nan"], "is not N or N-M"),
            "unknown law": ([*one, "--law", "pid"], "'pid' is not a law of this build"),
            "empty law": ([*one, "--law", ","], "--law: empty"),
            "zero jobs": ([*one, "-j", "0"], "-j: 0 is out of range"),
            "word jobs": ([*one, "-j", "many"], "-j: 'many' is not an integer"),
            "job index beyond the grid": ([*one, "--job-index", "99"], "--job-index: 99 is out of range"),
            "missing file": ([os.path.join(d, "none.toml"), "--build-dir", BUILD], "no such scenario file"),
            "folder without scenarios": ([empty_dir, "--build-dir", BUILD], "a folder without scenario files"),
            "binary file": ([binary, "--build-dir", BUILD], "binary.toml"),
            "empty file": ([empty, "--build-dir", BUILD], "empty.toml"),
            "emit-jobs without out": ([SCENARIOS[0], "--build-dir", BUILD, "--emit-jobs"], "need --out"),
            "bad build dir": ([SCENARIOS[0], "--build-dir", d], "lacks sil/app/divepilot-sim"),
        }
        for what, (args, text) in cases.items():
            with self.subTest(what):
                r = campaign(*args)
                self.assertEqual(r.returncode, 2, f"{what}: {r.stdout[-500:]} {r.stderr[-500:]}")
                lines = r.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, f"{what}: {r.stderr}")
                self.assertIn(text, lines[0], what)
                self.assertFalse(os.path.exists(os.path.join(d, "o", "runs")), what)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
