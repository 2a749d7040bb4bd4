#pragma once
// The video and the figures of a run are drawn by render/ (OpenCV, matplotlib); the simulation
// only hands them the record. The app plugs the renderer in through this seam, so cosim does not
// depend on render and compiles without OpenCV.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "record/timeseries.h"
#include "record/traffic.h"
#include "sumo_net/road_network.h"

namespace standoff::cosim {

struct VideoRequest {
  std::string path;  // empty: no video
  int width = 1280, height = 720;
  double fps = 30;
  double speed = 4;  // simulated seconds per video second
  std::string frames_dir;
  bool whole_network = false;
  std::string caption;  // network, seed, scenario (the run fills it in)
  // The footprints of radar.occlusion's buildings, to draw (the run fills them in).
  std::vector<std::vector<Eigen::Vector2d>> buildings;
};

// A video drawn while the chase runs, from each control step's rows.
class LiveVideo {
 public:
  virtual ~LiveVideo() = default;
  // One control step: its timeseries rows and the traffic around the target then.
  virtual void addStep(const std::vector<record::TimeseriesRow>& rows,
                       const record::StepTraffic& traffic) = 0;
  virtual void finish() = 0;  // publishes the video at the path it was started with
};

// The caption of a run's video, the same live and when `standoff render` redraws it.
inline std::string videoCaption(const std::string& network_file, unsigned long long seed,
                                const std::string& scenario) {
  return network_file + ", seed " + std::to_string(seed) + ", scenario " + scenario;
}

struct Renderer {
  // "" when the video options are usable for `duration_s` of simulation, else the problem.
  std::function<std::string(const VideoRequest&, double duration_s)> check_video;
  // Starts a live video of the given laws at `path` (whatever the request's path says).
  std::function<std::unique_ptr<LiveVideo>(const sumo_net::RoadNetwork&, const VideoRequest&,
                                           const std::string& path,
                                           const std::vector<std::string>& laws, double rd)>
      start_video;
  // Draws the paper's figures of the run in run_dir (its timeseries.csv) into out_dir.
  std::function<void(const std::string& run_dir, const std::string& out_dir)> write_figures;
};

}  // namespace standoff::cosim
