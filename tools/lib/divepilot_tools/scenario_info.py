"""A scenario as divepilot-sim resolves it: `divepilot-sim --scenario FILE --check --json`.

A scenario file may build on another (`[scenario] base = "FILE"`, sil/scenarios/README.md), so the
keys a tool needs ([scenario] name and duration_s, [autopilot] config and law, [[fault]], [expect])
need not be in the file itself: only the simulator's loader merges the chain, fills in the
defaults and resolves relative paths against the file that sets them. The tools ask it instead of
reading the TOML themselves.

  resolve(path, sim)     the whole resolved scenario (a dict of the JSON: keys in
                         sil/physics/scenario_json.hpp), ScenarioError if the loader rejects it
  expect_table(doc)      the [expect] keys the scenario sets, as written in TOML
  config_json(fw, cfg)   the autopilot configuration as divepilot loads it (--check --json)
  sil_info(path, sim, fw)  what tools/sil needs to fly a scenario
"""
from __future__ import annotations

import json
import math
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))))


class ScenarioError(Exception):
    """The scenario (or the simulator asked about it) cannot be used: one line, for exit status 2."""


def sim_path(build_dir: str | None = None) -> str:
    """divepilot-sim of a CMake build folder (default: build/release, the one tools/sil flies)."""
    return os.path.join(build_dir or os.path.join(ROOT, "build", "release"), "sil", "app", "divepilot-sim")


def built(build_dir: str) -> bool:
    """The build folder has both binaries a SIL run needs: divepilot-sim and divepilot."""
    return all(os.access(os.path.join(build_dir, *p), os.X_OK)
               for p in (("sil", "app", "divepilot-sim"), ("firmware", "app", "divepilot")))


def resolve(path: str, sim: str | None = None) -> dict:
    """The resolved scenario: divepilot-sim's `--check --json` output, parsed. Raises ScenarioError
    with the loader's own message (file:line, key, value, accepted range) if it rejects the file."""
    sim = sim or sim_path()
    if not os.access(sim, os.X_OK):
        raise ScenarioError(f"{sim}: no divepilot-sim there (build the divepilot-sim target)")
    try:
        r = subprocess.run([sim, "--scenario", path, "--check", "--json"], capture_output=True, text=True,
                           timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise ScenarioError(f"{path}: divepilot-sim --check --json failed: {e}")
    if r.returncode != 0:
        msg = (r.stderr or r.stdout).strip()
        raise ScenarioError(msg.removeprefix("divepilot-sim: ") or f"{path}: rejected by divepilot-sim "
                                                                   f"(exit status {r.returncode})")
    try:
        doc = json.loads(r.stdout)
    except json.JSONDecodeError as e:
        raise ScenarioError(f"{path}: divepilot-sim --check --json printed no JSON ({e})")
    if not isinstance(doc, dict) or "scenario" not in doc:
        raise ScenarioError(f"{path}: divepilot-sim --check --json printed no scenario")
    return doc


def expect_table(doc: dict) -> dict:
    """The [expect] keys the scenario sets, with their TOML values ({} without [expect]): the JSON
    has every key, null (faults: []) where the table does not set it."""
    e = doc.get("expect") or {}
    return {k: v for k, v in e.items() if k != "present" and v is not None and v != []}


def first_comment(path: str) -> str:
    """The first line of the file's header comment (a scenario's one-line description)."""
    try:
        with open(path) as f:
            for line in f:
                if line.startswith("#"):
                    return line.lstrip("# ").strip()
                if line.strip():
                    break
    except OSError:
        pass
    return ""


def config_json(fw: str, config: str, law: str | None = None) -> dict:
    """The autopilot configuration as the flight binary loads it (`divepilot --config F --check
    --json`: every key, the file's value or the default, --law applied); ScenarioError with
    divepilot's own message if it rejects the file."""
    cmd = [fw, "--config", config, "--check", "--json"] + (["--law", law] if law else [])
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise ScenarioError(f"{config}: divepilot --check --json failed: {e}")
    if r.returncode != 0:
        msg = (r.stderr or r.stdout).strip()
        raise ScenarioError(msg.removeprefix("divepilot: ") or f"{config}: rejected by divepilot "
                                                               f"(exit status {r.returncode})")
    try:
        return json.loads(r.stdout)
    except json.JSONDecodeError as e:
        raise ScenarioError(f"{config}: divepilot --check --json printed no JSON ({e})")


def sil_info(path: str, sim: str, fw: str) -> dict:
    """What tools/sil needs from a scenario: sil_info_of() of its resolution."""
    return sil_info_of(resolve(os.path.abspath(path), sim), path, fw)


def sil_info_of(doc: dict, path: str, fw: str, law: str | None = None) -> dict:
    """What tools/sil needs from a resolved scenario `doc` (of the file `path`): name, duration_s,
    autopilot_config (absolute), law (the scenario's; None: the configuration's own),
    plane_limit_rad, max_depth_limit_m and max_pitch_rad (as the flight binary `fw` loads the configuration,
    designing `law` if given, else the scenario's), description and autopilot_resolved (that load's
    --check --json: every key, its base chain merged)."""
    config = doc["autopilot"]["config"]
    if config is None:
        raise ScenarioError(f"{path}: [autopilot] config: missing (accepted: the autopilot TOML file the "
                            "scenario is flown with, relative to the file that sets it)")
    cfg = config_json(fw, config, law or doc["autopilot"]["law"])
    # The steepest pitch the depth loop may ask for: guidance.max_pitch_deg within the envelope's.
    max_pitch_deg = min(cfg["guidance"]["max_pitch_deg"], cfg["envelope"]["max_pitch_deg"])
    return {"name": doc["scenario"]["name"], "plane_limit_rad": cfg["smc"]["plane_limit_rad"],
            "max_depth_limit_m": cfg["envelope"]["max_depth_m"], "max_pitch_rad": math.radians(max_pitch_deg),
            "duration_s": float(doc["scenario"]["duration_s"]), "autopilot_config": config,
            "law": doc["autopilot"]["law"], "description": first_comment(path), "autopilot_resolved": cfg}
