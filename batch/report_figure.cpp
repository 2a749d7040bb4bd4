#include "batch/report_figure.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>

#include "common/atomic_file.h"
#include "render/box_plot.h"

namespace standoff::batch {
namespace {

struct Law {
  const char* key;
  const char* name;
  unsigned char bgr[3];
};
// matplotlib's tab:blue and tab:orange, as the run figures use.
constexpr Law kLaws[] = {{"nmpc", "NMPC", {180, 119, 31}}, {"lvfg", "LVFG", {14, 127, 255}}};

render::BoxPanel panelOf(const std::vector<const nlohmann::json*>& ok, const char* metric,
                         const char* label) {
  render::BoxPanel panel;
  panel.y_label = label;
  for (const Law& law : kLaws) {
    render::BoxSeries s;
    for (const nlohmann::json* record : ok) {
      const nlohmann::json& r = *record;
      const nlohmann::json* g = r.contains("guidance") && r["guidance"].contains(law.key)
                                    ? &r["guidance"][law.key]
                                    : nullptr;
      if (g && g->contains(metric) && (*g)[metric].is_number()) {
        const double v = (*g)[metric].get<double>();
        if (std::isfinite(v)) s.values.push_back(v);
      }
    }
    if (s.values.empty()) continue;
    s.name = std::string(law.name) + " (n=" + std::to_string(s.values.size()) + ")";
    std::copy(std::begin(law.bgr), std::end(law.bgr), s.bgr);
    panel.series.push_back(std::move(s));
  }
  return panel;
}

}  // namespace

std::string writeBoxplot(const std::vector<nlohmann::json>& records, const std::string& png_path) {
  std::vector<const nlohmann::json*> ok;  // the successful runs, not copies of them
  for (const nlohmann::json& r : records)
    if (r.is_object() && r.value("status", "") == "ok") ok.push_back(&r);
  const std::vector<render::BoxPanel> panels = {
      panelOf(ok, "mean_standoff_error_m", "mean standoff error [m]"),
      panelOf(ok, "mean_phase_error_deg", "mean phase error [deg]")};
  try {
    common::AtomicFile png(png_path);  // its temporary ends in .png, so OpenCV writes a PNG
    render::writeBoxPlots("standoff batch: " + std::to_string(ok.size()) + " successful runs",
                          panels, png.temporaryPath());
    png.commit();
  } catch (const std::exception& e) {
    return std::string(e.what()) + "; report_boxplot.png skipped";
  }
  return "";
}

}  // namespace standoff::batch
