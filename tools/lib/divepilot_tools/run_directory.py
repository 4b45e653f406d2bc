"""The files of one SIL (or vehicle) run, and how to read them.

A run directory holds:
  firmware.csv  the autopilot's log, one row per cycle (written by divepilot's logging thread):
                time_s, cycle, mode, faults, depth_m, pitch_rad, pitch_rate_rad_s,
                depth_setpoint_m, plane_cmd_rad, rpm_cmd, overrun, missed_frames, ... (more
                columns are allowed and ignored here; mode is a name, faults are names joined
                by '|', empty when none; overrun is 0/1 for that cycle; missed_frames counts the
                sensor frames that did not arrive by the cycle's deadline)
  truth.csv     the simulator's truth, one row per control step: time_s, depth_m, pitch_rad,
                plane_rad, rpm, ... (absent on a real vehicle: metrics then use firmware.csv)
  run.json      what was flown: scenario, controller, seed, bus, wall_time_s, ...
  bus.log       the CAN traffic in can-utils' candump -l format (replayable with canplayer)
  metrics.json, plot.png   written by tools/metrics and tools/plot
"""
from __future__ import annotations

import csv
import json
import os
from dataclasses import dataclass, field

import numpy as np


class RunDirectoryError(Exception):
    pass


@dataclass
class Table:
    """Columns of a CSV file: numeric columns as float arrays, the others as lists of str."""
    path: str
    numeric: dict[str, np.ndarray] = field(default_factory=dict)
    text: dict[str, list[str]] = field(default_factory=dict)

    def column(self, name: str) -> np.ndarray:
        if name not in self.numeric:
            raise RunDirectoryError(f"{self.path}: no numeric column '{name}' "
                                    f"(columns: {', '.join([*self.numeric, *self.text])})")
        return self.numeric[name]

    def has(self, name: str) -> bool:
        return name in self.numeric or name in self.text

    def __len__(self) -> int:
        for v in self.numeric.values():
            return len(v)
        for v in self.text.values():
            return len(v)
        return 0


def read_table(path: str) -> Table:
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise RunDirectoryError(f"cannot read {path}: {e.strerror}") from e
    except (UnicodeDecodeError, csv.Error) as e:
        raise RunDirectoryError(f"{path}: not a CSV text file ({e})") from e
    if not rows:
        raise RunDirectoryError(f"{path}: empty file (no header)")
    header, body = rows[0], rows[1:]
    table = Table(path)
    for j, name in enumerate(header):
        values = [r[j] if j < len(r) else "" for r in body]
        try:
            table.numeric[name] = np.array([float(v) for v in values], dtype=float)
        except ValueError:
            table.text[name] = values
    return table


@dataclass
class Run:
    path: str
    firmware: Table
    truth: Table | None
    info: dict

    @property
    def name(self) -> str:
        return self.info.get("name") or os.path.basename(os.path.normpath(self.path))


def load_run(path: str) -> Run:
    if not os.path.isdir(path):
        raise RunDirectoryError(f"{path}: not a run directory")
    fw_path = os.path.join(path, "firmware.csv")
    if not os.path.exists(fw_path):
        raise RunDirectoryError(f"{path}: no firmware.csv (is this a run directory?)")
    firmware = read_table(fw_path)
    truth_path = os.path.join(path, "truth.csv")
    truth = read_table(truth_path) if os.path.exists(truth_path) else None
    info = {}
    info_path = os.path.join(path, "run.json")
    if os.path.exists(info_path):
        try:
            with open(info_path) as f:
                info = json.load(f)
        except OSError as e:
            raise RunDirectoryError(f"cannot read {info_path}: {e.strerror}") from e
        except (UnicodeDecodeError, ValueError) as e:
            raise RunDirectoryError(f"{info_path}: not JSON ({e})") from e
        if not isinstance(info, dict):
            raise RunDirectoryError(f"{info_path}: not a JSON object (a {type(info).__name__})")
    return Run(path, firmware, truth, info)
