"""Time histories of one or more runs, in the style of the papers' figures: depth with its set
point (depth down), pitch, plane command and actual angle, thruster speed; legs marked."""
from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")  # files only: no display on a CI machine or inside UML
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .run_directory import Run  # noqa: E402
from .step_metrics import depth_legs  # noqa: E402

DEG = 180.0 / math.pi


def _series(run: Run, name: str, firmware_fallback: str | None = None):
    if run.truth is not None and run.truth.has(name):
        return run.truth.column("time_s"), run.truth.column(name)
    fw = run.firmware
    col = firmware_fallback or name
    if fw.has(col):
        return fw.column("time_s"), fw.column(col)
    return None


def plot_runs(runs: list[Run], out_path: str, title: str | None = None) -> None:
    fig, axes = plt.subplots(4, 1, figsize=(10, 10), sharex=True, constrained_layout=True)
    ax_depth, ax_pitch, ax_plane, ax_rpm = axes
    single = len(runs) == 1
    for k, run in enumerate(runs):
        color = f"C{k}"
        label = "" if single else f"{run.name}: "
        fw = run.firmware
        t = fw.column("time_s")
        d = _series(run, "depth_m")
        if d:
            ax_depth.plot(*d, color=color, label=f"{label}depth")
        ax_depth.plot(t, fw.column("depth_setpoint_m"), color=color if not single else "k",
                      linestyle="--", linewidth=1.0, label=f"{label}set point")
        if single and fw.has("depth_reference_m") and not np.allclose(
                fw.column("depth_reference_m"), fw.column("depth_setpoint_m")):
            ax_depth.plot(t, fw.column("depth_reference_m"), color="0.5", linestyle=":", linewidth=1.0,
                          label="reference (command generator)")
        p = _series(run, "pitch_rad")
        if p:
            ax_pitch.plot(p[0], p[1] * DEG, color=color, label=f"{label}pitch")
        ax_plane.plot(t, fw.column("plane_cmd_rad") * DEG, color=color, linewidth=1.0,
                      label=f"{label}command")
        a = _series(run, "plane_rad", "plane_feedback_rad")
        if a:
            ax_plane.plot(a[0], a[1] * DEG, color=color, linestyle=":" if single else "-.",
                          linewidth=1.2, label=f"{label}actual")
        r = _series(run, "rpm", "rpm_feedback")
        if r:
            ax_rpm.plot(*r, color=color, label=f"{label}actual")
        if fw.has("rpm_cmd"):
            ax_rpm.plot(t, fw.column("rpm_cmd"), color=color, linestyle="--", linewidth=1.0,
                        label=f"{label}command")
        if single:
            for i0, _ in depth_legs(t, fw.column("depth_setpoint_m"), fw.text.get("mode"))[1:]:
                for ax in axes:
                    ax.axvline(t[i0], color="0.6", linestyle=":", linewidth=0.8)
            # Mode changes (a failsafe, the end of the mission) as labelled lines on the depth axis.
            modes = fw.text.get("mode")
            if modes:
                for i in range(1, len(modes)):
                    if modes[i] != modes[i - 1]:
                        for ax in axes:
                            ax.axvline(t[i], color="C3", linestyle="-", linewidth=0.6, alpha=0.6)
                        ax_depth.annotate(modes[i], (t[i], 1.0), xycoords=("data", "axes fraction"),
                                          fontsize=7, color="C3", rotation=90, va="top", ha="right")
            if fw.has("max_depth_limit_m"):
                limit = fw.column("max_depth_limit_m")
                if len(limit) and np.max(limit) > 0.0:
                    ax_depth.axhline(float(np.max(limit)), color="C3", linestyle="--", linewidth=0.8,
                                     label="max depth limit")
    ax_depth.invert_yaxis()  # depth positive down, drawn down
    ax_depth.set_ylabel("depth (m)")
    ax_pitch.set_ylabel("pitch (deg)")
    ax_plane.set_ylabel("stern plane (deg)")
    ax_rpm.set_ylabel("thruster (rpm)")
    ax_rpm.set_xlabel("time (s)")
    for ax in axes:
        ax.grid(True, linewidth=0.4)
        handles, _ = ax.get_legend_handles_labels()
        if handles:
            ax.legend(loc="best", fontsize=8)
    fig.suptitle(title or ", ".join(r.name for r in runs))
    fig.savefig(out_path, dpi=110)
    plt.close(fig)
