#include "render/box_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace standoff::render {
namespace {

// numpy.percentile's default: linear interpolation between the closest ranks.
double quantile(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

// 1, 2, 2.5 or 5 times a power of ten, near span / 5.
double tickStep(double span) {
  const double raw = span / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * power >= raw) return m * power;
  return 10.0 * power;
}

std::string tickLabel(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return text;
}

const cv::Scalar kBlack(0, 0, 0), kGrid(225, 225, 225), kMedian(14, 127, 255), kMean(44, 160, 44),
    kWhite(255, 255, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickScale = 0.42, kLabelScale = 0.5, kTitleScale = 0.6;

void centredText(cv::Mat& image, const std::string& text, cv::Point centre, double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::putText(image, text, {centre.x - size.width / 2, centre.y + size.height / 2}, kFont, scale,
              kBlack, 1, cv::LINE_AA);
}

// The y axis label, written along the axis (rotated a quarter turn anticlockwise).
void verticalText(cv::Mat& image, const std::string& text, cv::Point centre, double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::Mat strip(size.height + baseline + 4, size.width + 4, CV_8UC3, kWhite);
  cv::putText(strip, text, {2, size.height + 2}, kFont, scale, kBlack, 1, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect where(centre.x - rotated.cols / 2, centre.y - rotated.rows / 2, rotated.cols,
                       rotated.rows);
  const cv::Rect inside = where & cv::Rect(0, 0, image.cols, image.rows);
  if (inside.area() > 0)
    rotated(cv::Rect(inside.x - where.x, inside.y - where.y, inside.width, inside.height))
        .copyTo(image(inside));
}

struct YAxis {
  double low, high;
  int top, bottom;
  int pixel(double v) const {
    return static_cast<int>(std::lround(bottom - (v - low) / (high - low) * (bottom - top)));
  }
};

YAxis yAxisFor(const BoxPanel& panel, int top, int bottom) {
  double low = INFINITY, high = -INFINITY;
  for (const BoxSeries& s : panel.series)
    for (double v : s.values) low = std::min(low, v), high = std::max(high, v);
  if (!std::isfinite(low)) low = 0, high = 1;
  if (!(high > low)) low -= 1, high += 1;
  const double pad = 0.05 * (high - low);
  return {low - pad, high + pad, top, bottom};
}

void drawBox(cv::Mat& image, const YAxis& y, const BoxSeries& s, int x, int half_width) {
  const BoxStatistics b = boxStatistics(s.values);
  const cv::Scalar colour(s.bgr[0], s.bgr[1], s.bgr[2]);
  // matplotlib's patch alpha 0.4 over white.
  const cv::Scalar fill(0.4 * s.bgr[0] + 153, 0.4 * s.bgr[1] + 153, 0.4 * s.bgr[2] + 153);
  const cv::Rect box(cv::Point(x - half_width, y.pixel(b.q3)),
                     cv::Point(x + half_width, y.pixel(b.q1)));
  cv::rectangle(image, box, fill, cv::FILLED);
  cv::rectangle(image, box, kBlack, 1);
  const int cap = half_width / 2;
  for (const auto& [from, to] : {std::pair{b.q1, b.whisker_low}, std::pair{b.q3, b.whisker_high}}) {
    cv::line(image, {x, y.pixel(from)}, {x, y.pixel(to)}, kBlack, 1, cv::LINE_AA);
    cv::line(image, {x - cap, y.pixel(to)}, {x + cap, y.pixel(to)}, kBlack, 1, cv::LINE_AA);
  }
  cv::line(image, {x - half_width, y.pixel(b.median)}, {x + half_width, y.pixel(b.median)}, kMedian,
           2, cv::LINE_AA);
  const int my = y.pixel(b.mean);
  const cv::Point triangle[3] = {{x, my - 5}, {x - 5, my + 4}, {x + 5, my + 4}};
  cv::fillConvexPoly(image, triangle, 3, kMean, cv::LINE_AA);
  for (double v : b.outliers) cv::circle(image, {x, y.pixel(v)}, 3, colour, 1, cv::LINE_AA);
}

void drawPanel(cv::Mat& image, const BoxPanel& panel, const cv::Rect& area) {
  const YAxis y = yAxisFor(panel, area.y, area.y + area.height);
  const double step = tickStep(y.high - y.low);
  for (double v = std::ceil(y.low / step) * step; v <= y.high; v += step) {
    const int py = y.pixel(v);
    cv::line(image, {area.x, py}, {area.x + area.width, py}, kGrid, 1);
    cv::line(image, {area.x - 4, py}, {area.x, py}, kBlack, 1);
    int baseline = 0;
    const std::string label = tickLabel(v);
    const cv::Size size = cv::getTextSize(label, kFont, kTickScale, 1, &baseline);
    cv::putText(image, label, {area.x - 8 - size.width, py + size.height / 2}, kFont, kTickScale,
                kBlack, 1, cv::LINE_AA);
  }
  cv::rectangle(image, area, kBlack, 1);
  verticalText(image, panel.y_label, {area.x - 58, area.y + area.height / 2}, kLabelScale);
  std::vector<const BoxSeries*> drawn;
  for (const BoxSeries& s : panel.series)
    if (!s.values.empty()) drawn.push_back(&s);
  if (drawn.empty()) {
    centredText(image, "no value (no finished run measured it)",
                {area.x + area.width / 2, area.y + area.height / 2}, kLabelScale);
    return;
  }
  const int spacing = area.width / static_cast<int>(drawn.size() + 1);
  for (size_t i = 0; i < drawn.size(); ++i) {
    const int x = area.x + spacing * static_cast<int>(i + 1);
    drawBox(image, y, *drawn[i], x, std::min(40, spacing / 4));
    centredText(image, drawn[i]->name, {x, area.y + area.height + 18}, kTickScale);
  }
}

}  // namespace

BoxStatistics boxStatistics(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("boxStatistics: no values");
  std::sort(values.begin(), values.end());
  BoxStatistics b;
  b.q1 = quantile(values, 0.25);
  b.median = quantile(values, 0.5);
  b.q3 = quantile(values, 0.75);
  double sum = 0;
  for (double v : values) sum += v;
  b.mean = sum / static_cast<double>(values.size());
  const double reach = 1.5 * (b.q3 - b.q1);
  b.whisker_low = b.q1;
  b.whisker_high = b.q3;
  for (double v : values) {
    if (v < b.q1 - reach || v > b.q3 + reach) {
      b.outliers.push_back(v);
      continue;
    }
    b.whisker_low = std::min(b.whisker_low, v);
    b.whisker_high = std::max(b.whisker_high, v);
  }
  return b;
}

// What the marks mean, along the bottom edge: the median line, the mean triangle, an outlier.
void drawKey(cv::Mat& image) {
  const int y = image.rows - 14;
  int x = 90;
  auto label = [&](const std::string& text) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, kFont, kTickScale, 1, &baseline);
    cv::putText(image, text, {x, y + size.height / 2}, kFont, kTickScale, kBlack, 1, cv::LINE_AA);
    x += size.width + 28;
  };
  cv::line(image, {x, y}, {x + 22, y}, kMedian, 2, cv::LINE_AA);
  x += 28;
  label("median");
  const cv::Point triangle[3] = {{x + 5, y - 5}, {x, y + 4}, {x + 10, y + 4}};
  cv::fillConvexPoly(image, triangle, 3, kMean, cv::LINE_AA);
  x += 16;
  label("mean");
  cv::circle(image, {x + 4, y}, 3, kBlack, 1, cv::LINE_AA);
  x += 14;
  label("outlier (beyond 1.5 x the box's height); box: quartiles; whiskers: the rest");
}

void writeBoxPlots(const std::string& title, const std::vector<BoxPanel>& panels,
                   const std::string& png_path) {
  const int panel_width = 495, height = 462;  // the key along the bottom: 22 px
  const int n = std::max<int>(1, static_cast<int>(panels.size()));
  cv::Mat image(height, panel_width * n, CV_8UC3, kWhite);
  centredText(image, title, {image.cols / 2, 20}, kTitleScale);
  for (int i = 0; i < static_cast<int>(panels.size()); ++i) {
    const cv::Rect area(panel_width * i + 90, 45, panel_width - 110, height - 45 - 67);
    drawPanel(image, panels[i], area);
  }
  drawKey(image);
  bool written = false;
  try {
    written = cv::imwrite(png_path, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(png_path + ": " + e.what());
  }
  if (!written) throw std::runtime_error(png_path + ": cannot write the image");
}

}  // namespace standoff::render
