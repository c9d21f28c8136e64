#!/usr/bin/env python3
"""Judges a `rigd run` of tests/vm/socketcan_rig.yaml in the VM (vm.socketcan_drive) by the CAN
traffic candump recorded on vcan0 and rigd's own records.

usage: check_can_trace.py CAN_LOG RUN_DIR
       check_can_trace.py --speed-gate RUN_DIR   (exit 77 when the guest CPU was too slow)

CAN_LOG is `candump -L` output: "(seconds.micro) vcan0 ID#HEXDATA" per frame. The PDO layout is
the one rigd's master configures (hal/canopen/profile.hpp), node 1, all little-endian:
  0x080       SYNC, no data, one per loop cycle (write()).
  0x201 RPDO1 controlword u16 + target velocity i32 (rpm), one per cycle after the SYNC.
  0x181 TPDO1 statusword u16 + velocity actual i32, 0x281 TPDO2 position actual i32 (counts),
              the drive's answers to each SYNC.
The telemetry has one record per cycle, so the RPDO1 sequence and the telemetry rows are matched
by order (an offset for the frames before the first record), and every position the loop saw
must be one the drive sent in TPDO2, in the order it sent them. Exit 0 when every check holds.
"""
import json
import math
import re
import sys

from vm_checks import check, check_clean_run, read_telemetry, verdict

NODE = 1
SYNC_ID = 0x080
RPDO1_ID = 0x200 + NODE
TPDO1_ID = 0x180 + NODE
TPDO2_ID = 0x280 + NODE
RPM_PER_RADPS = 60.0 / (2.0 * math.pi)  # velocity_unit: rpm
COUNTS_PER_M = 1.0e6  # position_counts_per_m
PERIOD_S = 0.001  # loop.period_s
AMPLITUDE_M = 0.005  # the reference sine
CHANNEL = "pump"

# CiA 402 statusword states under their masks (IEC 61800-7-201 table 30).
OPERATION_ENABLED = (0x6F, 0x27)
CW_SHUTDOWN, CW_SWITCH_ON, CW_ENABLE = 0x06, 0x07, 0x0F
CW_QUICK_STOP, CW_DISABLE_VOLTAGE = 0x02, 0x00

FRAME = re.compile(r"^\((\d+\.\d+)\)\s+\S+\s+([0-9A-Fa-f]+)#([0-9A-Fa-f]*)\s*$")

# candump -d reports its socket's receive-queue overflows between the frames.
DROPCOUNT = re.compile(r"^DROPCOUNT: .*\(total drops (\d+)\)")


def read_frames(path):
    """The frames of a candump -L log and the number its socket dropped."""
    frames, dropped = [], 0
    with open(path) as f:
        for line in f:
            m = FRAME.match(line)
            if m:
                frames.append((float(m.group(1)), int(m.group(2), 16), bytes.fromhex(m.group(3))))
            elif d := DROPCOUNT.match(line):
                dropped = int(d.group(1))
    return frames, dropped


def u16(b, at):
    return int.from_bytes(b[at:at + 2], "little")


def i32(b, at):
    return int.from_bytes(b[at:at + 4], "little", signed=True)


def runs(values):
    """Consecutive repeats collapsed: [6, 6, 7, 15, 15] -> [6, 7, 15]."""
    out = []
    for v in values:
        if not out or out[-1] != v:
            out.append(v)
    return out


def is_subsequence(wanted, seq):
    it = iter(seq)
    return all(any(v == w for v in it) for w in wanted)


def check_sync(syncs, rows):
    check(len(syncs) > 1, f"{len(syncs)} SYNC frames")
    if len(syncs) < 2:
        return
    # One SYNC per loop cycle, plus the ones quick_stop() and disable() send at shutdown.
    check(len(rows) <= len(syncs) <= len(rows) + 10,
          f"{len(syncs)} SYNCs for {len(rows)} loop cycles (one per cycle + shutdown's)")
    # Judged on the average only: single TCG wake-ups come milliseconds late and catch_up then
    # runs the missed cycles back to back (tests/vm/README.md). The cycle SYNCs are the first
    # len(rows); shutdown's come after the loop ended.
    cycle = syncs[:len(rows)]
    mean = (cycle[-1] - cycle[0]) / (len(cycle) - 1)
    check(abs(mean / PERIOD_S - 1) <= 0.10,
          f"SYNC mean period {mean * 1e6:.1f} us over {len(cycle)} cycles "
          f"({cycle[-1] - cycle[0]:.3f} s), 1000 us +/- 10 % expected")
    gaps = sorted(b - a for a, b in zip(cycle, cycle[1:]))
    print(f"  SYNC gaps: median {gaps[len(gaps) // 2] * 1e6:.0f} us, "
          f"99th percentile {gaps[int(0.99 * (len(gaps) - 1))] * 1e6:.0f} us, "
          f"max {gaps[-1] * 1e6:.0f} us (not judged)")


def check_state_walk(rpdos, tpdo1):
    words = [cw for _, cw, _ in rpdos]
    walk = runs(words)
    print(f"  controlword walk: {' -> '.join(f'0x{w:02X}' for w in walk[:8])}"
          f"{' ...' if len(walk) > 8 else ''}")
    check(is_subsequence([CW_SHUTDOWN, CW_SWITCH_ON, CW_ENABLE], walk),
          "RPDO1 controlwords walk shutdown 0x06 -> switch on 0x07 -> enable operation 0x0F")
    enabled = [t for t, sw in tpdo1 if sw & OPERATION_ENABLED[0] == OPERATION_ENABLED[1]]
    check(bool(enabled), f"the drive reports Operation Enabled in TPDO1 ({len(enabled)} frames)")
    first_enable = next((t for t, cw, _ in rpdos if cw == CW_ENABLE), None)
    if enabled and first_enable is not None:
        check(enabled[0] >= first_enable,
              "Operation Enabled only after rigd sent enable operation")
    last_enable = max((i for i, w in enumerate(words) if w == CW_ENABLE), default=None)
    if last_enable is not None:
        after = runs(words[last_enable + 1:])
        # The station's hydraulics going off at the end shuts the power stage down (0x06, the
        # speed already ramped to zero); rigd's safe() at exit quick-stops and disables voltage.
        stops = (CW_SHUTDOWN, CW_QUICK_STOP, CW_DISABLE_VOLTAGE)
        check(CW_QUICK_STOP in after and all(w in stops for w in after),
              "after the last enable operation a quick stop 0x02, and only shutdown 0x06 / "
              "quick stop 0x02 / disable voltage 0x00 "
              f"(then {' -> '.join(f'0x{w:02X}' for w in after) or 'nothing'})")
    if tpdo1:
        final = tpdo1[-1][1]
        print(f"  last statusword 0x{final:04X}")


def check_velocities(rpdos, rows):
    """RPDO1 i carries cycle (i - offset)'s drive command, in rpm while enable operation is on
    (the master sends 0 in every other state)."""
    commands = [float(r[f"{CHANNEL}.drive_speed_radps"]) for r in rows]
    if len(rpdos) < len(commands):
        check(False, f"{len(rpdos)} RPDO1 frames for {len(commands)} cycles")
        return

    def expected(cw, cmd):
        return round(cmd * RPM_PER_RADPS) if cw == CW_ENABLE else 0

    def mismatches(offset):
        return sum(
            1 for k, cmd in enumerate(commands)
            if abs(rpdos[k + offset][2] - expected(rpdos[k + offset][1], cmd)) > 1)

    offsets = range(0, min(len(rpdos) - len(commands), 50) + 1)
    best = min(offsets, key=mismatches)
    bad = mismatches(best)
    moving = sum(1 for k in range(len(commands)) if rpdos[k + best][1] == CW_ENABLE)
    check(bad == 0,
          f"RPDO1 target velocity = telemetry drive command in rpm (+/- 1) on every cycle: "
          f"{bad} of {len(commands)} differ (offset {best}, {moving} cycles enabled)")
    peak = max((abs(v) for _, _, v in rpdos), default=0)
    want = AMPLITUDE_M * 2 * math.pi * 0.5 / 1.0e-3 * RPM_PER_RADPS
    check(0.7 * want < peak < 1.5 * want,
          f"the loop commanded the sine's peak speed (peak {peak} rpm, about {want:.0f} expected)")


def check_positions(tpdo2, rows):
    """Every position the loop saw is a TPDO2 value, in the order the drive sent them (the loop
    may see one frame for several cycles when the drive process was not scheduled)."""
    sent = [counts / COUNTS_PER_M for _, counts in tpdo2]
    seen = [float(r[f"{CHANNEL}.position_m"]) for r in rows]
    seen = [x for x in seen if math.isfinite(x)]
    check(bool(sent) and bool(seen), f"{len(sent)} TPDO2 frames, {len(seen)} cycles with a position")
    j, unmatched = 0, 0
    tol = 0.5 / COUNTS_PER_M
    for x in seen:
        k = j
        while k < len(sent) and abs(sent[k] - x) > tol:
            k += 1
        if k == len(sent):
            unmatched += 1
        else:
            j = k
    check(unmatched == 0,
          f"telemetry position = a TPDO2 position actual, in send order: {unmatched} of "
          f"{len(seen)} cycles not found")
    peak = max((abs(x) for x in sent), default=0.0)
    check(0.8 * AMPLITUDE_M < peak < 1.2 * AMPLITUDE_M,
          f"the drive's position followed the sine (peak {peak * 1e3:.3f} mm of "
          f"{AMPLITUDE_M * 1e3} mm)")


def check_tracking(rows, run_dir):
    """The error while RUNNING (the start and stop events' cycles), after the soft start."""
    with open(f"{run_dir}/events.jsonl") as f:
        events = [json.loads(line) for line in f if line.strip()]
    start = next((e["cycle"] for e in events if e.get("command") == "start"), None)
    stop = next((e["cycle"] for e in events if e.get("command") == "stop"), None)
    check(start is not None and stop is not None, "the run started and stopped")
    if start is None or stop is None:
        return
    errors = [float(r[f"{CHANNEL}.error_m"]) for r in rows if start <= int(r["cycle"]) < stop]
    errors = [e for e in errors if math.isfinite(e)]
    rmse = math.sqrt(sum(e * e for e in errors) / len(errors)) if errors else math.inf
    check(rmse < 0.05 * AMPLITUDE_M,
          f"position tracks the sine: RMSE {rmse * 1e6:.1f} um < 5 % of {AMPLITUDE_M * 1e3} mm "
          f"over {len(errors)} RUNNING cycles")


# The loop's cycle must leave room in its period for the drive process and candump on the one
# emulated CPU: past this share of the period (the cycle's median compute time, which TCG on a
# busy or nested host can stretch 5x) the 1 kHz cadence cannot hold, and the run says nothing
# about rigd.
MAX_COMPUTE_SHARE = 0.7


def emulated_cpu_too_slow(run_dir):
    """The reason to skip when the guest's CPU cannot carry a 1 kHz loop, else None."""
    try:
        with open(f"{run_dir}/metrics.json") as f:
            compute_p50_us = json.load(f)["compute_us"]["p50"]
    except (OSError, KeyError, ValueError):
        return None
    if compute_p50_us <= MAX_COMPUTE_SHARE * PERIOD_S * 1e6:
        return None
    return (f"the emulated CPU is too slow for a 1 kHz loop on this host: rigd's cycle took "
            f"{compute_p50_us:.0f} us (median) of the {PERIOD_S * 1e6:.0f} us period under TCG "
            f"(at most {MAX_COMPUTE_SHARE:.0%}); a quiet host runs it in ~160 us")


def main(can_log, run_dir):
    frames, dropped = read_frames(can_log)
    check(bool(frames), f"{len(frames)} frames in {can_log}")
    # Every judgement below counts frames: a trace with holes would blame rigd for candump.
    check(dropped == 0, f"candump's socket dropped {dropped} frame(s)")
    rpdos = [(t, u16(d, 0), i32(d, 2)) for t, cob, d in frames if cob == RPDO1_ID and len(d) == 6]
    tpdo1 = [(t, u16(d, 0)) for t, cob, d in frames if cob == TPDO1_ID and len(d) == 6]
    tpdo2 = [(t, i32(d, 0)) for t, cob, d in frames if cob == TPDO2_ID and len(d) == 4]
    # rigd sends SYNCs only from its loop (and at shutdown), each followed by an RPDO1: a SYNC
    # before the first RPDO1 came from elsewhere (the guest script's diagnostic primer).
    first = next((i for i, (_, cob, _) in enumerate(frames) if cob == RPDO1_ID), len(frames))
    first = max((i for i in range(first) if frames[i][1] == SYNC_ID), default=first)
    syncs = [t for t, cob, _ in frames[first:] if cob == SYNC_ID]
    print(f"  {len(syncs)} SYNC, {len(rpdos)} RPDO1, {len(tpdo1)} TPDO1, {len(tpdo2)} TPDO2")

    check_clean_run(run_dir, "socketcan")
    rows = read_telemetry(run_dir)
    check_sync(syncs, rows)
    check_state_walk(rpdos, tpdo1)
    check_velocities(rpdos, rows)
    check_positions(tpdo2, rows)
    check_tracking(rows, run_dir)
    return verdict()


if __name__ == "__main__":
    if sys.argv[1] == "--speed-gate":
        why = emulated_cpu_too_slow(sys.argv[2])
        if why:
            print(f"SKIP: {why}")
            sys.exit(77)
        sys.exit(0)
    sys.exit(main(sys.argv[1], sys.argv[2]))
