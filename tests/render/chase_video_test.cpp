#include "render/chase_video.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "render/synthetic_chase.h"

namespace standoff::render {
namespace {

// Keeps every frame, for comparison.
class CaptureSink : public FrameSink {
 public:
  explicit CaptureSink(std::vector<cv::Mat>* frames) : frames_(frames) {}
  void write(const cv::Mat& bgr) override { frames_->push_back(bgr.clone()); }
  void finish() override { finished = true; }
  bool finished = false;

 private:
  std::vector<cv::Mat>* frames_;
};

RenderOptions smallOptions() {
  RenderOptions options;
  options.width = 640;
  options.height = 360;
  options.fps = 10;
  options.speed = 2;
  options.write_video = false;
  return options;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(ChaseVideo, FramesFromTheCsvEqualFramesFromLiveSteps) {
  const auto net = test::gridNetwork();
  const auto rows = test::circlingRecording({"nmpc", "lvfg"}, 4.0);
  const RenderOptions options = smallOptions();

  std::vector<cv::Mat> live;
  {
    ChaseVideo video(net, options, {"nmpc", "lvfg"}, 500, std::make_unique<CaptureSink>(&live));
    for (const auto& step : groupByControlStep(rows))
      video.addStep(record::roundTripThroughText(step));
    video.finish();
  }

  const std::string path = ::testing::TempDir() + "/render_chase_video_rows.csv";
  {
    std::ofstream out(path);
    record::writeTimeseriesHeader(out);
    for (const auto& row : rows) record::writeTimeseriesRow(out, row);
  }
  std::vector<cv::Mat> offline;
  renderRecording(net, record::readTimeseries(path), options, 500, {},
                  std::make_unique<CaptureSink>(&offline));
  std::remove(path.c_str());

  ASSERT_EQ(live.size(), offline.size());
  ASSERT_GT(live.size(), 3u);
  for (std::size_t i = 0; i < live.size(); ++i)
    EXPECT_TRUE(identical(live[i], offline[i])) << "frame " << i;
}

TEST(ChaseVideo, ProducesOneFramePerGridTimeIncludingTheLast) {
  const auto net = test::gridNetwork();
  const auto rows = test::circlingRecording({"nmpc"}, 6.0);
  std::vector<cv::Mat> frames;
  const RenderOptions options = smallOptions();  // 0.2 s per frame over 6 s
  renderRecording(net, rows, options, 500, {}, std::make_unique<CaptureSink>(&frames));
  EXPECT_EQ(static_cast<int>(frames.size()), expectedFrameCount(0, 6, options));
  EXPECT_EQ(frames.size(), 31u);
}

TEST(ChaseVideo, InterpolatedFramesDifferFromStepFrames) {
  const auto net = test::gridNetwork();
  const auto rows = test::circlingRecording({"nmpc"}, 1.0);
  std::vector<cv::Mat> frames;
  renderRecording(net, rows, smallOptions(), 500, {}, std::make_unique<CaptureSink>(&frames));
  ASSERT_GE(frames.size(), 3u);
  EXPECT_FALSE(identical(frames[0], frames[1]));  // t = 0.0 and 0.2: between control steps
}

TEST(ChaseVideo, SideBySideFrameHasOnePanelPerLaw) {
  const auto net = test::gridNetwork();
  const auto rows = test::circlingRecording({"nmpc", "lvfg"}, 1.0);
  std::vector<cv::Mat> frames;
  RenderOptions options = smallOptions();
  options.width = 1280;
  options.height = 720;
  renderRecording(net, rows, options, 500, {}, std::make_unique<CaptureSink>(&frames));
  ASSERT_FALSE(frames.empty());
  const cv::Mat& f = frames.front();
  EXPECT_EQ(f.cols, 1280);
  // Each half has its own HUD: the two halves differ (different laws, different UAV positions).
  EXPECT_FALSE(identical(f(cv::Rect(0, 0, 640, 720)), f(cv::Rect(640, 0, 640, 720))));
}

TEST(ChaseVideo, WritesPngFramesWhenAsked) {
  const auto net = test::gridNetwork();
  RenderOptions options = smallOptions();
  options.frames_dir = ::testing::TempDir();
  renderRecording(net, test::circlingRecording({"nmpc"}, 0.4), options, 500);
  const std::string first = options.frames_dir + "/frame_000000.png";
  std::ifstream in(first);
  EXPECT_TRUE(in.good()) << first;
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d.png", i);
    std::remove((options.frames_dir + name).c_str());
  }
}

TEST(ChaseVideo, InvalidOptionsNameTheField) {
  const auto net = test::gridNetwork();
  RenderOptions options = smallOptions();
  options.width = 641;
  try {
    ChaseVideo video(net, options, {"nmpc"}, 500);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("width"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace standoff::render
