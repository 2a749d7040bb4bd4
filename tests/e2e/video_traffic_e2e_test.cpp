// The video shows the traffic the car drives in: the other vehicles and the traffic lights near
// the target are recorded in DIR/traffic.csv and DIR/signals.csv and drawn, live and when
// `standoff render` redraws the run.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "e2e/cli_harness.h"
#include "e2e/frames.h"
#include "record/traffic.h"
#include "render/road_style.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

TEST(VideoTraffic, TheOtherVehiclesAndTheLightsAreRecordedAndDrawnLiveAndWhenRedrawn) {
  const std::string base = freshDir("video_traffic");
  const std::string drive =
      "run --no-progress --seed 3 --duration 30 --set control.warmup_s=5 --video --size 640x360 ";
  const CliResult busy =
      runStandoff(drive + "--frames " + base + "/busy_frames --out " + base + "/busy");
  ASSERT_EQ(busy.exit_code, 0) << busy.err;
  const CliResult empty = runStandoff(drive + "--set traffic.period_s=0 --frames " + base +
                                      "/empty_frames --out " + base + "/empty");
  ASSERT_EQ(empty.exit_code, 0) << empty.err;

  const auto traffic = record::readTraffic(base + "/busy/traffic.csv");
  EXPECT_GT(traffic.size(), 100u);  // 60 control steps with a few cars within 300 m
  EXPECT_TRUE(record::readTraffic(base + "/empty/traffic.csv").empty());

  const long with_traffic = pixelsOf(render::style::kTraffic, base + "/busy_frames");
  const long without = pixelsOf(render::style::kTraffic, base + "/empty_frames");
  std::printf("    vehicle pixels with traffic %ld, without %ld\n", with_traffic, without);
  EXPECT_GT(with_traffic, 10 * (without + 100));

  // The bundled network's fixed-time lights around the car, as SUMO shows them, on the map.
  const auto lights = record::readSignals(base + "/busy/signals.csv");
  ASSERT_FALSE(lights.empty());
  for (const record::SignalRow& light : lights)
    EXPECT_EQ(light.state.find_first_not_of("rRyYgGsuoO"), std::string::npos) << light.state;
  EXPECT_GT(pixelsOf(render::style::kSignalGo, base + "/busy_frames"), 100);
  EXPECT_GT(pixelsOf(render::style::kSignalStop, base + "/busy_frames"), 100);

  // `standoff render` redraws the same frames from the record, traffic and lights included.
  const CliResult redrawn = runStandoff("render " + base + "/busy --size 640x360 --frames " + base +
                                        "/redrawn_frames --out " + base + "/redrawn.mp4");
  ASSERT_EQ(redrawn.exit_code, 0) << redrawn.err;
  const auto live = framesIn(base + "/busy_frames");
  const auto offline = framesIn(base + "/redrawn_frames");
  ASSERT_EQ(live.size(), offline.size());
  for (size_t i = 0; i < live.size(); i += 10)
    EXPECT_EQ(readFile(live[i]), readFile(offline[i])) << live[i];
}

}  // namespace
}  // namespace standoff::test
