// `standoff run --sumo-gui`: the traffic runs in a real sumo-gui (here on a virtual X display,
// Debian's Xvfb), which shows the same chase as embedded SUMO; without a display it is refused
// before anything is written.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"
#include "record/timeseries.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

// A virtual X server for the test's lifetime.
class VirtualDisplay {
 public:
  VirtualDisplay() {
    display_ = ":" + std::to_string(90 + getpid() % 500);
    pid_ = fork();
    if (pid_ == 0) {
      execlp("Xvfb", "Xvfb", display_.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp",
             static_cast<char*>(nullptr));
      _exit(127);
    }
    const std::string socket = "/tmp/.X11-unix/X" + display_.substr(1);
    for (int i = 0; i < 100 && !fs::exists(socket); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ready_ = fs::exists(socket);
  }
  ~VirtualDisplay() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool ready() const { return ready_; }
  const std::string& name() const { return display_; }

 private:
  std::string display_;
  pid_t pid_ = -1;
  bool ready_ = false;
};

TEST(SumoGui, WithoutADisplayItIsRefusedBeforeAnythingIsWritten) {
  const std::string out = freshDir("no_display") + "/out";
  const CliResult r = runStandoff("run --sumo-gui --duration 20 --out " + out,
                                  "env -u DISPLAY -u WAYLAND_DISPLAY ");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--sumo-gui"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("DISPLAY"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SumoGui, CannotBeCombinedWithAServerOrATrajectory) {
  const CliResult r = runStandoff(
      "run --sumo-gui --traci 127.0.0.1:1 --out " + freshDir("gui_traci") + "/out", "DISPLAY=:0 ");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--sumo-gui cannot be combined with --traci"), std::string::npos) << r.err;
}

TEST(SumoGui, OnADisplayTheChaseRunsInSumoGuiAsInEmbeddedSumo) {
  VirtualDisplay display;
  ASSERT_TRUE(display.ready()) << "Xvfb did not start (scripts/setup installs xvfb)";
  const std::string base = freshDir("gui_run");
  const std::string drive = "run --no-progress --seed 5 --duration 40 --set control.warmup_s=10 ";
  const CliResult gui =
      runStandoff(drive + "--sumo-gui --out " + base + "/gui", "DISPLAY=" + display.name() + " ");
  ASSERT_EQ(gui.exit_code, 0) << gui.err;
  EXPECT_EQ(readJson(base + "/gui/summary.json")["target"]["source"], "sumo-gui");
  const CliResult embedded = runStandoff(drive + "--out " + base + "/embedded");
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;
  // The same traffic: the car where embedded SUMO drove it, at every control step (the overlay
  // of UAVs, estimate and circle changes nothing in the simulation).
  const auto a = record::readTimeseries(base + "/gui/timeseries.csv");
  const auto b = record::readTimeseries(base + "/embedded/timeseries.csv");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 300u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].target_x, b[i].target_x) << i;
    EXPECT_EQ(a[i].target_y, b[i].target_y) << i;
  }
}

}  // namespace
}  // namespace standoff::test
