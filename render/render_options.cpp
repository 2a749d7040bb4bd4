#include "render/render_options.h"

#include <cmath>

namespace standoff::render {

std::string RenderOptions::validate() const {
  if (width < 160 || width > 7680 || width % 2 != 0) {
    return "width: must be an even number of pixels in [160, 7680]";
  }
  if (height < 120 || height > 4320 || height % 2 != 0) {
    return "height: must be an even number of pixels in [120, 4320]";
  }
  if (!(fps > 0 && fps <= 240)) return "fps: must be in (0, 240]";
  if (!(speed >= 1e-3 && speed <= 1e5))
    return "speed: must be in [0.001, 100000] simulated seconds per video second (--speed)";
  if (!(camera_smoothing_s >= 0 && std::isfinite(camera_smoothing_s))) {
    return "camera_smoothing_s: must be >= 0";
  }
  if (!(trail_s >= 0 && std::isfinite(trail_s))) return "trail_s: must be >= 0";
  if (crf < 0 || crf > 51) return "crf: must be in [0, 51]";
  if (preset.empty()) return "preset: must not be empty";
  if (write_video && output_path.empty()) return "output_path: must not be empty";
  return {};
}

std::string RenderOptions::validateFrameCount(double simulated_s) const {
  const double frames = simulated_s / frameInterval_s();
  if (!(frames <= kMaxFrames)) {
    return "speed: " + std::to_string(simulated_s) + " simulated s at --speed " +
           std::to_string(speed) + " and --fps " + std::to_string(fps) + " would make " +
           std::to_string(frames) + " frames (at most 250000); raise --speed or lower --fps";
  }
  if (!(frames >= 1)) {
    return "speed: " + std::to_string(simulated_s) + " simulated s at --speed " +
           std::to_string(speed) + " would not fill a single frame; lower --speed";
  }
  return {};
}

}  // namespace standoff::render
