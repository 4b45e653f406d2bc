"""The 4-state observer keeps its pitch estimate inside +-pi/2 on a shipped scenario.

The scenario is flown as shipped (divepilot-sim --bus memory) except for the observer: its
autopilot configuration gets observer.model = "4state" and, unless it has one, the
[vehicle.heave_pitch_model] table that divepilot-design --vehicle FILE --speed U --emit-config writes
for the scenario's vehicle at the configuration's design speed (its linear model's u0). Every submerged cycle's est_pitch_rad in
firmware.csv must stay within +-pi/2 (a pitch estimate beyond it is no estimate of a vehicle that
is still flying); cycles afloat (truth depth under surface.depth_m) are outside the submerged
model and only reported.

Exit 0 passed, 1 failed, 77 skipped: a scenario that names no autopilot configuration (open loop,
or flown with an explicit --autopilot-config) or on a linear
vehicle file (Cristi1990's 3-state pitch model has no heave, so the 4-state model built from it is
not observable).

Usage: four_state_pitch_bound_test.py DIVEPILOT_SIM DIVEPILOT_DESIGN SCENARIO"""
import csv
import json
import math
import os
import subprocess
import sys
import tomllib
import tempfile

SKIP = 77


def run(cmd: list[str]) -> str:
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def merged_config(path: str) -> dict:
    """The configuration with its top-level `base` chain merged (tables key by key, the naming
    file winning; app/config/base_files.hpp), for the keys this test reads itself."""
    with open(path, "rb") as f:
        doc = tomllib.load(f)
    base = doc.pop("base", None)
    if base is None:
        return doc
    out = merged_config(os.path.join(os.path.dirname(path), base))

    def merge(into: dict, src: dict) -> None:
        for k, v in src.items():
            if isinstance(v, dict) and isinstance(into.get(k), dict):
                merge(into[k], v)
            else:
                into[k] = v
    merge(out, doc)
    return out


def absolute_base(config_text: str, config_path: str) -> str:
    """The text with its top-level `base` made absolute, so the copy flies from another folder."""
    base = tomllib.loads(config_text).get("base")
    if base is None:
        return config_text
    target = json.dumps(os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(config_path)), base)))
    lines = config_text.splitlines()
    for i, line in enumerate(lines):
        if line.split("=")[0].strip() == "base":
            lines[i] = f"base = {target}"
            break
    return "\n".join(lines) + "\n"


def with_four_state(config_text: str, heave_pitch_table: str) -> str:
    if tomllib.loads(config_text).get("observer", {}).get("model") == "4state":
        return config_text + "\n" + heave_pitch_table  # flies on it already
    lines = config_text.splitlines()
    if "[observer]" in (l.strip() for l in lines):
        i = [l.strip() for l in lines].index("[observer]")
        lines.insert(i + 1, 'model = "4state"')
    else:
        lines += ["", "[observer]", 'model = "4state"']
    return "\n".join(lines) + "\n\n" + heave_pitch_table


def main() -> int:
    sim, design, scenario = sys.argv[1:4]
    info = json.loads(run([sim, "--scenario", scenario, "--check", "--json"]))
    vehicle = info["vehicle"]["nominal"]
    if not info.get("autopilot") or not info["autopilot"].get("config"):
        print(f"skipped: {scenario} names no autopilot configuration ([autopilot] config)")
        return SKIP
    if vehicle["kind"] == "linear":
        print(f"skipped: {scenario} flies a linear vehicle without heave ({vehicle['file']})")
        return SKIP
    config_path = info["autopilot"]["config"]
    with open(config_path, encoding="utf-8") as f:
        text = absolute_base(f.read(), config_path)
    # The design speed: the configuration's 3-state model's u0 (the speed its laws are designed at,
    # which an off-design-speed scenario or one in a current does not start at), else the
    # scenario's initial speed.
    speed = merged_config(config_path).get("vehicle", {}).get("linear_model", {}).get(
        "u0_length_per_s", info["initial"]["u_m_s"])
    # A configuration that carries the table already (remus100-default.autopilot.toml, for the
    # laws on the 4-state estimate) flies with its own.
    if "heave_pitch_model" in merged_config(config_path).get("vehicle", {}):
        table = ""
    else:
        table = run([design, "--vehicle", vehicle["file"], "--speed", repr(float(speed)), "--emit-config"])
    config = with_four_state(text, table)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "four_state.autopilot.toml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(config)
        out = os.path.join(d, "run")
        r = subprocess.run([sim, "--scenario", scenario, "--bus", "memory", "--autopilot-config", path,
                            "--quiet", "--out", out], capture_output=True, text=True)
        if r.returncode != 0:
            # A scenario that ends in an expected abort still exits 0; anything else is a failure to
            # fly, not a bound.
            print(f"FAIL: divepilot-sim exited {r.returncode}: {r.stderr.strip()}")
            return 1
        worst, at = 0.0, 0.0
        # Afloat (truth depth under surface.depth_m) the hull is partly out of the water and the
        # submerged heave-pitch model the observer runs on does not hold: those cycles are not
        # judged, and the largest estimate there is reported beside the verdict.
        surface_m = merged_config(config_path).get("surface", {}).get("depth_m", 0.5)
        afloat_worst = 0.0
        with open(os.path.join(out, "firmware.csv"), newline="") as f, \
                open(os.path.join(out, "truth.csv"), newline="") as g:
            for row, truth in zip(csv.DictReader(f), csv.DictReader(g)):
                e = float(row["est_pitch_rad"])
                e = math.inf if not math.isfinite(e) else abs(e)
                if float(truth["depth_m"]) < surface_m:
                    afloat_worst = max(afloat_worst, e)
                elif e > worst:
                    worst, at = e, float(row["time_s"])
    verdict = "ok" if worst < math.pi / 2 else "FAIL"
    print(f"{verdict}: {scenario}: max |est_pitch_rad| submerged = {worst:.4f} rad at t = {at:.2f} s "
          f"(bound pi/2 = 1.5708); afloat (depth < {surface_m} m, not judged): {afloat_worst:.4f} rad")
    return 0 if verdict == "ok" else 1


if __name__ == "__main__":
    sys.exit(main())
