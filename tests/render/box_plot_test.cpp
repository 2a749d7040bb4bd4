// The batch report's box plot: its statistics against numpy/matplotlib's convention, and the
// image it writes.
#include "render/box_plot.h"

#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace standoff::render {
namespace {

namespace fs = std::filesystem;

TEST(BoxStatistics, QuartilesInterpolateLinearlyLikeNumpy) {
  // numpy.percentile([1, 2], [25, 50, 75]) = 1.25, 1.5, 1.75.
  const BoxStatistics b = boxStatistics({2, 1});
  EXPECT_DOUBLE_EQ(b.q1, 1.25);
  EXPECT_DOUBLE_EQ(b.median, 1.5);
  EXPECT_DOUBLE_EQ(b.q3, 1.75);
  EXPECT_DOUBLE_EQ(b.mean, 1.5);
  EXPECT_TRUE(b.outliers.empty());
}

TEST(BoxStatistics, WhiskersStopAtOneAndAHalfIqrAndTheRestAreOutliers) {
  // Quartiles 2 and 4: the whiskers reach 1 and 4 (within 2 - 3 and 4 + 3); 100 is an outlier.
  const BoxStatistics b = boxStatistics({3, 1, 100, 4, 2});
  EXPECT_DOUBLE_EQ(b.q1, 2);
  EXPECT_DOUBLE_EQ(b.median, 3);
  EXPECT_DOUBLE_EQ(b.q3, 4);
  EXPECT_DOUBLE_EQ(b.whisker_low, 1);
  EXPECT_DOUBLE_EQ(b.whisker_high, 4);
  ASSERT_EQ(b.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(b.outliers[0], 100);
  EXPECT_DOUBLE_EQ(b.mean, 22);
}

TEST(BoxStatistics, NoValuesIsAnError) { EXPECT_THROW(boxStatistics({}), std::invalid_argument); }

TEST(BoxPlot, WritesAPngWithTheBoxesDrawn) {
  const fs::path png = fs::temp_directory_path() / "standoff_box_plot_test.png";
  BoxPanel standoff{"mean standoff error [m]", {}};
  standoff.series.push_back({"NMPC (n=4)", {4.1, 4.6, 5.0, 9.0}});
  standoff.series.push_back({"LVFG (n=4)", {9.5, 10.2, 11.0, 12.5}, {14, 127, 255}});
  const BoxPanel empty{"mean phase error [deg]", {}};
  writeBoxPlots("standoff batch: 4 successful runs", {standoff, empty}, png.string());
  const cv::Mat image = cv::imread(png.string());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 2 * 495);
  EXPECT_EQ(image.rows, 462);
  // The key: the mean's green triangle along the bottom edge, left of the first panel's middle.
  const cv::Vec3b mean_green(44, 160, 44);
  int key = 0;
  for (int y = image.rows - 24; y < image.rows; ++y)
    for (int x = 0; x < image.cols / 2; ++x)
      if (cv::norm(image.at<cv::Vec3b>(y, x), mean_green) < 3) ++key;
  EXPECT_GT(key, 10);
  // The NMPC box is filled with its colour at 40 % over white, somewhere in the left panel.
  const cv::Vec3b fill(0.4 * 180 + 153, 0.4 * 119 + 153, 0.4 * 31 + 153);
  int filled = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols / 2; ++x)
      if (cv::norm(image.at<cv::Vec3b>(y, x), fill) < 3) ++filled;
  EXPECT_GT(filled, 200);
  fs::remove(png);
}

TEST(BoxPlot, AnUnwritablePathIsAnError) {
  const BoxPanel panel{"y", {}};
  EXPECT_THROW(writeBoxPlots("t", {panel}, "/nonexistent-dir/plot.png"), std::runtime_error);
}

}  // namespace
}  // namespace standoff::render
