#pragma once
// Encodes BGR frames to an H.264 mp4: raw frames piped to an ffmpeg child (libx264, yuv420p,
// faststart), or OpenCV's avc1 writer plus a faststart remux when no ffmpeg binary is on PATH.
// The video is written under a temporary name in the same directory and renamed only by finish(),
// so a killed or aborted render never leaves a corrupt file under the final name.
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "common/atomic_file.h"
#include "common/subprocess.h"
#include "render/render_options.h"

namespace standoff::render {

// Where rendered frames go: a video, PNG files, a test's capture.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void write(const cv::Mat& bgr) = 0;  // CV_8UC3, the sink's frame size
  virtual void finish() = 0;                   // flush and publish the result
};

struct VideoSinkOptions {
  std::string path;  // final mp4 path
  cv::Size size{1280, 720};
  double fps = 30;
  int crf = 23;                     // x264 constant rate factor (ffmpeg route)
  std::string preset = "veryfast";  // x264 preset (ffmpeg route)
  EncoderChoice encoder = EncoderChoice::kAuto;
};

class VideoSink : public FrameSink {
 public:
  // Starts the encoder. Throws std::runtime_error naming the path when no encoder can be started.
  explicit VideoSink(const VideoSinkOptions& options);
  ~VideoSink() override;  // without finish(): abort()
  VideoSink(const VideoSink&) = delete;
  VideoSink& operator=(const VideoSink&) = delete;

  // Throws std::runtime_error (naming the path and ffmpeg's message) when the encoder has failed.
  void write(const cv::Mat& bgr) override;
  // Closes the encoder, waits for it, renames the temporary file to the final path. Throws on
  // encoder failure (the temporary is removed).
  void finish() override;
  // Stops the encoder and removes the temporary file; the final path is left untouched.
  void abort() noexcept;

  const std::string& temporaryPath() const { return video_.temporaryPath(); }
  bool usesFfmpeg() const { return uses_ffmpeg_; }
  int framesWritten() const { return frames_; }

 private:
  void startFfmpeg(const std::string& ffmpeg);
  std::string ffmpegLog() const;
  // Ends ffmpeg's input and waits for it (kill: SIGKILL first); the exit it returns.
  common::ProcessExit closeFfmpeg(bool kill);

  VideoSinkOptions options_;
  common::AtomicFile video_;  // the encoder writes its temporary; finish() commits it
  std::string log_path_;
  common::Subprocess ffmpeg_;  // running while frames are piped to it
  bool uses_ffmpeg_ = false;
  cv::VideoWriter writer_;
  int frames_ = 0;
  bool done_ = false;
};

// Rewrites an mp4 so that its index (moov) precedes the media data (browsers can start playing
// before the whole file arrived), patching the chunk offsets. Returns false with `error` set when
// the file is not a well-formed mp4; an already fast-started file is copied unchanged.
bool faststartMp4(const std::string& input_path, const std::string& output_path,
                  std::string* error);

}  // namespace standoff::render
