"""Step-response and actuator-activity figures of one depth leg, from sampled time histories.

Definitions (the ones printed in every SIL run's metrics table):
- settling time: first time after the leg start from which |y - target| stays inside the band
  until the leg ends; the band is a fraction of the step size (2 %) or an absolute width (0.1 m).
  None if the response is outside the band at the end of the leg.
- overshoot: the largest excursion past the target in the direction of the step, in percent of
  the step size; 0 if the response never passes the target.
- rise time: from the first crossing of 10 % of the step to the first crossing of 90 %
  (linear interpolation between samples). None if 90 % is never reached.
- RMS error after settling: over the samples from the 2 % settling time to the end of the leg.
- total variation of the plane command per second (a chattering index): sum |delta_k - delta_k-1|
  divided by the leg duration.
Samples are numpy arrays of equal length; times strictly increasing.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass
class StepFigures:
    step: float
    settling_time_s: float | None       # 2 % band of the step
    settling_time_abs_s: float | None   # absolute band
    overshoot_pct: float
    rise_time_s: float | None
    rms_error_after_settling: float | None


def _first_crossing(t: np.ndarray, progress: np.ndarray, level: float) -> float | None:
    """Time at which progress (0 at the start, 1 at the target) first reaches level."""
    above = np.nonzero(progress >= level)[0]
    if above.size == 0:
        return None
    i = int(above[0])
    if i == 0:
        return float(t[0])
    p0, p1 = progress[i - 1], progress[i]
    frac = (level - p0) / (p1 - p0) if p1 != p0 else 0.0
    return float(t[i - 1] + frac * (t[i] - t[i - 1]))


def _settling_time(t: np.ndarray, error: np.ndarray, band: float) -> float | None:
    outside = np.nonzero(np.abs(error) > band)[0]
    if outside.size == 0:
        return 0.0
    last = int(outside[-1])
    if last == len(t) - 1:
        return None
    return float(t[last + 1] - t[0])


def step_figures(t: np.ndarray, y: np.ndarray, start: float, target: float,
                 band_fraction: float = 0.02, band_abs: float = 0.1) -> StepFigures:
    """Figures of the response y(t) to a step from `start` to `target` applied at t[0]."""
    if len(t) != len(y) or len(t) < 2:
        raise ValueError("step_figures needs two or more samples of t and y of equal length")
    step = target - start
    error = y - target
    # A leg starting within the absolute band of its set point is a hold, not a step: its "step"
    # is the vehicle's drift since the set point was given (1e-7 m), and figures relative to it
    # (a 2 % band, an overshoot in percent) would be noise.
    if abs(step) < band_abs:
        settle = _settling_time(t, error, band_abs)
        return StepFigures(step, settle, settle, 0.0, None, _rms_after(t, error, settle))
    progress = (y - start) / step
    settle = _settling_time(t, error, band_fraction * abs(step))
    settle_abs = _settling_time(t, error, band_abs)
    overshoot = max(0.0, float(np.max(progress)) - 1.0) * 100.0
    t10 = _first_crossing(t, progress, 0.1)
    t90 = _first_crossing(t, progress, 0.9)
    rise = None if t10 is None or t90 is None else t90 - t10
    return StepFigures(step, settle, settle_abs, overshoot, rise, _rms_after(t, error, settle))


def _rms_after(t: np.ndarray, error: np.ndarray, settle: float | None) -> float | None:
    if settle is None:
        return None
    keep = t - t[0] >= settle
    return float(math.sqrt(np.mean(error[keep] ** 2)))


def total_variation_per_second(t: np.ndarray, u: np.ndarray) -> float:
    duration = float(t[-1] - t[0])
    if duration <= 0.0:
        raise ValueError("total_variation_per_second needs a positive duration")
    return float(np.sum(np.abs(np.diff(u)))) / duration


def saturated_fraction(u: np.ndarray, limit: float, tolerance: float = 1e-6) -> float:
    """Fraction of samples at the magnitude limit (within tolerance)."""
    return float(np.mean(np.abs(u) >= limit - tolerance))


def legs(t: np.ndarray, setpoint: np.ndarray) -> list[tuple[int, int]]:
    """Index ranges [begin, end) over which the set point is constant, in order."""
    change = np.nonzero(np.diff(setpoint) != 0.0)[0] + 1
    bounds = [0, *change.tolist(), len(t)]
    return [(bounds[i], bounds[i + 1]) for i in range(len(bounds) - 1) if bounds[i + 1] - bounds[i] >= 2]


# The modes whose rows are depth legs; BOOT, IDLE, ARMED (holding still), SURFACE and ABORT (the
# failsafe rises) and the other mission modes are not depth steps.
DEPTH_LEG_MODES = frozenset({"DEPTH"})


def depth_legs(t: np.ndarray, setpoint: np.ndarray, modes: list[str] | None) -> list[tuple[int, int]]:
    """legs() restricted to the rows flown in DEPTH: a leg is a run of constant set point inside
    one stretch of DEPTH rows. Without a mode column (an old log) every row counts."""
    if modes is None:
        return legs(t, setpoint)
    flying = np.array([m in DEPTH_LEG_MODES for m in modes], dtype=bool)
    out = []
    i, n = 0, len(t)
    while i < n:
        if not flying[i]:
            i += 1
            continue
        j = i
        while j < n and flying[j]:
            j += 1
        out += [(i + a, i + b) for a, b in legs(t[i:j], setpoint[i:j])]
        i = j
    return out
