"""The numbers every run ends with (metrics.json and the printed table), per depth leg and overall.

Depth, pitch and plane angle come from the simulator's truth when there is one (what the vehicle
did, not what the noisy sensors said); set points, commands, modes, faults and cycle counts come
from the autopilot's log. Leg i spans a constant depth set point while the autopilot flies DEPTH
(BOOT/IDLE/ARMED before and SURFACE/ABORT after are not steps); its step is measured from the
depth at the leg's start to the set point.

Safety keys:
  faults        one entry per fault that was ever active: name, first_raised_s, cleared_s (the
                time of its last clear, null while it is still active at the end), times_raised
  mode_changes  t_s, from, to, cause (firmware.csv's previous_mode and cause columns; in old
                logs from the row before and null) and cause_fault (the fault behind cause
                "fault", else null)
  max_depth_m, max_depth_limit_m, max_depth_margin_m
                the deepest the vehicle went (truth), the configured limit (the log's
                max_depth_limit_m column, else run.json's, else the run's autopilot.toml
                [envelope] max_depth_m, else null) and limit - deepest (negative: the limit was
                broken)
"""
from __future__ import annotations

import json
import math
import os
import tomllib

import numpy as np

from .run_directory import Run
from .step_metrics import depth_legs, saturated_fraction, step_figures, total_variation_per_second

# Keys of each leg and of "overall", in the order the table prints them.
LEG_KEYS = ("settling_time_s", "settling_time_0p1m_s", "overshoot_pct", "rise_time_s",
            "rms_depth_error_m", "max_depth_m", "max_abs_pitch_rad", "max_abs_plane_rad",
            "plane_total_variation_rad_per_s", "plane_saturated_fraction")
# Keys the campaign compares laws by (per leg and overall; not in the printed table):
#   steady_error_mean_m, steady_error_max_m  mean and max |z - zd| over the last STEADY_WINDOW_S
#                               of the leg (the whole leg if shorter): the offset a law holds
#   plane_travel_rad            integral of |d(delta)/dt| dt, the servo's travel (wear)
#   plane_energy_rad2_s         integral of delta^2 dt, an energy proxy
#   settling_to_limit_ratio     settling time (2 %) over the physical limit |dz| / (U sin theta_max)
#                               + T_PITCH_S (U: mean speed over the leg, truth; theta_max: run.json's
#                               max_pitch_rad), null where either is unknown or the leg is no step
#   time_near_surface_s         (overall) time shallower than NEAR_SURFACE_M (truth)
#   max_reference_error_m       (overall) max |z - zr| in DEPTH mode, truth against the command
#                               generator's reference (depth_reference_m): how closely a law flies
#                               the trajectory it is given; null without that column
STEADY_WINDOW_S = 30.0
# The time to pitch over to theta_max and back level, added to the transit at full pitch (the
# allowance of the project's 30 m step target: |dz| / (U sin theta_max) + 10 s).
T_PITCH_S = 10.0
NEAR_SURFACE_M = 1.0
HOLD_BAND_M = 0.1  # the absolute settling band: a leg starting within it is a hold (step_metrics)


def _clean(x):
    """JSON has no NaN: a figure that does not exist is null."""
    if x is None:
        return None
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return float(x)


def _truth_on(run: Run, name: str, fw_time: np.ndarray, fallback: str) -> np.ndarray:
    if run.truth is not None and run.truth.has(name):
        return np.interp(fw_time, run.truth.column("time_s"), run.truth.column(name))
    return run.firmware.column(fallback)


def _none_if_empty(v: str | None) -> str | None:
    return v if v not in (None, "", "none") else None


def _mode_changes(times: np.ndarray, modes: list[str], previous: list[str] | None, causes: list[str] | None,
                  cause_faults: list[str] | None) -> list[dict]:
    """Every row on which the mode changed: its previous_mode differs from its mode (a log with
    that column, row 0 included) or, in an older log, its mode differs from the row before."""
    out = []
    for i, mode in enumerate(modes):
        if previous is not None:
            before = previous[i]
        elif i > 0:
            before = modes[i - 1]
        else:
            continue
        if before == mode:
            continue
        out.append({"t_s": float(times[i]), "from": before, "to": mode,
                    "cause": _none_if_empty(causes[i]) if causes is not None else None,
                    "cause_fault": _none_if_empty(cause_faults[i]) if cause_faults is not None else None})
    return out


def _faults(times: np.ndarray, labels: list[str]) -> list[dict]:
    """Per fault name, in the order first raised: onsets from the '|'-joined faults column."""
    out: dict[str, dict] = {}
    active: set[str] = set()
    for t, label in zip(times, labels):
        now = {n for n in label.split("|") if n}
        for name in sorted(now - active):
            f = out.setdefault(name, {"name": name, "first_raised_s": float(t), "cleared_s": None,
                                      "times_raised": 0})
            f["times_raised"] += 1
            f["cleared_s"] = None
        for name in sorted(active - now):
            out[name]["cleared_s"] = float(t)
        active = now
    return list(out.values())


def _max_depth_limit(run: Run) -> float | None:
    fw = run.firmware
    if fw.has("max_depth_limit_m"):
        col = fw.column("max_depth_limit_m")
        if len(col) and np.any(col > 0.0):
            return float(np.max(col))
    if run.info.get("max_depth_limit_m") is not None:
        return float(run.info["max_depth_limit_m"])
    resolved = os.path.join(run.path, "autopilot.json")  # tools/sil: the config as loaded, bases merged
    try:
        with open(resolved) as f:
            value = json.load(f).get("envelope", {}).get("max_depth_m")
        if value is not None:
            return float(value)
    except (OSError, ValueError, TypeError, AttributeError):
        pass
    config = os.path.join(run.path, "autopilot.toml")  # older runs: the config as given
    try:
        with open(config, "rb") as f:
            value = tomllib.load(f).get("envelope", {}).get("max_depth_m")
        return float(value) if value is not None else None
    except (OSError, tomllib.TOMLDecodeError, ValueError, TypeError):
        return None


def compute(run: Run, plane_limit_rad: float | None = None) -> dict:
    fw = run.firmware
    t = fw.column("time_s")
    setpoint = fw.column("depth_setpoint_m")
    depth = _truth_on(run, "depth_m", t, "depth_m")
    pitch = _truth_on(run, "pitch_rad", t, "pitch_rad")
    plane_cmd = fw.column("plane_cmd_rad")
    # The limit comes from tools/sil's run.json (the autopilot config's) or the command line;
    # without it the saturated fraction is unknown (null), not guessed from the data.
    limit = plane_limit_rad if plane_limit_rad is not None else run.info.get("plane_limit_rad")
    speed = _truth_on(run, "u_m_s", t, "") if run.truth is not None and run.truth.has("u_m_s") else None

    def block(i0: int, i1: int, start: float, target: float) -> dict:
        tt, yy = t[i0:i1], depth[i0:i1]
        f = step_figures(tt, yy, start, target, band_fraction=0.02, band_abs=HOLD_BAND_M)
        return {
            "start_time_s": float(tt[0]), "end_time_s": float(tt[-1]),
            "depth_from_m": float(start), "depth_setpoint_m": float(target),
            "settling_time_s": _clean(f.settling_time_s),
            "settling_time_0p1m_s": _clean(f.settling_time_abs_s),
            "overshoot_pct": _clean(f.overshoot_pct),
            "rise_time_s": _clean(f.rise_time_s),
            "rms_depth_error_m": _clean(f.rms_error_after_settling),
            "max_depth_m": float(np.max(yy)),
            "max_abs_pitch_rad": float(np.max(np.abs(pitch[i0:i1]))),
            "max_abs_plane_rad": float(np.max(np.abs(plane_cmd[i0:i1]))),
            "plane_total_variation_rad_per_s": total_variation_per_second(tt, plane_cmd[i0:i1]),
            "plane_saturated_fraction": saturated_fraction(plane_cmd[i0:i1], limit) if limit else None,
            **steady_error(tt, yy, setpoint[i0:i1]),
            "plane_travel_rad": plane_travel(plane_cmd[i0:i1]),
            "plane_energy_rad2_s": plane_energy(tt, plane_cmd[i0:i1]),
            "settling_to_limit_ratio": settling_ratio(f.settling_time_s, target - start,
                                                      float(np.mean(speed[i0:i1])) if speed is not None else None,
                                                      run.info.get("max_pitch_rad")),
        }

    modes = fw.text.get("mode")
    leg_list = []
    for i0, i1 in depth_legs(t, setpoint, modes):
        leg_list.append(block(i0, i1, depth[i0], setpoint[i0]))
    max_depth = float(np.max(depth))
    limit_m = _max_depth_limit(run)
    overall = {
        "max_depth_m": max_depth,
        "max_depth_limit_m": limit_m,
        "max_abs_pitch_rad": float(np.max(np.abs(pitch))),
        "max_abs_plane_rad": float(np.max(np.abs(plane_cmd))),
        "plane_total_variation_rad_per_s": total_variation_per_second(t, plane_cmd),
        "plane_saturated_fraction": saturated_fraction(plane_cmd, limit) if limit else None,
        # Worst leg: the figure a reader compares against a requirement.
        "settling_time_s": _worst([leg["settling_time_s"] for leg in leg_list]),
        "settling_time_0p1m_s": _worst([leg["settling_time_0p1m_s"] for leg in leg_list]),
        "overshoot_pct": max((leg["overshoot_pct"] or 0.0 for leg in leg_list), default=None),
        "rise_time_s": _worst([leg["rise_time_s"] for leg in leg_list if _is_step(leg)]),
        "rms_depth_error_m": _rms_of_legs(leg_list),
        "steady_error_max_m": max((leg["steady_error_max_m"] for leg in leg_list), default=None),
        "steady_error_mean_m": max((leg["steady_error_mean_m"] for leg in leg_list), default=None),
        "plane_travel_rad": plane_travel(plane_cmd),
        "plane_energy_rad2_s": plane_energy(t, plane_cmd),
        "settling_to_limit_ratio": _worst([leg["settling_to_limit_ratio"] for leg in leg_list if _is_step(leg)]),
        "time_near_surface_s": float(np.sum(np.diff(t)[depth[:-1] < NEAR_SURFACE_M])) if len(t) > 1 else 0.0,
        "max_reference_error_m": _max_reference_error(fw, depth, modes),
        "step_legs": sum(1 for leg in leg_list if _is_step(leg)),  # 0: holds only (no settling ratio)
    }
    wall = run.info.get("wall_time_s")
    duration = float(t[-1] - t[0]) if len(t) > 1 else 0.0
    counts = {
        "cycles": int(len(t)),
        "overruns": int(np.sum(fw.column("overrun"))) if fw.has("overrun") else 0,
        "missed_sensor_frames": int(np.sum(fw.column("missed_frames"))) if fw.has("missed_frames") else 0,
        "sim_speed_x": _clean(duration / wall) if wall else None,
        "max_depth_m": max_depth,
        "max_depth_limit_m": limit_m,
        "max_depth_margin_m": limit_m - max_depth if limit_m is not None else None,
        "faults": _faults(t, fw.text.get("faults", [""] * len(t))),
        "mode_changes": _mode_changes(t, modes, fw.text.get("previous_mode"), fw.text.get("cause"),
                                      fw.text.get("cause_fault"))
        if modes is not None else [],
    }
    return {"run": run.name, "legs": leg_list, "overall": overall, **counts}


def _max_reference_error(fw, depth: np.ndarray, modes: list[str] | None) -> float | None:
    if not fw.has("depth_reference_m") or modes is None:
        return None
    in_depth = np.array([m == "DEPTH" for m in modes])
    err = np.abs(depth - fw.column("depth_reference_m"))[in_depth]
    err = err[np.isfinite(err)]
    return float(np.max(err)) if err.size else None


def _is_step(leg: dict) -> bool:
    """A leg that starts further than the 0.1 m band from its set point (else a hold)."""
    return abs(leg["depth_setpoint_m"] - leg["depth_from_m"]) >= HOLD_BAND_M


def steady_error(t: np.ndarray, depth: np.ndarray, setpoint: np.ndarray) -> dict:
    """Mean and max |z - zd| over the last STEADY_WINDOW_S of a leg."""
    tail = t >= t[-1] - STEADY_WINDOW_S
    e = np.abs(depth[tail] - setpoint[tail])
    return {"steady_error_mean_m": float(np.mean(e)), "steady_error_max_m": float(np.max(e))}


def plane_travel(plane: np.ndarray) -> float:
    """Integral of |d(delta)/dt| dt over samples: the sum of |delta(k) - delta(k-1)|."""
    return float(np.sum(np.abs(np.diff(plane)))) if len(plane) > 1 else 0.0


def plane_energy(t: np.ndarray, plane: np.ndarray) -> float:
    """Integral of delta^2 dt (trapezoidal)."""
    if len(t) < 2:
        return 0.0
    sq = np.square(plane)
    return float(np.sum(0.5 * (sq[1:] + sq[:-1]) * np.diff(t)))


def settling_ratio(settling_s: float | None, step_m: float, speed_m_s: float | None,
                   max_pitch_rad: float | None) -> float | None:
    """Settling time over the physical limit |dz| / (U sin theta_max) + T_PITCH_S."""
    if settling_s is None or speed_m_s is None or max_pitch_rad is None or abs(step_m) < HOLD_BAND_M:
        return None
    if not (speed_m_s > 0.0 and 0.0 < max_pitch_rad < math.pi / 2):
        return None
    return _clean(settling_s / (abs(step_m) / (speed_m_s * math.sin(max_pitch_rad)) + T_PITCH_S))


def _worst(values: list) -> float | None:
    """None (never settled) anywhere makes the overall figure None."""
    if not values or any(v is None for v in values):
        return None
    return max(values)


def _rms_of_legs(leg_list: list[dict]) -> float | None:
    vals = [leg["rms_depth_error_m"] for leg in leg_list if leg["rms_depth_error_m"] is not None]
    return float(math.sqrt(np.mean(np.square(vals)))) if vals else None


def format_table(metrics: dict) -> str:
    """The table printed at the end of a run: one row per leg and one overall."""
    def cell(v, unit_scale=1.0, fmt="{:.2f}"):
        return "-" if v is None else fmt.format(v * unit_scale)

    head = (f"{'leg':<10}{'setpoint m':>11}{'settle 2% s':>12}{'settle .1m s':>13}{'overshoot %':>12}"
            f"{'rise s':>8}{'rms err m':>10}{'max depth m':>12}{'max|pitch| deg':>15}"
            f"{'max|plane| deg':>15}{'TV rad/s':>9}{'sat %':>7}")
    lines = [head, "-" * len(head)]
    rows = [(f"{i + 1}", leg) for i, leg in enumerate(metrics["legs"])] + [("overall", metrics["overall"])]
    for label, m in rows:
        sp = m.get("depth_setpoint_m")
        lines.append(
            f"{label:<10}{cell(sp):>11}{cell(m['settling_time_s'], fmt='{:.1f}'):>12}"
            f"{cell(m['settling_time_0p1m_s'], fmt='{:.1f}'):>13}{cell(m['overshoot_pct']):>12}"
            f"{cell(m['rise_time_s'], fmt='{:.1f}'):>8}{cell(m['rms_depth_error_m'], fmt='{:.3f}'):>10}"
            f"{cell(m['max_depth_m']):>12}{cell(m['max_abs_pitch_rad'], 180 / math.pi, '{:.1f}'):>15}"
            f"{cell(m['max_abs_plane_rad'], 180 / math.pi, '{:.1f}'):>15}"
            f"{cell(m['plane_total_variation_rad_per_s'], fmt='{:.3f}'):>9}"
            f"{cell(m['plane_saturated_fraction'], 100, '{:.1f}'):>7}")
    speed = metrics.get("sim_speed_x")
    lines.append(f"cycles {metrics['cycles']}, overruns {metrics['overruns']}, missed sensor frames "
                 f"{metrics['missed_sensor_frames']}, speed {cell(speed, fmt='{:.0f}')}x real time, "
                 f"faults {len(metrics['faults'])}, mode changes {len(metrics['mode_changes'])}")
    limit = metrics.get("max_depth_limit_m")
    if limit is not None:
        lines.append(f"max depth {metrics['max_depth_m']:.2f} m of limit {limit:.2f} m "
                     f"(margin {metrics['max_depth_margin_m']:.2f} m)")
    for c in metrics["mode_changes"]:
        why = c["cause"] or "?"
        if c.get("cause_fault"):
            why += f" {c['cause_fault']}"
        lines.append(f"  t={c['t_s']:8.2f} s  mode {c['from']} -> {c['to']} ({why})")
    for f in metrics["faults"]:
        cleared = "still active" if f["cleared_s"] is None else f"cleared {f['cleared_s']:.2f} s"
        lines.append(f"  fault {f['name']:<22} first {f['first_raised_s']:8.2f} s, raised {f['times_raised']}x, {cleared}")
    return "\n".join(lines)
