#include "render/video_sink.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include <opencv2/imgproc.hpp>

#include "common/subprocess.h"

namespace standoff::render {
namespace {

bool exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

std::string run(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return out;
  std::array<char, 256> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

cv::Mat testFrame(int i, cv::Size size) {
  cv::Mat frame(size, CV_8UC3, cv::Scalar(30, 30, 30));
  cv::circle(frame, {20 + 5 * i, size.height / 2}, 20, cv::Scalar(0, 200, 255), cv::FILLED,
             cv::LINE_AA);
  return frame;
}

std::string probe(const std::string& path) {
  return run(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,nb_read_frames -of default=noprint_wrappers=1 '" +
      path + "' 2>&1");
}

std::string tempVideo(const std::string& name) {
  return ::testing::TempDir() + "/render_sink_" + name;
}

void requireFfprobe() {
  if (common::findOnPath("ffprobe").empty())
    GTEST_SKIP() << "ffprobe not on PATH (apt-get install ffmpeg)";
}

void writeAndCheck(EncoderChoice encoder, const std::string& name) {
  VideoSinkOptions options;
  options.path = tempVideo(name);
  options.size = {320, 240};
  options.fps = 25;
  options.encoder = encoder;
  std::remove(options.path.c_str());
  {
    VideoSink sink(options);
    for (int i = 0; i < 37; ++i) sink.write(testFrame(i, options.size));
    sink.finish();
    EXPECT_FALSE(exists(sink.temporaryPath()));
  }
  const std::string info = probe(options.path);
  EXPECT_NE(info.find("codec_name=h264"), std::string::npos) << info;
  EXPECT_NE(info.find("pix_fmt=yuv420p"), std::string::npos) << info;
  EXPECT_NE(info.find("nb_read_frames=37"), std::string::npos) << info;
  // Fast start: the index (moov) precedes the media data (mdat).
  std::ifstream in(options.path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(bytes.find("moov"), std::string::npos);
  EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));
  std::remove(options.path.c_str());
}

TEST(VideoSink, FfmpegVideoDecodesAsH264Yuv420WithEveryFrame) {
  requireFfprobe();
  if (common::findOnPath("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg not on PATH";
  writeAndCheck(EncoderChoice::kFfmpeg, "ffmpeg.mp4");
}

TEST(VideoSink, OpenCvFallbackVideoDecodesAsH264Yuv420WithEveryFrame) {
  requireFfprobe();
  writeAndCheck(EncoderChoice::kOpenCv, "opencv.mp4");
}

TEST(VideoSink, AbortedSinkLeavesNoFileUnderTheFinalName) {
  VideoSinkOptions options;
  options.path = tempVideo("aborted.mp4");
  options.size = {320, 240};
  std::remove(options.path.c_str());
  std::string temporary;
  {
    VideoSink sink(options);
    temporary = sink.temporaryPath();
    for (int i = 0; i < 10; ++i) sink.write(testFrame(i, options.size));
  }  // destroyed without finish()
  EXPECT_FALSE(exists(options.path));
  EXPECT_FALSE(exists(temporary));
}

TEST(VideoSink, KilledRenderLeavesNoFileUnderTheFinalName) {
  VideoSinkOptions options;
  options.path = tempVideo("killed.mp4");
  options.size = {320, 240};
  std::remove(options.path.c_str());
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    VideoSink sink(options);
    for (int i = 0; i < 10; ++i) sink.write(testFrame(i, options.size));
    ::raise(SIGKILL);  // as if the user killed the render mid-way
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  ::usleep(300 * 1000);  // the orphaned encoder finishes its (temporary) file
  EXPECT_FALSE(exists(options.path));
  // The killed render's temporary (render_sink_killed.partial-<pid>-<n>.mp4) is left to the
  // orphaned encoder; clean it up.
  for (const auto& entry : std::filesystem::directory_iterator(::testing::TempDir()))
    if (entry.path().filename().string().rfind("render_sink_killed.partial-", 0) == 0)
      std::filesystem::remove(entry.path());
  std::remove((options.path + ".ffmpeg.log").c_str());
}

TEST(VideoSink, UnwritableDirectoryIsAnErrorNamingThePath) {
  VideoSinkOptions options;
  options.path = "/nonexistent-dir-for-render-test/chase.mp4";
  options.size = {320, 240};
  try {
    VideoSink sink(options);
    for (int i = 0; i < 200; ++i) sink.write(testFrame(i, options.size));
    sink.finish();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(options.path), std::string::npos) << e.what();
  }
}

TEST(VideoSink, WrongFrameSizeIsRejected) {
  VideoSinkOptions options;
  options.path = tempVideo("wrongsize.mp4");
  options.size = {320, 240};
  VideoSink sink(options);
  EXPECT_THROW(sink.write(cv::Mat(100, 100, CV_8UC3)), std::runtime_error);
}

TEST(FaststartMp4, RejectsAFileThatIsNotMp4) {
  const std::string path = tempVideo("garbage.mp4");
  {
    std::ofstream out(path);
    out << "this is not an mp4 file";
  }
  std::string error;
  EXPECT_FALSE(faststartMp4(path, path + ".out", &error));
  EXPECT_NE(error.find(path), std::string::npos);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace standoff::render
