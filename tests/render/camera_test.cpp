#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace standoff::render {
namespace {

TEST(CameraView, PixelAndWorldAreInverse) {
  const CameraView view = CameraView::centredOn({1000, -250}, 1.7, {640, 360});
  const Eigen::Vector2d world(1234.5, -100.25);
  const Eigen::Vector2d back = view.toWorld(view.toPixel(world));
  EXPECT_NEAR(back.x(), world.x(), 1e-9);
  EXPECT_NEAR(back.y(), world.y(), 1e-9);
}

TEST(CameraView, CentreMapsToImageCentreAndNorthIsUp) {
  const CameraView view = CameraView::centredOn({50, 60}, 2.0, {641, 361});
  const cv::Point2d centre = view.toPixel({50, 60});
  EXPECT_NEAR(centre.x, 320, 1e-9);
  EXPECT_NEAR(centre.y, 180, 1e-9);
  EXPECT_LT(view.toPixel({50, 80}).y, centre.y);  // north (+y) is up the image
  EXPECT_GT(view.toPixel({70, 60}).x, centre.x);  // east (+x) is right
}

TEST(CriticallyDamped, ApproachesAStepGoalWithoutOvershoot) {
  CriticallyDamped smooth(0.5);
  smooth.reset(0);
  double previous = 0;
  for (int i = 0; i < 300; ++i) {
    const double value = smooth.update(10, 1.0 / 30);
    EXPECT_GE(value, previous - 1e-12);
    EXPECT_LE(value, 10 + 1e-9);
    previous = value;
  }
  EXPECT_NEAR(previous, 10, 1e-3);
}

TEST(FollowCamera, KeepsStandoffCircleAndUavsInViewWhileTargetMoves) {
  const cv::Size viewport(1280, 616);
  FollowCamera camera(viewport, 0.6, 28);
  for (int frame = 0; frame < 600; ++frame) {
    const double t = frame * 4.0 / 30;
    const Eigen::Vector2d target(15 * t, 3 * t);
    const Eigen::Vector2d uav =
        target + 520 * Eigen::Vector2d(std::cos(0.06 * t), std::sin(0.06 * t));
    const CameraView view = camera.update(target, 500, {target, uav}, 1.0 / 30);
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(target + Eigen::Vector2d(500, 0)),
                                     Eigen::Vector2d(target - Eigen::Vector2d(0, 500)), uav}) {
      const cv::Point2d px = view.toPixel(p);
      ASSERT_GE(px.x, 0) << "frame " << frame;
      ASSERT_LT(px.x, viewport.width) << "frame " << frame;
      ASSERT_GE(px.y, 0) << "frame " << frame;
      ASSERT_LT(px.y, viewport.height) << "frame " << frame;
    }
  }
}

TEST(FollowCamera, ZoomStaysConstantInSteadyTracking) {
  FollowCamera camera({1280, 616}, 0.6, 28);
  double last_scale = 0;
  for (int frame = 0; frame < 400; ++frame) {
    const double t = frame * 4.0 / 30;
    const Eigen::Vector2d target(15 * t, 0);
    const Eigen::Vector2d uav =
        target + 500 * Eigen::Vector2d(std::cos(0.06 * t), std::sin(0.06 * t));
    const CameraView view = camera.update(target, 500, {target, uav, 2 * target - uav}, 1.0 / 30);
    if (frame > 200) {
      EXPECT_NEAR(view.m_per_px, last_scale, 1e-6 * last_scale);
    }
    last_scale = view.m_per_px;
  }
}

}  // namespace
}  // namespace standoff::render
