"""fault-campaign: fly fault scenarios with tools/sil and check each one's [expect] table.

  tools/fault-campaign                    every scenario in sil/scenarios/faults/ and its variants/
                                          folder, memory bus
  tools/fault-campaign FILE... [options]  only these scenario files

Each scenario is flown by tools/sil (--no-plot) into OUT/<scenario>/; its [expect] table (keys in
sil/scenarios/faults/README.md: faults, no_faults, mode, degraded, detect_within_cycles,
max_depth_margin_m, min_altitude_m) is checked against that run's metrics.json, firmware.csv and
truth.csv. A scenario without [expect], or whose run fails, fails the campaign.

Written to OUT: campaign.json (per scenario: the fault scheduled, the expectations, what was
measured, one check per expectation, the verdict) and campaign.md (the table printed at the end:
scenario, fault kind and start, first detection with its latency in control cycles from the first
[[fault]]'s start_s (from the scenario's start when it has none), mode reached with time and cause,
degraded-flag time, max depth / limit / margin, verdict naming each failed expectation).

Each scenario is read as divepilot-sim resolves it (--check --json: base files merged, every key
validated), so build/release is bootstrapped and built first when --build-dir is not given and its
binaries are missing.

Exit status: 0 every scenario passes, 1 some scenario fails (or its run fails), 2 usage error (bad
option, missing scenario file or one the loader rejects, e.g. an unknown [expect] key), nothing run.
"""
import argparse
import datetime
import glob
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))

from divepilot_tools.fault_campaign import (CampaignError, evaluate, format_markdown, format_table,  # noqa: E402
                                            read_scenario, summary)
from divepilot_tools.scenario_info import built  # noqa: E402

FAULTS_DIR = os.path.join(ROOT, "sil", "scenarios", "faults")
SIL = os.path.join(ROOT, "tools", "sil")
DEFAULT_BUILD = os.path.join(ROOT, "build", "release")


def say(msg: str) -> None:
    print(f"fault-campaign: {msg}", file=sys.stderr, flush=True)


def main() -> int:
    ap = argparse.ArgumentParser(prog="tools/fault-campaign", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="*", metavar="FILE",
                    help="scenario files (default: every *.toml in sil/scenarios/faults and "
                         "sil/scenarios/faults/variants, sorted)")
    ap.add_argument("--bus", choices=["memory", "can"], default="memory",
                    help="memory: one process, no CAN (default, < 1 s a scenario); can: over vcan via "
                         "tools/with-vcan (a fault that stops a per-cycle frame makes each cycle wait "
                         "app.lockstep_wait_s: slow)")
    ap.add_argument("--build-dir", help="use the binaries of this CMake build folder as they are; default: "
                    "build/release, bootstrapped and built by tools/sil if its binaries are missing")
    ap.add_argument("--out", help="campaign directory (default: out/fault-campaign/<time>)")
    ap.add_argument("--timeout", type=int, default=1800, help="wall-clock limit of each run, s (default %(default)s)")
    args = ap.parse_args()

    files = [os.path.abspath(f) for f in args.files] or (sorted(glob.glob(os.path.join(FAULTS_DIR, "*.toml")))
                                                     + sorted(glob.glob(os.path.join(FAULTS_DIR, "variants", "*.toml"))))
    if not files:
        raise CampaignError(f"no scenario files in {FAULTS_DIR}")
    build = os.path.abspath(args.build_dir) if args.build_dir else DEFAULT_BUILD
    if args.build_dir and not built(build):
        raise CampaignError(f"--build-dir: {build} lacks sil/app/divepilot-sim or firmware/app/divepilot")
    if not args.build_dir and not built(build):
        # The scenarios are read through divepilot-sim (a file may build on a base): bootstrap and
        # build it first, as tools/sil would on its first run.
        from sil_main import SilError, ensure_built
        try:
            ensure_built(quiet=False)
        except SilError as e:
            raise CampaignError(str(e))
    sim = os.path.join(build, "sil", "app", "divepilot-sim")
    infos = [read_scenario(f, sim) for f in files]  # every file read before anything flies
    names = [i.name for i in infos]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise CampaignError(f"two scenario files named {', '.join(dup)}: their run directories would collide")

    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    out = os.path.abspath(args.out or os.path.join(ROOT, "out", "fault-campaign", stamp))
    os.makedirs(out, exist_ok=True)

    entries = []
    t_all = time.monotonic()
    for k, info in enumerate(infos, 1):
        run_dir = os.path.join(out, info.name)
        cmd = [SIL, "--bus", args.bus, "--no-plot", "--timeout", str(args.timeout), "--build-dir", build,
               info.path, "--out", run_dir]
        t0 = time.monotonic()
        with open(os.path.join(out, f"{info.name}.log"), "w") as log:
            rc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT).returncode
        entry = evaluate(info, run_dir, rc)
        entries.append(entry)
        failed = "" if entry["verdict"] == "PASS" else " (" + ", ".join(entry["failed"]) + ")"
        print(f"[{k}/{len(infos)}] {info.name}: {entry['verdict']}{failed} in {time.monotonic() - t0:.1f} s",
              flush=True)

    s = summary(entries)
    with open(os.path.join(out, "campaign.json"), "w") as f:
        json.dump({"bus": args.bus, "build_dir": build, "started": stamp, "summary": s, "scenarios": entries}, f,
                  indent=2)
        f.write("\n")
    with open(os.path.join(out, "campaign.md"), "w") as f:
        f.write(format_markdown(entries, args.bus))
    print()
    print(format_table(entries))
    print()
    worst = s["worst_max_depth_margin"]
    print(f"fault-campaign: {s['passed']} of {s['scenarios']} pass; "
          + (f"worst max-depth margin {worst['margin_m']:.3f} m ({worst['scenario']}); " if worst else "")
          + f"{time.monotonic() - t_all:.1f} s; results in {os.path.relpath(out, os.getcwd())}")
    return 0 if s["failed"] == 0 else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except CampaignError as e:
        say(str(e))
        sys.exit(2)
    except KeyboardInterrupt:
        say("interrupted")
        sys.exit(130)
