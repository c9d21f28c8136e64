#!/usr/bin/python3
"""Figures of rigd runs, like the papers': rigd_plot.py run RUN_DIR [--out DIR]
                                          rigd_plot.py compare OUT_DIR

run (what `rigd plot RUN_DIR` executes): reads RUN_DIR/telemetry.csv (and RUN_DIR/metrics.json
when present, for the PE/RMSE in the titles) and writes into DIR (default RUN_DIR), per channel:
  <channel>-tracking.png   reference and response (top), tracking error (bottom)
  <channel>-command.png    the command: valve_V, or drive_speed_radps for a drive channel
  <channel>-internals.png  the controller's internals (observer estimates, adaptive parameters,
                           gain schedules...), one panel each; only when the controller logs any

compare (what `rigd compare --plots` executes, through plot_compare.py): reads
OUT_DIR/summary.json (a list of {variant, controller, pe, rmse, ..., telemetry}, telemetry being
the variant's telemetry.csv path relative to OUT_DIR) and writes
  OUT_DIR/tracking.png        the reference and every variant's measured value vs time
  OUT_DIR/error.png           every variant's tracking error vs time
  OUT_DIR/<variant-slug>.png  per variant: tracking (top) and error (bottom)

Telemetry CSV (src/telemetry/columns.hpp): '#' lines are the YAML header (header.hpp), then a
header row, then rows. A channel is the prefix of a column <channel>.reference_<unit> (unit N or
m); its measured value is <channel>.force_N or <channel>.position_m (the first column of that
name: a controller may log an internal under the same name after it); every <channel>.* column
after the fixed ones (FIXED_FIELDS) is a controller internal. A channel's actuator comes from the
header's channels list when python3-yaml is there, else from which command column moves.

Needs matplotlib only, from Debian's python3-matplotlib, which serves the system interpreter
/usr/bin/python3 (hence the shebang: a python3 earlier on PATH, e.g. pyenv's, will not see it).
Exit codes: 0 plots written, 2 bad arguments or input, 3 matplotlib missing.
"""

import csv
import json
import math
import os
import re
import sys

EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 3

MEASURED = {"N": ("force_N", "force"), "m": ("position_m", "position")}

# The per-channel columns every channel has, in the CSV's order after reference_ and error_.
FIXED_FIELDS = ("force_N", "position_m", "velocity_mps", "pressure_a_Pa", "pressure_b_Pa",
                "supply_Pa", "return_Pa", "far_end_position_m", "far_end_velocity_mps",
                "invalid_mask", "valve_V", "drive_speed_radps", "far_end_cmd_m")

# Name suffix -> unit, as the header's columns list gives them (header.cpp's table).
SUFFIX_UNITS = (("_m3ps", "m^3/s"), ("_mps2", "m/s^2"), ("_radps", "rad/s"), ("_mps", "m/s"),
                ("_Pa", "Pa"), ("_Ns", "N*s"), ("_us", "us"), ("_N", "N"), ("_m", "m"),
                ("_V", "V"), ("_s", "s"), ("_A", "A"), ("_rad", "rad"))


class InputError(Exception):
    pass


class Table:
    """A telemetry CSV: header YAML text, column names and float columns."""

    def __init__(self, path):
        self.path = path
        self.header_yaml = ""
        try:
            with open(path, newline="") as f:
                data_lines = []
                for line in f:
                    if line.startswith("#"):
                        self.header_yaml += line[2:] if line.startswith("# ") else line[1:]
                    elif line.strip():
                        data_lines.append(line)
        except OSError as e:
            raise InputError(f"cannot read {path}: {e.strerror}") from None
        rows = csv.reader(data_lines)
        header = next(rows, None)
        if header is None:
            raise InputError(f"{path}: no header row")
        self.names = [h.strip() for h in header]
        self.columns = [[] for _ in self.names]
        for line_no, row in enumerate(rows, start=2):
            if len(row) < len(self.names):
                raise InputError(f"{path}: data row {line_no}: {len(row)} of "
                                 f"{len(self.names)} values")
            try:
                for series, cell in zip(self.columns, row):
                    series.append(float(cell))
            except ValueError:
                raise InputError(f"{path}: data row {line_no}: bad value") from None

    def index(self, name):
        if name not in self.names:
            raise InputError(f"{self.path}: no column '{name}'")
        return self.names.index(name)  # the first one

    def column(self, name):
        return self.columns[self.index(name)]

    def channels(self):
        """[(channel, unit)] in column order."""
        out = []
        for h in self.names:
            if h.endswith(".reference_N") or h.endswith(".reference_m"):
                out.append(tuple(h.rsplit(".reference_", 1)))
        if not out:
            raise InputError(f"{self.path}: no column ending in .reference_N or .reference_m")
        return out

    def internals(self, channel):
        """Names (without the channel prefix) of the channel's controller internals."""
        prefix = channel + "."
        start = self.index(prefix + FIXED_FIELDS[-1]) + 1
        out = []
        for h in self.names[start:]:
            if not h.startswith(prefix):
                break
            out.append(h[len(prefix):])
        return out

    def header(self):
        """The header YAML as a dict, or {} (no header, or no python3-yaml)."""
        try:
            import yaml
        except ImportError:
            return {}
        try:
            doc = yaml.safe_load(self.header_yaml) or {}
        except yaml.YAMLError:
            return {}
        return doc.get("rigd", {}) if isinstance(doc, dict) else {}


def read_telemetry(path):
    """(t, reference, measured, error, unit, channel) of the first channel of a telemetry CSV."""
    table = Table(path)
    channel, unit = table.channels()[0]
    return (table.column("t_s"), table.column(f"{channel}.reference_{unit}"),
            table.column(f"{channel}.{MEASURED[unit][0]}"), table.column(f"{channel}.error_{unit}"),
            unit, channel)


def unit_of(field):
    for suffix, unit in SUFFIX_UNITS:
        if len(field) > len(suffix) and field.endswith(suffix):
            return unit
    return ""


def slug(name):
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-") or "variant"


def unique_slugs(names):
    seen, out = {}, []
    for name in names:
        base = slug(name)
        seen[base] = seen.get(base, 0) + 1
        out.append(base if seen[base] == 1 else f"{base}-{seen[base]}")
    return out


def import_pyplot(prog):
    """matplotlib.pyplot on the Agg backend, or None after saying which package to install."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"{prog}: matplotlib is not installed for {sys.executable}; on Debian/Ubuntu "
              "install the package python3-matplotlib (apt-get install python3-matplotlib) and run "
              "this script with /usr/bin/python3", file=sys.stderr)
        return None
    return plt


def finish(fig, ax_list, path):
    for a in ax_list:
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    fig.clf()


def tracking_figure(plt, t, ref, measured, error, unit, title, path, label="measured"):
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(10, 6))
    top.plot(t, ref, "k--", linewidth=1.2, label="reference")
    top.plot(t, measured, linewidth=0.9, label=label)
    top.set(ylabel=f"{MEASURED[unit][1]} [{unit}]", title=title)
    top.legend(loc="best", fontsize="small")
    bottom.plot(t, error, linewidth=0.9, color="tab:red")
    bottom.set(xlabel="t [s]", ylabel=f"error [{unit}]")
    finish(fig, (top, bottom), path)
    plt.close(fig)


# --- rigd compare --plots -------------------------------------------------------------------

def variant_label(entry):
    rmse = entry.get("rmse")
    return f"{entry['variant']} (RMSE {rmse:.4g})" if isinstance(rmse, (int, float)) else \
        entry["variant"]


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: not JSON: {e}") from None


def load_compare(out_dir):
    summary_path = os.path.join(out_dir, "summary.json")
    summary = load_json(summary_path)
    if not isinstance(summary, list) or not summary:
        raise InputError(f"{summary_path}: expected a non-empty list of variants")
    variants = []
    for i, entry in enumerate(summary):
        if not isinstance(entry, dict) or "variant" not in entry or "telemetry" not in entry:
            raise InputError(f"{summary_path}: entry {i} needs 'variant' and 'telemetry'")
        variants.append((entry, read_telemetry(os.path.join(out_dir, entry["telemetry"]))))
    return variants


def plot_compare(out_dir, variants, plt):
    unit = variants[0][1][4]
    quantity = MEASURED[unit][1]
    slugs = unique_slugs(entry["variant"] for entry, _ in variants)

    fig, ax = plt.subplots(figsize=(10, 4.5))
    t, ref = variants[0][1][0], variants[0][1][1]
    ax.plot(t, ref, "k--", linewidth=1.2, label="reference")
    for entry, (t, _, measured, _, _, _) in variants:
        ax.plot(t, measured, linewidth=0.9, label=variant_label(entry))
    ax.set(xlabel="t [s]", ylabel=f"{quantity} [{unit}]", title="tracking")
    ax.legend(loc="best", fontsize="small")
    finish(fig, (ax,), os.path.join(out_dir, "tracking.png"))
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(10, 4.5))
    for entry, (t, _, _, error, _, _) in variants:
        ax.plot(t, error, linewidth=0.9, label=variant_label(entry))
    ax.set(xlabel="t [s]", ylabel=f"error [{unit}]", title="tracking error")
    ax.legend(loc="best", fontsize="small")
    finish(fig, (ax,), os.path.join(out_dir, "error.png"))
    plt.close(fig)

    for (entry, (t, ref, measured, error, unit_v, channel)), name in zip(variants, slugs):
        tracking_figure(plt, t, ref, measured, error, unit_v, variant_label(entry),
                        os.path.join(out_dir, f"{name}.png"), label=f"measured ({channel})")
    return ["tracking.png", "error.png"] + [f"{s}.png" for s in slugs]


def compare_main(prog, args):
    if len(args) != 1 or args[0] in ("-h", "--help"):
        print(f"usage: {prog} OUT_DIR  (reads OUT_DIR/summary.json)", file=sys.stderr)
        return EXIT_BAD_INPUT
    plt = import_pyplot(prog)
    if plt is None:
        return EXIT_NO_MATPLOTLIB
    out_dir = args[0]
    try:
        variants = load_compare(out_dir)
    except InputError as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for name in plot_compare(out_dir, variants, plt):
        print(os.path.join(out_dir, name))
    return 0


# --- rigd plot RUN_DIR ----------------------------------------------------------------------

def channel_metrics(run_dir):
    """{channel: metrics dict} from metrics.json, {} when there is none."""
    path = os.path.join(run_dir, "metrics.json")
    if not os.path.exists(path):
        return {}
    doc = load_json(path)
    return {c.get("name"): c for c in doc.get("channels", []) if isinstance(c, dict)}


def metrics_text(m, unit):
    parts = [f"{key.upper()} {m[key]:.4g} {unit}" for key in ("pe", "rmse")
             if isinstance(m.get(key), (int, float)) and math.isfinite(m[key])]
    return ", ".join(parts)


def actuator_of(table, header, channel):
    for c in header.get("channels", []) or []:
        if isinstance(c, dict) and c.get("name") == channel and c.get("actuator") in ("valve",
                                                                                   "drive"):
            return c["actuator"]
    drive = table.column(f"{channel}.drive_speed_radps")
    return "drive" if any(v != 0.0 for v in drive) else "valve"


def plot_run(run_dir, out_dir, plt):
    table = Table(os.path.join(run_dir, "telemetry.csv"))
    metrics = channel_metrics(run_dir)
    header = table.header()
    t = table.column("t_s")
    written = []
    for channel, unit in table.channels():
        p = f"{channel}."
        m = metrics.get(channel, {})
        controller = m.get("controller") or next(
            (c.get("controller") for c in header.get("channels", []) or []
             if isinstance(c, dict) and c.get("name") == channel), "")
        title = f"{channel}: {controller}" if controller else channel
        if metrics_text(m, unit):
            title += f" ({metrics_text(m, unit)})"
        name = slug(channel)

        path = os.path.join(out_dir, f"{name}-tracking.png")
        tracking_figure(plt, t, table.column(f"{p}reference_{unit}"),
                        table.column(p + MEASURED[unit][0]), table.column(f"{p}error_{unit}"), unit,
                        title, path, label=MEASURED[unit][1])
        written.append(path)

        field, axis = (("drive_speed_radps", "drive speed [rad/s]")
                       if actuator_of(table, header, channel) == "drive" else
                       ("valve_V", "valve command [V]"))
        fig, ax = plt.subplots(figsize=(10, 3.5))
        ax.plot(t, table.column(p + field), linewidth=0.9, color="tab:green")
        ax.set(xlabel="t [s]", ylabel=axis, title=f"{channel}: command")
        path = os.path.join(out_dir, f"{name}-command.png")
        finish(fig, (ax,), path)
        plt.close(fig)
        written.append(path)

        internals = table.internals(channel)
        if internals:
            fig, axes = plt.subplots(len(internals), 1, sharex=True, squeeze=False,
                                     figsize=(10, 1.2 + 1.6 * len(internals)))
            axes = [a[0] for a in axes]
            for a, internal in zip(axes, internals):
                a.plot(t, table.column(p + internal), linewidth=0.9)
                unit_text = unit_of(internal)
                a.set_ylabel(f"{internal} [{unit_text}]" if unit_text else internal,
                             fontsize="small")
            axes[0].set_title(f"{title}: controller internals")
            axes[-1].set_xlabel("t [s]")
            path = os.path.join(out_dir, f"{name}-internals.png")
            finish(fig, axes, path)
            plt.close(fig)
            written.append(path)
    return written


def run_main(prog, args):
    usage = f"usage: {prog} run RUN_DIR [--out DIR]  (reads RUN_DIR/telemetry.csv)"
    run_dir, out_dir = None, None
    i = 0
    while i < len(args):
        if args[i] in ("-h", "--help"):
            print(usage, file=sys.stderr)
            return EXIT_BAD_INPUT
        if args[i] == "--out":
            if i + 1 >= len(args):
                print(f"{prog}: --out needs a folder\n{usage}", file=sys.stderr)
                return EXIT_BAD_INPUT
            out_dir = args[i + 1]
            i += 2
            continue
        if run_dir is not None or args[i].startswith("-"):
            print(f"{prog}: unexpected argument '{args[i]}'\n{usage}", file=sys.stderr)
            return EXIT_BAD_INPUT
        run_dir = args[i]
        i += 1
    if run_dir is None:
        print(usage, file=sys.stderr)
        return EXIT_BAD_INPUT
    if not os.path.isdir(run_dir):
        print(f"{prog}: no run folder {run_dir}", file=sys.stderr)
        return EXIT_BAD_INPUT
    plt = import_pyplot(prog)
    if plt is None:
        return EXIT_NO_MATPLOTLIB
    out_dir = out_dir or run_dir
    try:
        os.makedirs(out_dir, exist_ok=True)
        written = plot_run(run_dir, out_dir, plt)
    except InputError as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as e:
        print(f"{prog}: cannot write into {out_dir}: {e.strerror}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for path in written:
        print(path)
    return 0


def main(argv):
    prog = os.path.basename(argv[0])
    if len(argv) >= 2 and argv[1] == "run":
        return run_main(prog, argv[2:])
    if len(argv) >= 2 and argv[1] == "compare":
        return compare_main(prog, argv[2:])
    print(f"usage: {prog} run RUN_DIR [--out DIR] | {prog} compare OUT_DIR", file=sys.stderr)
    return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main(sys.argv))
