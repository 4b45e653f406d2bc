"""Steady sinusoidal tracking of a run: amplitude ratio and phase lag of the depth at a known period.

Over a window, each signal is fitted by least squares as c + a cos(wt) + b sin(wt) (w = 2 pi /
period); its amplitude is sqrt(a^2 + b^2), its phase atan2(-b, a) (so the signal is A cos(wt + phi)).
The depth is compared with the reference the law was given (depth_reference_m, the command
generator's output) and with the set point (depth_setpoint_m): the amplitude ratio and the lag
(phase difference / w, wrapped into half a period; positive: the depth lags). What the single
frequency does not explain is reported as the residual rms, so a reader sees how good the fit is.
Yang2016's claim for its Fig. 5, "no steady amplitude or phase error", is ratio 1 and lag 0."""
from __future__ import annotations

import math

import numpy as np

from divepilot_tools.run_directory import Run, RunDirectoryError


def fit(t: np.ndarray, y: np.ndarray, period_s: float) -> dict:
    """The least-squares sinusoid of `period_s` in y(t): mean, amplitude, phase (rad), residual rms."""
    w = 2.0 * math.pi / period_s
    basis = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    residual = y - basis @ coef
    return {"mean": float(coef[0]), "amplitude": float(math.hypot(coef[1], coef[2])),
            "phase_rad": float(math.atan2(-coef[2], coef[1])),
            "residual_rms": float(np.sqrt(np.mean(residual ** 2)))}


def _lag(reference: dict, signal: dict, period_s: float) -> float:
    d = reference["phase_rad"] - signal["phase_rad"]
    d = (d + math.pi) % (2.0 * math.pi) - math.pi
    return d / (2.0 * math.pi) * period_s


# Modes in which the set point is not yet flown (its first value arrives with DEPTH).
NOT_FLYING = {"BOOT", "IDLE", "ARMED"}


def default_window(t: np.ndarray, setpoint: np.ndarray, flying: np.ndarray,
                   period_s: float) -> tuple[float, float]:
    """The whole periods that end at the set point's last change and start at least half a period
    after its first (the transient: the generator and the law pick the sinusoid up within it)."""
    changes = np.flatnonzero((np.abs(np.diff(setpoint)) > 0.0) & flying[1:] & flying[:-1])
    if changes.size == 0:
        raise RunDirectoryError("the set point never changes: no sinusoid to fit (give --from and --to)")
    first, last = float(t[changes[0] + 1]), float(t[changes[-1] + 1])
    periods = math.floor((last - first - 0.5 * period_s) / period_s + 1e-9)
    if periods < 1:
        raise RunDirectoryError(f"the set point moves from {first:.2f} s to {last:.2f} s: less than 1.5 "
                                f"periods of {period_s:g} s (give --from and --to)")
    return last - periods * period_s, last


# Fewer samples a period and the three basis functions are no longer independent on the samples.
MIN_SAMPLES_PER_PERIOD = 8


def analyse(run: Run, period_s: float, start_s: float | None = None, end_s: float | None = None) -> dict:
    fw = run.firmware
    t = fw.column("time_s")
    if len(t) < 2:
        raise RunDirectoryError(f"{fw.path}: fewer than 2 rows: no time series to fit")
    step = float(np.median(np.diff(t)))
    if not period_s >= MIN_SAMPLES_PER_PERIOD * step:
        raise RunDirectoryError(f"--period {period_s:g} s: out of range for this run (accepted >= "
                                f"{MIN_SAMPLES_PER_PERIOD} samples of {step:g} s, i.e. >= "
                                f"{MIN_SAMPLES_PER_PERIOD * step:g} s)")
    setpoint = fw.column("depth_setpoint_m")
    reference = fw.column("depth_reference_m") if fw.has("depth_reference_m") else None
    # The true depth where the simulator wrote it, else the autopilot's measurement.
    if run.truth is not None and run.truth.has("depth_m"):
        depth_t, depth = run.truth.column("time_s"), run.truth.column("depth_m")
    else:
        depth_t, depth = t, fw.column("depth_m")
    if start_s is None or end_s is None:
        modes = fw.text.get("mode")
        flying = (np.array([m not in NOT_FLYING for m in modes]) if modes is not None
                  else np.ones(len(t), dtype=bool))
        s, e = default_window(t, setpoint, flying, period_s)
        start_s = s if start_s is None else start_s
        end_s = e if end_s is None else end_s
    if not end_s > start_s:
        raise RunDirectoryError(f"the window {start_s:g} .. {end_s:g} s is empty (--to must be after --from)")
    if start_s < t[0] - 1e-9 or end_s > t[-1] + 1e-9:
        raise RunDirectoryError(f"the window {start_s:g} .. {end_s:g} s reaches beyond the run "
                                f"({t[0]:g} .. {t[-1]:g} s): --from and --to must lie within it")
    if end_s - start_s < period_s - 1e-9:
        raise RunDirectoryError(f"the window {start_s:g} .. {end_s:g} s is shorter than one period ({period_s:g} s)")

    def window(tt, yy):
        m = (tt >= start_s) & (tt <= end_s) & np.isfinite(yy)
        if np.count_nonzero(m) < 10:
            raise RunDirectoryError(f"fewer than 10 samples in the window {start_s:g} .. {end_s:g} s")
        return tt[m], yy[m]

    out = {"run": run.name, "period_s": period_s, "from_s": start_s, "to_s": end_s,
           "depth": fit(*window(depth_t, depth), period_s),
           "setpoint": fit(*window(t, setpoint), period_s)}
    comparisons = [("setpoint", out["setpoint"])]
    # The reference is optional (a run without guidance logs none, or only NaN): compared when present.
    if reference is not None and np.count_nonzero(np.isfinite(reference)) >= 10:
        out["reference"] = fit(*window(t, reference), period_s)
        comparisons.insert(0, ("reference", out["reference"]))
    for name, ref in comparisons:
        # A reference without a sinusoid at this period (flat, or rounding only) has no ratio or lag.
        moves = ref["amplitude"] > 1e-6 * max(1.0, abs(ref["mean"]))
        out[f"vs_{name}"] = {"amplitude_ratio": out["depth"]["amplitude"] / ref["amplitude"] if moves else None,
                             "lag_s": _lag(ref, out["depth"], period_s) if moves else None,
                             "mean_offset_m": out["depth"]["mean"] - ref["mean"]}
    return out


def format_table(r: dict) -> str:
    lines = [f"{r['run']}: sinusoid of {r['period_s']:g} s fitted over {r['from_s']:g} .. {r['to_s']:g} s",
             "| signal | mean m | amplitude m | residual rms m |", "|---|---|---|---|"]
    for name in ("depth", "reference", "setpoint"):
        if name in r:
            f = r[name]
            lines.append(f"| {name} | {f['mean']:.3f} | {f['amplitude']:.3f} | {f['residual_rms']:.3f} |")
    lines += ["", "| depth against | amplitude ratio | lag s | mean offset m |", "|---|---|---|---|"]
    for name in ("reference", "setpoint"):
        if f"vs_{name}" in r:
            c = r[f"vs_{name}"]
            ratio = "-" if c["amplitude_ratio"] is None else f"{c['amplitude_ratio']:.3f}"
            lag = "- (no sinusoid)" if c["lag_s"] is None else f"{c['lag_s']:+.2f}"
            lines.append(f"| {name} | {ratio} | {lag} | {c['mean_offset_m']:+.3f} |")
    return "\n".join(lines)
