#include "app/video_renderer.h"

#include "render/chase_video.h"
#include "render/figures.h"

namespace standoff::app {
namespace {

render::RenderOptions renderOptions(const cosim::VideoRequest& v) {
  render::RenderOptions ro;
  ro.output_path = v.path;
  ro.width = v.width;
  ro.height = v.height;
  ro.fps = v.fps;
  ro.speed = v.speed;
  ro.frames_dir = v.frames_dir;
  if (v.whole_network) ro.camera = render::CameraMode::kWholeNetwork;
  ro.caption = v.caption;
  ro.buildings = v.buildings;
  return ro;
}

class LiveChaseVideo : public cosim::LiveVideo {
 public:
  LiveChaseVideo(const sumo_net::RoadNetwork& network, const render::RenderOptions& options,
                 const std::vector<std::string>& laws, double rd)
      : video_(network, options, laws, rd) {}
  void addStep(const std::vector<record::TimeseriesRow>& rows,
               const record::StepTraffic& traffic) override {
    video_.addStep(rows, traffic);
  }
  void finish() override { video_.finish(); }

 private:
  render::ChaseVideo video_;
};

}  // namespace

cosim::Renderer chaseRenderer() {
  cosim::Renderer r;
  r.check_video = [](const cosim::VideoRequest& v, double duration_s) {
    const render::RenderOptions ro = renderOptions(v);
    std::string bad = ro.validate();
    // The frame count is known before the run: refuse millions of frames (or none) now.
    if (bad.empty()) bad = ro.validateFrameCount(duration_s);
    return bad;
  };
  r.start_video = [](const sumo_net::RoadNetwork& network, const cosim::VideoRequest& v,
                     const std::string& path, const std::vector<std::string>& laws, double rd) {
    render::RenderOptions ro = renderOptions(v);
    ro.output_path = path;
    return std::unique_ptr<cosim::LiveVideo>(new LiveChaseVideo(network, ro, laws, rd));
  };
  r.write_figures = [](const std::string& run_dir, const std::string& out_dir) {
    render::writeFigures(run_dir, out_dir);
  };
  return r;
}

}  // namespace standoff::app
