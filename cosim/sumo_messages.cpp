#include "cosim/sumo_messages.h"

#include <vector>

namespace standoff::cosim {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

// The text's lines, trimmed and joined with single spaces.
std::string oneLine(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    const std::string part = trimmed(line);
    if (part.empty()) continue;
    out += (out.empty() ? "" : " ") + part;
  }
  return out;
}

// SUMO's error messages in its console output: each "Error: ..." line with the indented lines
// that continue it.
std::vector<std::string> errorMessages(const std::string& sumo_output) {
  std::vector<std::string> errors;
  std::istringstream in(sumo_output);
  std::string line;
  bool continuing = false;
  while (std::getline(in, line)) {
    if (line.rfind("Error:", 0) == 0) {
      errors.push_back(trimmed(line));
      continuing = true;
    } else if (continuing && !line.empty() && (line[0] == ' ' || line[0] == '\t')) {
      const std::string part = trimmed(line);
      if (!part.empty()) errors.back() += " " + part;
    } else {
      continuing = false;
    }
  }
  return errors;
}

}  // namespace

std::string sumoReason(const std::string& sumo_output, const std::string& what) {
  const std::vector<std::string> errors = errorMessages(sumo_output);
  if (!errors.empty()) {
    std::string reason = errors.front();
    if (errors.size() > 1)
      reason += " (and " + std::to_string(errors.size() - 1) + " more SUMO error" +
                (errors.size() > 2 ? "s" : "") + ")";
    return reason;
  }
  std::string reason = oneLine(what);
  if (reason.empty()) reason = "(SUMO gave no reason)";
  if (reason.rfind("Error:", 0) != 0) reason = "Error: " + reason;
  return reason;
}

}  // namespace standoff::cosim
