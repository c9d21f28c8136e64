#!/usr/bin/python3
"""Plots of a `rigd compare` run: plot_compare.py OUT_DIR

Reads OUT_DIR/summary.json (a list of {variant, controller, pe, rmse, mean_abs, std_abs, cycles,
dropped_records, telemetry}, telemetry being the variant's telemetry.csv path relative to OUT_DIR)
and writes
  OUT_DIR/tracking.png        the reference and every variant's measured value vs time
  OUT_DIR/error.png           every variant's tracking error vs time
  OUT_DIR/<variant-slug>.png  per variant: tracking (top) and error (bottom)

From each telemetry CSV ('#' lines are comments, then a header row) it takes the first channel's
columns: the first column ending in .reference_N or .reference_m names the channel prefix and the
unit; then <prefix>.error_<unit> and the measured value of that unit, <prefix>.force_N or
<prefix>.position_m (the first column of that name: controllers may log internals under the same
name after it).

Needs matplotlib only, from Debian's python3-matplotlib, which serves the system interpreter
/usr/bin/python3 (hence the shebang: a python3 earlier on PATH, e.g. pyenv's, will not see it).
Exit codes: 0 plots written,
2 bad arguments or input, 3 matplotlib missing.
"""

import csv
import json
import os
import re
import sys

EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 3

MEASURED = {"N": ("force_N", "force"), "m": ("position_m", "position")}


class InputError(Exception):
    pass


def read_telemetry(path):
    """(t, reference, measured, error, unit, channel) of the first channel of a telemetry CSV."""
    try:
        with open(path, newline="") as f:
            rows = csv.reader(line for line in f if line.strip() and not line.startswith("#"))
            header = next(rows, None)
            if header is None:
                raise InputError(f"{path}: no header row")
            header = [h.strip() for h in header]
            ref_col = next((i for i, h in enumerate(header)
                            if h.endswith(".reference_N") or h.endswith(".reference_m")), None)
            if ref_col is None:
                raise InputError(f"{path}: no column ending in .reference_N or .reference_m")
            channel, unit_name = header[ref_col].rsplit(".reference_", 1)
            measured_name = MEASURED[unit_name][0]

            def column(name):
                if name not in header:
                    raise InputError(f"{path}: no column '{name}'")
                return header.index(name)  # the first one

            cols = [column("t_s"), ref_col, column(f"{channel}.{measured_name}"),
                    column(f"{channel}.error_{unit_name}")]
            data = [[], [], [], []]
            for line_no, row in enumerate(rows, start=2):
                try:
                    values = [float(row[c]) for c in cols]
                except (ValueError, IndexError):
                    raise InputError(f"{path}: data row {line_no}: bad or missing value") from None
                for series, v in zip(data, values):
                    series.append(v)
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from None
    return (*data, unit_name, channel)


def slug(name):
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-") or "variant"


def unique_slugs(names):
    seen, out = {}, []
    for name in names:
        base = slug(name)
        seen[base] = seen.get(base, 0) + 1
        out.append(base if seen[base] == 1 else f"{base}-{seen[base]}")
    return out


def label(entry):
    rmse = entry.get("rmse")
    return f"{entry['variant']} (RMSE {rmse:.4g})" if isinstance(rmse, (int, float)) else \
        entry["variant"]


def load(out_dir):
    summary_path = os.path.join(out_dir, "summary.json")
    try:
        with open(summary_path) as f:
            summary = json.load(f)
    except OSError as e:
        raise InputError(f"cannot read {summary_path}: {e.strerror}")
    except json.JSONDecodeError as e:
        raise InputError(f"{summary_path}: not JSON: {e}")
    if not isinstance(summary, list) or not summary:
        raise InputError(f"{summary_path}: expected a non-empty list of variants")
    variants = []
    for i, entry in enumerate(summary):
        if not isinstance(entry, dict) or "variant" not in entry or "telemetry" not in entry:
            raise InputError(f"{summary_path}: entry {i} needs 'variant' and 'telemetry'")
        variants.append((entry, read_telemetry(os.path.join(out_dir, entry["telemetry"]))))
    return variants


def plot(out_dir, variants, plt):
    unit = variants[0][1][4]
    quantity = MEASURED[unit][1]
    slugs = unique_slugs(entry["variant"] for entry, _ in variants)

    fig, ax = plt.subplots(figsize=(10, 4.5))
    t, ref = variants[0][1][0], variants[0][1][1]
    ax.plot(t, ref, "k--", linewidth=1.2, label="reference")
    for entry, (t, _, measured, _, _, _) in variants:
        ax.plot(t, measured, linewidth=0.9, label=label(entry))
    ax.set(xlabel="t [s]", ylabel=f"{quantity} [{unit}]", title="tracking")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "tracking.png"), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(10, 4.5))
    for entry, (t, _, _, error, _, _) in variants:
        ax.plot(t, error, linewidth=0.9, label=label(entry))
    ax.set(xlabel="t [s]", ylabel=f"error [{unit}]", title="tracking error")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "error.png"), dpi=120)
    plt.close(fig)

    for (entry, (t, ref, measured, error, unit_v, channel)), name in zip(variants, slugs):
        fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(10, 6))
        top.plot(t, ref, "k--", linewidth=1.2, label="reference")
        top.plot(t, measured, linewidth=0.9, label=f"measured ({channel})")
        top.set(ylabel=f"{MEASURED[unit_v][1]} [{unit_v}]", title=label(entry))
        top.legend(loc="best", fontsize="small")
        bottom.plot(t, error, linewidth=0.9, color="tab:red")
        bottom.set(xlabel="t [s]", ylabel=f"error [{unit_v}]")
        for a in (top, bottom):
            a.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, f"{name}.png"), dpi=120)
        plt.close(fig)
    return ["tracking.png", "error.png"] + [f"{s}.png" for s in slugs]


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print("usage: plot_compare.py OUT_DIR  (reads OUT_DIR/summary.json)", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"plot_compare.py: matplotlib is not installed for {sys.executable}; on Debian/Ubuntu "
              "install the package python3-matplotlib (apt-get install python3-matplotlib) and run "
              "this script with /usr/bin/python3", file=sys.stderr)
        return EXIT_NO_MATPLOTLIB
    out_dir = argv[1]
    try:
        variants = load(out_dir)
    except InputError as e:
        print(f"plot_compare.py: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for name in plot(out_dir, variants, plt):
        print(os.path.join(out_dir, name))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
