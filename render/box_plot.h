#pragma once
// Box plots drawn with OpenCV, in-process: a batch's report figure must not cost a Python
// interpreter and a matplotlib import (about a second, more than the rest of a batch's fixed
// cost). Boxes follow matplotlib's convention: the box spans the quartiles (linear
// interpolation, numpy's default), the line is the median, the whiskers reach the furthest
// sample within 1.5 IQR of the box, samples beyond are drawn as outliers, and a marker shows
// the mean.
#include <string>
#include <vector>

namespace standoff::render {

struct BoxSeries {
  std::string name;  // the tick label, e.g. "NMPC (n=10)"
  std::vector<double> values;
  unsigned char bgr[3] = {180, 119, 31};  // matplotlib's tab:blue
};

struct BoxPanel {
  std::string y_label;
  std::vector<BoxSeries> series;  // empty series are drawn as "no value"
};

// The numbers a box is drawn from.
struct BoxStatistics {
  double q1 = 0, median = 0, q3 = 0, mean = 0;
  double whisker_low = 0, whisker_high = 0;
  std::vector<double> outliers;
};

// Throws std::invalid_argument when values is empty.
BoxStatistics boxStatistics(std::vector<double> values);

// Writes the panels side by side, under the title, to png_path (a temporary of the caller's
// choosing: the format comes from its extension). Throws std::runtime_error when the image
// cannot be written.
void writeBoxPlots(const std::string& title, const std::vector<BoxPanel>& panels,
                   const std::string& png_path);

}  // namespace standoff::render
