#!/usr/bin/env python3
"""Writes docs/RESULTS.md from the batches of scripts/reproduce-paper.

usage: write-results.py --batches DIR --runs N --duration S --out docs/RESULTS.md
DIR holds one `standoff batch` output per study (default, paper, paper-lm, horizon, terminal,
delay, loss, team, fault, tracking-<network>-<model>), the showcase run and commands.txt
(name TAB command). Standard library only.
"""
import argparse
import json
import math
import os
import statistics

# The paper's Table 2 (LVFG, NMPCST) and the metric each row corresponds to.
PAPER_TABLE2 = [
    ("mean_standoff_error_m", "mean standoff distance error (m)", 25.73, 7.87),
    ("mean_phase_error_deg", "mean phase keeping error (deg)", 7.61, 7.28),
    ("uv_consumption", "u_v control consumption (m/s)", 18.79e2, 17.33e2),
    ("uw_consumption", "u_omega control consumption (rad/s)", 28.61, 29.30),
]
EXTRA_METRICS = [
    ("limit_violation_frac", "steps whose command broke the limits"),
    ("min_separation_m", "closest UAV-UAV distance (m)"),
    ("max_standoff_error_m", "largest standoff error (m)"),
    ("p99_standoff_error_m", "99th percentile of the standoff error (m)"),
    ("target_rmse_m", "fused target position RMSE (m)"),
    ("prediction_rmse_m.2", "fused track's 2 s prediction RMSE (m)"),
    ("prediction_rmse_m.4", "fused track's 4 s prediction RMSE (m)"),
    ("prediction_rmse_m.8", "fused track's 8 s prediction RMSE (m)"),
    ("target_nees", "fused track's mean position NEES (2 = consistent)"),
    ("solve_us_mean", "guidance time per UAV per step (us)"),
]


def load(path):
    with open(path) as f:
        return json.load(f)


def runs(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def fmt(x):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    a = abs(x)
    if a >= 1000:
        return f"{x:.0f}"
    if a >= 100:
        return f"{x:.1f}"
    if a >= 1:
        return f"{x:.2f}"
    return f"{x:.3g}"


def cell(stats):
    """'mean [low, high]' of one law's entry in report.json."""
    if not stats or stats.get("n", 0) == 0 or stats.get("mean") is None:
        return "-"
    if stats.get("ci95_low") is None:
        return fmt(stats["mean"])
    return f"{fmt(stats['mean'])} [{fmt(stats['ci95_low'])}, {fmt(stats['ci95_high'])}]"


def metric(report, key, law):
    return report["metrics"].get(key, {}).get(law)


def mean_of(report, key, law):
    m = metric(report, key, law)
    return m["mean"] if m and m.get("n") else None


def scenario_value(path, key):
    """A number from a run's effective scenario.yaml (flat `  key: value  # comment` lines)."""
    try:
        with open(path) as f:
            for line in f:
                name, _, rest = line.strip().partition(":")
                if name == key:
                    return float(rest.split("#")[0])
    except OSError:
        pass
    return None


def commands(batches):
    out = {}
    path = os.path.join(batches, "commands.txt")
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                name, _, cmd = line.rstrip("\n").partition("\t")
                out[name] = cmd
    return out


def sweep_table(sweep, keys, laws):
    head = [sweep["key"]] + [f"{k} {law.upper()}" for k in keys for law in laws]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for v in sweep["values"]:
        row = [str(v["value"])]
        for k in keys:
            for law in laws:
                row.append(cell(metric(v["report"], k, law)))
        lines.append("| " + " | ".join(row) + " |")
    return lines


TRACKING_NETWORKS = [
    ("bundled", "the bundled urban network"),
    ("rand", "`netgenerate --rand`: organic streets"),
    ("spider", "`netgenerate --spider`: radial arms and rings"),
    ("irregular", "jittered town: one-way streets, 3-lane arterial, roundabout"),
    ("queue", "1-2 lane grid with dense background traffic (the car crawls)"),
]
TRACKING_COLUMNS = [
    ("target_rmse_m", "nmpc", "fused RMSE (m)"),
    ("prediction_rmse_m.2", "nmpc", "2 s prediction (m)"),
    ("prediction_rmse_m.4", "nmpc", "4 s prediction (m)"),
    ("prediction_rmse_m.8", "nmpc", "8 s prediction (m)"),
    ("target_nees", "nmpc", "NEES (2 = consistent)"),
    ("mean_standoff_error_m", "nmpc", "NMPC standoff (m)"),
    ("mean_standoff_error_m", "lvfg", "LVFG standoff (m)"),
    ("mean_phase_error_deg", "nmpc", "NMPC phase (deg)"),
    ("mean_phase_error_deg", "lvfg", "LVFG phase (deg)"),
    ("max_standoff_error_m", "nmpc", "NMPC worst route's max (m)"),
    ("p99_standoff_error_m", "nmpc", "NMPC worst route's p99 (m)"),
]
# Columns that show the worst route rather than the mean over routes.
WORST_COLUMNS = ("max_standoff_error_m", "p99_standoff_error_m")


def tracking_batch(b, net, model):
    """The report of one road-vs-singer batch; the bundled road batch is the default one."""
    name = "default" if (net, model) == ("bundled", "road") else f"tracking-{net}-{model}"
    path = os.path.join(b, name, "report.json")
    return (name, load(path)) if os.path.exists(path) else (name, None)


def worst(b, name, key, law):
    """The largest per-run value of key over a batch's finished runs (None without any)."""
    path = os.path.join(b, name, "runs.jsonl")
    if not os.path.exists(path):
        return None
    vals = [r["guidance"][law].get(key) for r in runs(path) if r["status"] == "ok"]
    vals = [v for v in vals if v is not None]
    return max(vals) if vals else None


def lights_known(b, net):
    """How many traffic lights the road tracker knew on a network (tracking_signals), or None."""
    name, _ = tracking_batch(b, net, "road")
    path = os.path.join(b, name, "runs.jsonl")
    if not os.path.exists(path):
        return None
    known = [r.get("tracking_signals") for r in runs(path) if r["status"] == "ok"]
    known = [k for k in known if k is not None]
    return max(known) if known else None


def tracking_table(b):
    head = ["network", "tracker"] + [c[2] for c in TRACKING_COLUMNS]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    changes = []
    for net, _ in TRACKING_NETWORKS:
        reports = {}
        for model in ("singer", "road"):
            name, report = tracking_batch(b, net, model)
            if report is None:
                continue
            reports[model] = report
            row = [net, model]
            for key, law, _ in TRACKING_COLUMNS:
                if key in WORST_COLUMNS:
                    row.append(fmt(worst(b, name, key, law)))
                else:
                    row.append(cell(metric(report, key, law)))
            lines.append("| " + " | ".join(row) + " |")
        if len(reports) == 2:
            row = [net, "road vs singer"]
            change = {}
            for key, law, _ in TRACKING_COLUMNS:
                s_, r_ = mean_of(reports["singer"], key, law), mean_of(reports["road"], key, law)
                if key == "target_nees" or key in WORST_COLUMNS or not s_ or r_ is None:
                    row.append("")
                    continue
                change[(key, law)] = 100 * (r_ - s_) / s_
                row.append(f"{change[(key, law)]:+.0f} %")
            changes.append((net, change, reports))
            lines.append("| " + " | ".join(row) + " |")
    return lines, changes


WIND_KEYS = ["mean_standoff_error_m", "mean_phase_error_deg", "limit_violation_frac"]


def wind_section(b, cmd):
    """The chase in wind: lines for RESULTS.md, or [] when the wind batches were not run."""
    speed_path = os.path.join(b, "wind-speed", "report.json")
    if not os.path.exists(speed_path):
        return []
    L = []
    w = L.append
    w("## Wind")
    w("")
    w("The aircraft fly through the air (`u_v` commands airspeed; the ground velocity is the "
      "airspeed along the heading plus the wind). `wind.speed_mps` is a steady wind from "
      "`wind.from_deg` (0, the north, by default); `wind.turbulence` adds Dryden gusts "
      "(MIL-F-8785C low altitude, at `uav.altitude_m` = 150 m: sigma 0.96 / 1.92 / 2.87 m/s, "
      "L 287 m). Every UAV knows the wind from its own ground and air velocities: the mean (a 10 s "
      "average) and the wind now; the NMPC predicts its drift with the mean plus the gust of "
      "now decaying as Dryden's gusts decorrelate, LVFG flies its field in the air mass's frame "
      "(Summers, Akella and Mears) with its heading solved for the airspeed its phase loop "
      "commands (`lvfg.heading_for_speed`). `limit_violation_frac` is how often a law asked for more than the limits; the "
      "aircraft fly saturated commands (hard limits), so every flown command is inside them.")
    w("")
    L.extend(sweep_table(load(speed_path), WIND_KEYS, ["nmpc", "lvfg"]))
    w("")
    turbulence_path = os.path.join(b, "wind-turbulence", "report.json")
    if os.path.exists(turbulence_path):
        w("In 8 m/s of wind, each turbulence level:")
        w("")
        L.extend(sweep_table(load(turbulence_path), WIND_KEYS, ["nmpc", "lvfg"]))
        w("")
    # Each network in 8 m/s with moderate turbulence against its calm batch (the same routes).
    head = ["network", "air"] + [f"{k} {law.upper()}" for k in WIND_KEYS[:2] for law in ("nmpc", "lvfg")]
    rows = []
    for net, _ in TRACKING_NETWORKS:
        calm_name, calm = tracking_batch(b, net, "road")
        windy_path = os.path.join(b, f"wind-{net}", "report.json")
        if calm is None or not os.path.exists(windy_path):
            continue
        windy = load(windy_path)
        for label, report in (("calm", calm), ("8 m/s, moderate", windy)):
            row = [net, label]
            for k in WIND_KEYS[:2]:
                for law in ("nmpc", "lvfg"):
                    row.append(cell(metric(report, k, law)))
            rows.append("| " + " | ".join(row) + " |")
        ratio = [net, "ratio"]
        for k in WIND_KEYS[:2]:
            for law in ("nmpc", "lvfg"):
                c_, w_ = mean_of(calm, k, law), mean_of(windy, k, law)
                ratio.append(f"{w_ / c_:.2f}x" if c_ and w_ is not None else "")
        rows.append("| " + " | ".join(ratio) + " |")
    if rows:
        w("On every network, 8 m/s from the north with moderate turbulence against still air "
          "(the same routes; calm is the network's road-tracker batch above):")
        w("")
        w("| " + " | ".join(head) + " |")
        w("|" + "---|" * len(head))
        L.extend(rows)
        w("")
    relief = []
    for net in ("bundled", "spider"):
        fixed_path = os.path.join(b, f"wind-{net}-no-relief", "report.json")
        relieved_path = os.path.join(b, f"wind-{net}", "report.json")
        if not (os.path.exists(fixed_path) and os.path.exists(relieved_path)):
            continue
        fixed, relieved = load(fixed_path), load(relieved_path)
        relief.append(
            f"{net}: standoff {fmt(mean_of(fixed, 'mean_standoff_error_m', 'nmpc'))} -> "
            f"{fmt(mean_of(relieved, 'mean_standoff_error_m', 'nmpc'))} m, phase "
            f"{fmt(mean_of(fixed, 'mean_phase_error_deg', 'nmpc'))} -> "
            f"{fmt(mean_of(relieved, 'mean_phase_error_deg', 'nmpc'))} deg")
    if relief:
        w("`wind.phase_relief` (the default) lets the NMPC's phase weight give way when the wind "
          "eats more than half the airspeed margin; against fixed weights "
          "(`wind.phase_relief=false`) in 8 m/s with moderate turbulence: " + "; ".join(relief) +
          ".")
        w("")
    envelope = []
    for net in ("bundled", "spider"):
        calm_path = os.path.join(b, f"envelope-{net}-calm", "report.json")
        wind_path = os.path.join(b, f"envelope-{net}-wind", "report.json")
        if not (os.path.exists(calm_path) and os.path.exists(wind_path)):
            continue
        calm, windy = load(calm_path), load(wind_path)
        for law in ("nmpc", "lvfg"):
            c_ = mean_of(calm, "mean_standoff_error_m", law)
            w_ = mean_of(windy, "mean_standoff_error_m", law)
            if c_ and w_ is not None:
                envelope.append(f"{net} {law.upper()} {fmt(c_)} -> {fmt(w_)} m ({w_ / c_:.2f}x)")
    if envelope:
        w("With a +-15 m/s airspeed envelope (`uav.vmax=15`) instead of +-10, the same 8 m/s with "
          "moderate turbulence against still air, mean standoff error: " + "; ".join(envelope) +
          ". For the NMPC most of the loss at +-10 m/s is the margin: to hold the circle around a "
          "car driving at v_t the aircraft needs airspeeds within about v0 +- |v_t - w|, and the "
          "wind with the car's speed on long fast roads exceeds 10 m/s. LVFG's airspeed is vd "
          "plus its phase loop's correction: the wider envelope only widens that loop's range.")
        w("")
    naive_path = os.path.join(b, "wind-uncompensated", "report.json")
    if os.path.exists(naive_path):
        naive = load(naive_path)
        w("Without compensation (`wind.compensation=false`: both laws plan as in still air), 8 m/s "
          "with moderate turbulence on the bundled network: mean standoff error NMPC "
          f"{cell(metric(naive, 'mean_standoff_error_m', 'nmpc'))} m, LVFG "
          f"{cell(metric(naive, 'mean_standoff_error_m', 'lvfg'))} m; phase error NMPC "
          f"{cell(metric(naive, 'mean_phase_error_deg', 'nmpc'))} deg, LVFG "
          f"{cell(metric(naive, 'mean_phase_error_deg', 'lvfg'))} deg.")
        w("")
    for name, c in cmd.items():
        if name.startswith(("wind-", "envelope-")):
            w(f"- `{c}`")
    w("")
    return L


DETECTION_COLUMNS = [
    ("measured_frac", "nmpc", "looks that measured"),
    ("target_rmse_m", "nmpc", "fused RMSE (m)"),
    ("target_nees", "nmpc", "NEES (2 = consistent)"),
    ("prediction_rmse_m.8", "nmpc", "8 s prediction (m)"),
    ("mean_standoff_error_m", "nmpc", "NMPC standoff (m)"),
    ("mean_standoff_error_m", "lvfg", "LVFG standoff (m)"),
]


def network_pair_section(b, cmd, title, intro, columns, variant, kind, labels,
                         ratio_metric=None):
    """Per network, its road-tracker batch against the batch `variant`-NET: one row each, in
    the column `kind` labelled by `labels` (baseline, variant), and with ratio_metric a row of
    the NMPC's variant / baseline mean; under a heading and intro, the variant batches'
    commands after. [] when none was run."""
    head = ["network", kind] + [c[2] for c in columns]
    rows = []
    for net, _ in TRACKING_NETWORKS:
        _, base = tracking_batch(b, net, "road")
        path = os.path.join(b, f"{variant}-{net}", "report.json")
        if base is None or not os.path.exists(path):
            continue
        other = load(path)
        for label, report in zip(labels, (base, other)):
            row = [net, label] + [cell(metric(report, k, law)) for k, law, _ in columns]
            rows.append("| " + " | ".join(row) + " |")
        if ratio_metric:
            f_, l_ = mean_of(base, ratio_metric, "nmpc"), mean_of(other, ratio_metric, "nmpc")
            ratio = [net, "ratio", "", f"{l_ / f_:.2f}x" if f_ and l_ is not None else ""]
            rows.append("| " + " | ".join(ratio + [""] * (len(head) - len(ratio))) + " |")
    if not rows:
        return []
    L = [f"## {title}", "", intro, "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    L.extend(rows)
    L.append("")
    for name, c in cmd.items():
        if name.startswith(f"{variant}-"):
            L.append(f"- `{c}`")
    L.append("")
    return L


def detection_section(b, cmd):
    """Missed detections: lines for RESULTS.md, or [] when those batches were not run."""
    return network_pair_section(
        b, cmd, "Missed detections",
        "`radar.detection_probability` = 0.6: each look returns the car with probability 0.6; "
        "the trackers coast on their prediction through the misses and fusion uses the tracks "
        "as they are. `measured_frac` is the share of the looks that returned the car; the "
        "tracking columns are the NMPC's UAVs' fused track.",
        DETECTION_COLUMNS, "detect", "detections", ("every look", "60 %"), "target_rmse_m")


OCCLUSION_COLUMNS = [
    ("blocked_frac", "nmpc", "looks blocked"),
    ("measured_frac", "nmpc", "looks that measured"),
    ("target_rmse_m", "nmpc", "fused RMSE (m)"),
    ("target_nees", "nmpc", "NEES (2 = consistent)"),
    ("mean_standoff_error_m", "nmpc", "NMPC standoff (m)"),
    ("mean_standoff_error_m", "lvfg", "LVFG standoff (m)"),
]


def occlusion_section(b, cmd):
    """Buildings that hide the car: lines for RESULTS.md, or [] without those batches."""
    return network_pair_section(
        b, cmd, "Buildings that hide the car",
        "`radar.occlusion=true` at the default `uav.altitude_m` = 150 m: a look is blocked when "
        "the line from the UAV to the car passes through a building below its roof. These "
        "networks come without buildings, so each gets blocks generated between its roads (a "
        "25 m square on a 45 m grid wherever it keeps 8 m from every lane, 8-30 m high); a "
        "blocked look is a missed detection. The tracking columns are the NMPC's UAVs' fused "
        "track; the NEES is the mean over routes, which one route's lapse can dominate (the "
        "per-route values are in each batch's runs.jsonl).",
        OCCLUSION_COLUMNS, "occlusion", "sky", ("open", "buildings"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--batches", required=True)
    ap.add_argument("--runs", type=int, required=True)
    ap.add_argument("--duration", type=float, required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    b = a.batches
    cmd = commands(b)
    default = load(os.path.join(b, "default", "report.json"))
    paper = load(os.path.join(b, "paper", "report.json"))
    paper_lm = load(os.path.join(b, "paper-lm", "report.json"))
    horizon = load(os.path.join(b, "horizon", "report.json"))
    terminal = load(os.path.join(b, "terminal", "report.json"))
    delay = load(os.path.join(b, "delay", "report.json"))
    loss = load(os.path.join(b, "loss", "report.json"))
    team = load(os.path.join(b, "team", "report.json"))
    fault_runs = [r for r in runs(os.path.join(b, "fault", "runs.jsonl")) if r["status"] == "ok"]
    default_runs = [r for r in runs(os.path.join(b, "default", "runs.jsonl")) if r["status"] == "ok"]
    # A metric that did not exist in a run is null (None): it counts in no mean.
    lm_errors = [r["guidance"]["nmpc"]["mean_standoff_error_m"]
                 for r in runs(os.path.join(b, "paper-lm", "runs.jsonl"))
                 if r["status"] == "ok" and r["guidance"]["nmpc"]["mean_standoff_error_m"] is not None]

    # Facts of the default batch that the report does not aggregate.
    fused, single, per_route = [], [], []
    for r in default_runs:
        for law in ("nmpc", "lvfg"):
            g = r["guidance"][law]
            if g["target_rmse_m"] is None or None in g["target_rmse_single_m"][:2]:
                continue
            fused.append(g["target_rmse_m"])
            single.extend(g["target_rmse_single_m"])
            per_route.append((g["target_rmse_m"], *g["target_rmse_single_m"][:2]))
    speeds = [r["target"]["duration_s"] / r["timing_s"]["total"] for r in default_runs]
    traffic_share = [r["timing_s"]["traffic"] / r["timing_s"]["total"] for r in default_runs]
    stops = [r["target"]["stops"] for r in default_runs]
    route = [r["target"]["route_length_m"] for r in default_runs]
    rc = scenario_value(os.path.join(b, "default", "runs", "run-0", "scenario.yaml"), "rc")
    warmup = default_runs[0]["warmup_s"] if default_runs else 60
    wins = default["metrics"]["mean_standoff_error_m"]["wins"]

    L = []
    w = L.append
    w("# Reproducing Kim, Oh, Tsourdos: NMPC vs LVFG coordinated standoff tracking")
    w("")
    w("Written by `scripts/reproduce-paper` "
      f"({a.runs} random routes per batch, {a.duration:.0f} s chases, the first {warmup:.0f} s "
      "of each excluded from the metrics as the convergence warm-up). Every table names the "
      "command that produced it; `standoff batch` resumes, so re-running a command re-reads "
      "its results. Intervals are 95 % Student-t confidence intervals of the mean over routes.")
    w("")
    w("![the chase: NMPC | LVFG on the same SUMO drive](figures/still.png)")
    w("")
    w("## Table 2, side by side")
    w("")
    w("| metric | paper LVFG | paper NMPCST | default LVFG | default NMPC | `paper` LVFG | "
      "`paper` NMPC (paper solver) | `paper` NMPC (LM solver) |")
    w("|---|---|---|---|---|---|---|---|")
    for key, label, p_lvfg, p_nmpc in PAPER_TABLE2:
        w(f"| {label} | {fmt(p_lvfg)} | {fmt(p_nmpc)} | {cell(metric(default, key, 'lvfg'))} | "
          f"{cell(metric(default, key, 'nmpc'))} | {cell(metric(paper, key, 'lvfg'))} | "
          f"{cell(metric(paper, key, 'nmpc'))} | {cell(metric(paper_lm, key, 'nmpc'))} |")
    for key, label in EXTRA_METRICS:
        w(f"| {label} | - | - | {cell(metric(default, key, 'lvfg'))} | "
          f"{cell(metric(default, key, 'nmpc'))} | {cell(metric(paper, key, 'lvfg'))} | "
          f"{cell(metric(paper, key, 'nmpc'))} | {cell(metric(paper_lm, key, 'nmpc'))} |")
    w("")
    w("Columns: **default** = `config/default.yaml` (Table 1 with hard actuator limits: the "
      "aircraft cannot fly outside |u_v - v0| <= vmax, |u_omega| <= omega_max; box-constrained "
      "Levenberg-Marquardt NMPC solved by a Riccati recursion, N = 16, exact discretisation of the "
      "actuator lags; the road-map-assisted tracker); **`paper`** "
      "= `config/paper.yaml` (Table 1 as printed: N = 4, Euler prediction, soft penalties only, "
      "limits not enforced by the aircraft, the Singer EKF). `limit_violation_frac` is the fraction of control "
      "steps whose command (before any saturation) lay outside the limits.")
    w("")
    for name in ("default", "paper", "paper-lm"):
        if name in cmd:
            w(f"- {name}: `{cmd[name]}`")
    w("")
    w("### Reading the table")
    w("")
    d_n = mean_of(default, "mean_standoff_error_m", "nmpc")
    d_l = mean_of(default, "mean_standoff_error_m", "lvfg")
    d_pn = mean_of(default, "mean_phase_error_deg", "nmpc")
    d_pl = mean_of(default, "mean_phase_error_deg", "lvfg")
    w(f"- **Under hard limits the NMPC beats LVFG**: mean standoff error {fmt(d_n)} m vs "
      f"{fmt(d_l)} m (NMPC better on {wins['nmpc']} of {wins['nmpc'] + wins['lvfg'] + wins['tie']} "
      f"routes), phase error {fmt(d_pn)} vs {fmt(d_pl)} deg, with no command outside the limits "
      f"(LVFG's own law asks for more than the aircraft can fly on "
      f"{fmt(100 * (mean_of(default, 'limit_violation_frac', 'lvfg') or 0))} % of the steps). "
      "The paper reports 7.87 m vs 25.73 m and 7.28 vs 7.61 deg.")
    p_n = mean_of(paper, "mean_standoff_error_m", "nmpc")
    p_l = mean_of(paper, "mean_standoff_error_m", "lvfg")
    w(f"- **Table 1 as printed does not reproduce the paper's NMPC result**: with N = 4 and the "
      f"paper's gradient iterations the NMPC's mean standoff error is {fmt(p_n)} m against "
      f"LVFG's {fmt(p_l)} m. Two measured causes: (1) the paper's raw gradient step does not "
      "reach the optimum of its own objective in the iterations available (median relative "
      "optimality gap ~0.5 on random problems vs < 1e-9 for Levenberg-Marquardt: "
      "`ctest -R ReachesTheOptimum -V` prints both), and (2) a 2 s horizon is too short for "
      "a 40 m/s aircraft whose turn rate is limited to 0.2 rad/s (the horizon study below). With "
      "the LM solver on the same soft-penalty objective the NMPC tracks closely on most routes "
      f"(median {fmt(statistics.median(lm_errors)) if lm_errors else '-'} m, worst "
      f"{fmt(max(lm_errors)) if lm_errors else '-'} m; mean {fmt(mean_of(paper_lm, 'mean_standoff_error_m', 'nmpc'))} m), "
      f"but only by commanding what no aircraft of Table 1 can fly on "
      f"{fmt(100 * (mean_of(paper_lm, 'limit_violation_frac', 'nmpc') or 0))} % of the steps - the soft "
      "penalties (mu = 1e3) are too weak to hold the limits, and a route where the commands run "
      "away has nothing to stop them. That is why the default scenario puts the limits inside "
      "the solver and the aircraft.")
    w("- **Consumption** is an integral over the run, so it scales with the chase length; the "
      "paper does not state its duration. Its u_omega consumption of 28.6 rad at the orbit rate "
      "v0/rd = 0.08 rad/s corresponds to roughly 360 s of tracking, which is why the quick "
      "reproduction measures 360 s after the warm-up. Compare the two laws within a column, not "
      "across the paper's.")
    w("- **LVFG here is better than the paper's** (its 25.73 m). We have no way to re-fly the "
      "paper's LVFG, so these are candidate reasons, not measured ones: our LVFG follows the "
      "corrected equations (the signed phase gap in the speed law, the wrapped heading error, "
      "eq. 64's positive root; in the default scenario also eq. 64 solved for the airspeed the "
      "phase loop commands, `lvfg.heading_for_speed`, where the `paper` column solves it for vd "
      "as printed), and the paper flew one S-Paramics drive in Devizes sampled at "
      "2 Hz where we fly SUMO random routes with stops at lights and queues "
      f"(on average {fmt(statistics.mean(stops) if stops else 0)} stops and "
      f"{fmt(statistics.mean(route) / 1000 if route else 0)} km per route).")
    w("- **Initial placement**: the paper does not state it. Here each UAV starts at a random "
      "phase (at least 60 deg from the other), 1.4 to 2.2 rd from the target, with a random "
      "heading (scenario keys `placement.*`); the warm-up keeps that transient out of the metrics.")
    w("- **The NMPC restarts from the nominal orbit** (eq. 57) every step besides the shifted "
      "warm start and keeps the lower optimum (`nmpc.orbit_restart`, on in the default "
      "scenario, off in `paper`): warm-started alone, the box-constrained solve sometimes stays "
      "in a local minimum - a loop at the turn-rate bound hundreds of metres off the circle - for "
      "minutes, which showed up as 2-3 bad routes in 10 as soon as the link had a delay.")
    w("")
    w("## Estimation and safety (default batch)")
    w("")
    if fused:
        better = sum(1 for f, s1, s2 in per_route if f < min(s1, s2))
        w(f"- Fused target RMSE {fmt(statistics.mean(fused))} m vs each UAV's own EKF "
          f"{fmt(statistics.mean(single))} m (mean over UAVs, laws and routes); the fused track "
          f"beats both UAVs' own tracks in {better} of {len(per_route)} route-law pairs.")
    w(f"- The fused track predicted ahead by its own motion model (the road prediction) misses the car by "
      f"{cell(metric(default, 'prediction_rmse_m.2', 'nmpc'))} m at 2 s, "
      f"{cell(metric(default, 'prediction_rmse_m.4', 'nmpc'))} m at 4 s and "
      f"{cell(metric(default, 'prediction_rmse_m.8', 'nmpc'))} m at 8 s (RMS, NMPC's UAVs); "
      f"its mean position NEES is {cell(metric(default, 'target_nees', 'nmpc'))} (NMPC), "
      f"{cell(metric(default, 'target_nees', 'lvfg'))} (LVFG) against 2 for a consistent track.")
    w(f"- Closest approach between the UAVs: {cell(metric(default, 'min_separation_m', 'nmpc'))} m "
      f"(NMPC), {cell(metric(default, 'min_separation_m', 'lvfg'))} m (LVFG); the collision "
      f"radius rc is {fmt(rc)} m.")
    w("")
    w("## Computation time")
    w("")
    w(f"- The paper: about 0.1 s per NMPC solve (Xeon E5440, 2.83 GHz). Here, measured inside the "
      f"co-simulation: {cell(metric(paper, 'solve_us_mean', 'nmpc'))} us per solve at N = 4 "
      f"(paper solver), {cell(metric(paper_lm, 'solve_us_mean', 'nmpc'))} us (LM), and "
      f"{cell(metric(default, 'solve_us_mean', 'nmpc'))} us for the default N = 16 with "
      "limits and the orbit restart (two solves). These are wall-clock times on a shared "
      "2-core machine running two chases at once; the isolated benchmarks "
      "(`build/bench/guidance/guidance_nmpc_bench`, README) are the clean figures.")
    if speeds:
        w(f"- The whole co-simulation (SUMO, both laws, two UAVs each, no video) runs at "
          f"{fmt(statistics.mean(speeds))} simulated seconds per wall second on this 2-core "
          f"machine; SUMO itself takes {fmt(100 * statistics.mean(traffic_share))} % of the "
          "wall time.")
    w("")
    w("## Horizon length (the paper's proposed future work)")
    w("")
    w("NMPC only, default scenario (hard limits, Riccati LM).")
    w("")
    L.extend(sweep_table(horizon, ["mean_standoff_error_m", "mean_phase_error_deg", "solve_us_mean"], ["nmpc"]))
    w("")
    if "horizon" in cmd:
        w(f"`{cmd['horizon']}`")
    w("")
    by_n = {int(v["value"]): mean_of(v["report"], "mean_standoff_error_m", "nmpc") for v in horizon["values"]}
    w("Short horizons fail under hard limits: a 40 m/s aircraft limited to 0.2 rad/s needs "
      "about 16 s for a half turn, so within a 1-2 s horizon the optimiser sees no benefit in "
      "starting a turn early, and the UAVs overshoot the circle. Long horizons fail too, for a "
      "different reason: the plan flies against the tracker's prediction of the car, which is "
      f"tens of metres off after 8 s (the tracking table below) and worse beyond; with N = 32 "
      f"(16 s) the mean error is {fmt(by_n.get(32))} m and with N = 64 (32 s) {fmt(by_n.get(64))} m, "
      f"against {fmt(by_n.get(16))} m at the default N = 16 (8 s). The Riccati solver makes long "
      "horizons cheap (the solve time column); it is the car's unknown future that makes them "
      "useless. A cost-to-go beyond the horizon is the better way to see a whole loop (next "
      "section).")
    w("")
    w("## A cost-to-go beyond the horizon")
    w("")
    w("`nmpc.terminal_cost`: `none` is the paper's terminal standoff and phase terms only; "
      "`orbit_tangent` adds pt (1 - cos) of the last predicted heading against the orbit's "
      "counter-clockwise tangent, so a plan that ends pointing away from the orbit (the start of "
      "a loop at the turn-rate bound) pays for the loop it cannot see. NMPC only; both rows "
      "use the default weights (pr = pt = 1e6; `none` with Table 1's pr = 2e5 was the default "
      "before, docs/contract.md).")
    w("")
    L.extend(sweep_table(terminal, ["mean_standoff_error_m", "p99_standoff_error_m", "max_standoff_error_m", "mean_phase_error_deg"], ["nmpc"]))
    w("")
    if "terminal" in cmd:
        w(f"`{cmd['terminal']}`")
    w("")
    w("## Road-map-assisted tracking vs the Singer EKF")
    w("")
    w("`tracking.model`: `singer` is the paper's EKF on the Singer model with track-to-track "
      "fusion; `road` (the default) a variable-structure IMM on the network's lanes: per-lane "
      "hypotheses (cruise, manoeuvre, stopped) through junctions and lane changes, an off-road "
      "Singer mode, fusion of the mixtures' moments, and a prediction along the lanes through "
      "junctions (a mixture over the successor lanes; `tracking.prediction`, below). Which way "
      "a car leaves a junction is weighed, before the returns show it, by the network's fastest "
      "routes between every pair of roads through each junction link, by the road the car came "
      "from, blended with a heading-change prior (`tracking.route_turns`, "
      "`tracking.route_history`; docs/contract.md measures each). Both laws "
      "take their prediction of the car from the same tracker. Tracking columns are the NMPC's UAVs' fused track (LVFG's "
      "agree within the intervals); the last row of each network is the relative change of the "
      "mean.")
    w("")
    lines, changes = tracking_table(b)
    L.extend(lines)
    w("")
    for net, label in TRACKING_NETWORKS:
        w(f"- {net}: {label}.")
    w("")
    if changes:
        rmse = [c[("target_rmse_m", "nmpc")] for _, c, _ in changes if ("target_rmse_m", "nmpc") in c]
        pred = [c[("prediction_rmse_m.8", "nmpc")] for _, c, _ in changes if ("prediction_rmse_m.8", "nmpc") in c]
        nmpc_wins = sum(1 for _, _, r in changes
                        if (mean_of(r["road"], "mean_standoff_error_m", "nmpc") or 1e9)
                        < (mean_of(r["road"], "mean_standoff_error_m", "lvfg") or 0))
        road_nmpc = [mean_of(r["road"], "mean_standoff_error_m", "nmpc") for _, _, r in changes]
        road_nmpc = [x for x in road_nmpc if x is not None]
        if rmse and pred:
            w(f"- With the road the fused RMSE changes by {min(rmse, key=abs):+.0f} to "
              f"{max(rmse, key=abs):+.0f} % and the 8 s prediction by {min(pred, key=abs):+.0f} to "
              f"{max(pred, key=abs):+.0f} % over the {len(changes)} networks.")
        if road_nmpc:
            w(f"- With the road tracker the NMPC's mean standoff error is {fmt(min(road_nmpc))} to "
              f"{fmt(max(road_nmpc))} m, below LVFG's on {nmpc_wins} of {len(changes)} networks.")
        worse = [net for net, _, r in changes
                 if (mean_of(r["road"], "mean_standoff_error_m", "nmpc") or 0)
                 > (mean_of(r["singer"], "mean_standoff_error_m", "nmpc") or 1e9)]
        if worse:
            w(f"- On {', '.join(worse)} the NMPC's standoff error is lower with the Singer "
              "tracker than with the road one, although the road's fused error is about half. A "
              "candidate reason, not yet measured: the NMPC flies against the predicted car over "
              "8 s, where the road prediction is no better than Singer's there, and the "
              "mixture's mean over the branches jumps as their weights change.")
        gains = [(c[("prediction_rmse_m.8", "nmpc")], net) for net, c, _ in changes
                 if ("prediction_rmse_m.8", "nmpc") in c]
        if gains:
            least, least_net = max(gains)
            lights = lights_known(b, least_net)
            known = (f" (the road tracker knew {lights} traffic light{'' if lights == 1 else 's'} "
                     "there)" if lights is not None else "")
            w(f"- The 8 s prediction gains least on {least_net} ({least:+.0f} %){known}. Most of "
              "what is left is the driver's future: the tracker cannot know which way the driver "
              "turns before the car shows it (the mixture's mean lies between the branches), nor "
              "when a car yields at a junction without a light or queues behind others. The "
              "fixed-time lights' programs (`tracking.signals`) tell it where a car will wait "
              "and when it will leave; the estimate still lags a car braking or pulling away "
              "where no light says so, by seconds with the radars' 17-30 m cross-range noise.")
    for net, _ in TRACKING_NETWORKS:
        for model in ("singer", "road"):
            name, _ = tracking_batch(b, net, model)
            if name in cmd and name != "default":
                w(f"- `{cmd[name]}`")
    if "networks" in cmd:
        w(f"- the networks: `{cmd['networks']}`")
    w("")
    prediction_path = os.path.join(b, "prediction", "report.json")
    if os.path.exists(prediction_path):
        w("### The road tracker's prediction: Singer's or along the lanes")
        w("")
        w("`tracking.prediction`: `road` (the default) carries the road tracker's fused, "
          "road-constrained estimate along the lanes and through the junctions (a mixture over "
          "the branches); `singer` extrapolates it by the Singer model. The estimate is the same; the "
          "guidance flies against the prediction. Bundled network.")
        w("")
        L.extend(sweep_table(load(prediction_path), ["mean_standoff_error_m", "mean_phase_error_deg",
                                                     "max_standoff_error_m", "prediction_rmse_m.8"],
                             ["nmpc"]))
        w("")
        if "prediction" in cmd:
            w(f"`{cmd['prediction']}`")
        w("")
    w("### Estimate vs truth through a turn")
    w("")
    w("One drive (seed 1, bundled network), the same radar measurements, each tracker's fused "
      "estimate around the car's sharpest turn after the warm-up (`scripts/turn-figure.py`).")
    w("")
    for name in ("turn-road", "turn-singer"):
        if name in cmd:
            w(f"- `{cmd[name]}`")
    w("")
    w("![estimate vs truth through a turn](figures/turn.png)")
    w("")
    w("## The decentralised link: delay and loss")
    w("")
    w("Agents know their partner only from the messages the link delivers (state, last plan, "
      "local track); a delayed or lost message is replaced by the newest one received, shifted "
      "by its age (eq. 58).")
    w("")
    L.extend(sweep_table(delay, ["mean_standoff_error_m", "mean_phase_error_deg"], ["nmpc", "lvfg"]))
    w("")
    L.extend(sweep_table(loss, ["mean_standoff_error_m", "mean_phase_error_deg"], ["nmpc", "lvfg"]))
    w("")
    for name in ("delay", "loss"):
        if name in cmd:
            w(f"- `{cmd[name]}`")
    w("")
    w("## Teams of 2, 3 and 4 UAVs")
    w("")
    w("Equal spacing 2*pi/n in slot order; each UAV fuses its track with all partners' by "
      "covariance intersection (n > 2) and keeps its gap to its counter-clockwise neighbour. The "
      "phase error is the mean |gap - 2*pi/n| over neighbour gaps.")
    w("")
    L.extend(sweep_table(team, ["mean_standoff_error_m", "mean_phase_error_deg", "min_separation_m", "target_rmse_m"], ["nmpc", "lvfg"]))
    w("")
    if "team" in cmd:
        w(f"`{cmd['team']}`")
    w("")
    w("## Losing a UAV mid-chase")
    w("")
    w("Three UAVs; slot 1 stops transmitting and leaves at half time. The survivors learn it only "
      "from the silence of the link (`link.timeout_steps` = 6 control periods), then re-space to "
      "antipodal. `respace_time_s` runs from the loss until the survivors' phase error stays "
      "within 10 deg for 10 s (docs/contract.md).")
    w("")
    w("| law | standoff error before / after (m) | phase error before / after (deg) | detected after (s) | re-spaced after (s), median [min, max] | routes re-spaced |")
    w("|---|---|---|---|---|---|")
    for law in ("nmpc", "lvfg"):
        faults = [r["guidance"][law].get("fault") for r in fault_runs]
        faults = [f for f in faults if f]
        if not faults:
            continue
        def avg(path):
            vals = [f[path[0]][path[1]] for f in faults if f[path[0]].get(path[1]) is not None]
            return statistics.mean(vals) if vals else None
        det = [f["detected_s"] for f in faults if f.get("detected_s") is not None]
        resp = [f["respace_time_s"] for f in faults if f.get("respace_time_s") is not None]
        resp_cell = (f"{fmt(statistics.median(resp))} [{fmt(min(resp))}, {fmt(max(resp))}]"
                     if resp else "-")
        w(f"| {law.upper()} | {fmt(avg(('before', 'mean_standoff_error_m')))} / "
          f"{fmt(avg(('after', 'mean_standoff_error_m')))} | "
          f"{fmt(avg(('before', 'mean_phase_error_deg')))} / {fmt(avg(('after', 'mean_phase_error_deg')))} | "
          f"{fmt(statistics.mean(det)) if det else '-'} | {resp_cell} | {len(resp)} of {len(faults)} |")
    w("")
    if "fault" in cmd:
        w(f"`{cmd['fault']}`")
    w("")
    L.extend(wind_section(b, cmd))
    L.extend(detection_section(b, cmd))
    L.extend(occlusion_section(b, cmd))
    w("## Figures (one route, seed 1)")
    w("")
    if "showcase" in cmd:
        w(f"`{cmd['showcase']}`")
        w("")
    for fig, title in [
        ("default_boxplot.png", "Standoff and phase errors over the default batch"),
        ("target_velocity.png", "Fig. 4: target velocity, estimated vs true"),
        ("trajectories.png", "Fig. 5: absolute trajectories"),
        ("relative_trajectories.png", "Fig. 6: trajectories relative to the target"),
        ("standoff_distance.png", "Fig. 7: standoff distance"),
        ("phase_difference.png", "Fig. 8: phase difference"),
        ("controls.png", "Figs. 9-10: u_v and u_omega"),
    ]:
        w(f"### {title}")
        w("")
        w(f"![{title}](figures/{fig})")
        w("")
    with open(a.out + ".tmp", "w") as f:
        f.write("\n".join(L))
    os.replace(a.out + ".tmp", a.out)


if __name__ == "__main__":
    main()
