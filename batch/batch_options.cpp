#include "batch/batch_options.h"

#include <cctype>
#include <cstdlib>

#include "cosim/chase.h"
#include "cosim/seeds.h"

namespace standoff::batch {
namespace {

bool parseInt(const std::string& text, int& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || v < 0 || v > 1000000000) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace

std::string parseShard(const std::string& text, Shard& shard) {
  const size_t slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parseInt(text.substr(0, slash), s.index) ||
      !parseInt(text.substr(slash + 1), s.count)) {
    return "--shard '" + text + "': expected I/K, e.g. 0/4";
  }
  if (s.count < 1) return "--shard '" + text + "': K must be >= 1";
  if (s.index >= s.count) return "--shard '" + text + "': I must be in 0..K-1";
  shard = s;
  return "";
}

int64_t batchRunSeed(uint64_t batch_seed, int run_index) {
  const uint64_t derived =
      cosim::deriveSeed(batch_seed, cosim::SeedStream::BatchRun, static_cast<uint64_t>(run_index));
  return static_cast<int64_t>(derived % 2147483646ULL) + 1;
}

std::vector<int> shardRunIndices(int runs, const Shard& shard) {
  std::vector<int> indices;
  for (int i = shard.index; i < runs; i += shard.count) indices.push_back(i);
  return indices;
}

std::string BatchOptions::validate() const {
  if (runs < 1 || runs > kMaxRuns) return "runs: must be in [1, 1000000] (--runs N)";
  if (jobs < 1 || jobs > kMaxJobs) return "jobs: must be in [1, 1024] (--jobs J)";
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
    return "shard: expected I/K with 0 <= I < K";
  if (!(duration_s > 0) || !(duration_s <= cosim::kMaxDuration_s))
    return "duration_s: must be in (0, 1e6] (--duration S)";
  if (run_timeout_s < 0) return "run_timeout_s: must be >= 0 (--run-timeout S; 0 = automatic)";
  if (out_dir.empty()) return "out_dir: required (--out DIR)";
  return "";
}

std::string parseSweep(const std::string& text, SweepSpec& sweep) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    return "--sweep '" + text + "': expected KEY=v1,v2,..., e.g. nmpc.horizon=2,4,8";
  SweepSpec s;
  s.key = text.substr(0, eq);
  const std::string list = text.substr(eq + 1);
  size_t begin = 0;
  while (begin <= list.size()) {
    const size_t comma = list.find(',', begin);
    const std::string value =
        list.substr(begin, comma == std::string::npos ? comma : comma - begin);
    if (value.empty()) return "--sweep '" + text + "': empty value in the list";
    for (const std::string& seen : s.values) {
      if (seen == value) return "--sweep '" + text + "': value '" + value + "' is repeated";
      // Two values must not share a folder (a/b and a_b would both be sweep-a_b).
      if (sweepDirectoryName(seen) == sweepDirectoryName(value))
        return "--sweep '" + text + "': values '" + seen + "' and '" + value +
               "' would share the folder " + sweepDirectoryName(value);
    }
    s.values.push_back(value);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  sweep = s;
  return "";
}

std::string sweepDirectoryName(const std::string& value) {
  std::string name = "sweep-";
  for (char c : value) {
    const bool safe =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '+';
    name += safe ? c : '_';
  }
  // "." and ".." after the prefix are harmless ("sweep-.."), so no further special case.
  return name;
}

}  // namespace standoff::batch
