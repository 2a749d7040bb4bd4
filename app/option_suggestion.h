#pragma once
// "did you mean --duration?": the option a mistyped one most likely meant, as SUMO's and most
// command lines suggest, so that a typo costs one glance instead of a trip to --help.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace standoff::app {

// Levenshtein distance (insertions, deletions, substitutions; a swap of neighbours counts 1).
int editDistance(const std::string& a, const std::string& b);

// The name of `names` closest to `typed` ("--duraton" -> "--duration", "bacth" -> "batch"), or
// "" when none is within max_edits or `typed` is one of them.
std::string closestName(const std::string& typed, const std::vector<std::string>& names,
                        int max_edits);

// For a command line that CLI11 refused: " (did you mean --X?)" for the first argument that
// looks like an option `command`'s subcommand does not have and is within a quarter of its length
// in edits of one it has, or " (did you mean run?)" for a subcommand within a third; "" otherwise.
std::string suggestionFor(const CLI::App& command, int argc, char** argv);

}  // namespace standoff::app
