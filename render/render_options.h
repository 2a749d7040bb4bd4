#pragma once
// Options of a chase video: output, frame geometry, time scaling and camera behaviour.
#include <string>

namespace standoff::render {

enum class CameraMode {
  kFollow,        // follows the target, keeping the standoff circle and every UAV in view
  kWholeNetwork,  // fixed view of the whole road network
};

enum class EncoderChoice {
  kAuto,    // ffmpeg pipe when an ffmpeg binary is on PATH, else OpenCV's avc1 writer
  kFfmpeg,  // ffmpeg pipe only
  kOpenCv,  // OpenCV avc1 writer only
};

struct RenderOptions {
  std::string output_path = "chase.mp4";  // final video; written as a temporary, then renamed
  int width = 1280;                       // frame size in pixels; both even (yuv420p)
  int height = 720;
  double fps = 30;          // video frames per second
  double speed = 4;         // simulated seconds per video second
  std::string frames_dir;   // when not empty, every frame is also written there as PNG
  bool write_video = true;  // false: frames only (frames_dir or a custom FrameSink)
  CameraMode camera = CameraMode::kFollow;
  double camera_smoothing_s = 0.6;  // video seconds; critically damped centre and zoom
  double trail_s = 60;              // simulated seconds of UAV trail drawn
  bool show_inset = true;           // overview map of the whole network in the HUD
  EncoderChoice encoder = EncoderChoice::kAuto;
  int crf = 23;                     // x264 constant rate factor (ffmpeg route)
  std::string preset = "veryfast";  // x264 preset (ffmpeg route)

  // Empty when valid, else a message naming the first bad field.
  std::string validate() const;
  double frameInterval_s() const { return speed / fps; }  // simulated time between frames
};

}  // namespace standoff::render
