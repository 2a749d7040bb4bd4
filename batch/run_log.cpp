#include "batch/run_log.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/write_error.h"

namespace standoff::batch {
namespace {

std::string systemError(const std::string& path, const std::string& what) {
  return path + ": " + what + ": " + std::strerror(errno);
}

}  // namespace

RunLogContents readRunLog(const std::string& path) {
  RunLogContents contents;
  std::ifstream in(path, std::ios::binary);
  if (!in) return contents;  // no log yet: nothing recorded
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const size_t last_newline = text.rfind('\n');
  contents.valid_bytes = last_newline == std::string::npos ? 0 : last_newline + 1;
  contents.torn_bytes = text.size() - contents.valid_bytes;
  size_t begin = 0;
  int line_number = 0;
  while (begin < contents.valid_bytes) {
    const size_t end = text.find('\n', begin);
    ++line_number;
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    if (line.empty()) continue;
    nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.is_object() || !record.contains("run") ||
        !record["run"].is_number_integer()) {
      throw RunLogError(path + ":" + std::to_string(line_number) +
                        ": not a run record (a JSON object with an integer \"run\")");
    }
    // The readers compare "status" with strings; another type would throw inside the JSON library.
    for (const char* key : {"status", "error"})
      if (record.contains(key) && !record[key].is_string())
        throw RunLogError(path + ":" + std::to_string(line_number) + ": \"" + key +
                          "\" is not a string");
    const int64_t run = record["run"].get<int64_t>();
    if (run < 0 || run > std::numeric_limits<int>::max())
      throw RunLogError(path + ":" + std::to_string(line_number) + ": \"run\" is out of range");
    contents.records.push_back(std::move(record));
  }
  return contents;
}

std::vector<nlohmann::json> deduplicateRuns(const std::vector<nlohmann::json>& records) {
  std::map<int, nlohmann::json> by_run;
  for (const nlohmann::json& r : records) {
    const int run = r["run"].get<int>();
    auto it = by_run.find(run);
    if (it == by_run.end()) {
      by_run.emplace(run, r);
      continue;
    }
    if (it->second.value("seed", nlohmann::json()) != r.value("seed", nlohmann::json())) {
      throw RunLogError("run " + std::to_string(run) +
                        " is recorded with two different seeds: the inputs come from "
                        "different batches (different --seed?)");
    }
    // A run retried after a failure elsewhere: the successful record is the one that counts.
    if (it->second.value("status", "") != "ok" && r.value("status", "") == "ok") it->second = r;
  }
  std::vector<nlohmann::json> out;
  out.reserve(by_run.size());
  for (auto& [run, r] : by_run) out.push_back(std::move(r));
  return out;
}

RunLog::RunLog(const std::string& path) : path_(path) {
  RunLogContents contents = readRunLog(path);
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw common::WriteError(systemError(path, "cannot open for appending"));
  if (contents.torn_bytes > 0) {
    // Only this process appends (one batch per directory), so truncating here cannot race.
    if (::ftruncate(fd_, static_cast<off_t>(contents.valid_bytes)) != 0)
      throw common::WriteError(systemError(path, "cannot truncate a torn last line"));
    ::fsync(fd_);
  }
  torn_bytes_ = contents.torn_bytes;
  records_ = std::move(contents.records);
  for (const auto& r : records_) ++recorded_[r["run"].get<int>()];
}

RunLog::~RunLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RunLog::append(const nlohmann::json& record) {
  // error_handler::replace: a stray invalid UTF-8 byte in a SUMO message must not lose the run.
  const std::string line =
      record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  ssize_t written;
  do {
    written = ::write(fd_, line.data(), line.size());
  } while (written < 0 && errno == EINTR);
  if (written < 0) throw common::WriteError(systemError(path_, "append failed"));
  if (static_cast<size_t>(written) != line.size()) {
    // A short write leaves a torn line: cut it off now rather than at the next resume.
    struct stat st {};
    if (::fstat(fd_, &st) == 0) ::ftruncate(fd_, st.st_size - static_cast<off_t>(written));
    throw common::WriteError(path_ + ": short write (disk full?)");
  }
  if (::fsync(fd_) != 0) throw common::WriteError(systemError(path_, "fsync failed"));
  records_.push_back(record);
  ++recorded_[record["run"].get<int>()];
}

}  // namespace standoff::batch
