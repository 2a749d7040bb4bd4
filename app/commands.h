#pragma once
// Each `standoff` sub-command registers its options on the parser and returns the action to run.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace standoff::app {

using Action = std::function<int()>;

// Exit statuses of the contract.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitSimulationFailed = 3;
inline constexpr int kExitOutputFailed = 4;   // the outputs could not be written (disk full, I/O)
inline constexpr int kExitInterrupted = 130;  // SIGINT / SIGTERM (the shell's 128 + SIGINT)

Action addRunCommand(CLI::App& app);
Action addRenderCommand(CLI::App& app);
Action addBatchCommand(CLI::App& app);
Action addMergeCommand(CLI::App& app);

// Prints "standoff: <message>" on stderr (one line).
void printError(const std::string& message);

// The whole program: parses argv (argv[0] the program's name) and runs its sub-command;
// returns the exit status. main() is this; the batch's workers call it in a fork.
int standoffMain(int argc, char** argv);
int standoffMain(const std::vector<std::string>& args);

}  // namespace standoff::app
