#include "render/chase_video.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "render/road_style.h"

namespace standoff::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTimeEpsilon = 1e-9;

double lerp(double a, double b, double w) { return a + (b - a) * w; }
Eigen::Vector2d lerp(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w) {
  return a + (b - a) * w;
}
double lerpAngle(double a, double b, double w) {
  double d = std::remainder(b - a, 2 * kPi);  // shortest way round
  return a + d * w;
}

// Writes every frame to the video (if any) and to PNG files (if asked).
class TeeSink : public FrameSink {
 public:
  // --frames DIR is checked to be creatable before the run; it is created here, once.
  TeeSink(std::unique_ptr<FrameSink> video, std::string frames_dir)
      : video_(std::move(video)), frames_dir_(std::move(frames_dir)) {
    std::error_code error;
    if (!frames_dir_.empty()) std::filesystem::create_directories(frames_dir_, error);
    if (error) throw std::runtime_error(frames_dir_ + ": cannot create it: " + error.message());
  }
  void write(const cv::Mat& bgr) override {
    if (video_) video_->write(bgr);
    if (!frames_dir_.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%06d.png", count_);
      const std::string path = frames_dir_ + name;
      if (!cv::imwrite(path, bgr)) throw std::runtime_error(path + ": cannot write frame");
    }
    ++count_;
  }
  void finish() override {
    if (video_) video_->finish();
  }

 private:
  std::unique_ptr<FrameSink> video_;
  std::string frames_dir_;
  int count_ = 0;
};

}  // namespace

ChaseVideo::ChaseVideo(const sumo_net::RoadNetwork& network, const RenderOptions& options,
                       std::vector<std::string> laws, double rd_m, std::unique_ptr<FrameSink> sink)
    : options_(options), laws_(std::move(laws)), rd_m_(rd_m) {
  if (const std::string bad = options_.validate(); !bad.empty()) {
    throw std::invalid_argument("render options: " + bad);
  }
  if (laws_.empty()) throw std::invalid_argument("render: no guidance law to show");
  if (!(rd_m_ > 0)) throw std::invalid_argument("render: standoff radius must be positive");
  const int n = static_cast<int>(laws_.size());
  // Equal panels; the frame width is even, each panel gets its share (last takes the remainder).
  for (int i = 0; i < n; ++i) {
    const int x0 = options_.width * i / n, x1 = options_.width * (i + 1) / n;
    panels_.push_back(std::make_unique<ChaseRenderer>(network, cv::Size(x1 - x0, options_.height),
                                                      options_.camera, options_.camera_smoothing_s,
                                                      options_.show_inset, options_.buildings));
  }
  if (!sink && options_.write_video) {
    VideoSinkOptions video;
    video.path = options_.output_path;
    video.size = {options_.width, options_.height};
    video.fps = options_.fps;
    video.crf = options_.crf;
    video.preset = options_.preset;
    video.encoder = options_.encoder;
    sink = std::make_unique<VideoSink>(video);
  }
  sink_ = std::make_unique<TeeSink>(std::move(sink), options_.frames_dir);
  // A controlled link starts where its internal lane does (the links out of one lane fan out
  // there), or at its lane's end in a network without internal lanes.
  std::map<std::string, const sumo_net::Lane*> lanes;
  for (const sumo_net::Edge& edge : network.edges)
    for (const sumo_net::Lane& lane : edge.lanes) lanes[lane.id] = &lane;
  for (const sumo_net::Connection& c : network.connections) {
    if (c.tl.empty() || c.link_index < 0) continue;
    const auto via = c.via.empty() ? lanes.end() : lanes.find(c.via);
    if (via != lanes.end() && !via->second->shape.empty()) {
      light_links_[c.tl].emplace_back(c.link_index, via->second->shape.front());
      continue;
    }
    const auto from = lanes.find(c.fromLaneId());
    if (from != lanes.end() && !from->second->shape.empty())
      light_links_[c.tl].emplace_back(c.link_index, from->second->shape.back());
  }
  frame_.create(options_.height, options_.width, CV_8UC3);
}

ChaseVideo::~ChaseVideo() = default;  // the sinks' destructors abort an unfinished video

double ChaseVideo::frameTime(int index) const {
  return t0_ + index * options_.frameInterval_s();  // not accumulated: no drift
}

void ChaseVideo::addStep(const std::vector<record::TimeseriesRow>& rows,
                         const record::StepTraffic& traffic) {
  if (finished_) throw std::logic_error("ChaseVideo::addStep after finish");
  if (rows.empty()) return;
  Step step;
  step.t = rows.front().t;
  step.traffic = traffic.vehicles;
  step.signals = traffic.signals;
  std::sort(step.traffic.begin(), step.traffic.end(),
            [](const record::TrafficRow& a, const record::TrafficRow& b) { return a.id < b.id; });
  for (const auto& row : rows) step.by_law[row.guidance].push_back(row);
  for (auto& [law, law_rows] : step.by_law) {
    std::stable_sort(law_rows.begin(), law_rows.end(),
                     [](const record::TimeseriesRow& a, const record::TimeseriesRow& b) {
                       return a.uav < b.uav;
                     });
    for (const auto& row : law_rows) {
      auto& trail = trails_[law][row.uav];
      trail.emplace_back(row.t, Eigen::Vector2d(row.x, row.y));
      while (!trail.empty() && trail.front().first < row.t - options_.trail_s - 1.0)
        trail.pop_front();
    }
  }
  if (!have_previous_) {
    t0_ = step.t;
    have_previous_ = true;
  } else {
    if (step.t <= previous_.t)
      throw std::invalid_argument("ChaseVideo::addStep: time went backwards");
    while (frameTime(next_frame_) < step.t - kTimeEpsilon) {
      renderFrame(previous_, step, frameTime(next_frame_));
      ++next_frame_;
    }
  }
  previous_ = std::move(step);
}

void ChaseVideo::finish() {
  if (finished_) return;
  finished_ = true;
  if (have_previous_) {
    while (frameTime(next_frame_) <= previous_.t + kTimeEpsilon) {
      renderFrame(previous_, previous_, frameTime(next_frame_));
      ++next_frame_;
    }
  }
  sink_->finish();
}

PanelScene ChaseVideo::buildScene(const std::string& law, const Step& a, const Step& b,
                                  double t) const {
  PanelScene scene;
  scene.law = law;
  scene.t = t;
  scene.standoff_radius_m = rd_m_;
  if (!options_.caption.empty()) scene.caption = options_.caption + ", " + law;
  const auto ia = a.by_law.find(law);
  if (ia == a.by_law.end() || ia->second.empty()) return scene;
  const auto ib = b.by_law.find(law);
  const std::vector<record::TimeseriesRow>& rows_a = ia->second;
  const std::vector<record::TimeseriesRow>* rows_b = ib != b.by_law.end() ? &ib->second : nullptr;
  const double w = b.t > a.t ? std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0) : 0.0;

  auto partner = [&](const record::TimeseriesRow& ra) -> const record::TimeseriesRow& {
    if (rows_b) {
      for (const auto& rb : *rows_b) {
        if (rb.uav == ra.uav) return rb;
      }
    }
    return ra;  // the UAV has no row in the next step: hold
  };

  // Target truth and the estimate (from the first UAV still flying: its fused track).
  const record::TimeseriesRow* reference = &rows_a.front();
  for (const auto& r : rows_a) {
    if (!r.lost) {
      reference = &r;
      break;
    }
  }
  const record::TimeseriesRow& ra = *reference;
  const record::TimeseriesRow& rb = partner(ra);
  scene.target_position = lerp({ra.target_x, ra.target_y}, {rb.target_x, rb.target_y}, w);
  scene.target_velocity = lerp({ra.target_vx, ra.target_vy}, {rb.target_vx, rb.target_vy}, w);
  scene.target_heading = scene.target_velocity.norm() > 0.5
                             ? std::atan2(scene.target_velocity.y(), scene.target_velocity.x())
                             : lerpAngle(ra.target_heading, rb.target_heading, w);
  scene.estimate = lerp({ra.est_x, ra.est_y}, {rb.est_x, rb.est_y}, w);
  scene.estimate_covariance << lerp(ra.est_pxx, rb.est_pxx, w), lerp(ra.est_pxy, rb.est_pxy, w),
      lerp(ra.est_pxy, rb.est_pxy, w), lerp(ra.est_pyy, rb.est_pyy, w);
  scene.phase_deg = lerp(ra.phase_deg, rb.phase_deg, w);
  if (!std::isfinite(scene.estimate.x()) || !std::isfinite(scene.estimate.y())) {
    scene.estimate = scene.target_position;  // no track yet: centre on the truth
  }

  // The other vehicles, moved between the steps when both know them (by id).
  for (const record::TrafficRow& va : a.traffic) {
    const auto next = std::lower_bound(
        b.traffic.begin(), b.traffic.end(), va.id,
        [](const record::TrafficRow& v, const std::string& id) { return v.id < id; });
    const record::TrafficRow& vb = next != b.traffic.end() && next->id == va.id ? *next : va;
    scene.traffic.push_back(
        {lerp({va.x, va.y}, {vb.x, vb.y}, w), lerpAngle(va.heading, vb.heading, w), va.length_m});
  }

  // The lights as the earlier step shows them (they switch at whole seconds, not in between).
  for (const record::SignalRow& light : a.signals) {
    const auto links = light_links_.find(light.tls);
    if (links == light_links_.end()) continue;
    for (const auto& [index, position] : links->second)
      if (index >= 0 && index < static_cast<int>(light.state.size()))
        scene.signals.push_back({position, light.state[static_cast<size_t>(index)]});
  }

  const auto law_trails = trails_.find(law);
  for (const auto& row : rows_a) {
    const record::TimeseriesRow& next = partner(row);
    UavScene uav;
    uav.index = row.uav;
    uav.position = lerp({row.x, row.y}, {next.x, next.y}, row.lost ? 0.0 : w);
    uav.heading = lerpAngle(row.psi, next.psi, row.lost ? 0.0 : w);
    uav.lost = row.lost;
    uav.measured = row.measured;
    uav.blocked = row.blocked;
    uav.standoff_error_m = lerp(row.standoff_error_m, next.standoff_error_m, w);
    if (law_trails != trails_.end()) {
      const auto trail = law_trails->second.find(row.uav);
      if (trail != law_trails->second.end()) {
        for (const auto& [tp, p] : trail->second) {
          if (tp <= t + kTimeEpsilon && tp >= t - options_.trail_s) uav.trail.push_back(p);
        }
      }
    }
    uav.trail.push_back(uav.position);
    scene.uavs.push_back(std::move(uav));
  }
  return scene;
}

void ChaseVideo::renderFrame(const Step& a, const Step& b, double t) {
  const double dt_video = 1.0 / options_.fps;
  const int n = static_cast<int>(panels_.size());
  for (int i = 0; i < n; ++i) {
    const int x0 = options_.width * i / n, x1 = options_.width * (i + 1) / n;
    // Drawn in place: a separate panel image would cost a full-frame copy per frame.
    cv::Mat target = frame_(cv::Rect(x0, 0, x1 - x0, options_.height));
    panels_[i]->render(buildScene(laws_[i], a, b, t), dt_video, target);
    if (i > 0) cv::line(frame_, {x0, 0}, {x0, options_.height - 1}, cv::Scalar(110, 110, 110), 2);
  }
  sink_->write(frame_);
  ++frames_;
}

std::vector<std::vector<record::TimeseriesRow>> groupByControlStep(
    const std::vector<record::TimeseriesRow>& rows) {
  std::map<double, std::vector<record::TimeseriesRow>> by_time;
  for (const auto& row : rows) by_time[row.t].push_back(row);
  std::vector<std::vector<record::TimeseriesRow>> steps;
  steps.reserve(by_time.size());
  for (auto& [t, step] : by_time) steps.push_back(std::move(step));
  return steps;
}

std::vector<std::string> lawsInRecording(const std::vector<record::TimeseriesRow>& rows) {
  std::vector<std::string> laws;
  for (const auto& row : rows) {
    if (std::find(laws.begin(), laws.end(), row.guidance) == laws.end())
      laws.push_back(row.guidance);
  }
  return laws;
}

int expectedFrameCount(double t_first, double t_last, const RenderOptions& options) {
  if (t_last < t_first) return 0;
  return static_cast<int>(
             std::floor((t_last - t_first + kTimeEpsilon) / options.frameInterval_s())) +
         1;
}

void renderRecording(const sumo_net::RoadNetwork& network,
                     const std::vector<record::TimeseriesRow>& rows, const RenderOptions& options,
                     double rd_m, std::vector<std::string> laws, std::unique_ptr<FrameSink> sink,
                     const std::vector<record::TrafficRow>& traffic,
                     const std::vector<record::SignalRow>& signals) {
  if (laws.empty()) laws = lawsInRecording(rows);
  if (rows.empty()) throw std::invalid_argument("render: the recording has no rows");
  std::map<double, record::StepTraffic> traffic_at;
  for (const record::TrafficRow& v : traffic) traffic_at[v.t].vehicles.push_back(v);
  for (const record::SignalRow& light : signals) traffic_at[light.t].signals.push_back(light);
  static const record::StepTraffic none;
  ChaseVideo video(network, options, laws, rd_m, std::move(sink));
  for (const auto& step : groupByControlStep(rows)) {
    const auto at = traffic_at.find(step.front().t);
    video.addStep(step, at != traffic_at.end() ? at->second : none);
  }
  video.finish();
}

}  // namespace standoff::render
