#include "render/video_sink.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace standoff::render {
namespace {

std::string temporaryNameFor(const std::string& path) {
  // Same directory (rename is atomic there); ends in .mp4 so every muxer recognises it.
  return path + ".partial.mp4";
}

bool isExecutable(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
         ::access(path.c_str(), X_OK) == 0;
}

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

std::string findOnPath(const std::string& name) {
  if (name.find('/') != std::string::npos) return isExecutable(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + name;
    if (isExecutable(candidate)) return candidate;
  }
  return "";
}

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
  std::ofstream out(output_path, std::ios::binary | std::ios::trunc);
  out.write(result.data(), static_cast<std::streamsize>(result.size()));
  out.close();
  if (!out) return fail("cannot write " + output_path);
  return true;
}

VideoSink::VideoSink(const VideoSinkOptions& options)
    : options_(options), temporary_path_(temporaryNameFor(options.path)) {
  if (options_.size.width <= 0 || options_.size.height <= 0 || options_.size.width % 2 ||
      options_.size.height % 2) {
    throw std::runtime_error(options_.path + ": frame size must be positive and even");
  }
  std::remove(temporary_path_.c_str());
  const std::string ffmpeg =
      options_.encoder == EncoderChoice::kOpenCv ? std::string() : findOnPath("ffmpeg");
  if (!ffmpeg.empty()) {
    startFfmpeg(ffmpeg);
    return;
  }
  if (options_.encoder == EncoderChoice::kFfmpeg) {
    throw std::runtime_error(options_.path + ": cannot encode video: no ffmpeg on PATH");
  }
  writer_.open(temporary_path_, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), options_.fps,
               options_.size, true);
  if (!writer_.isOpened()) {
    std::remove(temporary_path_.c_str());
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
  // A socket rather than a pipe: send(MSG_NOSIGNAL) reports a dead encoder as EPIPE without a
  // process-wide SIGPIPE handler (a library must not change signal dispositions).
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    throw std::runtime_error(options_.path +
                             ": cannot start ffmpeg: socketpair: " + std::strerror(errno));
  }
  const std::string size =
      std::to_string(options_.size.width) + "x" + std::to_string(options_.size.height);
  char fps[32];
  std::snprintf(fps, sizeof fps, "%.6g", options_.fps);
  const std::string crf = std::to_string(options_.crf);
  std::vector<std::string> args = {ffmpeg,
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
                                   temporary_path_};
  // -nostdin only stops ffmpeg reading keys from stdin; "pipe:0" still reads the frames.
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(options_.path +
                             ": cannot start ffmpeg: fork: " + std::strerror(errno));
  }
  if (pid == 0) {  // child: only async-signal-safe calls until exec
    ::dup2(fds[1], 0);
    const int log = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (null_fd >= 0) ::dup2(null_fd, 1);
    if (log >= 0) ::dup2(log, 2);
    ::signal(SIGPIPE, SIG_DFL);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  socket_fd_ = fds[0];
  child_pid_ = pid;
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
  if (child_pid_ <= 0) {
    writer_.write(bgr);
    ++frames_;
    return;
  }
  const cv::Mat contiguous = bgr.isContinuous() ? bgr : bgr.clone();
  const auto* data = contiguous.data;
  std::size_t left = contiguous.total() * contiguous.elemSize();
  while (left > 0) {
    const ssize_t sent = ::send(socket_fd_, data, left, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      const std::string why = errno == EPIPE ? "ffmpeg stopped" : std::strerror(errno);
      closeFfmpeg(true);
      const std::string log = ffmpegLog();
      std::remove(temporary_path_.c_str());
      std::remove(log_path_.c_str());
      done_ = true;
      throw std::runtime_error(options_.path + ": video encoding failed (" + why + "): " + log);
    }
    data += sent;
    left -= static_cast<std::size_t>(sent);
  }
  ++frames_;
}

void VideoSink::closeFfmpeg(bool kill) {
  if (socket_fd_ >= 0) {
    ::close(socket_fd_);
    socket_fd_ = -1;
  }
  if (child_pid_ > 0) {
    if (kill) ::kill(child_pid_, SIGKILL);
    int status = 0;
    while (::waitpid(child_pid_, &status, 0) < 0 && errno == EINTR) {
    }
    child_pid_ = -child_pid_;  // remember that ffmpeg was used, but is gone
    last_status_ = status;
  }
}

void VideoSink::finish() {
  if (done_) return;
  done_ = true;
  std::string failure;
  if (child_pid_ > 0) {
    closeFfmpeg(false);
    if (!WIFEXITED(last_status_) || WEXITSTATUS(last_status_) != 0) {
      failure = "ffmpeg failed: " + ffmpegLog();
    }
    std::remove(log_path_.c_str());
  } else {
    writer_.release();
    // OpenCV writes the index at the end; move it to the front as ffmpeg's +faststart does.
    const std::string faststarted = temporary_path_ + ".faststart.mp4";
    std::string error;
    if (faststartMp4(temporary_path_, faststarted, &error)) {
      std::rename(faststarted.c_str(), temporary_path_.c_str());
    } else {
      std::remove(faststarted.c_str());
      failure = "faststart remux failed: " + error;
    }
  }
  if (failure.empty() && frames_ == 0) failure = "no frames were written";
  if (failure.empty() && std::rename(temporary_path_.c_str(), options_.path.c_str()) != 0) {
    failure = std::string("cannot rename the finished video: ") + std::strerror(errno);
  }
  if (!failure.empty()) {
    std::remove(temporary_path_.c_str());
    throw std::runtime_error(options_.path + ": " + failure);
  }
}

void VideoSink::abort() noexcept {
  done_ = true;
  if (child_pid_ > 0) {
    closeFfmpeg(true);
    std::remove(log_path_.c_str());
  } else if (writer_.isOpened()) {
    writer_.release();
  }
  std::remove(temporary_path_.c_str());
}

}  // namespace standoff::render
