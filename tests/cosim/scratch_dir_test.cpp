#include "cosim/scratch_dir.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace standoff::cosim {
namespace {
namespace fs = std::filesystem;

TEST(ScratchDir, IsAFreshDirectoryRemovedWithItsContents) {
  std::string path;
  {
    const ScratchDir a("unit"), b("unit");
    path = a.path();
    EXPECT_TRUE(fs::is_directory(a.path()));
    EXPECT_NE(a.path(), b.path());
    EXPECT_NE(fs::path(a.path()).filename().string().find("standoff-unit-"), std::string::npos);
    fs::create_directories(a.path() + "/sumo");
    std::ofstream(a.path() + "/sumo/x.net.xml") << "<net/>";
  }
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace standoff::cosim
