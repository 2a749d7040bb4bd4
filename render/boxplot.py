#!/usr/bin/env python3
"""Box plots of a batch's standoff and phase errors per guidance law, from its runs.jsonl.

usage: boxplot.py RUNS_JSONL OUT_PNG
One box per law (NMPC, LVFG) for mean_standoff_error_m and mean_phase_error_deg over the runs
that succeeded. Needs matplotlib (Agg backend, headless). A torn last line is ignored.
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LAWS = [("nmpc", "NMPC", "tab:blue"), ("lvfg", "LVFG", "tab:orange")]
PANELS = [("mean_standoff_error_m", "mean standoff error [m]"),
          ("mean_phase_error_deg", "mean phase error [deg]")]


def read_runs(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    runs = {}
    for line in text.split("\n")[:-1]:  # the part after the last newline is a torn append
        if not line.strip():
            continue
        record = json.loads(line)
        if record.get("status") == "ok":
            runs.setdefault(record["run"], record)
    return [runs[k] for k in sorted(runs)]


def values(runs, law, metric):
    out = []
    for r in runs:
        v = r.get("guidance", {}).get(law, {}).get(metric)
        if isinstance(v, (int, float)) and math.isfinite(v):
            out.append(v)
    return out


def main():
    if len(sys.argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    runs = read_runs(sys.argv[1])
    fig, axes = plt.subplots(1, len(PANELS), figsize=(9, 4))
    for ax, (metric, label) in zip(axes, PANELS):
        data, names, colours = [], [], []
        for law, name, colour in LAWS:
            v = values(runs, law, metric)
            if v:
                data.append(v)
                names.append("%s (n=%d)" % (name, len(v)))
                colours.append(colour)
        if data:
            box = ax.boxplot(data, patch_artist=True, showmeans=True)
            ax.set_xticks(range(1, len(names) + 1), names)
            for patch, colour in zip(box["boxes"], colours):
                patch.set_facecolor(colour)
                patch.set_alpha(0.4)
        else:
            ax.text(0.5, 0.5, "no successful runs", ha="center", va="center",
                    transform=ax.transAxes)
        ax.set_ylabel(label)
        ax.grid(True, axis="y", alpha=0.3)
    fig.suptitle("standoff batch: %d successful runs" % len(runs))
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
