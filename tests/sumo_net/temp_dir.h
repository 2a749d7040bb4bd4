#pragma once
// A fresh directory per test under GoogleTest's temporary directory, removed afterwards. The pid
// keeps test programs of different build trees running at once apart.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace standoff::sumo_net::test {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(::testing::TempDir()) /
            ("sumo_net_" + std::to_string(getpid()) + "_" + info->test_suite_name() + "_" +
             info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace standoff::sumo_net::test
