"""A campaign: a grid of scenario x control law x seed, each flown by tools/sil, and its report.

The grid is fixed by its arguments alone (scenarios sorted as given, laws in the given order, seeds
ascending), so job I means the same run on every machine: `--emit-jobs` prints one command per job
and `--job-index I` flies only that one, for GNU parallel or a Slurm job array.

A run's directory is OUT/runs/<scenario>/<law>-seed<S>/ (tools/sil's files, metrics.json among
them); the report reads every run directory back from there, so it can be made again from the
files alone (`--report`).
"""
from __future__ import annotations

import math
import os
import re
import shlex
from dataclasses import dataclass

# The measures compared, per run, from metrics.json's "overall": (key, column title, scale, format,
# smaller is better). The headline of the law x scenario summary is the first.
MEASURES = (
    ("steady_error_max_m", "steady err m", 1.0, "{:.3f}", True),
    ("settling_time_s", "settle 2% s", 1.0, "{:.1f}", True),
    ("settling_to_limit_ratio", "settle/limit", 1.0, "{:.2f}", True),
    ("overshoot_pct", "overshoot %", 1.0, "{:.1f}", True),
    ("rms_depth_error_m", "rms err m", 1.0, "{:.3f}", True),
    ("max_reference_error_m", "max abs z-zr m", 1.0, "{:.3f}", True),
    ("max_abs_pitch_rad", "max abs pitch deg", 180.0 / math.pi, "{:.1f}", True),
    ("plane_travel_rad", "plane travel rad", 1.0, "{:.1f}", True),
    ("plane_energy_rad2_s", "plane energy rad^2 s", 1.0, "{:.3f}", True),
    ("time_near_surface_s", "t < 1 m s", 1.0, "{:.1f}", True),
)
HEADLINE = MEASURES[0]
STEP_ONLY = ("settling_to_limit_ratio",)


class CampaignError(Exception):
    """Bad input: one line, exit status 2."""


# --law scenario / --seeds scenario: fly each scenario with its own law / seed (the fault campaign).
OWN = "scenario"


@dataclass(frozen=True)
class Job:
    index: int
    scenario: str    # absolute path
    name: str        # the scenario's name ([scenario] name)
    law: str         # OWN: the scenario's own
    seed: int | None  # None: the scenario's own

    def run_dir(self, out: str) -> str:
        seed = "own" if self.seed is None else str(self.seed)
        return os.path.join(out, "runs", self.name, f"{self.law}-seed{seed}")


def parse_seeds(text: str) -> list[int | None]:
    """'1-5', '1,3,7', '7' or a mix ('1-3,9'): ascending, each once, 0 .. 2^31-1; 'scenario': [None]."""
    if text.strip() == OWN:
        return [None]
    seeds: set[int] = set()
    if not text.strip():
        raise CampaignError("--seeds: empty (accepted: N, N-M or a comma-separated list of them, 0 .. 2147483647)")
    for part in text.split(","):
        m = re.fullmatch(r"\s*(\d{1,10})\s*(?:-\s*(\d{1,10})\s*)?", part)
        if not m:
            raise CampaignError(f"--seeds: '{part}' is not N or N-M (accepted: N, N-M or a comma-separated "
                                "list of them, 0 .. 2147483647)")
        lo = int(m.group(1))
        hi = int(m.group(2)) if m.group(2) is not None else lo
        if hi < lo or hi > 2**31 - 1:
            raise CampaignError(f"--seeds: '{part.strip()}' is not an ascending range within 0 .. 2147483647")
        if hi - lo >= 10000:
            raise CampaignError(f"--seeds: '{part.strip()}' has {hi - lo + 1} seeds (accepted: at most 10000)")
        seeds.update(range(lo, hi + 1))
    return sorted(seeds)


def parse_laws(text: str, known: list[str], baseline: str | None) -> list[str]:
    """A comma-separated list of law names of the build; the baseline is added if missing.
    'scenario': each scenario's own law, alone."""
    if text.strip() == OWN:
        return [OWN]
    laws = [w.strip() for w in text.split(",") if w.strip()]
    if not laws:
        raise CampaignError(f"--law: empty (accepted: a comma-separated list of {', '.join(known)})")
    for w in laws:
        if w not in known:
            raise CampaignError(f"--law: '{w}' is not a law of this build (accepted: {', '.join(known)})")
    laws = list(dict.fromkeys(laws))
    if baseline and baseline not in laws:
        laws.append(baseline)
    return laws


def scenario_files(args: list[str], default_dir: str) -> list[str]:
    """Files as given, folders as their *.toml (not *.autopilot.toml), sorted; each once."""
    out: list[str] = []
    for a in args or [default_dir]:
        if os.path.isdir(a):
            found = sorted(os.path.join(a, f) for f in os.listdir(a)
                           if f.endswith(".toml") and not f.endswith(".autopilot.toml") and f != "base.toml")
            if not found:
                raise CampaignError(f"{a}: a folder without scenario files (*.toml)")
            out += found
        elif os.path.isfile(a):
            out.append(a)
        else:
            raise CampaignError(f"{a}: no such scenario file or folder")
    return list(dict.fromkeys(os.path.abspath(f) for f in out))


def grid(scenarios: list[tuple[str, str]], laws: list[str], seeds: list[int]) -> list[Job]:
    """(path, name) x law x seed, in that nesting order."""
    jobs = []
    for path, name in scenarios:
        for law in laws:
            for seed in seeds:
                jobs.append(Job(len(jobs), path, name, law, seed))
    return jobs


def sil_command(sil: str, job: Job, out: str, build: str, bus: str, timeout: int,
                duration: int | None = None) -> list[str]:
    return [sil, "--bus", bus, "--no-plot", *(["--law", job.law] if job.law != OWN else []),
            *(["--seed", str(job.seed)] if job.seed is not None else []), "--timeout", str(timeout),
            "--build-dir", build, "--out", job.run_dir(out), *(["--duration", str(duration)] if duration else []),
            job.scenario]


def shell_line(argv: list[str]) -> str:
    return " ".join(shlex.quote(a) for a in argv)


# ---- the report --------------------------------------------------------------------------------

def _stats(values: list[float | None]) -> tuple[float | None, float | None, int]:
    """Mean and sample standard deviation of the values that exist, and how many are missing."""
    vals = [v for v in values if v is not None]
    missing = len(values) - len(vals)
    if not vals:
        return None, None, missing
    mean = sum(vals) / len(vals)
    sd = math.sqrt(sum((v - mean) ** 2 for v in vals) / (len(vals) - 1)) if len(vals) > 1 else 0.0
    return mean, sd, missing


def aggregate(entries: list[dict]) -> dict:
    """{scenario: {law: {measure: {"mean", "sd", "missing", "n"}}}} over seeds, from the entries
    (one per run: scenario, law, seed, status, overall metrics or None)."""
    table: dict = {}
    for e in entries:
        per_law = table.setdefault(e["scenario"], {}).setdefault(e["law"], {"runs": []})
        per_law["runs"].append(e)
    for per_scenario in table.values():
        for per_law in per_scenario.values():
            runs = per_law.pop("runs")
            for key, *_ in MEASURES:
                # The settling ratio exists only for a run with a step: a hold's is not applicable,
                # not "never settled".
                counted = [r for r in runs if not (key in STEP_ONLY and r["status"] == 0
                                                   and (r["overall"] or {}).get("step_legs") == 0)]
                vals = [(r["overall"] or {}).get(key) if r["status"] == 0 else None for r in counted]
                mean, sd, missing = _stats(vals)
                per_law[key] = {"mean": mean, "sd": sd, "missing": missing, "n": len(counted)}
            per_law["failed_runs"] = sum(1 for r in runs if r["status"] != 0)
            verdicts = [r["verdict"] for r in runs if r.get("verdict")]
            per_law["expect"] = (None if not verdicts else
                                 "PASS" if all(v == "PASS" for v in verdicts) else
                                 f"FAIL {sum(v != 'PASS' for v in verdicts)}/{len(verdicts)}")
    return table


def _cell(stat: dict, scale: float, fmt: str) -> str:
    if stat["mean"] is None:
        return "never" if stat["missing"] else "-"
    text = fmt.format(stat["mean"] * scale)
    if stat["n"] > 1:
        text += " ± " + fmt.format(stat["sd"] * scale)
    if stat["missing"]:
        text += f" ({stat['missing']} never)"
    return text


def _best(per_scenario: dict, laws: list[str], key: str, smaller: bool) -> set[str]:
    """The laws with the best mean (ties all marked); a law with a missing run is not best."""
    means = {law: per_scenario[law][key]["mean"] for law in laws
             if law in per_scenario and per_scenario[law][key]["mean"] is not None
             and per_scenario[law][key]["missing"] == 0}
    if not means:
        return set()
    best = min(means.values()) if smaller else max(means.values())
    return {law for law, v in means.items() if v == best}


def format_markdown(table: dict, laws: list[str], seeds: list[int], descriptions: dict[str, str],
                    commands: dict[str, str]) -> str:
    lines = [f"# Campaign: {len(table)} scenarios x {len(laws)} laws x {len(seeds)} seeds",
             "",
             f"Seeds {', '.join('each scenario' + chr(39) + 's own' if x is None else str(x) for x in seeds)}. Each cell: mean ± sample standard deviation over the seeds; "
             "**bold**: the best mean of the column (smaller is better); \"never\": a run that never settled "
             "(or failed). Measures: metrics.json's \"overall\" (tools/lib/divepilot_tools/run_metrics.py): the "
             "worst leg for settling, overshoot and steady error (mean |z - zd| over a leg's last 30 s: max over "
             "legs), all legs for the rest.",
             ""]
    key, title, scale, fmt, smaller = HEADLINE
    lines += [f"## Summary: {title} (headline), law x scenario", ""]
    lines.append("| scenario | " + " | ".join(laws) + " |")
    lines.append("|---|" + "---|" * len(laws))
    for scenario in table:
        best = _best(table[scenario], laws, key, smaller)
        cells = []
        for law in laws:
            if law not in table[scenario]:
                cells.append("-")
                continue
            c = _cell(table[scenario][law][key], scale, fmt)
            cells.append(f"**{c}**" if law in best else c)
        lines.append(f"| {scenario} | " + " | ".join(cells) + " |")
    lines.append("")
    for scenario, per_scenario in table.items():
        lines += [f"## {scenario}", ""]
        if descriptions.get(scenario):
            lines += [descriptions[scenario], ""]
        has_expect = any(per_scenario[law].get("expect") for law in per_scenario)
        head = ["law"] + [m[1] for m in MEASURES] + (["[expect]"] if has_expect else [])
        lines.append("| " + " | ".join(head) + " |")
        lines.append("|---|" + "---|" * (len(head) - 1))
        bests = {m[0]: _best(per_scenario, laws, m[0], m[4]) for m in MEASURES}
        for law in laws:
            if law not in per_scenario:
                continue
            row = [law]
            for k, _, sc, fm, _ in MEASURES:
                c = _cell(per_scenario[law][k], sc, fm)
                row.append(f"**{c}**" if law in bests[k] else c)
            if has_expect:
                row.append(per_scenario[law].get("expect") or "-")
            if per_scenario[law]["failed_runs"]:
                row[0] += f" ({per_scenario[law]['failed_runs']} runs failed)"
            lines.append("| " + " | ".join(row) + " |")
        if commands.get(scenario):
            lines += ["", f"One run again: `{commands[scenario]}`"]
        lines.append("")
    return "\n".join(lines)
