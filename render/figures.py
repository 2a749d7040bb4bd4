#!/usr/bin/env python3
"""Paper-style figures (Kim, Oh, Tsourdos, Figs. 4-10) from a run's timeseries.csv.

usage: figures.py RUN_DIR OUT_DIR
Writes: target_velocity, trajectories, relative_trajectories, standoff_distance,
phase_difference, controls, each as .png and as vector .pdf (for papers). With RUN_DIR's
scenario.yaml the time plots shade the warm-up (before the metrics start) and carry the
reference lines: the standoff r_d, the phase spacing 360/n, and the actuator limits.
Needs matplotlib (Agg backend, headless).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = ["tab:blue", "tab:purple", "tab:orange", "tab:green", "tab:brown", "tab:pink"]
LAW_STYLE = {"nmpc": "-", "lvfg": "--"}
UAV_KEYS = ("x", "y", "psi", "v", "omega", "u_v", "u_omega", "standoff_error_m", "phase_deg")


def read_rows(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = []
        for r in reader:
            row = {"guidance": r["guidance"], "uav": int(r["uav"])}
            for k, v in r.items():
                if k in ("guidance", "uav"):
                    continue
                try:
                    row[k] = float(v) if v != "" else math.nan
                except ValueError:
                    row[k] = math.nan
            if r.get("lost") == "1":
                # A lost UAV stays where it was lost; its curves end there instead of drifting.
                for k in UAV_KEYS:
                    row[k] = math.nan
            rows.append(row)
    return rows


def read_scenario(run_dir):
    """The numbers of RUN_DIR/scenario.yaml as {"section.key": value}; {} without the file.

    The file is standoff's own (one `section:` line, then `  key: value  # comment` lines), so
    this reads it without a YAML library.
    """
    values, section = {}, ""
    try:
        with open(os.path.join(run_dir, "scenario.yaml")) as f:
            for line in f:
                text = line.split("#", 1)[0].rstrip()
                if not text.strip():
                    continue
                if not text.startswith(" ") and text.endswith(":"):
                    section = text[:-1]
                    continue
                key, _, value = text.strip().partition(":")
                try:
                    values[f"{section}.{key}" if text.startswith(" ") else key] = float(value)
                except ValueError:
                    pass
    except OSError:
        pass
    return values


def shade_warmup(ax, scenario):
    warmup = scenario.get("control.warmup_s")
    if warmup:
        ax.axvspan(0, warmup, color="0.9", zorder=0, label="warm-up (no metrics)")


def series(rows, law, uav, key):
    return [r[key] for r in rows if r["guidance"] == law and r["uav"] == uav]


def laws_of(rows):
    laws = []
    for r in rows:
        if r["guidance"] not in laws:
            laws.append(r["guidance"])
    return laws


def uavs_of(rows, law):
    return sorted({r["uav"] for r in rows if r["guidance"] == law})


def save(fig, out_dir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name + ".png"), dpi=120)
    fig.savefig(os.path.join(out_dir, name + ".pdf"))  # vector, for papers
    plt.close(fig)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: figures.py RUN_DIR OUT_DIR\n")
        return 2
    run_dir, out_dir = argv[1], argv[2]
    rows = read_rows(os.path.join(run_dir, "timeseries.csv"))
    if not rows:
        sys.stderr.write(f"{run_dir}/timeseries.csv: no rows\n")
        return 2
    os.makedirs(out_dir, exist_ok=True)
    scenario = read_scenario(run_dir)
    laws = laws_of(rows)
    first = laws[0]
    u0 = uavs_of(rows, first)[0]
    t = series(rows, first, u0, "t")

    # Fig. 4: target trajectory and estimated vs true velocity.
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    ax[0].plot(series(rows, first, u0, "target_x"), series(rows, first, u0, "target_y"), "k-", label="true")
    ax[0].plot(series(rows, first, u0, "est_x"), series(rows, first, u0, "est_y"), "r--", lw=0.8, label="estimated")
    ax[0].set(title="Target trajectory", xlabel="x [m]", ylabel="y [m]")
    ax[0].axis("equal")
    ax[0].legend()
    for i, (comp, name) in enumerate((("vx", "x"), ("vy", "y"))):
        ax[i + 1].plot(t, series(rows, first, u0, "target_" + comp), "k-", label="true")
        ax[i + 1].plot(t, series(rows, first, u0, "est_" + comp), "r--", lw=0.8, label="estimated")
        shade_warmup(ax[i + 1], scenario)
        ax[i + 1].set(title=f"Target velocity ({name})", xlabel="time [s]", ylabel=f"v_{name} [m/s]")
        ax[i + 1].legend()
    save(fig, out_dir, "target_velocity")

    # Figs. 5-6: absolute trajectories of UAVs and target, per law.
    fig, axes = plt.subplots(1, len(laws), figsize=(7 * len(laws), 6), squeeze=False)
    for ax, law in zip(axes[0], laws):
        for u in uavs_of(rows, law):
            ax.plot(series(rows, law, u, "x"), series(rows, law, u, "y"), color=COLOURS[u % 6], lw=0.9, label=f"UAV{u + 1}")
        ax.plot(series(rows, law, u0, "target_x"), series(rows, law, u0, "target_y"), "k-", lw=1.5, label="target")
        ax.set(title=f"Trajectories ({law.upper()})", xlabel="x [m]", ylabel="y [m]")
        ax.axis("equal")
        ax.legend()
    save(fig, out_dir, "trajectories")

    # Target-relative trajectories with the desired standoff circle.
    fig, axes = plt.subplots(1, len(laws), figsize=(6 * len(laws), 6), squeeze=False)
    for ax, law in zip(axes[0], laws):
        rd = None
        for u in uavs_of(rows, law):
            dx = [a - b for a, b in zip(series(rows, law, u, "x"), series(rows, law, u, "target_x"))]
            dy = [a - b for a, b in zip(series(rows, law, u, "y"), series(rows, law, u, "target_y"))]
            ax.plot(dx, dy, color=COLOURS[u % 6], lw=0.8, label=f"UAV{u + 1}")
            # r_d from the last sample: distance minus signed error is ambiguous, so use the median.
            dist = sorted(d for d in (math.hypot(a, b) for a, b in zip(dx, dy)) if not math.isnan(d))
            if rd is None and dist:
                rd = dist[len(dist) // 2]
        label = "~ standoff"
        if scenario.get("standoff.rd"):
            rd, label = scenario["standoff.rd"], "r_d"
        if rd:
            th = [2 * math.pi * i / 360 for i in range(361)]
            ax.plot([rd * math.cos(a) for a in th], [rd * math.sin(a) for a in th], "g:", lw=1, label=label)
        ax.plot([0], [0], "k*", ms=10, label="target")
        ax.set(title=f"Target-relative trajectories ({law.upper()})", xlabel="x - x_t [m]", ylabel="y - y_t [m]")
        ax.axis("equal")
        ax.legend()
    save(fig, out_dir, "relative_trajectories")

    # Fig. 7-8: standoff distance vs time.
    fig, ax = plt.subplots(figsize=(10, 4.5))
    for law in laws:
        for u in uavs_of(rows, law):
            d = [math.hypot(x - a, y - b) for x, y, a, b in zip(series(rows, law, u, "x"), series(rows, law, u, "y"),
                                                                series(rows, law, u, "target_x"), series(rows, law, u, "target_y"))]
            ax.plot(series(rows, law, u, "t"), d, LAW_STYLE.get(law, "-"), color=COLOURS[u % 6], lw=0.9,
                    label=f"{law.upper()} UAV{u + 1}")
    if scenario.get("standoff.rd"):
        ax.axhline(scenario["standoff.rd"], color="k", ls=":", lw=1, label="r_d")
    shade_warmup(ax, scenario)
    ax.set(title="Standoff distance", xlabel="time [s]", ylabel="distance to target [m]")
    ax.legend()
    ax.grid(alpha=0.3)
    save(fig, out_dir, "standoff_distance")

    # Fig. 9: phase difference vs time.
    fig, ax = plt.subplots(figsize=(10, 4.5))
    for law in laws:
        u = uavs_of(rows, law)[0]
        ax.plot(series(rows, law, u, "t"), series(rows, law, u, "phase_deg"), LAW_STYLE.get(law, "-"), label=law.upper())
    n = scenario.get("uav.count") or len(uavs_of(rows, first))
    if n:
        ax.axhline(360.0 / n, color="k", ls=":", lw=1, label=f"desired {360.0 / n:.0f} deg")
    shade_warmup(ax, scenario)
    ax.set(title="Phase difference", xlabel="time [s]", ylabel="phase [deg]")
    ax.legend()
    ax.grid(alpha=0.3)
    save(fig, out_dir, "phase_difference")

    # Fig. 10: control inputs per law.
    fig, axes = plt.subplots(2, len(laws), figsize=(7 * len(laws), 6.5), squeeze=False)
    for col, law in enumerate(laws):
        for u in uavs_of(rows, law):
            tt = series(rows, law, u, "t")
            axes[0][col].plot(tt, series(rows, law, u, "u_v"), color=COLOURS[u % 6], lw=0.8, label=f"UAV{u + 1}")
            axes[1][col].plot(tt, series(rows, law, u, "u_omega"), color=COLOURS[u % 6], lw=0.8, label=f"UAV{u + 1}")
        v0, vmax, wmax = (scenario.get(k) for k in ("uav.v0", "uav.vmax", "uav.wmax"))
        if v0 is not None and vmax is not None:
            for level in (v0 - vmax, v0 + vmax):
                axes[0][col].axhline(level, color="r", ls=":", lw=1)
            axes[0][col].plot([], [], "r:", lw=1, label="limits")
        if wmax is not None:
            for level in (-wmax, wmax):
                axes[1][col].axhline(level, color="r", ls=":", lw=1)
            axes[1][col].plot([], [], "r:", lw=1, label="limits")
        for a in (axes[0][col], axes[1][col]):
            shade_warmup(a, scenario)
        axes[0][col].set(title=f"u_v ({law.upper()})", xlabel="time [s]", ylabel="u_v [m/s]")
        axes[1][col].set(title=f"u_omega ({law.upper()})", xlabel="time [s]", ylabel="u_omega [rad/s]")
        for a in (axes[0][col], axes[1][col]):
            a.legend()
            a.grid(alpha=0.3)
    save(fig, out_dir, "controls")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
