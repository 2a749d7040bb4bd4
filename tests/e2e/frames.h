#pragma once
// Reading a video's PNG frames (--frames DIR) in the end-to-end tests.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

namespace standoff::test {

// The frame files of DIR in frame order.
inline std::vector<std::string> framesIn(const std::string& dir) {
  std::vector<std::string> frames;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    frames.push_back(entry.path().string());
  std::sort(frames.begin(), frames.end());
  return frames;
}

// Pixels of colour c (within 6 per channel) in the map below the HUD and the legend (which
// shows a sample of each mark), over every frame.
inline long pixelsOf(const cv::Scalar& c, const std::string& frames_dir) {
  long count = 0;
  for (const std::string& path : framesIn(frames_dir)) {
    const cv::Mat frame = cv::imread(path, cv::IMREAD_COLOR);
    for (int y = frame.rows * 2 / 5; y < frame.rows; ++y)
      for (int x = 0; x < frame.cols; ++x) {
        const cv::Vec3b p = frame.at<cv::Vec3b>(y, x);
        bool match = true;
        for (int k = 0; k < 3; ++k) match = match && std::abs(p[k] - c[k]) <= 6;
        count += match;
      }
  }
  return count;
}

}  // namespace standoff::test
