#include "render/overlay_draw.h"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace standoff::render {
namespace {

const cv::Scalar kBackground(30, 27, 34);
const cv::Scalar kInk(120, 220, 120);

cv::Point fixed4(const cv::Point2d& p) {  // 4 fractional bits, as the renderer draws
  return {static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16))};
}

// Sum over pixels of how far each moved from the background towards the ink, in pixels of ink.
double ink(const cv::Mat& img) {
  cv::Mat channel;
  cv::extractChannel(img, channel, 1);  // green: background 27, ink 220
  return (cv::sum(channel)[0] - 27.0 * channel.total()) / (220 - 27);
}

double meanAbsDifference(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L1) / static_cast<double>(a.total() * a.channels());
}

std::vector<cv::Point2d> arc(cv::Point2d centre, double radius, int points, double step_rad) {
  std::vector<cv::Point2d> out;
  for (int i = 0; i < points; ++i) {
    out.emplace_back(centre.x + radius * std::cos(0.3 + i * step_rad),
                     centre.y + radius * std::sin(0.3 + i * step_rad));
  }
  return out;
}

TEST(StrokePolyline, LooksLikeCvLineSegments) {
  for (int thickness : {2, 4}) {
    const auto points = arc({100.3, 99.7}, 70, 40, 0.08);
    cv::Mat expected(200, 200, CV_8UC3, kBackground), actual = expected.clone();
    for (std::size_t i = 1; i < points.size(); ++i) {
      cv::line(expected, fixed4(points[i - 1]), fixed4(points[i]), kInk, thickness, cv::LINE_AA, 4);
    }
    strokePolyline(actual, points, kInk, thickness);
    EXPECT_NEAR(ink(actual), ink(expected), 0.05 * ink(expected)) << thickness;
    EXPECT_LT(meanAbsDifference(actual, expected), 1.0) << thickness;
  }
}

TEST(StrokePolyline, JoinOfTwoSegmentsIsBlendedOnce) {
  cv::Mat img(100, 100, CV_8UC3, kBackground);
  strokePolyline(img, {{10, 50}, {50, 50}, {90, 50}}, kInk, 2);
  // Two rows off the centre line coverage is partial: a second blend at the join would show.
  EXPECT_EQ(img.at<cv::Vec3b>(52, 50), img.at<cv::Vec3b>(52, 30));
  EXPECT_EQ(img.at<cv::Vec3b>(48, 50), img.at<cv::Vec3b>(48, 70));
  EXPECT_NE(img.at<cv::Vec3b>(52, 30), cv::Vec3b(30, 27, 34));
}

TEST(StrokePolyline, EachSegmentHasItsOwnColour) {
  cv::Mat img(60, 100, CV_8UC3, kBackground);
  strokePolyline(img, {{10, 30}, {50, 30}, {90, 30}},
                 {cv::Scalar(255, 0, 0), cv::Scalar(0, 0, 255)}, 2);
  EXPECT_EQ(img.at<cv::Vec3b>(30, 25), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(img.at<cv::Vec3b>(30, 75), cv::Vec3b(0, 0, 255));
}

TEST(StrokeCircle, LooksLikeCvCircle) {
  const cv::Point2d centre(100.3, 99.6);
  const double radius = 80.2;
  cv::Mat expected(200, 200, CV_8UC3, kBackground), actual = expected.clone();
  cv::circle(expected, fixed4(centre), static_cast<int>(std::lround(radius * 16)), kInk, 2,
             cv::LINE_AA, 4);
  strokeCircle(actual, centre, radius, kInk, 2);
  EXPECT_NEAR(ink(actual), ink(expected), 0.05 * ink(expected));
  EXPECT_LT(meanAbsDifference(actual, expected), 1.5);
}

TEST(StrokeCircle, PartlyOutsideTheImageDrawsTheVisibleArc) {
  cv::Mat img(100, 100, CV_8UC3, kBackground);
  strokeCircle(img, {-50, 50}, 120, kInk, 2);  // crosses the image from top to bottom near x = 69
  EXPECT_EQ(img.at<cv::Vec3b>(50, 70), cv::Vec3b(120, 220, 120));
  EXPECT_EQ(img.at<cv::Vec3b>(50, 10), cv::Vec3b(30, 27, 34));
}

TEST(TextStamp, DrawsWhatPutTextDraws) {
  cv::Mat expected(60, 300, CV_8UC3, kBackground), actual = expected.clone();
  const std::string text = "UAV2 err 26.2 m (lost)";
  cv::putText(expected, text, {10, 40}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3,
              cv::LINE_AA);
  cv::putText(expected, text, {10, 40}, cv::FONT_HERSHEY_SIMPLEX, 0.6, kInk, 1, cv::LINE_AA);
  TextStamp stamp;
  stamp.drawWithHalo(actual, text, {10, 40}, 0.6, kInk, cv::Scalar(0, 0, 0));
  EXPECT_LE(cv::norm(actual, expected, cv::NORM_INF), 4);  // 8-bit rounding of the blends
  EXPECT_LT(meanAbsDifference(actual, expected), 0.1);
}

TEST(TextStamp, RasterisesOnlyWhenTheTextChanges) {
  cv::Mat img(60, 300, CV_8UC3, kBackground);
  TextStamp stamp;
  for (int i = 0; i < 3; ++i) stamp.draw(img, "t = 12.5 s", {10 + i, 40}, 0.55, kInk);
  EXPECT_EQ(stamp.rasterisations(), 1);
  stamp.draw(img, "t = 12.6 s", {10, 40}, 0.55, kInk);
  stamp.draw(img, "t = 12.6 s", {10, 40}, 0.55, kInk, 2);
  EXPECT_EQ(stamp.rasterisations(), 3);
}

TEST(TextStamp, IsClippedAtTheImageBorder) {
  cv::Mat expected(30, 40, CV_8UC3, kBackground), actual = expected.clone();
  cv::putText(expected, "UAV1 lost", {25, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk, 1, cv::LINE_AA);
  TextStamp stamp;
  stamp.draw(actual, "UAV1 lost", {25, 20}, 0.5, kInk);
  // OpenCV anti-aliases a stroke it clipped differently in the last column: compare the rest.
  const cv::Rect inside(0, 0, 39, 30);
  EXPECT_LE(cv::norm(actual(inside), expected(inside), cv::NORM_INF), 4);
}

}  // namespace
}  // namespace standoff::render
