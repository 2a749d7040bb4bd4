#pragma once
// runs.jsonl: the batch's durable record, one JSON object per finished run and line.
// A line is appended with a single write() on an O_APPEND descriptor and fsync'ed, so a kill at
// any moment leaves either the whole line or (if the kernel was mid-write) a last line without
// its newline, which the next open discards. Nothing else is ever written to the file.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace standoff::batch {

// The content of a runs.jsonl is not a batch's record (a corrupt line, runs of two batches):
// bad input, as opposed to an I/O failure (common::WriteError).
struct RunLogError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads the complete lines of a runs.jsonl. A last line without a trailing newline is a torn
// append and is ignored (reported in `torn_bytes`). Lines that are not JSON objects with an
// integer "run" throw RunLogError naming the file and line number.
struct RunLogContents {
  std::vector<nlohmann::json> records;  // in file order
  size_t valid_bytes = 0;               // length of the complete lines
  size_t torn_bytes = 0;                // bytes after the last newline
};
RunLogContents readRunLog(const std::string& path);

// Keeps one record per run index (the first "ok" one, else the first one) and sorts by index.
// Throws RunLogError when two records of the same index carry different seeds: they come
// from different batches and must not be joined.
std::vector<nlohmann::json> deduplicateRuns(const std::vector<nlohmann::json>& records);

class RunLog {
 public:
  // Opens (creating if needed) PATH for appending, first truncating a torn last line away.
  // Throws common::WriteError when it cannot.
  explicit RunLog(const std::string& path);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  // The records present when the log was opened, plus those appended since.
  const std::vector<nlohmann::json>& records() const { return records_; }
  bool contains(int run) const { return recorded_.count(run) > 0; }
  size_t discardedTornBytes() const { return torn_bytes_; }

  // Appends one record as one line: a single write(), then fsync. Throws common::WriteError
  // when the write fails or is short (disk full): the batch must not go on silently.
  void append(const nlohmann::json& record);

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<nlohmann::json> records_;
  std::map<int, int> recorded_;  // run index -> count
  size_t torn_bytes_ = 0;
};

}  // namespace standoff::batch
