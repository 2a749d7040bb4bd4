#pragma once
// report_boxplot.png: box plots of the standoff and phase errors per law over a batch's runs,
// drawn by render/boxplot.py with matplotlib (the same way render/figures.* draws a run's figures).
#include <string>

namespace standoff::batch {

// Path of boxplot.py: $STANDOFF_BOXPLOT_SCRIPT when set, else share/standoff/boxplot.py.
std::string boxplotScriptPath();

// Draws the box plot of RUNS_JSONL into PNG_PATH. Returns "" on success, else a one-line reason
// the figure was skipped (no python3 with matplotlib, script missing or failing): the figure is
// optional and never fails a batch.
std::string writeBoxplot(const std::string& runs_jsonl, const std::string& png_path);

}  // namespace standoff::batch
