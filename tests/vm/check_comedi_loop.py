#!/usr/bin/env python3
"""Judges a `rigd run` of tests/vm/comedi_rig.yaml in the VM (vm.rigd_comedi_loop).

usage: check_comedi_loop.py RUN_DIR

comedi_test returns on AI 0 the counts last written to AO 0 (tests/vm/README.md), and rigd reads
before it writes, so every cycle's load cell must be the previous cycle's valve command times the
force scaling G = 1000 N/V, to within a count of the 16-bit converter. That ties the whole
telemetry record to the real driver, cycle by cycle. Exit 0 when every check holds; 1 otherwise.
"""
import json
import math
import sys

from vm_checks import check, check_clean_run, read_telemetry, verdict

GAIN_N_PER_V = 1000.0  # hal.daq.channels[0].inputs.force.scaling.gain
COUNT_V = 20.0 / 65535  # one count of the +/-10 V range
PERIOD_S = 0.001
RUN_S = 3.0  # run.duration_s
AMPLITUDE_N = 2000.0

def main(run_dir):
    metrics = check_clean_run(run_dir, "daq")

    with open(f"{run_dir}/events.jsonl") as f:
        events = [json.loads(line) for line in f if line.strip()]
    kinds = {e["kind"] for e in events}
    check(not any("fault" in k or "trip" in k for k in kinds), f"no fault events (kinds {sorted(kinds)})")
    start = next((e for e in events if e.get("command") == "start"), None)
    stop = next((e for e in events if e.get("command") == "stop"), None)
    check(start is not None and stop is not None, "the run started and stopped")
    if start and stop:
        running = stop["cycle"] - start["cycle"]
        want = RUN_S / PERIOD_S
        check(abs(running - want) <= 0.05 * want,
              f"{running} cycles while RUNNING, {want:.0f} +/- 5 % expected")
        elapsed = stop["t_s"] - start["t_s"]
        check(abs(elapsed - RUN_S) <= 0.05 * RUN_S, f"RUNNING lasted {elapsed:.3f} s of {RUN_S} s")

    rows = read_telemetry(run_dir)
    check(len(rows) == metrics["cycles"], f"{len(rows)} telemetry records, one per cycle")
    # t_s is a cycle's deadline, latency_us how late it woke: their sum is when it really ran.
    # The policy is catch_up (TCG wakes 1-12 ms late), so the count of cycles over the wall time
    # they took is the loop's true average rate.
    if len(rows) > 1:
        woke = [float(r["t_s"]) + 1e-6 * float(r["latency_us"]) for r in (rows[0], rows[-1])]
        rate = (len(rows) - 1) / (woke[1] - woke[0])
        check(abs(rate * PERIOD_S - 1) <= 0.05,
              f"{len(rows)} cycles in {woke[1] - woke[0]:.3f} s of wall time: "
              f"{rate:.1f} Hz, 1 kHz +/- 5 % expected")
    worst = 0.0
    for prev, row in zip(rows, rows[1:]):
        expect = GAIN_N_PER_V * float(prev["force.valve_V"])
        worst = max(worst, abs(float(row["force.force_N"]) - expect))
    check(worst <= GAIN_N_PER_V * COUNT_V,
          f"load cell = 1000 N/V x previous valve command on every cycle (worst {worst:.3f} N)")

    running_rows = [r for r in rows if 0.2 <= float(r["t_s"]) <= RUN_S]
    errors = [float(r["force.error_N"]) for r in running_rows]
    rmse = math.sqrt(sum(e * e for e in errors) / len(errors)) if errors else math.inf
    check(rmse < 0.05 * AMPLITUDE_N, f"force tracks the sine: RMSE {rmse:.1f} N < 5 % of {AMPLITUDE_N} N")
    peak = max((abs(float(r["force.valve_V"])) for r in running_rows), default=0.0)
    check(1.5 < peak < 2.5, f"the loop drove the valve to about 2 V (peak {peak:.3f} V)")
    return verdict()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
