"""sil: fly a SIL mission: divepilot-sim (the vehicle and every device) and the divepilot flight
binary over virtual CAN, then print the metrics and draw the plot.

  tools/sil                      the default mission (sil/scenarios/default.toml)
  tools/sil SCENARIO [options]   another scenario (see --list)

The run goes to out/sil/<scenario>-<time>/: firmware.csv (the autopilot's log), truth.csv (the
simulator's), bus.log (candump -l, replayable with canplayer), scenario.toml (as given) and
scenario.json (as the simulator resolved it, base chain merged), autopilot.toml (as given) and
autopilot.json (as the flight binary loaded it, base chain merged, --law applied), run.json,
metrics.json, plot.png.
Over CAN the two processes run under tools/with-vcan: directly on vcan where the kernel has CAN,
in User-Mode Linux where it has not (the line saying which is printed). --bus memory runs both in
one process on an in-memory bus instead (no CAN, no candump: for fast batch runs).
"""
import argparse
import datetime
import json
import os
import shutil
import subprocess
import sys
import time
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "lib"))
from divepilot_tools.version import version_argument  # noqa: E402

DEFAULT_SCENARIO = os.path.join(ROOT, "sil", "scenarios", "default.toml")
BUILD = os.path.join(ROOT, "build", "release")


class SilError(Exception):
    """A problem with the user's input or set-up: one line, exit status 2."""


def say(msg: str) -> None:
    print(f"sil: {msg}", file=sys.stderr, flush=True)


def precheck(path: str) -> None:
    """Cheap checks before any build: the file is there and is TOML. The loader (divepilot-sim
    --check, after the build) validates the rest and resolves its [scenario] base chain."""
    try:
        with open(path, "rb") as f:
            tomllib.load(f)
    except OSError as e:
        raise SilError(f"{path}: {e.strerror}")
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise SilError(f"{path}: TOML syntax error: {e}")


def resolved_scenario(path: str, sim: str) -> dict:
    """The scenario as divepilot-sim resolves and validates it (base chain merged, defaults filled
    in; file:line, key, value and range if it rejects it)."""
    from divepilot_tools.scenario_info import ScenarioError, resolve
    try:
        return resolve(path, sim)
    except ScenarioError as e:
        raise SilError(str(e))


def flight_info(doc: dict, path: str, fw: str, law: str | None) -> dict:
    """What tools/sil needs to fly the resolved scenario; divepilot loads its configuration and
    designs `law` on it (--check --json), so a bad configuration stops the run here."""
    from divepilot_tools.scenario_info import ScenarioError, sil_info_of
    try:
        return sil_info_of(doc, path, fw, law)
    except ScenarioError as e:
        raise SilError(str(e))


def list_laws(fw: str) -> list[str]:
    """The flight binary's law table (divepilot --list-laws): one line per law, its name first."""
    try:
        r = subprocess.run([fw, "--list-laws"], capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        raise SilError(f"{fw} --list-laws did not answer within 60 s")
    if r.returncode != 0:
        raise SilError(f"{fw} --list-laws failed: {(r.stderr or r.stdout).strip()}")
    return r.stdout.splitlines()


def list_everything(fw: str, sim: str) -> int:
    from divepilot_tools.scenario_info import ScenarioError, first_comment, resolve
    print("scenarios (tools/sil FILE):")
    base = os.path.join(ROOT, "sil", "scenarios")
    for dirpath, _, files in sorted(os.walk(base)):
        for name in sorted(files):
            if not name.endswith(".toml") or name.endswith(".autopilot.toml"):
                continue
            p = os.path.join(dirpath, name)
            try:
                doc = resolve(p, sim)
            except ScenarioError:
                continue  # not a scenario this simulator flies (its --check says why)
            if doc["autopilot"]["config"] is None:
                continue  # open-loop scenarios: divepilot-sim --open-loop, not tools/sil
            print(f"  {os.path.relpath(p, ROOT):<55} {first_comment(p)}")
    print("control laws (--law NAME; from divepilot --list-laws):")
    for line in list_laws(fw):
        print(f"  {line}")
    return 0


def ensure_built(quiet: bool) -> None:
    """Bootstrap and build the Release binaries when missing or out of date (ninja is quick when
    nothing changed)."""
    if subprocess.run([os.path.join(ROOT, "tools", "bootstrap")], stdout=subprocess.DEVNULL).returncode != 0:
        raise SilError("tools/bootstrap failed (run it to see why)")
    if not os.path.exists(os.path.join(BUILD, "CMakeCache.txt")):
        say("configuring the release build (first run)")
        r = subprocess.run(["cmake", "--preset", "release"], cwd=ROOT, capture_output=True, text=True)
        if r.returncode != 0:
            sys.stderr.write(r.stdout + r.stderr)
            raise SilError("cmake --preset release failed")
    say("building divepilot and divepilot-sim (release)")
    r = subprocess.run(["cmake", "--build", "--preset", "release", "--target", "divepilot", "divepilot-sim"],
                       cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stdout[-4000:] + r.stderr[-4000:])
        raise SilError("the release build failed")


def main() -> int:
    ap = argparse.ArgumentParser(prog="tools/sil", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", **version_argument("tools/sil"))
    ap.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO, help="scenario file (default: %(default)s)")
    ap.add_argument("--law", "--controller", dest="law", metavar="NAME",
                    help="control law, overriding the scenario's (--list shows them; --controller is an alias)")
    ap.add_argument("--realtime", action="store_true", help="wall clock instead of lockstep (runs as long as the mission)")
    ap.add_argument("--bus", choices=["can", "memory"], default="can",
                    help="can: two processes over vcan (default); memory: one process, no CAN")
    ap.add_argument("--seed", type=int, help="random seed, overriding the scenario's")
    ap.add_argument("--duration", type=float, help="simulated seconds, overriding the scenario's")
    ap.add_argument("--out", help="run directory (default: out/sil/<scenario>-<time>)")
    ap.add_argument("--no-plot", action="store_true", help="skip plot.png")
    ap.add_argument("--list", action="store_true", help="list the shipped scenarios and control laws")
    ap.add_argument("--timeout", type=int, default=1800, help="wall-clock limit of the run, s (default %(default)s)")
    ap.add_argument("--ready-timeout", type=float, default=120.0,
                    help="over CAN: wall seconds each process (candump, divepilot-sim, divepilot) may take to report "
                         "ready before the run is stopped, naming it (default %(default)g)")
    ap.add_argument("--build-dir", help="use the binaries of this CMake build folder as they are (no bootstrap, "
                    "no build); default: bootstrap and build build/release")
    args = ap.parse_args()
    if args.seed is not None and args.seed < 0:
        raise SilError(f"--seed: value {args.seed} (accepted: 0 .. 2^64-1)")
    if args.duration is not None and not args.duration > 0:
        raise SilError(f"--duration: value {args.duration} (accepted: > 0 s)")
    if not 0 < args.ready_timeout < 1e6:
        raise SilError(f"--ready-timeout: value {args.ready_timeout} (accepted: > 0 and < 1e6 s)")
    if args.bus == "memory" and args.realtime:
        raise SilError("--realtime: not with --bus memory (one process has no wall-clock devices)")

    if args.out is not None and os.path.exists(args.out) and not os.path.isdir(args.out):
        raise SilError(f"--out: {args.out!r} is a file (accepted: a directory, created if missing)")

    build = os.path.abspath(args.build_dir) if args.build_dir else BUILD
    sim = os.path.join(build, "sil", "app", "divepilot-sim")
    fw = os.path.join(build, "firmware", "app", "divepilot")
    if args.list:
        if not args.build_dir:
            ensure_built(quiet=False)
        return list_everything(fw, sim)
    scenario = os.path.abspath(args.scenario)
    precheck(scenario)
    if not args.build_dir:
        ensure_built(quiet=False)
    for exe in (sim, fw):
        if not os.access(exe, os.X_OK):
            raise SilError(f"--build-dir: {exe} is missing (build the divepilot and divepilot-sim targets there)")
    resolved = resolved_scenario(scenario, sim)
    law = args.law or resolved["autopilot"]["law"]
    if law is not None:
        names = [line.split()[0] for line in list_laws(fw) if line.strip()]
        if law not in names:
            raise SilError(f"--law: value {law!r} (accepted: {', '.join(names)})")
    info = flight_info(resolved, scenario, fw, law)

    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    run_dir = os.path.abspath(args.out or os.path.join(ROOT, "out", "sil", f"{info['name']}-{stamp}"))
    try:
        os.makedirs(run_dir, exist_ok=True)
    except OSError as e:
        raise SilError(f"--out: {run_dir!r}: {e.strerror} (accepted: a directory that can be created)") from None
    shutil.copyfile(info["autopilot_config"], os.path.join(run_dir, "autopilot.toml"))
    shutil.copyfile(scenario, os.path.join(run_dir, "scenario.toml"))
    # Either file may build on a base the run directory does not hold: keep the resolved wholes too.
    with open(os.path.join(run_dir, "scenario.json"), "w") as f:
        json.dump(resolved, f, indent=2)
        f.write("\n")
    with open(os.path.join(run_dir, "autopilot.json"), "w") as f:
        json.dump(info["autopilot_resolved"], f, indent=2)
        f.write("\n")
    duration = args.duration or info["duration_s"]
    run_info = {"name": os.path.basename(run_dir), "scenario": os.path.relpath(scenario, ROOT),
                "autopilot_config": os.path.relpath(info["autopilot_config"], ROOT),
                "controller": law or "(from the autopilot config)", "seed": args.seed,
                "bus": args.bus, "clock": "realtime" if args.realtime else "lockstep",
                "duration_s": duration, "plane_limit_rad": info["plane_limit_rad"],
                "max_depth_limit_m": info["max_depth_limit_m"], "max_pitch_rad": info["max_pitch_rad"],
                "started": stamp}

    sim_args = ["--scenario", scenario, "--out", run_dir, "--duration", str(duration)]
    if args.seed is not None:
        sim_args += ["--seed", str(args.seed)]
    fw_args = ["--config", info["autopilot_config"], "--log", run_dir, "--duration", str(duration)]
    if law:
        fw_args += ["--law", law]

    t0 = time.monotonic()
    if args.bus == "memory":
        say("bus memory: simulator and autopilot in one process, no CAN (candump not recorded)")
        cmd = [sim, "--bus", "memory", "--autopilot-config", info["autopilot_config"], *sim_args]
        if law:
            cmd += ["--law", law]
        rc = subprocess.run(cmd).returncode
        failed = "divepilot-sim" if rc != 0 else None
    else:
        if args.realtime:
            sim_args.append("--realtime")
        else:
            fw_args.append("--lockstep")
        guest = os.path.join(ROOT, "tools", "lib", "sil-guest")
        cmd = [os.path.join(ROOT, "tools", "with-vcan"), "--iface", "vcan0", "--timeout", str(args.timeout), "--",
               guest, "--ready-timeout", str(args.ready_timeout), run_dir, sim, *sim_args, "--", fw, *fw_args]
        rc = subprocess.run(cmd).returncode
        failed = None
        status_path = os.path.join(run_dir, "processes.json")
        if os.path.exists(status_path):
            with open(status_path) as f:
                statuses = json.load(f)
            why = statuses.pop("failure", None)
            run_info["exit_status"] = statuses
            bad = [f"{name} " + ("not started" if st is None else f"exited {st}")
                   for name, st in statuses.items() if st != 0]
            failed = why or (", ".join(bad) if bad else None)
        elif rc != 0:
            failed = f"tools/with-vcan exited {rc}"
    wall = time.monotonic() - t0
    run_info["wall_time_s"] = round(wall, 3)
    with open(os.path.join(run_dir, "run.json"), "w") as f:
        json.dump(run_info, f, indent=2)
        f.write("\n")
    if failed:
        say(f"the run failed ({failed}); logs kept in {run_dir}")
        return 1

    from divepilot_tools.run_directory import load_run
    from divepilot_tools.run_metrics import compute, format_table
    metrics = compute(load_run(run_dir))
    with open(os.path.join(run_dir, "metrics.json"), "w") as f:
        json.dump(metrics, f, indent=2)
        f.write("\n")
    print(format_table(metrics))
    if not args.no_plot:
        from divepilot_tools.run_plot import plot_runs
        plot_runs([load_run(run_dir)], os.path.join(run_dir, "plot.png"), f"{info['name']} ({law or 'config law'})")
    print(f"sil: {duration:.0f} s simulated in {wall:.1f} s wall; results in {os.path.relpath(run_dir, os.getcwd())}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except SilError as e:
        say(str(e))
        sys.exit(2)
    except KeyboardInterrupt:
        say("interrupted")
        sys.exit(130)
