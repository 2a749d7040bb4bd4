#!/usr/bin/env python3
"""Estimate vs truth through a turn at a junction, road tracker against Singer (docs/RESULTS.md).

usage: turn-figure.py ROAD_RUN SINGER_RUN NET OUT_PNG

ROAD_RUN and SINGER_RUN are two `standoff run` folders of the same drive (same --seed and network,
tracking.model = road and singer). NET is the network (.net.xml or .net.xml.gz) for the lanes
drawn behind. Picks the sharpest turn of the car after the warm-up (the largest heading change
within 8 s at more than 3 m/s) and draws, around it, the true path and each tracker's fused
estimate (UAV 1, the first guidance law), and the position error of each over time.
Needs matplotlib (Agg backend, headless).
"""
import csv
import gzip
import math
import sys
import xml.etree.ElementTree as ElementTree

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TURN_WINDOW_S = 8.0  # a turn is a heading change within this long
MIN_SPEED_MPS = 3.0  # slower than this the heading is noise
HALF_SPAN_S = 20.0  # the figure shows this long either side of the turn
WARMUP_S = 60.0
MAP_HALF_WIDTH_M = 120.0


def track(run_dir):
    """(t, truth x, y, heading, speed, estimate x, y) of the first law's first UAV."""
    rows = []
    with open(f"{run_dir}/timeseries.csv", newline="") as f:
        reader = csv.DictReader(f)
        law = uav = None
        for r in reader:
            law = law or r["guidance"]
            uav = uav if uav is not None else r["uav"]
            if r["guidance"] != law or r["uav"] != uav or r.get("lost") == "1":
                continue
            vx, vy = float(r["target_vx"]), float(r["target_vy"])
            rows.append((float(r["t"]), float(r["target_x"]), float(r["target_y"]),
                         math.atan2(vy, vx), math.hypot(vx, vy), float(r["est_x"]), float(r["est_y"])))
    return rows


def sharpest_turn(rows):
    """Index of the middle of the largest heading change within TURN_WINDOW_S, or None."""
    best, best_turn = None, math.radians(45)
    j = 0
    for i, (t, _, _, heading, speed, _, _) in enumerate(rows):
        if t < WARMUP_S + HALF_SPAN_S or speed < MIN_SPEED_MPS:
            continue
        while rows[j][0] < t - TURN_WINDOW_S:
            j += 1
        if rows[j][4] < MIN_SPEED_MPS:
            continue
        turn = abs(math.remainder(heading - rows[j][3], 2 * math.pi))
        if turn > best_turn and rows[-1][0] - t > HALF_SPAN_S:
            best, best_turn = (i + j) // 2, turn
    return best


def lanes_near(net_path, x0, y0, half_width):
    opener = gzip.open if net_path.endswith(".gz") else open
    with opener(net_path, "rb") as f:
        root = ElementTree.parse(f).getroot()
    shapes = []
    for lane in root.iter("lane"):
        points = [tuple(float(c) for c in p.split(",")[:2]) for p in lane.get("shape", "").split()]
        if any(abs(x - x0) < half_width and abs(y - y0) < half_width for x, y in points):
            shapes.append(points)
    return shapes


def main(argv):
    if len(argv) != 5:
        sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
        return 2
    road, singer = track(argv[1]), track(argv[2])
    if not road or len(road) != len(singer) or any(a[1:3] != b[1:3] for a, b in zip(road, singer)):
        sys.stderr.write(f"turn-figure.py: {argv[1]} and {argv[2]} are not the same drive\n")
        return 2
    centre = sharpest_turn(road)
    if centre is None:
        sys.stderr.write(f"turn-figure.py: {argv[1]}: the car makes no turn of more than 45 degrees\n")
        return 2
    t0 = road[centre][0]
    span = [i for i, r in enumerate(road) if abs(r[0] - t0) <= HALF_SPAN_S]
    x0, y0 = road[centre][1], road[centre][2]
    # Zoomed on the junction: the error panel carries the whole window.
    extent = min(MAP_HALF_WIDTH_M, max(max(abs(road[i][1] - x0), abs(road[i][2] - y0)) for i in span) + 20)

    fig, (ax_map, ax_err) = plt.subplots(1, 2, figsize=(13, 5.8), gridspec_kw={"width_ratios": [1, 1.2]})
    for shape in lanes_near(argv[3], x0, y0, extent * 1.5):
        ax_map.plot([p[0] for p in shape], [p[1] for p in shape], color="0.82", lw=2.5, zorder=0)
    ax_map.plot([road[i][1] for i in span], [road[i][2] for i in span], "k-", lw=2, label="true")
    for rows, colour, name in ((singer, "tab:orange", "singer"), (road, "tab:blue", "road")):
        ax_map.plot([rows[i][5] for i in span], [rows[i][6] for i in span], ".-", color=colour, ms=3,
                    lw=0.8, label=f"fused estimate ({name})")
    ax_map.plot([x0], [y0], "ko", mfc="none", ms=10)
    ax_map.set(xlim=(x0 - extent, x0 + extent), ylim=(y0 - extent, y0 + extent), xlabel="x [m]",
               ylabel="y [m]", title=f"Through a turn at t = {t0:.0f} s")
    ax_map.set_aspect("equal")
    ax_map.legend(loc="best", fontsize=8)

    for rows, colour, name in ((singer, "tab:orange", "singer"), (road, "tab:blue", "road")):
        errors = [math.hypot(rows[i][5] - rows[i][1], rows[i][6] - rows[i][2]) for i in span]
        rms = math.sqrt(sum(e * e for e in errors) / len(errors))
        ax_err.plot([rows[i][0] - t0 for i in span], errors, color=colour,
                    label=f"{name} (RMS {rms:.1f} m over the window)")
    ax_err.axvline(0, color="k", lw=0.6, ls=":")
    ax_err.set(xlabel="time from the turn [s]", ylabel="position error [m]",
               title="Fused position error through the turn")
    ax_err.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[4], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
