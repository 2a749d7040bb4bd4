// Markdown renderings of report.json and the sweep report (declared in report.h).
#include <cstdio>
#include <string>

#include "batch/report.h"

namespace standoff::batch {
namespace {

std::string number(const nlohmann::json& v) {
  if (!v.is_number()) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", v.get<double>());
  return buffer;
}

// "12.3 [11.1, 13.5] (n=20)" or "-" when the law never ran.
std::string interval(const nlohmann::json& m) {
  if (!m.is_object() || m.value("n", 0) == 0) return "-";
  std::string s = number(m["mean"]);
  if (m["ci95_low"].is_number())
    s += " [" + number(m["ci95_low"]) + ", " + number(m["ci95_high"]) + "]";
  return s + " (n=" + std::to_string(m["n"].get<int>()) + ")";
}

std::string wins(const nlohmann::json& w) {
  return std::to_string(w.value("nmpc", 0)) + " / " + std::to_string(w.value("lvfg", 0)) + " / " +
         std::to_string(w.value("tie", 0));
}

std::string runsLine(const nlohmann::json& runs) {
  return std::to_string(runs.value("expected", 0)) + " runs expected, " +
         std::to_string(runs.value("recorded", 0)) +
         " recorded: " + std::to_string(runs.value("ok", 0)) + " ok, " +
         std::to_string(runs.value("failed", 0)) + " failed, " +
         std::to_string(runs["missing"].size()) + " missing.";
}

}  // namespace

std::string reportMarkdown(const nlohmann::json& report, const std::string& figure) {
  std::string md = "# standoff batch report\n\n";
  const nlohmann::json& runs = report["runs"];
  md += runsLine(runs) + "\n\n";
  md +=
      "Means over runs with a 95 % Student-t confidence interval [low, high]. NMPC - LVFG is the "
      "paired difference over the runs in which both laws succeeded. Wins count, per such run, "
      "which law did better: lower is better for every metric except `min_separation_m`, where "
      "higher (farther apart) is better, and `target_nees`, where closer to 2 (a consistent "
      "track) is better. `solve_us_*` are wall-clock times of this machine.\n\n";
  md += "| metric | better | NMPC | LVFG | NMPC - LVFG | wins NMPC / LVFG / tie |\n";
  md += "|---|---|---|---|---|---|\n";
  for (const MetricSpec& spec : reportMetrics()) {
    if (!report["metrics"].contains(spec.name)) continue;
    const nlohmann::json& m = report["metrics"][spec.name];
    md += std::string("| `") + spec.name + "` | " + m.value("better", "") + " | " +
          interval(m["nmpc"]) + " | " + interval(m["lvfg"]) + " | " +
          interval(m["nmpc_minus_lvfg"]) + " | " + wins(m["wins"]) + " |\n";
  }
  if (!runs["failed_runs"].empty()) {
    md += "\n## Failed runs\n\n| run | seed | error |\n|---|---|---|\n";
    for (const auto& f : runs["failed_runs"]) {
      std::string error = f.value("error", "");
      for (char& c : error)
        if (c == '|' || c == '\n') c = ' ';
      md += "| " + std::to_string(f["run"].get<int>()) + " | " + f["seed"].dump() + " | " + error +
            " |\n";
    }
  }
  if (!runs["missing"].empty()) {
    md += "\nMissing runs (no record yet; re-run the same command to resume):";
    for (const auto& i : runs["missing"]) md += " " + i.dump();
    md += "\n";
  }
  if (!figure.empty()) md += "\n![standoff and phase errors per law](" + figure + ")\n";
  return md;
}

std::string sweepReportMarkdown(const nlohmann::json& sweep) {
  const std::string key = sweep.value("key", "");
  std::string md = "# standoff sweep report: `" + key + "`\n\n";
  md +=
      "Each value ran its own batch (DIR/sweep-<value>/, with its own report.md). Means with "
      "95 % Student-t intervals; NMPC - LVFG paired over runs where both laws succeeded; lower "
      "is better except `min_separation_m` (higher) and `target_nees` (closer to 2).\n\n";
  md += "| " + key + " | runs |\n|---|---|\n";
  for (const auto& e : sweep["values"])
    md += "| " + e.value("value", "") + " | " + runsLine(e["report"]["runs"]) + " |\n";
  for (const MetricSpec& spec : reportMetrics()) {
    md += std::string("\n## `") + spec.name + "` (" + betterText(spec) + " is better)\n\n";
    md += "| " + key + " | NMPC | LVFG | NMPC - LVFG | wins NMPC / LVFG / tie |\n";
    md += "|---|---|---|---|---|\n";
    for (const auto& e : sweep["values"]) {
      const nlohmann::json& metrics = e["report"]["metrics"];
      if (!metrics.contains(spec.name)) continue;
      const nlohmann::json& m = metrics[spec.name];
      md += "| " + e.value("value", "") + " | " + interval(m["nmpc"]) + " | " +
            interval(m["lvfg"]) + " | " + interval(m["nmpc_minus_lvfg"]) + " | " + wins(m["wins"]) +
            " |\n";
    }
  }
  return md;
}

}  // namespace standoff::batch
