#include "app/option_suggestion.h"

#include <algorithm>

namespace standoff::app {

int editDistance(const std::string& a, const std::string& b) {
  // Optimal string alignment: three rows of the dynamic programme.
  std::vector<int> two(b.size() + 1), one(b.size() + 1), row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) one[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({one[j] + 1, row[j - 1] + 1, one[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        row[j] = std::min(row[j], two[j - 2] + 1);
    }
    std::swap(two, one);
    std::swap(one, row);
  }
  return one[b.size()];
}

std::string closestName(const std::string& typed, const std::vector<std::string>& names,
                        int max_edits) {
  if (std::find(names.begin(), names.end(), typed) != names.end()) return "";
  std::string best;
  int best_distance = max_edits + 1;
  for (const std::string& name : names) {
    const int d = editDistance(typed, name);
    if (d < best_distance) best = name, best_distance = d;
  }
  return best;
}

std::string suggestionFor(const CLI::App& command, int argc, char** argv) {
  // The subcommand named on the line (its options are the ones that count), else the top level.
  const CLI::App* scope = &command;
  int first = 1;
  for (int i = 1; i < argc; ++i) {
    for (const CLI::App* sub : command.get_subcommands([](const CLI::App*) { return true; }))
      if (sub->get_name() == argv[i]) scope = sub, first = i + 1;
    if (scope != &command) break;
  }
  if (scope == &command && argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> commands;
    for (const CLI::App* sub : command.get_subcommands([](const CLI::App*) { return true; }))
      commands.push_back(sub->get_name());
    const std::string typed = argv[1];
    const std::string near =
        closestName(typed, commands, std::max<int>(1, static_cast<int>(typed.size()) / 3));
    if (!near.empty()) return " (did you mean " + near + "?)";
  }
  std::vector<std::string> names;
  for (const CLI::Option* option : scope->get_options())
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg.size() < 3) continue;
    arg = arg.substr(0, arg.find('='));
    const std::string near =
        closestName(arg, names, std::max<int>(1, static_cast<int>(arg.size()) / 4));
    if (!near.empty()) return " (did you mean " + near + "?)";
  }
  return "";
}

}  // namespace standoff::app
