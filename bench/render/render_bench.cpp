// Drawing one 1280x720 frame without encoding (target <= 2 ms, one panel or NMPC | LVFG side by
// side), and the encoder's share: (render + encode wall) / (encode-only wall) of the same frames.
#include <benchmark/benchmark.h>

#include <time.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "render/chase_renderer.h"
#include "render/chase_video.h"
#include "render/synthetic_chase.h"
#include "render/video_sink.h"
#include "sumo_net/road_network.h"

namespace {

using namespace standoff::render;
using standoff::record::TimeseriesRow;

// The bundled city when it can be read (set STANDOFF_BENCH_NET), else a synthetic grid.
const standoff::sumo_net::RoadNetwork& network() {
  static const standoff::sumo_net::RoadNetwork net = [] {
    const char* path = std::getenv("STANDOFF_BENCH_NET");
    if (path && *path) return standoff::sumo_net::loadRoadNetwork(path);
    return test::gridNetwork(16, 200);
  }();
  return net;
}

std::vector<TimeseriesRow> recording(double duration_s) {
  auto rows = test::circlingRecording({"nmpc", "lvfg"}, duration_s);
  const auto& b = network().boundary_m;
  const double dx = 0.5 * (b[0] + b[2]) - 1000, dy = 0.5 * (b[1] + b[3]) - 1000;
  for (auto& r : rows) {
    r.x += dx, r.y += dy, r.target_x += dx, r.target_y += dy, r.est_x += dx, r.est_y += dy;
  }
  return rows;
}

// 30 other vehicles around the target at every control step, as a busy street has them.
std::vector<standoff::record::TrafficRow> trafficAround(const std::vector<TimeseriesRow>& rows) {
  std::vector<standoff::record::TrafficRow> traffic;
  double last_t = -1;
  for (const TimeseriesRow& r : rows) {
    if (r.t == last_t) continue;
    last_t = r.t;
    for (int i = 0; i < 30; ++i) {
      const double angle = 0.21 * i + 0.02 * r.t, distance = 50 + 7.5 * i;
      traffic.push_back({r.t, "bg" + std::to_string(i), r.target_x + distance * std::cos(angle),
                         r.target_y + distance * std::sin(angle), angle + 1.57, 4.5});
    }
  }
  return traffic;
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

class NullSink : public FrameSink {
 public:
  void write(const cv::Mat&) override {}
  void finish() override {}
};

void drawOneFrame(benchmark::State& state, int laws) {
  RenderOptions options;
  options.write_video = false;
  options.speed = 1;
  std::vector<std::string> names =
      laws == 1 ? std::vector<std::string>{"nmpc"} : std::vector<std::string>{"nmpc", "lvfg"};
  const auto rows = recording(600);
  const auto steps = groupByControlStep(rows);
  ChaseVideo video(network(), options, names, 500, std::make_unique<NullSink>());
  std::size_t next = 0;
  const int frames_per_step = static_cast<int>(0.5 / options.frameInterval_s());
  const double cpu0 = threadCpuSeconds();
  for (auto _ : state) {
    // One control step gives frames_per_step frames; time per frame is what is reported.
    if (next >= steps.size()) next = 0, state.SkipWithError("recording exhausted");
    video.addStep(steps[next++]);
  }
  // Seconds per drawn frame (shown with an SI prefix: "1.2m" = 1.2 ms): wall, and this thread's
  // CPU time, which is what to compare on a shared, busy machine.
  const double frames = static_cast<double>(state.iterations()) * frames_per_step;
  state.counters["s_per_frame"] =
      benchmark::Counter(frames, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cpu_s_per_frame"] = (threadCpuSeconds() - cpu0) / frames;
}
void BM_DrawFrame1280x720_OneLaw(benchmark::State& s) { drawOneFrame(s, 1); }
void BM_DrawFrame1280x720_BothLaws(benchmark::State& s) { drawOneFrame(s, 2); }
BENCHMARK(BM_DrawFrame1280x720_OneLaw)
    ->Iterations(400)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_DrawFrame1280x720_BothLaws)
    ->Iterations(400)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Render + encode vs encode-only of the same 300 frames (ffmpeg libx264 veryfast), with the
// traffic around the car and the caption drawn.
void BM_RenderAndEncode300(benchmark::State& state) {
  const auto rows = recording(50);  // 300 frames at speed 5, 30 fps
  const auto traffic = trafficAround(rows);
  RenderOptions options;
  options.speed = 5;
  options.output_path = "/tmp/render_bench.mp4";
  options.caption = "bench.net.xml, seed 1, scenario default";
  for (auto _ : state) renderRecording(network(), rows, options, 500, {}, nullptr, traffic);
}
void BM_EncodeOnly300(benchmark::State& state) {
  const auto rows = recording(50);
  RenderOptions options;
  options.speed = 5;
  options.write_video = false;
  std::vector<cv::Mat> frames;
  class Keep : public FrameSink {
   public:
    explicit Keep(std::vector<cv::Mat>* f) : f_(f) {}
    void write(const cv::Mat& m) override { f_->push_back(m.clone()); }
    void finish() override {}
    std::vector<cv::Mat>* f_;
  };
  renderRecording(network(), rows, options, 500, {}, std::make_unique<Keep>(&frames));
  for (auto _ : state) {
    VideoSinkOptions video;
    video.path = "/tmp/render_bench_encode.mp4";
    VideoSink sink(video);
    for (const auto& f : frames) sink.write(f);
    sink.finish();
  }
}
BENCHMARK(BM_RenderAndEncode300)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EncodeOnly300)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
