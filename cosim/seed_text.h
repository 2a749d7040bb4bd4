#pragma once
// The text of a --seed: a decimal integer in [0, 2^64 - 1], nothing else. CLI11 would wrap "-1"
// to 2^64 - 1 or clamp 2^64 without a word, and a run must not silently use a seed the user did
// not write.
#include <charconv>
#include <cstdint>
#include <optional>
#include <string>

namespace standoff::cosim {

inline std::optional<uint64_t> parseSeedText(const std::string& text) {
  uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, 10);  // no sign, no spaces
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

inline std::string seedTextProblem(const std::string& option, const std::string& text) {
  return option + " '" + text + "': expected an integer in [0, 18446744073709551615]";
}

}  // namespace standoff::cosim
