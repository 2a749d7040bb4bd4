#pragma once
// The one rendering path for live and offline use: control steps in (the recorder's rows), video
// frames out. Frames are produced on a fixed time grid (speed / fps simulated seconds apart),
// interpolating between the recorded control steps, so `standoff render RUN_DIR` and
// `standoff run --video` give byte-identical frames when fed identical rows.
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "record/timeseries.h"
#include "record/traffic.h"
#include "render/chase_renderer.h"
#include "render/panel_scene.h"
#include "render/render_options.h"
#include "render/video_sink.h"
#include "sumo_net/road_network.h"

namespace standoff::render {

class ChaseVideo {
 public:
  // laws: one panel per law, left to right (e.g. {"nmpc", "lvfg"}). rd_m: desired standoff radius.
  // sink: where frames go; when null, a VideoSink on options.output_path (if write_video).
  // Throws std::invalid_argument naming the bad option, std::runtime_error when the video cannot
  // be started.
  ChaseVideo(const sumo_net::RoadNetwork& network, const RenderOptions& options,
             std::vector<std::string> laws, double rd_m, std::unique_ptr<FrameSink> sink = nullptr);
  ~ChaseVideo();  // without finish(): the video is aborted (no file under the final name)
  ChaseVideo(const ChaseVideo&) = delete;
  ChaseVideo& operator=(const ChaseVideo&) = delete;

  // All rows of one control step (every law, every UAV; one time), and the other vehicles near
  // the target then. Steps must come in time order.
  void addStep(const std::vector<record::TimeseriesRow>& rows,
               const record::StepTraffic& traffic = {});
  // Renders the frame at the last step's time (when on the grid) and publishes the video.
  void finish();

  int framesWritten() const { return frames_; }
  const cv::Mat& lastFrame() const { return frame_; }

 private:
  struct Step {
    double t = 0;
    std::map<std::string, std::vector<record::TimeseriesRow>> by_law;  // rows sorted by UAV index
    std::vector<record::TrafficRow> traffic;                           // sorted by id
    std::vector<record::SignalRow> signals;
  };
  double frameTime(int index) const;
  void renderFrame(const Step& a, const Step& b, double t);
  PanelScene buildScene(const std::string& law, const Step& a, const Step& b, double t) const;

  RenderOptions options_;
  std::vector<std::string> laws_;
  double rd_m_;
  std::vector<std::unique_ptr<ChaseRenderer>> panels_;
  // Where each traffic light's links start on the map: light id -> (link index, position).
  std::map<std::string, std::vector<std::pair<int, Eigen::Vector2d>>> light_links_;
  std::unique_ptr<FrameSink> sink_;
  bool have_previous_ = false;
  bool finished_ = false;
  Step previous_;
  double t0_ = 0;
  int next_frame_ = 0;
  int frames_ = 0;
  // Trail points (t, position) per law and UAV.
  std::map<std::string, std::map<int, std::deque<std::pair<double, Eigen::Vector2d>>>> trails_;
  cv::Mat frame_;
};

// Rows grouped by control step (time), in time order.
std::vector<std::vector<record::TimeseriesRow>> groupByControlStep(
    const std::vector<record::TimeseriesRow>& rows);

// The guidance laws of a recording, in order of first appearance.
std::vector<std::string> lawsInRecording(const std::vector<record::TimeseriesRow>& rows);

// Number of frames a recording spanning [t_first, t_last] gives.
int expectedFrameCount(double t_first, double t_last, const RenderOptions& options);

// Offline rendering of a recording: groups the rows (and the traffic rows, by time) into steps
// and feeds a ChaseVideo. laws empty: every law in the recording, side by side.
void renderRecording(const sumo_net::RoadNetwork& network,
                     const std::vector<record::TimeseriesRow>& rows, const RenderOptions& options,
                     double rd_m, std::vector<std::string> laws = {},
                     std::unique_ptr<FrameSink> sink = nullptr,
                     const std::vector<record::TrafficRow>& traffic = {},
                     const std::vector<record::SignalRow>& signals = {});

}  // namespace standoff::render
