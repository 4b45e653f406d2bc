"""The fault campaign's evaluation: a scenario's [expect] table against what its SIL run measured.

A scenario (sil/scenarios/faults/*.toml) says what the autopilot must do in an [expect] table
(validated by divepilot-sim's scenario loader; the keys are documented in
sil/scenarios/faults/README.md). read_scenario() takes the scenario as the simulator resolves it
(divepilot-sim --check --json, scenario_info.py: a file built on a base need not hold [expect],
[[fault]] or the control rate itself). tools/fault-campaign flies each scenario with tools/sil and
hands the run directory to evaluate(), which reads metrics.json, firmware.csv, truth.csv and
returns the measured reaction and one check per expectation. No numpy: the CSVs are read with csv.

The reference time t_ref of a scenario is its first [[fault]]'s start_s (the earliest one), or 0
for a fault-free provocation (max depth, min altitude): detection latency, "after the fault" and
the mode reached are all counted from t_ref.
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field

from divepilot_tools import run_directory
from divepilot_tools.scenario_info import ScenarioError, expect_table, resolve

FLYING_MODES = ("DEPTH", "PITCH", "ALTITUDE")
TERMINAL_MODES = ("SURFACE", "ABORT")
# Fault times are cycle stamps (k * dt printed to 0.01 s): a fault raised "at" t_ref may print a
# hair below it.
TIME_SLACK_S = 1e-6


class CampaignError(Exception):
    """A problem with the user's input: one line, exit status 2."""


@dataclass
class ScenarioInfo:
    path: str
    name: str                 # the file's stem (the run directory's name)
    control_rate_hz: float
    duration_s: float
    faults: list[dict]        # the [[fault]] tables as resolved (kind, start_s, end_s: None to the end, ...)
    expect: dict              # the [expect] keys the scenario sets ({} without [expect])

    @property
    def t_ref(self) -> float:
        return min((float(f["start_s"]) for f in self.faults), default=0.0)

    @property
    def first_fault(self) -> dict | None:
        return min(self.faults, key=lambda f: float(f["start_s"])) if self.faults else None

    @property
    def period_s(self) -> float:
        return 1.0 / self.control_rate_hz


def read_scenario(path: str, sim: str | None = None) -> ScenarioInfo:
    """The parts of a scenario the campaign needs, from the scenario as divepilot-sim `sim`
    (default: build/release's) resolves it: base files merged, every key validated (an unknown
    [expect] key or mode, a misspelt fault name is the loader's file:line message)."""
    try:
        doc = resolve(path, sim)
    except ScenarioError as e:
        raise CampaignError(str(e))
    return scenario_info_of(doc, path)


def scenario_info_of(doc: dict, path: str) -> ScenarioInfo:
    """read_scenario() of a scenario already resolved (`doc`, divepilot-sim --check --json of `path`)."""
    sc = doc["scenario"]
    return ScenarioInfo(path=path, name=os.path.splitext(os.path.basename(path))[0],
                        control_rate_hz=float(sc["control_rate_hz"]), duration_s=float(sc["duration_s"]),
                        faults=doc["faults"], expect=expect_table(doc))


# ---- the run's files ------------------------------------------------------------------------

@dataclass
class RunView:
    """What the checks read of a run, from the one run reader (run_directory.load_run)."""
    metrics: dict
    # firmware.csv: time_s, mode, degraded (0/1; 0 where the log has no such column)
    fw_time: list[float] = field(default_factory=list)
    fw_mode: list[str] = field(default_factory=list)
    fw_degraded: list[int] = field(default_factory=list)
    # truth.csv: time_s, altitude_m (NaN where there is no seabed)
    truth_time: list[float] = field(default_factory=list)
    truth_altitude: list[float] = field(default_factory=list)


def _floats(table: run_directory.Table, name: str, default: float) -> list[float]:
    """A column as floats; a cell that is no number (or a missing column) is `default`."""
    if name in table.numeric:
        return [float(x) for x in table.numeric[name]]
    out = []
    for cell in table.text.get(name, [""] * len(table)):
        try:
            out.append(float(cell))
        except ValueError:
            out.append(default)
    return out


def load_run(run_dir: str) -> RunView:
    run = run_directory.load_run(run_dir)
    with open(os.path.join(run_dir, "metrics.json")) as f:
        view = RunView(metrics=json.load(f))
    fw = run.firmware
    view.fw_time = [float(x) for x in fw.column("time_s")]
    view.fw_mode = list(fw.text.get("mode", []))
    view.fw_degraded = [0 if math.isnan(x) else int(x) for x in _floats(fw, "degraded", 0.0)]
    if run.truth is not None:
        view.truth_time = [float(x) for x in run.truth.column("time_s")]
        view.truth_altitude = _floats(run.truth, "altitude_m", math.nan)
    return view


# ---- evaluation -------------------------------------------------------------------------------

def cycles(dt_s: float, period_s: float) -> int:
    """A latency in control cycles: round(dt / period)."""
    return int(round(dt_s / period_s))


def measure(info: ScenarioInfo, run: RunView) -> dict:
    """What the run did after t_ref: first detection, mode reached, degraded flag, depths, altitude."""
    t_ref = info.t_ref
    m = run.metrics
    faults = [f for f in m.get("faults", []) if f.get("first_raised_s") is not None]
    after = sorted((f for f in faults if f["first_raised_s"] >= t_ref - TIME_SLACK_S),
                   key=lambda f: (f["first_raised_s"], f["name"]))
    first = None
    if after:
        f = after[0]
        first = {"fault": f["name"], "t_s": f["first_raised_s"],
                 "latency_cycles": cycles(f["first_raised_s"] - t_ref, info.period_s)}

    changes = m.get("mode_changes", [])
    final_mode = changes[-1]["to"] if changes else (run.fw_mode[-1] if run.fw_mode else None)
    if run.fw_mode:
        final_mode = run.fw_mode[-1]
    terminal = next((c for c in changes if c["t_s"] >= t_ref - TIME_SLACK_S and c["to"] in TERMINAL_MODES), None)
    if terminal:
        reached = {"mode": terminal["to"], "t_s": terminal["t_s"], "cause": terminal["cause"],
                   "cause_fault": terminal["cause_fault"], "kept": False}
    else:
        mode_at_ref = None
        for c in changes:
            if c["t_s"] <= t_ref + TIME_SLACK_S:
                mode_at_ref = c["to"]
        reached = {"mode": final_mode, "t_s": None, "cause": None, "cause_fault": None,
                   "kept": final_mode == mode_at_ref}

    degraded_t = next((t for t, d in zip(run.fw_time, run.fw_degraded) if d and t >= t_ref - TIME_SLACK_S), None)
    degraded_before = any(d for t, d in zip(run.fw_time, run.fw_degraded) if t < t_ref - TIME_SLACK_S)

    alts = [(t, a) for t, a in zip(run.truth_time, run.truth_altitude) if t >= t_ref - TIME_SLACK_S and not math.isnan(a)]
    min_alt = min(alts, key=lambda p: p[1]) if alts else None

    return {
        "t_ref_s": t_ref,
        "faults": [{"name": f["name"], "first_raised_s": f["first_raised_s"], "cleared_s": f.get("cleared_s"),
                    "times_raised": f.get("times_raised"),
                    "latency_cycles": cycles(f["first_raised_s"] - t_ref, info.period_s)} for f in faults],
        "first_detection": first,
        "mode_reached": reached,
        "final_mode": final_mode,
        "degraded_s": degraded_t,
        "degraded_before_ref": degraded_before,
        "max_depth_m": m.get("max_depth_m"),
        "max_depth_limit_m": m.get("max_depth_limit_m"),
        "max_depth_margin_m": m.get("max_depth_margin_m"),
        "min_altitude_m": None if min_alt is None else min_alt[1],
        "min_altitude_t_s": None if min_alt is None else min_alt[0],
    }


def check(info: ScenarioInfo, meas: dict) -> list[dict]:
    """One {name, ok, detail} per [expect] key; detail says what was measured against what."""
    e = info.expect
    out: list[dict] = []

    def add(name: str, ok: bool, detail: str) -> None:
        out.append({"name": name, "ok": bool(ok), "detail": detail})

    raised = {f["name"]: f for f in meas["faults"] if f["first_raised_s"] >= info.t_ref - TIME_SLACK_S}
    if "faults" in e:
        missing = [n for n in e["faults"] if n not in raised]
        add("faults", not missing,
            f"not raised: {', '.join(missing)}" if missing else f"raised: {', '.join(e['faults'])}")
    if "no_faults" in e:
        names = [f["name"] for f in meas["faults"]]
        if e["no_faults"]:
            add("no_faults", not names, f"raised: {', '.join(names)}" if names else "none raised")
        else:
            add("no_faults", bool(names), "some raised" if names else "none raised (expected some)")
    if "detect_within_cycles" in e:
        limit = int(e["detect_within_cycles"])
        times = [raised[n] for n in e.get("faults", []) if n in raised]
        if not times:
            add("detect_within_cycles", False, f"none of {', '.join(e.get('faults', []))} raised")
        else:
            first = min(times, key=lambda f: f["first_raised_s"])
            lat = first["latency_cycles"]
            add("detect_within_cycles", lat <= limit, f"{first['name']} after {lat} cycles (limit {limit})")
    if "mode" in e:
        want = e["mode"]
        r = meas["mode_reached"]
        if want in TERMINAL_MODES:
            ok = r["mode"] == want and meas["final_mode"] == want
            got = f"{r['mode']}" + (f" at {r['t_s']:.2f} s" if r["t_s"] is not None else "")
            if meas["final_mode"] != r["mode"]:
                got += f", ended {meas['final_mode']}"
        else:
            # Staying: no SURFACE/ABORT after t_ref and the run ends in it (a mission may change
            # legs, e.g. PITCH -> DEPTH, without failing this).
            ok = r["t_s"] is None and meas["final_mode"] == want
            got = (f"{r['mode']} at {r['t_s']:.2f} s" if r["t_s"] is not None
                   else f"ended {meas['final_mode']}, no SURFACE/ABORT")
        add("mode", ok, f"{got} (expected {want})")
    if "degraded" in e:
        t = meas["degraded_s"]
        if e["degraded"]:
            add("degraded", t is not None, f"up at {t:.2f} s" if t is not None else "never up")
        else:
            add("degraded", t is None and not meas["degraded_before_ref"],
                "never up" if t is None and not meas["degraded_before_ref"]
                else f"up at {t:.2f} s" if t is not None else "up before the fault")
    if "max_depth_margin_m" in e:
        want = float(e["max_depth_margin_m"])
        got = meas["max_depth_margin_m"]
        ok = got is not None and got >= want
        add("max_depth_margin_m", ok,
            f"margin {got:.3f} m (max {meas['max_depth_m']:.3f} of {meas['max_depth_limit_m']:.1f} m; "
            f"required >= {want:g} m)" if got is not None else "no max_depth_margin_m in metrics.json")
    if "min_altitude_m" in e:
        want = float(e["min_altitude_m"])
        got = meas["min_altitude_m"]
        ok = got is not None and got >= want
        add("min_altitude_m", ok,
            f"min altitude {got:.3f} m at {meas['min_altitude_t_s']:.2f} s (required >= {want:g} m)"
            if got is not None else "no truth altitude after the fault (no seabed?)")
    return out


def evaluate(info: ScenarioInfo, run_dir: str, run_status: int = 0) -> dict:
    """The campaign entry of one scenario: what was scheduled, expected, measured, and the verdict."""
    ff = info.first_fault
    entry = {"scenario": info.name, "file": info.path,
             "fault": None if ff is None else {"kind": ff.get("kind"), "start_s": float(ff["start_s"]),
                                               "end_s": None if ff.get("end_s") is None else float(ff["end_s"])},
             "faults_scheduled": len(info.faults), "expect": info.expect,
             "run_dir": run_dir, "measured": None, "checks": [], "verdict": "FAIL", "failed": []}
    if run_status != 0 or not os.path.exists(os.path.join(run_dir, "metrics.json")):
        entry["checks"] = [{"name": "run", "ok": False, "detail": f"tools/sil exited {run_status}"}]
        entry["failed"] = ["run"]
        return entry
    meas = measure(info, load_run(run_dir))
    entry["measured"] = meas
    checks = check(info, meas)
    if not info.expect:
        checks.append({"name": "expect", "ok": False, "detail": "no [expect] table: nothing to check"})
    entry["checks"] = checks
    entry["failed"] = [c["name"] for c in checks if not c["ok"]]
    entry["verdict"] = "PASS" if not entry["failed"] else "FAIL"
    return entry


# ---- the report -------------------------------------------------------------------------------

COLUMNS = ["scenario", "fault (kind @ start)", "first detection (fault @ t, cycles)", "mode reached (@ t, cause)",
           "degraded", "max depth / limit / margin (m)", "verdict"]


def _fmt_row(e: dict) -> list[str]:
    f = e["fault"]
    fault = "none (provocation)" if f is None else f"{f['kind']} @ {f['start_s']:g} s"
    m = e["measured"]
    if m is None:
        return [e["scenario"], fault, "-", "-", "-", "-", "FAIL: run"]
    d = m["first_detection"]
    det = "-" if d is None else f"{d['fault']} @ {d['t_s']:.2f} s, {d['latency_cycles']}"
    r = m["mode_reached"]
    if r["t_s"] is not None:
        mode = f"{r['mode']} @ {r['t_s']:.2f} s, {r['cause_fault'] or r['cause']}"
    else:
        mode = f"{r['mode']} (kept)" if r["kept"] else f"{r['mode']} (no SURFACE/ABORT)"
    deg = "-" if m["degraded_s"] is None else f"{m['degraded_s']:.2f} s"
    if m["max_depth_m"] is None:
        depth = "-"
    else:
        depth = f"{m['max_depth_m']:.2f} / {m['max_depth_limit_m']:.0f} / {m['max_depth_margin_m']:.2f}"
    verdict = "PASS" if e["verdict"] == "PASS" else "FAIL: " + ", ".join(
        f"{c['name']} ({c['detail']})" for c in e["checks"] if not c["ok"])
    return [e["scenario"], fault, det, mode, deg, depth, verdict]


def format_table(entries: list[dict]) -> str:
    """A Markdown table (readable as plain text: the columns are padded)."""
    rows = [COLUMNS] + [_fmt_row(e) for e in entries]
    widths = [max(len(r[i]) for r in rows) for i in range(len(COLUMNS))]
    line = lambda r: "| " + " | ".join(c.ljust(w) for c, w in zip(r, widths)) + " |"
    out = [line(rows[0]), "|" + "|".join("-" * (w + 2) for w in widths) + "|"]
    out += [line(r) for r in rows[1:]]
    return "\n".join(out)


def summary(entries: list[dict]) -> dict:
    passed = sum(e["verdict"] == "PASS" for e in entries)
    margins = [(e["measured"]["max_depth_margin_m"], e["scenario"]) for e in entries
               if e["measured"] and e["measured"]["max_depth_margin_m"] is not None]
    worst = min(margins) if margins else None
    return {"scenarios": len(entries), "passed": passed, "failed": len(entries) - passed,
            "worst_max_depth_margin": None if worst is None else {"scenario": worst[1], "margin_m": worst[0]}}


def format_markdown(entries: list[dict], bus: str, heading: str = "#") -> str:
    """The checks of `entries` (evaluate()'s records) as a Markdown section; tools/campaign appends
    it to its report, with heading "##", for every run of a scenario with an [expect] table."""
    s = summary(entries)
    text = [f"{heading} Checks against [expect] ({bus} bus)", "",
            "Latency: control cycles from the first [[fault]]'s start_s (from the scenario's start for a "
            "fault-free provocation) to the fault's first raise; mode reached: the first SURFACE/ABORT after "
            "that time, else the mode kept; margin: configured max depth - max truth depth.", "",
            format_table(entries), "",
            f"{s['passed']} of {s['scenarios']} runs pass their [expect]."]
    if s["worst_max_depth_margin"]:
        w = s["worst_max_depth_margin"]
        text.append(f"Worst max-depth margin: {w['margin_m']:.3f} m ({w['scenario']}).")
    return "\n".join(text) + "\n"
