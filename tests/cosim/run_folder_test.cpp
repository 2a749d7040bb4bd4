#include "cosim/run_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "cosim/errors.h"

namespace standoff::cosim {
namespace {
namespace fs = std::filesystem;

std::string freshDir(const std::string& name) {
  const std::string dir =
      testing::TempDir() + "run_folder_" + std::to_string(::getpid()) + "_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunFolder, WithoutCommitTheFolderIsLeftAsItWas) {
  const std::string dir = freshDir("abandon");
  write(fs::path(dir) / "summary.json", "earlier");
  {
    RunFolder folder(dir);
    write(folder.staged("summary.json"), "new");
    write(folder.staged("sumo/run.sumocfg"), "new");
  }
  EXPECT_EQ(read(fs::path(dir) / "summary.json"), "earlier");
  EXPECT_FALSE(fs::exists(fs::path(dir) / "sumo"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(RunFolder, CommitReplacesEveryOutputOfTheEarlierRunAndKeepsOtherFiles) {
  const std::string dir = freshDir("commit");
  write(fs::path(dir) / "chase.mp4", "earlier video");
  write(fs::path(dir) / "figures/old.png", "x");
  write(fs::path(dir) / "notes.txt", "mine");
  RunFolder folder(dir);
  write(folder.staged("summary.json"), "new");
  write(folder.staged("figures/controls.png"), "y");
  folder.commit();
  EXPECT_EQ(read(fs::path(dir) / "summary.json"), "new");
  EXPECT_FALSE(fs::exists(fs::path(dir) / "chase.mp4"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "figures/old.png"));
  EXPECT_TRUE(fs::exists(fs::path(dir) / "figures/controls.png"));
  EXPECT_EQ(read(fs::path(dir) / "notes.txt"), "mine");
  EXPECT_FALSE(fs::exists(folder.staging()));
}

TEST(RunFolder, StagingOfADeadProcessIsRemovedAndALiveOnesIsKept) {
  const std::string dir = freshDir("stale");
  write(fs::path(dir) / ".standoff-staging-999999999/timeseries.csv", "half");
  const std::string live = ".standoff-staging-" + std::to_string(::getppid());
  write(fs::path(dir) / live / "timeseries.csv", "in progress");
  RunFolder folder(dir);
  EXPECT_FALSE(fs::exists(fs::path(dir) / ".standoff-staging-999999999"));
  EXPECT_TRUE(fs::exists(fs::path(dir) / live));
}

TEST(RunFolder, PublishedPathMapsStagedFilesToTheirFinalPlace) {
  const std::string dir = freshDir("published");
  RunFolder folder(dir);
  EXPECT_EQ(folder.publishedPath(folder.staged("sumo/net.xml").string()),
            (fs::absolute(dir).lexically_normal() / "sumo/net.xml").string());
  EXPECT_EQ(folder.publishedPath("/elsewhere/net.xml"), "/elsewhere/net.xml");
  EXPECT_EQ(folder.publishedPath(""), "");
}

TEST(OutputPaths, VideoFileRulesAreCheckedWithoutCreatingAnything) {
  const std::string dir = freshDir("paths");
  const std::vector<std::string> video = {".mp4"};
  EXPECT_NO_THROW(checkOutputFile(dir + "/new/deeper/v.mp4", "--video", video, dir + "/run"));
  EXPECT_FALSE(fs::exists(dir + "/new"));
  EXPECT_THROW(checkOutputFile(dir + "/v.csv", "--video", video, dir + "/run"), InputError);
  ASSERT_EQ(::mkfifo((dir + "/fifo.mp4").c_str(), 0600), 0);
  EXPECT_THROW(checkOutputFile(dir + "/fifo.mp4", "--video", video, dir + "/run"), InputError);
  fs::create_directories(dir + "/folder.mp4");
  EXPECT_THROW(checkOutputFile(dir + "/folder.mp4", "--video", video, dir + "/run"), InputError);
  EXPECT_THROW(checkOutputFile(dir + "/run/sumo/v.mp4", "--video", video, dir + "/run"),
               InputError);
  EXPECT_NO_THROW(checkOutputFile(dir + "/run/chase.mp4", "--video", video, dir + "/run"));
  write(fs::path(dir) / "file", "x");
  EXPECT_THROW(checkOutputDirectory(dir + "/file/run", "--out"), InputError);
  EXPECT_THROW(checkOutputDirectory(dir + "/file", "--out"), InputError);
  EXPECT_NO_THROW(checkOutputDirectory(dir + "/a/b/c", "--out"));
}

}  // namespace
}  // namespace standoff::cosim
