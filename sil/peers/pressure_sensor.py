#!/usr/bin/python3
"""pressure_sensor.py: an independent PRESSURE_SENSOR node (CANopen node 0x10) written with python-can.

It plays the pressure sensor on a SocketCAN bus in place of divepilot-sim's own emulator, to show that
the bus protocol works with a third-party CAN stack: nothing here comes from the C++ code base. The
frame layout below is written from the message table (hal/can/.../message_set.hpp, tools/can/divepilot.dbc):

  PRESSURE  COB-ID 0x190 (TPDO1 0x180 + node 0x10), DLC 7, little endian, answers every SYNC (0x080)
    bytes 0-3  pressure      uint32, 1 Pa/bit, 0 .. 20e6 Pa (absolute)
    bytes 4-5  temperature   int16, 0.01 degC/bit
    byte  6    status        bit0 invalid, bit1 degraded
  HEARTBEAT COB-ID 0x710, DLC 1, 0x05 (operational), once per second (every 50th SYNC at 50 Hz)

The physics stays in the simulator: run it with `--no-device pressure --pressure-feed PATH`, and it sends
one datagram per control step to the UNIX socket PATH, "<step> <pressure_pa> <status>", before waiting for
that step's SYNC; this node answers SYNC number k (counted from the first one it sees) with record k.
It ends on the simulator's "end" datagram, or after --idle seconds without a SYNC once SYNCs have come.
Started with NOTIFY_SOCKET set, it sends READY=1 there once its CAN socket and its feed socket are bound.

Usage (both before `divepilot --lockstep` starts):
  /usr/bin/python3 sil/peers/pressure_sensor.py --channel vcan0 --feed /tmp/pressure.sock &
  divepilot-sim --scenario ... --no-device pressure --pressure-feed /tmp/pressure.sock
"""
from __future__ import annotations

import argparse
import math
import os
import socket
import struct
import sys

import can

SYNC_ID = 0x080
PRESSURE_ID = 0x180 + 0x10
HEARTBEAT_ID = 0x700 + 0x10
NMT_OPERATIONAL = 0x05
TEMPERATURE_DEGC = 10.0  # what divepilot-sim's own emulator reports (the simulated sea has no thermocline)


def encode_pressure(pressure_pa: float, temperature_degc: float, status: int) -> bytes:
    # Round half away from zero, like the C++ codec's std::round, and saturate like a real transducer.
    raw = int(math.floor(pressure_pa + 0.5))
    raw = min(max(raw, 0), 20_000_000)
    t = int(math.floor(temperature_degc * 100.0 + 0.5))
    return struct.pack("<IhB", raw, t, status & 0xFF)


class Feed:
    """The simulator's per-step records, in order."""

    def __init__(self, path: str):
        if os.path.exists(path):
            os.unlink(path)
        self.path = path
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        self.sock.bind(path)
        self.ended = False
        self.pending: list[str] = []

    def _next(self, timeout_s: float) -> str | None:
        if self.pending:
            return self.pending.pop(0)
        self.sock.settimeout(timeout_s)
        try:
            return self.sock.recv(128).decode()
        except (socket.timeout, BlockingIOError):
            return None

    def record(self, step: int, timeout_s: float) -> tuple[float, int] | None:
        while True:
            text = self._next(timeout_s)
            if text is None:
                return None
            if text.startswith("end"):
                self.ended = True
                return None
            s, p, st = text.split()
            if int(s) == step:
                return float(p), int(st)
            # an older record (we joined late or skipped one): read on

    def poll(self) -> None:
        """Between SYNCs: notice the simulator's "end" without losing a record that came first."""
        text = self._next(0.0)
        if text is None:
            return
        if text.startswith("end"):
            self.ended = True
        else:
            self.pending.append(text)

    def close(self):
        self.sock.close()
        os.unlink(self.path)


def notify_ready() -> None:
    """READY=1 to $NOTIFY_SOCKET (sd_notify protocol), as divepilot and divepilot-sim do: a harness
    (tools/lib/sil-guest --peer) starts the simulator only once this node listens."""
    name = os.environ.get("NOTIFY_SOCKET")
    if not name:
        return
    with socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM) as s:
        s.sendto(b"READY=1", "\0" + name[1:] if name.startswith("@") else name)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--channel", default="vcan0", help="SocketCAN interface (default vcan0)")
    ap.add_argument("--feed", required=True, help="UNIX datagram socket to bind for divepilot-sim --pressure-feed")
    ap.add_argument("--idle", type=float, default=30.0,
                    help="exit after this many seconds without SYNC once the first has come (default 30)")
    ap.add_argument("--heartbeat-every", type=int, default=50, help="SYNCs between heartbeats (default 50: 1 Hz at 50 Hz)")
    args = ap.parse_args()

    feed = Feed(args.feed)
    bus = can.Bus(interface="socketcan", channel=args.channel, receive_own_messages=False,
                  can_filters=[{"can_id": SYNC_ID, "can_mask": 0x7FF, "extended": False}])
    print(f"pressure_sensor.py: node 0x10 on {args.channel}, feed {args.feed}: ready", file=sys.stderr, flush=True)
    notify_ready()
    step = 0
    sent = 0
    missing = 0
    try:
        idle = 0.0
        while not feed.ended:
            msg = bus.recv(timeout=0.2)
            if msg is None:
                feed.poll()
                idle += 0.2 if step > 0 else 0.0  # before the first SYNC: however long the others take to start
                if idle >= args.idle:
                    break
                continue
            idle = 0.0
            if msg.arbitration_id != SYNC_ID or msg.is_error_frame or msg.dlc != 1:
                continue
            if step % args.heartbeat_every == 0:
                bus.send(can.Message(arbitration_id=HEARTBEAT_ID, data=[NMT_OPERATIONAL], is_extended_id=False))
            rec = feed.record(step, timeout_s=5.0)
            if rec is None:
                if feed.ended:
                    break
                missing += 1
            else:
                pressure_pa, status = rec
                bus.send(can.Message(arbitration_id=PRESSURE_ID, data=encode_pressure(pressure_pa, TEMPERATURE_DEGC, status),
                                     is_extended_id=False))
                sent += 1
            step += 1
    finally:
        bus.shutdown()
        feed.close()
    print(f"pressure_sensor.py: {step} SYNCs, {sent} PRESSURE frames, {missing} without a feed record",
          file=sys.stderr, flush=True)
    return 0 if sent > 0 and missing == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
