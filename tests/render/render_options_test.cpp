#include "render/render_options.h"

#include <gtest/gtest.h>

namespace standoff::render {
namespace {

TEST(RenderOptions, ExtremeSpeedsAreRefused) {
  RenderOptions o;
  EXPECT_EQ(o.validate(), "");
  for (double speed : {1e-9, 0.0, -1.0, 1e12}) {
    o.speed = speed;
    EXPECT_EQ(o.validate().rfind("speed:", 0), 0u) << speed << ": " << o.validate();
  }
}

TEST(RenderOptions, FrameCountIsBounded) {
  RenderOptions o;  // 30 fps, 4 simulated s per video s: 7.5 frames per simulated s
  EXPECT_EQ(o.validateFrameCount(600), "");
  EXPECT_EQ(o.validateFrameCount(1e6).rfind("speed:", 0), 0u);  // 7.5 million frames
  o.speed = 1e-3;
  EXPECT_EQ(o.validateFrameCount(600).rfind("speed:", 0), 0u);  // 18 million frames
  o.speed = 1e5;
  EXPECT_EQ(o.validateFrameCount(20).rfind("speed:", 0), 0u);  // not one frame
  o.speed = 4;
  o.fps = 240;
  EXPECT_EQ(o.validateFrameCount(4000), "");  // exactly 240000 frames
}

}  // namespace
}  // namespace standoff::render
