#pragma once
// Options of a chase video: output, frame geometry, time scaling and camera behaviour.
#include <string>
#include <vector>

#include <Eigen/Core>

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

// A video longer than this (~2.3 h at 30 fps) is a mistake in --speed or --fps, not a wish.
constexpr double kMaxFrames = 250000;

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
  // The caption line under each panel ("urban.net.xml.gz, seed 3, scenario default"); the
  // panel's law is appended. Empty: no caption.
  std::string caption;
  // Building footprints to draw (the run's radar.occlusion buildings); empty: none.
  std::vector<std::vector<Eigen::Vector2d>> buildings;

  // Empty when valid, else a message naming the first bad field.
  std::string validate() const;
  // Empty when a video of `simulated_s` seconds has a sane number of frames (1..kMaxFrames),
  // else a message naming --speed/--fps. Checked before anything is simulated or drawn.
  std::string validateFrameCount(double simulated_s) const;
  double frameInterval_s() const { return speed / fps; }  // simulated time between frames
};

}  // namespace standoff::render
