#pragma once
// The output-folder discipline of `standoff run`.
//
// Everything a run writes goes first into a staging folder inside DIR (DIR/.standoff-staging-PID)
// and is moved into place only when the run has succeeded, all outputs together: a refused or
// failed run leaves DIR exactly as it was (an earlier run's summary.json included), and a
// successful one leaves no file of an earlier run beside its own (no stale chase.mp4, figures/ or
// sumo/). Staging folders of killed runs (their process gone) are removed by the next run in DIR.
#include <filesystem>
#include <string>
#include <vector>

namespace standoff::cosim {

// The names a run may write in DIR; a commit replaces all of them.
const std::vector<std::string>& runOutputNames();

// Checks, without creating anything, that `dir` is or can be made a writable directory.
// Throws InputError naming `option`.
void checkOutputDirectory(const std::string& dir, const std::string& option);

// The containers the video is written in (ffmpeg's H.264 muxers); a --video or render --out
// with another extension is a mistake.
const std::vector<std::string>& videoFileExtensions();

// Checks, without creating anything, a user-chosen output file (e.g. --video PATH): its folder can
// be created and written, its name ends in one of `extensions`, it is not a folder, device or
// other special file, and it is none of the run's own outputs in `run_dir`. An existing regular
// file with a matching extension is replaced. Throws InputError naming `option`.
void checkOutputFile(const std::string& path, const std::string& option,
                     const std::vector<std::string>& extensions, const std::string& run_dir);

class RunFolder {
 public:
  // Creates DIR (and its parents) and an empty staging folder; removes stale staging folders.
  // Throws OutputError when that fails.
  explicit RunFolder(std::string dir);
  // Without commit(): removes the staging folder and what it holds; DIR is left as it was.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& staging() const { return staging_; }
  // Where this run writes `name` (a run output name, or a relative path under one).
  std::filesystem::path staged(const std::string& name) const { return staging_ / name; }

  // Where a path inside the staging folder will be once committed (other paths are returned as
  // they are): what summary.json names.
  std::string publishedPath(const std::string& path) const;
  // Links (or copies) the file `from` (e.g. a cache under DIR/sumo) into the staging folder at
  // `relative`, so that the commit keeps it. Missing sources are ignored.
  void carryOver(const std::filesystem::path& from, const std::string& relative);
  // Publishes a staged file at an outside path (a --video PATH) as part of the commit.
  void publishElsewhere(const std::string& staged_name, const std::filesystem::path& to);

  // Removes the earlier run's outputs in DIR and moves the staged ones into place. Throws
  // OutputError when a move fails.
  void commit();

 private:
  std::filesystem::path dir_, staging_;
  std::vector<std::pair<std::string, std::filesystem::path>> elsewhere_;
  bool committed_ = false;
};

}  // namespace standoff::cosim
