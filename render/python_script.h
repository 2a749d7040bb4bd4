#pragma once
// Running the repository's matplotlib scripts (figures.py, boxplot.py) as child processes.
#include <string>
#include <vector>

namespace standoff::render {

// A python interpreter that has matplotlib: $STANDOFF_PYTHON when set, else the first of python3 on
// PATH and /usr/bin/python3 that imports matplotlib; "" when none does.
std::string findPythonWithMatplotlib();

// Runs `python script args...` (an argv, no shell: any file name is safe). Returns "" on success,
// otherwise the tail of the script's combined output (at most `max_chars`), for the caller's
// error message.
std::string runPythonScript(const std::string& python, const std::string& script,
                            const std::vector<std::string>& args, size_t max_chars = 800);

}  // namespace standoff::render
