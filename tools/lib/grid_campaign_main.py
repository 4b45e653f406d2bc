"""campaign: fly a grid of scenarios x control laws x seeds on the SIL and compare the laws.

  tools/campaign                              the robustness suite (sil/scenarios/suite/), every law
                                              of the build, seeds 1-3
  tools/campaign SCENARIO|DIR... [options]    these scenario files (a folder: its *.toml, except
                                              *.autopilot.toml and base.toml)
  tools/campaign sil/scenarios/faults sil/scenarios/faults/variants --law scenario --seeds scenario
                                              the fault campaign: each file as it is, its [expect]
                                              checked (tools/fault-campaign is this, --require-expect)

Every run is tools/sil --no-plot with --law and --seed, in -j parallel processes (default: the
number of cores), into OUT/runs/<scenario>/<law>-seed<S>/. The PID-cascade baseline
(pid_cascade, flown with the gains of the scenario's autopilot configuration, never re-tuned) is
always in the grid. Progress (runs done / total, ETA) goes to standard error.

Written to OUT (default out/campaign/<time>/):
  campaign.json  every run: scenario, law, seed, exit status, wall time, the exact command that
                 reproduces it, its overall metrics and, for a scenario with an [expect] table, the
                 checks and verdict (as tools/fault-campaign checks them); and the aggregate
  campaign.md    a summary table law x scenario of the headline measure (steady error), then one
                 table per scenario: a row per law, mean ± sd over seeds, the best value per column
                 in bold
  <scenario>.png depth, pitch, plane of every law on one figure (the first seed)

Across machines: --emit-jobs prints one self-contained command per run (this command with
--job-index I), one per line, for GNU parallel or a Slurm array (`--job-index $SLURM_ARRAY_TASK_ID`);
then --report (same arguments and --out) writes the report from the run directories.

Exit status: 0 every run flew (and every [expect] passed), 1 a run failed or an expectation did
not hold, 2 bad input (nothing flown).
"""
import argparse
import concurrent.futures
import datetime
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))

from divepilot_tools import grid_campaign as gc  # noqa: E402
from divepilot_tools.scenario_info import built  # noqa: E402
from divepilot_tools.version import version_argument  # noqa: E402

SIL = os.path.join(ROOT, "tools", "sil")
CAMPAIGN = os.path.join(ROOT, "tools", "campaign")
SUITE_DIR = os.path.join(ROOT, "sil", "scenarios", "suite")
DEFAULT_BUILD = os.path.join(ROOT, "build", "release")
BASELINE = "pid_cascade"


def say(msg: str) -> None:
    print(f"campaign: {msg}", file=sys.stderr, flush=True)


def positive_int(name: str, lo: int, hi: int):
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: '{text}' is not an integer (accepted: {lo} .. {hi})")
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"{name}: {v} is out of range (accepted: {lo} .. {hi})")
        return v
    return parse


class Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2 (argparse prints usage first)
        print(f"campaign: {message} (see tools/campaign --help)", file=sys.stderr)
        sys.exit(2)


def known_laws(fw: str) -> list[str]:
    """The law names of divepilot --list-laws (its name first on each line)."""
    from sil_main import SilError, list_laws
    try:
        return [line.split()[0] for line in list_laws(fw) if line.strip()]
    except SilError as e:
        raise gc.CampaignError(str(e))


def read_scenarios(files: list[str], sim: str, require_expect: bool = False) -> list[dict]:
    """Each file as divepilot-sim resolves it (every key validated), before anything flies. With
    require_expect, a file without an [expect] table is checked too, and fails ("nothing to check")."""
    from divepilot_tools.fault_campaign import scenario_info_of
    from divepilot_tools.scenario_info import ScenarioError, expect_table, first_comment, resolve
    out = []
    for f in files:
        try:
            doc = resolve(f, sim)
        except ScenarioError as e:
            raise gc.CampaignError(str(e))
        if doc["autopilot"]["config"] is None:
            raise gc.CampaignError(f"{f}: no [autopilot] config: an open-loop scenario (divepilot-sim --open-loop), "
                                   "not one a law flies")
        expect = scenario_info_of(doc, f) if expect_table(doc) or require_expect else None
        out.append({"path": f, "name": doc["scenario"]["name"], "description": first_comment(f), "expect": expect})
    names = [s["name"] for s in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise gc.CampaignError(f"two scenario files named {', '.join(dup)}: their run directories would collide")
    return out


def fly(job: gc.Job, argv: list[str], out: str) -> dict:
    run_dir = job.run_dir(out)
    os.makedirs(os.path.dirname(run_dir), exist_ok=True)
    t0 = time.monotonic()
    with open(run_dir + ".log", "w") as log:
        rc = subprocess.run(argv, stdout=log, stderr=subprocess.STDOUT).returncode
    return {"status": rc, "wall_time_s": round(time.monotonic() - t0, 3)}


def entry_of(job: gc.Job, out: str, command: str, flown: dict | None, scenario: dict) -> dict:
    """A run's record from its directory (metrics.json), flown now or earlier (--report)."""
    run_dir = job.run_dir(out)
    metrics_path = os.path.join(run_dir, "metrics.json")
    status = flown["status"] if flown else (0 if os.path.exists(metrics_path) else -1)
    overall = None
    if status == 0:
        try:
            with open(metrics_path) as f:
                overall = json.load(f)["overall"]
        except (OSError, ValueError, KeyError):
            status = -1
    e = {"index": job.index, "scenario": job.name, "law": job.law, "seed": job.seed, "status": status,
         "wall_time_s": flown["wall_time_s"] if flown else None, "run_dir": os.path.relpath(run_dir, out),
         "command": command, "overall": overall}
    if scenario["expect"] is not None:
        from divepilot_tools.fault_campaign import evaluate
        ev = evaluate(scenario["expect"], run_dir, 0 if status == 0 else 1)
        e["verdict"] = ev["verdict"]
        e["failed"] = ev.get("failed", [])
        e["check"] = ev  # what was scheduled, expected and measured, one check per expectation
    return e


def expect_checks(entries: list[dict], laws: list[str], seeds: list) -> list[dict]:
    """The [expect] records of the runs that have one, each named by its scenario, and by law and
    seed too when the grid flies more than one of them."""
    out = []
    for e in entries:
        if "check" not in e:
            continue
        c = dict(e["check"])
        if len(laws) > 1 or len(seeds) > 1:
            c["scenario"] = f"{e['scenario']} {e['law']} seed {'own' if e['seed'] is None else e['seed']}"
        out.append(c)
    return out


def overlay_plots(jobs: list[gc.Job], out: str, seed: int) -> None:
    from divepilot_tools.run_directory import RunDirectoryError, load_run
    from divepilot_tools.run_plot import plot_runs
    by_scenario: dict[str, list] = {}
    for j in jobs:
        if j.seed != seed:
            continue
        try:
            by_scenario.setdefault(j.name, []).append(load_run(j.run_dir(out)))
        except RunDirectoryError:
            continue  # a failed run has nothing to draw; campaign.json says why
    for name, runs in by_scenario.items():
        plot_runs(runs, os.path.join(out, f"{name}.png"), title=f"{name}: every law, seed {seed}")


def main() -> int:
    ap = Parser(prog="tools/campaign", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", **version_argument("tools/campaign"))
    ap.add_argument("scenarios", nargs="*", metavar="SCENARIO|DIR",
                    help="scenario files or folders (default: sil/scenarios/suite)")
    ap.add_argument("--law", "--controller", dest="law",
                    help="comma-separated control laws (default: every law of divepilot --list-laws); "
                         "pid_cascade, the baseline, is added when missing; 'scenario': each scenario's own law")
    ap.add_argument("--seeds", default="1-3", help="seeds: N, N-M or a comma list of them, or 'scenario' (each "
                    "scenario's own) (default: %(default)s)")
    ap.add_argument("-j", "--jobs", type=positive_int("-j", 1, 256), default=os.cpu_count() or 1,
                    help="runs in parallel (default: the number of cores, %(default)s)")
    ap.add_argument("--bus", choices=["memory", "can"], default="memory",
                    help="memory: one process per run, no CAN (default); can: over vcan via tools/with-vcan")
    ap.add_argument("--build-dir", help="binaries of this CMake build folder (default: build/release, built by "
                    "tools/sil when missing)")
    ap.add_argument("--out", help="campaign folder (default: out/campaign/<time>)")
    ap.add_argument("--timeout", type=positive_int("--timeout", 1, 86400), default=1800,
                    help="wall-clock limit of each run, s (default %(default)s)")
    ap.add_argument("--duration", type=positive_int("--duration", 1, 10**6),
                    help="fly only the first S seconds of every scenario (tools/sil --duration)")
    ap.add_argument("--no-plot", action="store_true", help="no overlay plots")
    ap.add_argument("--emit-jobs", action="store_true", help="print one command per run and exit (needs --out)")
    ap.add_argument("--job-index", type=positive_int("--job-index", 0, 10**9),
                    help="fly only run I of the grid (0-based, as --emit-jobs numbers them) into --out")
    ap.add_argument("--report", action="store_true", help="fly nothing: write the report from the runs in --out")
    ap.add_argument("--require-expect", action="store_true",
                    help="every scenario must have an [expect] table: one without fails its check "
                         "(tools/fault-campaign sets it)")
    args = ap.parse_args()

    seeds = gc.parse_seeds(args.seeds)
    if (args.emit_jobs or args.job_index is not None or args.report) and not args.out:
        raise gc.CampaignError("--emit-jobs, --job-index and --report need --out (the one folder every job writes to)")
    build = os.path.abspath(args.build_dir) if args.build_dir else DEFAULT_BUILD
    if not built(build):
        if args.build_dir:
            raise gc.CampaignError(f"--build-dir: {build} lacks sil/app/divepilot-sim or firmware/app/divepilot")
        from sil_main import SilError, ensure_built
        try:
            ensure_built(quiet=False)
        except SilError as e:
            raise gc.CampaignError(str(e))
    fw = os.path.join(build, "firmware", "app", "divepilot")
    sim = os.path.join(build, "sil", "app", "divepilot-sim")
    all_laws = known_laws(fw)
    laws = gc.parse_laws(args.law, all_laws, BASELINE) if args.law is not None else all_laws
    files = gc.scenario_files([os.path.abspath(s) for s in args.scenarios], SUITE_DIR)
    scenarios = read_scenarios(files, sim, args.require_expect)
    by_name = {s["name"]: s for s in scenarios}
    jobs = gc.grid([(s["path"], s["name"]) for s in scenarios], laws, seeds)
    out = os.path.abspath(args.out or os.path.join(ROOT, "out", "campaign",
                                                   datetime.datetime.now().strftime("%Y%m%d-%H%M%S")))

    # The command that re-makes job I: this tool with the same grid and --job-index I.
    grid_args = [CAMPAIGN, *files, "--law", ",".join(laws), "--seeds", args.seeds, "--bus", args.bus,
                 "--build-dir", build, "--timeout", str(args.timeout), "--out", out]
    if args.duration is not None:
        grid_args += ["--duration", str(args.duration)]

    def job_command(j: gc.Job) -> str:
        return gc.shell_line(grid_args + ["--job-index", str(j.index)])

    if args.emit_jobs:
        for j in jobs:
            print(job_command(j))
        return 0
    if args.job_index is not None:
        if args.job_index >= len(jobs):
            raise gc.CampaignError(f"--job-index: {args.job_index} is out of range (accepted: 0 .. {len(jobs) - 1})")
        j = jobs[args.job_index]
        r = fly(j, gc.sil_command(SIL, j, out, build, args.bus, args.timeout, args.duration), out)
        say(f"job {j.index}: {j.name} {j.law} seed {j.seed}: {'ok' if r['status'] == 0 else 'FAILED'} "
            f"in {r['wall_time_s']:.1f} s ({j.run_dir(out)})")
        return 0 if r["status"] == 0 else 1

    os.makedirs(out, exist_ok=True)
    flown: dict[int, dict] = {}
    t_all = time.monotonic()
    if not args.report:
        say(f"{len(jobs)} runs ({len(scenarios)} scenarios x {len(laws)} laws x {len(seeds)} seeds), "
            f"{args.jobs} at a time, into {out}")
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            futures = {pool.submit(fly, j, gc.sil_command(SIL, j, out, build, args.bus, args.timeout, args.duration), out): j
                       for j in jobs}
            for done, fut in enumerate(concurrent.futures.as_completed(futures), 1):
                j = futures[fut]
                flown[j.index] = fut.result()
                elapsed = time.monotonic() - t_all
                eta = elapsed / done * (len(jobs) - done)
                ok = "ok" if flown[j.index]["status"] == 0 else f"FAILED (see {j.run_dir(out)}.log)"
                say(f"[{done}/{len(jobs)}] {j.name} {j.law} seed {'own' if j.seed is None else j.seed}: {ok} in "
                    f"{flown[j.index]['wall_time_s']:.1f} s; ETA {eta:.0f} s")
    entries = [entry_of(j, out, job_command(j), flown.get(j.index) if not args.report else None, by_name[j.name])
               for j in jobs]
    table = gc.aggregate(entries)
    # One run of each scenario again, as the tools/sil command that flies it (campaign.json keeps the
    # grid's own --job-index command of every run, which names every file of the grid).
    first = {}
    for j, e in zip(jobs, entries):
        e["sil_command"] = gc.shell_line(gc.sil_command(SIL, j, out, build, args.bus, args.timeout, args.duration))
        first.setdefault(e["scenario"], e["sil_command"])
    with open(os.path.join(out, "campaign.json"), "w") as f:
        json.dump({"laws": laws, "seeds": seeds, "bus": args.bus, "build_dir": build, "baseline": BASELINE,
                   "wall_time_s": round(time.monotonic() - t_all, 1), "runs": entries, "aggregate": table}, f,
                  indent=2)
        f.write("\n")
    md = gc.format_markdown(table, laws, seeds, {s["name"]: s["description"] for s in scenarios}, first)
    checks = expect_checks(entries, laws, seeds)
    if checks:
        from divepilot_tools.fault_campaign import format_markdown as checks_markdown
        md += "\n" + checks_markdown(checks, args.bus, heading="##")
    with open(os.path.join(out, "campaign.md"), "w") as f:
        f.write(md + "\n")
    if not args.no_plot:
        overlay_plots(jobs, out, seeds[0])
    failed = [e for e in entries if e["status"] != 0]
    unmet = [e for e in entries if e.get("verdict") not in (None, "PASS")]
    print(md)
    worst = None
    if checks:
        from divepilot_tools.fault_campaign import summary as checks_summary
        worst = checks_summary(checks)["worst_max_depth_margin"]
    say(f"{len(entries) - len(failed)} of {len(entries)} runs flew"
        + (f", {len(checks) - len(unmet)} of {len(checks)} met their [expect]" if checks else "")
        + (f" (worst max-depth margin {worst['margin_m']:.3f} m, {worst['scenario']})" if worst else "")
        + f"; {time.monotonic() - t_all:.0f} s; results in {os.path.relpath(out, os.getcwd())}")
    return 0 if not failed and not unmet else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except gc.CampaignError as e:
        say(str(e))
        sys.exit(2)
    except KeyboardInterrupt:
        say("interrupted")
        sys.exit(130)
