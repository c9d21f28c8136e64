"""What the VM tests' checkers share (check_comedi_loop.py, check_can_trace.py): the verdict
list and the judgement of a clean real-clock `rigd run` from its metrics.json and telemetry.csv.
"""
import csv
import json

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def check_clean_run(run_dir, backend):
    """The run used `backend` on the real clock, latched no fault, ended SAFE and dropped no
    record. Returns its metrics.json."""
    with open(f"{run_dir}/metrics.json") as f:
        metrics = json.load(f)
    info = metrics["info"]
    check(info["backend"] == backend and info["clock"] == "real",
          f"{backend} backend on the real clock (backend {info['backend']}, clock {info['clock']})")
    check(metrics["faults"] == [], f"no fault latched (faults {metrics['faults']})")
    check(info["final_state"] == "SAFE", f"final state SAFE ({info['final_state']})")
    check(metrics["dropped_records"] == 0, f"no telemetry dropped ({metrics['dropped_records']})")
    return metrics


def read_telemetry(run_dir):
    """The telemetry records as dicts keyed by column (the '#' header lines skipped)."""
    with open(f"{run_dir}/telemetry.csv") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def verdict():
    """Prints the failure count; the process exit status."""
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0
