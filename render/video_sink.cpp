#include "render/video_sink.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace standoff::render {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// --- mp4 boxes (ISO/IEC 14496-12): just enough to move moov before mdat ---
std::uint64_t be(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}
void putBe(unsigned char* p, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i, v >>= 8) p[i] = static_cast<unsigned char>(v & 0xff);
}

struct Box {
  std::size_t begin, header, end;  // [begin, end) whole box; payload at begin + header
  std::string type;
};

bool parseBoxes(const std::string& data, std::size_t begin, std::size_t end,
                std::vector<Box>& out) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  std::size_t at = begin;
  while (at < end) {
    if (end - at < 8) return false;
    std::uint64_t size = be(bytes + at, 4);
    std::size_t header = 8;
    if (size == 1) {
      if (end - at < 16) return false;
      size = be(bytes + at + 8, 8);
      header = 16;
    } else if (size == 0) {
      size = end - at;
    }
    if (size < header || size > end - at) return false;
    out.push_back({at, header, at + static_cast<std::size_t>(size), data.substr(at + 4, 4)});
    at += static_cast<std::size_t>(size);
  }
  return true;
}

// Adds `delta` to every chunk offset (stco/co64) below `box`.
bool shiftChunkOffsets(std::string& data, const Box& box, std::uint64_t delta) {
  static const char* containers[] = {"moov", "trak", "mdia", "minf", "stbl", "edts", "dinf"};
  std::vector<Box> children;
  if (!parseBoxes(data, box.begin + box.header, box.end, children)) return false;
  auto* bytes = reinterpret_cast<unsigned char*>(data.data());
  for (const Box& child : children) {
    const std::size_t payload = child.begin + child.header;
    if (child.type == "stco" || child.type == "co64") {
      const int width = child.type == "stco" ? 4 : 8;
      if (child.end - payload < 8) return false;
      const std::uint64_t count = be(bytes + payload + 4, 4);
      if (count * width > child.end - payload - 8) return false;
      for (std::uint64_t i = 0; i < count; ++i) {
        unsigned char* entry = bytes + payload + 8 + i * width;
        const std::uint64_t shifted = be(entry, width) + delta;
        if (width == 4 && shifted > 0xffffffffull) return false;  // would need co64
        putBe(entry, shifted, width);
      }
    } else {
      for (const char* c : containers) {
        if (child.type == c && !shiftChunkOffsets(data, child, delta)) return false;
      }
    }
  }
  return true;
}

}  // namespace

bool faststartMp4(const std::string& input_path, const std::string& output_path,
                  std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = input_path + ": " + what;
    return false;
  };
  std::string data = readFile(input_path);
  if (data.empty()) return fail("empty or unreadable");
  std::vector<Box> top;
  if (!parseBoxes(data, 0, data.size(), top)) return fail("not a well-formed mp4 (box sizes)");
  int moov = -1, first_mdat = -1;
  for (int i = 0; i < static_cast<int>(top.size()); ++i) {
    if (top[i].type == "moov" && moov < 0) moov = i;
    if (top[i].type == "mdat" && first_mdat < 0) first_mdat = i;
  }
  if (moov < 0) return fail("no moov box");
  std::string result;
  if (first_mdat < 0 || moov < first_mdat) {
    result = data;  // already fast-started
  } else {
    // Moving moov in front of mdat shifts every media byte by moov's size.
    if (!shiftChunkOffsets(data, top[moov], top[moov].end - top[moov].begin)) {
      return fail("cannot patch chunk offsets");
    }
    result.reserve(data.size());
    for (int i = 0; i < static_cast<int>(top.size()); ++i) {
      if (i == first_mdat) result.append(data, top[moov].begin, top[moov].end - top[moov].begin);
      if (i != moov) result.append(data, top[i].begin, top[i].end - top[i].begin);
    }
  }
  // Whole or not at all, so that the output may be the input itself (read completely above).
  try {
    common::writeFileAtomically(output_path, result);
  } catch (const common::WriteError&) {
    return fail("cannot write " + output_path);
  }
  return true;
}

VideoSink::VideoSink(const VideoSinkOptions& options) : options_(options), video_(options.path) {
  if (options_.size.width <= 0 || options_.size.height <= 0 || options_.size.width % 2 ||
      options_.size.height % 2) {
    throw std::runtime_error(options_.path + ": frame size must be positive and even");
  }
  const std::string ffmpeg =
      options_.encoder == EncoderChoice::kOpenCv ? std::string() : common::findOnPath("ffmpeg");
  if (!ffmpeg.empty()) {
    startFfmpeg(ffmpeg);
    return;
  }
  if (options_.encoder == EncoderChoice::kFfmpeg) {
    throw std::runtime_error(options_.path + ": cannot encode video: no ffmpeg on PATH");
  }
  // The temporary ends in .mp4 (common::AtomicFile keeps the extension): OpenCV picks the
  // container by it.
  writer_.open(temporaryPath(), cv::VideoWriter::fourcc('a', 'v', 'c', '1'), options_.fps,
               options_.size, true);
  if (!writer_.isOpened()) {
    throw std::runtime_error(options_.path +
                             ": cannot encode video: no ffmpeg on PATH and OpenCV's avc1 (H.264) "
                             "writer does not open");
  }
}

VideoSink::~VideoSink() {
  if (!done_) abort();
}

void VideoSink::startFfmpeg(const std::string& ffmpeg) {
  log_path_ = options_.path + ".ffmpeg.log";
  const std::string size =
      std::to_string(options_.size.width) + "x" + std::to_string(options_.size.height);
  char fps[32];
  std::snprintf(fps, sizeof fps, "%.6g", options_.fps);
  const std::string crf = std::to_string(options_.crf);
  // -nostdin only stops ffmpeg reading keys from stdin; "pipe:0" still reads the frames.
  const std::vector<std::string> args = {ffmpeg,
                                         "-nostdin",
                                         "-loglevel",
                                         "error",
                                         "-y",
                                         "-f",
                                         "rawvideo",
                                         "-pix_fmt",
                                         "bgr24",
                                         "-s",
                                         size,
                                         "-r",
                                         fps,
                                         "-i",
                                         "pipe:0",
                                         "-c:v",
                                         "libx264",
                                         "-preset",
                                         options_.preset,
                                         "-crf",
                                         crf,
                                         "-pix_fmt",
                                         "yuv420p",
                                         "-movflags",
                                         "+faststart",
                                         "-f",
                                         "mp4",
                                         temporaryPath()};
  common::SubprocessOptions pipe_in;
  pipe_in.input_pipe = true;
  pipe_in.stdout_to = common::OutputTarget::null();
  pipe_in.stderr_to = common::OutputTarget::file(log_path_);
  try {
    ffmpeg_ = common::Subprocess::spawn(args, pipe_in);
  } catch (const common::SubprocessError& e) {
    throw std::runtime_error(options_.path + ": cannot start ffmpeg: " + e.what());
  }
  uses_ffmpeg_ = true;
}

std::string VideoSink::ffmpegLog() const {
  std::string log = readFile(log_path_);
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r')) log.pop_back();
  if (log.size() > 600) log = "..." + log.substr(log.size() - 600);
  return log.empty() ? "(no message)" : log;
}

void VideoSink::write(const cv::Mat& bgr) {
  if (done_) throw std::runtime_error(options_.path + ": write after finish");
  if (bgr.type() != CV_8UC3 || bgr.size() != options_.size) {
    throw std::runtime_error(options_.path + ": frame is not " +
                             std::to_string(options_.size.width) + "x" +
                             std::to_string(options_.size.height) + " BGR");
  }
  if (!uses_ffmpeg_) {
    writer_.write(bgr);
    ++frames_;
    return;
  }
  const cv::Mat contiguous = bgr.isContinuous() ? bgr : bgr.clone();
  std::string why;
  if (!ffmpeg_.writeInput(contiguous.data, contiguous.total() * contiguous.elemSize(), &why)) {
    closeFfmpeg(true);
    const std::string log = ffmpegLog();
    video_.discard();
    std::remove(log_path_.c_str());
    done_ = true;
    throw std::runtime_error(options_.path + ": video encoding failed (" + why + "): " + log);
  }
  ++frames_;
}

common::ProcessExit VideoSink::closeFfmpeg(bool kill) {
  ffmpeg_.closeInput();
  if (kill) ffmpeg_.kill();
  return ffmpeg_.wait();
}

void VideoSink::finish() {
  if (done_) return;
  done_ = true;
  std::string failure;
  if (uses_ffmpeg_) {
    const common::ProcessExit exit = closeFfmpeg(false);
    if (!exit.succeeded()) failure = "ffmpeg failed: " + ffmpegLog();
    std::remove(log_path_.c_str());
  } else {
    writer_.release();
    // OpenCV writes the index at the end; move it to the front as ffmpeg's +faststart does.
    std::string error;
    if (!faststartMp4(temporaryPath(), temporaryPath(), &error))
      failure = "faststart remux failed: " + error;
  }
  if (failure.empty() && frames_ == 0) failure = "no frames were written";
  if (failure.empty()) {
    try {
      video_.commit();
    } catch (const common::WriteError& e) {
      failure = std::string("cannot rename the finished video: ") + e.what();
    }
  }
  if (!failure.empty()) {
    video_.discard();
    throw std::runtime_error(options_.path + ": " + failure);
  }
}

void VideoSink::abort() noexcept {
  done_ = true;
  if (uses_ffmpeg_) {
    closeFfmpeg(true);
    std::remove(log_path_.c_str());
  } else if (writer_.isOpened()) {
    writer_.release();
  }
  video_.discard();
}

}  // namespace standoff::render
