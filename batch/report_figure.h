#pragma once
// report_boxplot.png: box plots of the standoff and phase errors per law over a batch's runs,
// drawn in-process by render/box_plot.h (no Python: the figure is part of the batch's fixed
// cost).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace standoff::batch {

// Draws the box plot of the run records (runs.jsonl's lines, one per run) into PNG_PATH: one
// box per law for mean_standoff_error_m and mean_phase_error_deg over the runs that
// succeeded. Returns "" on success, else a one-line reason the figure was skipped (it cannot be
// written): the figure is optional and never fails a batch. PNG_PATH is replaced whole or not at
// all.
std::string writeBoxplot(const std::vector<nlohmann::json>& records, const std::string& png_path);

}  // namespace standoff::batch
