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
  if (!(speed > 0 && std::isfinite(speed))) return "speed: must be a positive number";
  if (!(camera_smoothing_s >= 0 && std::isfinite(camera_smoothing_s))) {
    return "camera_smoothing_s: must be >= 0";
  }
  if (!(trail_s >= 0 && std::isfinite(trail_s))) return "trail_s: must be >= 0";
  if (crf < 0 || crf > 51) return "crf: must be in [0, 51]";
  if (preset.empty()) return "preset: must not be empty";
  if (write_video && output_path.empty()) return "output_path: must not be empty";
  return {};
}

}  // namespace standoff::render
