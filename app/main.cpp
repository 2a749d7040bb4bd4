// standoff: SUMO drives a car; simulated UAVs track it from a standoff distance.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/option_suggestion.h"

namespace standoff::app {

void printError(const std::string& message) {
  std::string line = message;
  for (char& c : line)
    if (c == '\n') c = ' ';
  std::fprintf(stderr, "standoff: %s\n", line.c_str());
}

int standoffMain(int argc, char** argv) {
  // A closed ffmpeg pipe or TraCI socket must surface as an error, not kill the process.
  std::signal(SIGPIPE, SIG_IGN);
  // SUMO looks for its XML schemas under SUMO_HOME; without it, it would try the network.
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  CLI::App app{"standoff: coordinated standoff tracking of a SUMO-driven car by simulated UAVs"};
  app.set_version_flag("--version", std::string(STANDOFF_VERSION));
  app.require_subcommand(1);
  const Action run = addRunCommand(app);
  const Action render = addRenderCommand(app);
  const Action batch = addBatchCommand(app);
  const Action merge = addMergeCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line naming the option, as the contract asks, instead of CLI11's usage dump; a
    // mistyped option gets the one it most likely meant.
    printError(e.what() + suggestionFor(app, argc, argv));
    return kExitBadInput;
  }
  try {
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("render")) return render();
    if (app.got_subcommand("batch")) return batch();
    if (app.got_subcommand("merge")) return merge();
  } catch (const std::exception& e) {
    printError(std::string("internal error: ") + e.what());
    return 1;
  }
  return kExitBadInput;
}

int standoffMain(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  return standoffMain(static_cast<int>(args.size()), argv.data());
}

}  // namespace standoff::app

int main(int argc, char** argv) { return standoff::app::standoffMain(argc, argv); }
