#include "common/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace standoff::common {
namespace {
namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("common_atomic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    return out;
  }
  static std::string read(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesTheContentAndLeavesNoTemporary) {
  writeFileAtomically(path("a.json"), "{}\n");
  writeFileAtomically(path("a.json"), "{\"x\": 1}\n");  // replaces
  EXPECT_EQ(read(path("a.json")), "{\"x\": 1}\n");
  EXPECT_EQ(names(), std::vector<std::string>{"a.json"});
}

TEST_F(AtomicFileTest, TemporaryKeepsTheExtensionBesideTheTarget) {
  AtomicFile file(path("osm-1.net.xml.gz"));
  const fs::path temporary = file.temporaryPath();
  EXPECT_EQ(temporary.parent_path(), dir_);
  const std::string name = temporary.filename().string();
  EXPECT_EQ(name.rfind("osm-1.partial-", 0), 0u) << name;
  EXPECT_EQ(name.substr(name.size() - 11), ".net.xml.gz") << name;
  EXPECT_NE(AtomicFile(path("osm-1.net.xml.gz")).temporaryPath(), file.temporaryPath());
}

TEST_F(AtomicFileTest, UncommittedFileLeavesTheTargetAsItWas) {
  writeFileAtomically(path("v.mp4"), "old");
  {
    AtomicFile file(path("v.mp4"));
    std::ofstream(file.temporaryPath()) << "half";
  }
  EXPECT_EQ(read(path("v.mp4")), "old");
  EXPECT_EQ(names(), std::vector<std::string>{"v.mp4"});
}

TEST_F(AtomicFileTest, CommitPublishesWhatTheWriterWrote) {
  AtomicFile file(path("v.mp4"));
  std::ofstream(file.temporaryPath()) << "whole";
  file.commit();
  EXPECT_EQ(read(path("v.mp4")), "whole");
  EXPECT_EQ(names(), std::vector<std::string>{"v.mp4"});
}

TEST_F(AtomicFileTest, CommitWithoutAWrittenTemporaryIsAWriteErrorNamingThePath) {
  AtomicFile file(path("nothing.txt"));
  try {
    file.commit();
    FAIL() << "no error";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find(path("nothing.txt")), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFileTest, UnwritableFolderIsAWriteErrorNamingThePath) {
  try {
    writeFileAtomically("/nonexistent-dir/x.json", "{}");
    FAIL() << "no error";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace standoff::common
