#pragma once
// Anti-aliased overlay primitives that are cheap where OpenCV's are not (measured in
// bench/render/render_bench.cpp: together they were over half of a side-by-side frame).
// - OpenCV draws a thick anti-aliased line as a filled polygon plus a polygon for each round cap,
//   so a 120-segment trail is ~360 polygon fills and a 2 px circle is a 72-gon with a cap per
//   vertex. Here a stroke is drawn from its exact distance field instead, with the same coverage
//   profile across the line as OpenCV's (see coverageReach), round caps and joins included, each
//   pixel visited once.
// - cv::putText rasterises every Hershey stroke on every call (a halo of thickness 3 is the thick
//   line above per stroke, ~20 us a character), while a panel's strings rarely change between
//   frames: TextStamp rasterises a string once into a coverage mask and blends it afterwards.
// Coordinates are OpenCV's: integer (x, y) at pixel centres. Images are CV_8UC3.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace standoff::render {

// What cv::polylines(img, points, false, colour, thickness, LINE_AA) draws (thickness >= 2; a
// 1 px line is cheap in OpenCV), segment i (points[i] -> points[i + 1]) in segment_colours[i].
// Where two consecutive segments overlap (the round join), a pixel takes the nearer one's colour,
// blended once.
void strokePolyline(cv::Mat& img, const std::vector<cv::Point2d>& points,
                    const std::vector<cv::Scalar>& segment_colours, double thickness);
void strokePolyline(cv::Mat& img, const std::vector<cv::Point2d>& points, const cv::Scalar& colour,
                    double thickness);

// What cv::circle(img, centre, radius, colour, thickness, LINE_AA) draws (thickness >= 2), but
// round rather than OpenCV's 72-gon.
void strokeCircle(cv::Mat& img, cv::Point2d centre, double radius_px, const cv::Scalar& colour,
                  double thickness);

// One string drawn as cv::putText(img, text, origin, FONT_HERSHEY_SIMPLEX, scale, colour,
// thickness, LINE_AA) would draw it, optionally over a halo (the same text at thickness + 2 in
// halo_colour first). The coverage masks are kept until the text, scale or thickness changes, so
// keep one stamp per place a string is drawn (a HUD line, a UAV's label).
class TextStamp {
 public:
  void draw(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
            const cv::Scalar& colour, int thickness = 1);
  void drawWithHalo(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
                    const cv::Scalar& colour, const cv::Scalar& halo_colour, int thickness = 1);
  int rasterisations() const { return rasterisations_; }  // cache misses, for tests

 private:
  void prepare(const std::string& text, double scale, int thickness, bool halo);

  std::string text_;
  double scale_ = 0;
  int thickness_ = 0;
  bool halo_ = false;
  cv::Mat text_mask_, halo_mask_;  // CV_8UC1 coverage 0..255, same size
  cv::Point offset_;               // masks' top-left pixel relative to the text origin
  int rasterisations_ = 0;
};

}  // namespace standoff::render
