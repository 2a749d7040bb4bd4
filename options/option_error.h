#pragma once
// The error of one option key (a value out of range, an unknown choice, a broken rule between
// keys). The message is one line that starts with the quoted key, e.g.
// "'nmpc.horizon' = 0 is out of range [1, 32]", so that a caller can say whose key it is
// ("scenario key ...") without rewriting it.
#include <stdexcept>

namespace standoff::options {

struct OptionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace standoff::options
