#pragma once
// "did you mean --duration?": the option a mistyped one most likely meant, as SUMO's and most
// command lines suggest, so that a typo costs one glance instead of a trip to --help.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace standoff::app {

// Levenshtein distance (insertions, deletions, substitutions; a swap of neighbours counts 1).
int editDistance(const std::string& a, const std::string& b);

// The long option of `names` closest to `typed` (both spelt with their dashes, "--duraton"), or
// "" when none is within max(1, length / 4) edits or `typed` is an option itself.
std::string closestOption(const std::string& typed, const std::vector<std::string>& names);

// For a command line that CLI11 refused: " (did you mean --X?)" for the first argument that
// looks like an option `command`'s subcommand does not have and is near one it has, or
// " (did you mean run?)" for a mistyped subcommand; "" otherwise.
std::string suggestionFor(const CLI::App& command, int argc, char** argv);

}  // namespace standoff::app
