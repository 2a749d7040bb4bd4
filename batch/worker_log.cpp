#include "batch/worker_log.h"

#include <fstream>

namespace standoff::batch {

std::string lastNonEmptyLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    const size_t begin = line.find_first_not_of(" \t\r");
    if (begin == std::string::npos) continue;
    const size_t end = line.find_last_not_of(" \t\r");
    last = line.substr(begin, end - begin + 1);
  }
  return last;
}

}  // namespace standoff::batch
