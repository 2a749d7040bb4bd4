#include "render/chase_renderer.h"

#include <gtest/gtest.h>

#include "render/road_style.h"
#include "render/synthetic_chase.h"

namespace standoff::render {
namespace {

PanelScene sceneAt(const Eigen::Vector2d& target) {
  PanelScene scene;
  scene.law = "nmpc";
  scene.t = 12.5;
  scene.target_position = target;
  scene.target_velocity = {10, 0};
  scene.estimate = target + Eigen::Vector2d(5, -3);
  scene.estimate_covariance << 100, 10, 10, 50;
  scene.standoff_radius_m = 500;
  scene.phase_deg = 178;
  for (int i = 0; i < 2; ++i) {
    UavScene uav;
    uav.index = i;
    uav.position = target + Eigen::Vector2d(i == 0 ? 500 : -500, i == 0 ? 0 : 50);
    uav.heading = i == 0 ? M_PI / 2 : -M_PI / 2;
    uav.measured = true;
    uav.standoff_error_m = 3.5;
    uav.trail = {uav.position - Eigen::Vector2d(0, 40), uav.position};
    scene.uavs.push_back(uav);
  }
  return scene;
}

cv::Vec3b at(const cv::Mat& img, const cv::Point2d& p) {
  return img.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
}

double colourDistance(const cv::Vec3b& pixel, const cv::Scalar& colour) {
  return std::abs(pixel[0] - colour[0]) + std::abs(pixel[1] - colour[1]) +
         std::abs(pixel[2] - colour[2]);
}

TEST(ChaseRenderer, TargetAndUavsAppearAtTheirProjectedPixelsInTheirColours) {
  const auto net = test::gridNetwork();
  ChaseRenderer renderer(net, {1280, 720}, CameraMode::kFollow, 0.6, true);
  cv::Mat panel;
  const PanelScene scene = sceneAt({1000, 1000});
  renderer.render(scene, 1.0 / 30, panel);
  const cv::Rect viewport = renderer.layout().viewport();

  const cv::Point2d target_px = renderer.panelPixel(scene.target_position);
  ASSERT_TRUE(viewport.contains(target_px));
  EXPECT_LT(colourDistance(at(panel, target_px), style::kTarget), 30) << at(panel, target_px);
  for (const auto& uav : scene.uavs) {
    const cv::Point2d px = renderer.panelPixel(uav.position);
    ASSERT_TRUE(viewport.contains(px));
    EXPECT_LT(colourDistance(at(panel, px), style::uavColour(uav.index)), 30) << at(panel, px);
  }
}

TEST(ChaseRenderer, PanelPixelIsTheCameraMappingBelowTheHud) {
  const auto net = test::gridNetwork();
  ChaseRenderer renderer(net, {1280, 720}, CameraMode::kFollow, 0.6, true);
  cv::Mat panel;
  renderer.render(sceneAt({1000, 1000}), 1.0 / 30, panel);
  const Eigen::Vector2d world(1234, 987);
  const cv::Point2d expected = renderer.lastView().toPixel(world);
  EXPECT_DOUBLE_EQ(renderer.panelPixel(world).x, expected.x);
  EXPECT_DOUBLE_EQ(renderer.panelPixel(world).y, expected.y + renderer.layout().hud_height);
}

TEST(ChaseRenderer, FirstFollowFrameIsCentredOnTheScene) {
  const auto net = test::gridNetwork();
  ChaseRenderer renderer(net, {1280, 720}, CameraMode::kFollow, 0.6, false);
  cv::Mat panel;
  PanelScene scene = sceneAt({1000, 1000});
  scene.uavs[1].position = scene.uavs[1].position - Eigen::Vector2d(0, 50);  // symmetric
  renderer.render(scene, 1.0 / 30, panel);
  const cv::Point2d px = renderer.lastView().toPixel(scene.estimate);
  EXPECT_NEAR(px.x, (renderer.layout().viewport().width - 1) / 2.0, 3);
}

TEST(ChaseRenderer, LostUavIsDrawnGrey) {
  const auto net = test::gridNetwork();
  ChaseRenderer renderer(net, {1280, 720}, CameraMode::kFollow, 0.6, true);
  PanelScene scene = sceneAt({1000, 1000});
  scene.uavs[1].lost = true;
  cv::Mat panel;
  renderer.render(scene, 1.0 / 30, panel);
  const cv::Point2d px = renderer.panelPixel(scene.uavs[1].position);
  EXPECT_LT(colourDistance(at(panel, px), style::kLost), 30) << at(panel, px);
}

TEST(ChaseRenderer, WholeNetworkViewContainsTheNetworkBoundary) {
  const auto net = test::gridNetwork();
  ChaseRenderer renderer(net, {1280, 720}, CameraMode::kWholeNetwork, 0.6, true);
  cv::Mat panel;
  renderer.render(sceneAt({1000, 1000}), 1.0 / 30, panel);
  const cv::Rect viewport = renderer.layout().viewport();
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(2000, 2000)}) {
    EXPECT_TRUE(viewport.contains(renderer.panelPixel(corner)));
  }
}

TEST(ChaseRenderer, DrawsInPlaceIntoAViewOfALargerFrame) {
  // ChaseVideo renders each panel straight into its part of the frame (no per-frame copy).
  const auto net = test::gridNetwork();
  ChaseRenderer alone(net, {640, 720}, CameraMode::kFollow, 0.6, true);
  ChaseRenderer in_frame(net, {640, 720}, CameraMode::kFollow, 0.6, true);
  cv::Mat panel;
  cv::Mat frame(720, 1280, CV_8UC3, cv::Scalar(1, 2, 3));
  cv::Mat view = frame(cv::Rect(640, 0, 640, 720));
  for (int i = 0; i < 3; ++i) {
    alone.render(sceneAt({1000 + 10 * i, 1000}), 1.0 / 30, panel);
    in_frame.render(sceneAt({1000 + 10 * i, 1000}), 1.0 / 30, view);
  }
  EXPECT_EQ(view.data, frame.data + 640 * 3);  // still the frame's memory
  EXPECT_EQ(cv::norm(view, panel, cv::NORM_INF), 0);
  const cv::Mat untouched(720, 640, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_EQ(cv::norm(frame(cv::Rect(0, 0, 640, 720)), untouched, cv::NORM_INF), 0);
}

TEST(ChaseRenderer, SteadyCameraReusesTheRoadRaster) {
  const auto net = test::gridNetwork();
  ChaseRenderer renderer(net, {1280, 720}, CameraMode::kWholeNetwork, 0.6, true);
  cv::Mat panel;
  for (int i = 0; i < 20; ++i) renderer.render(sceneAt({1000 + i, 1000}), 1.0 / 30, panel);
  EXPECT_EQ(renderer.background().rebuildCount(), 1);
}

// A track a few metres wide is a pixel or two at the zoom that shows the whole circle: the
// ellipse is drawn magnified to stay visible, and only then.
TEST(ChaseRenderer, ASmallEstimateEllipseIsDrawnMagnifiedAroundTheEstimate) {
  const auto net = test::gridNetwork();
  auto yellowRing = [&](const Eigen::Matrix2d& covariance) {
    ChaseRenderer renderer(net, {1280, 720}, CameraMode::kFollow, 0.6, true);
    PanelScene scene = sceneAt({1000, 1000});
    scene.estimate_covariance = covariance;
    cv::Mat panel;
    renderer.render(scene, 1.0 / 30, panel);
    // Estimate-coloured pixels 8-14 px from the estimate, away from the cross's arms.
    const cv::Point2d centre = renderer.panelPixel(scene.estimate);
    int count = 0;
    for (int dy = -14; dy <= 14; ++dy)
      for (int dx = -14; dx <= 14; ++dx) {
        const double r = std::hypot(dx, dy);
        if (r < 8 || r > 14 || std::abs(dx) < 3 || std::abs(dy) < 3) continue;
        count += colourDistance(at(panel, centre + cv::Point2d(dx, dy)), style::kEstimate) < 120;
      }
    return count;
  };
  Eigen::Matrix2d tiny;
  tiny << 0.25, 0, 0, 0.25;  // 1 m at 2 sigma: well under a pixel here
  EXPECT_GT(yellowRing(tiny), 6);
}

TEST(ChaseRenderer, TheCaptionIsWrittenUnderTheMap) {
  const auto net = test::gridNetwork();
  auto textPixels = [&](const std::string& caption) {
    ChaseRenderer renderer(net, {1280, 720}, CameraMode::kFollow, 0.6, true);
    PanelScene scene = sceneAt({1000, 1000});
    scene.caption = caption;
    cv::Mat panel;
    renderer.render(scene, 1.0 / 30, panel);
    int count = 0;
    for (int y = panel.rows - 20; y < panel.rows; ++y)
      for (int x = panel.cols / 4; x < panel.cols * 3 / 4; ++x)
        count += colourDistance(panel.at<cv::Vec3b>(y, x), style::kTextDim) < 60;
    return count;
  };
  EXPECT_GT(textPixels("urban.net.xml.gz, seed 3, scenario default, nmpc"),
            10 * (textPixels("") + 5));
}

}  // namespace
}  // namespace standoff::render
