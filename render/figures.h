#pragma once
// Paper-style figures (Figs. 4-10) of a finished run, drawn by render/figures.py with matplotlib.
#include <string>
#include <vector>

namespace standoff::render {

// The files figures.py writes into OUT_DIR: each figure as PNG and as PDF.
const std::vector<std::string>& figureFileNames();

// Path of figures.py: $STANDOFF_FIGURES_SCRIPT when set, else share/standoff/figures.py.
std::string figuresScriptPath();

// Runs figures.py on RUN_DIR/timeseries.csv. Throws std::runtime_error with a clear message when
// python3 or matplotlib is missing, or the script fails (its message included).
void writeFigures(const std::string& run_dir, const std::string& out_dir);

}  // namespace standoff::render
