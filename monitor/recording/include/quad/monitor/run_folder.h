// The output folder a run owns (quad_launch's, quad_reference's). A run takes <out>/.quad.lock
// (flock, shared by the launchers of one run: a deployment's hosts may write into one folder
// on a shared file system) and writes its run id in it; a program of another run is refused
// while one of the run in it lives. The first of a run into a folder needs it empty (but for
// the lock of a run that is over). `force` clears a folder that holds an earlier run, the one
// marked by its .quad.lock: a folder of other files (no .quad.lock) is never cleared, and is
// refused with the reason. Files are not followed through symlinks: a symlink in the way of
// the lock is refused.
#pragma once

#include <filesystem>
#include <string>

namespace quad {

class RunFolder {
 public:
  // Takes `dir` (created if missing) for run `run_id`; throws ConfigError
  // (quad/cli/config_error.h) naming the folder and what stops it.
  RunFolder(const std::filesystem::path& dir, const std::string& run_id, bool force);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  // True when this launcher found another launcher of its run already in the folder.
  bool joined() const { return joined_; }
  // Entries removed by `force` (0 without it).
  long cleared() const { return cleared_; }

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
  bool joined_ = false;
  long cleared_ = 0;
};

// A fresh run id: 12 hexadecimal digits from the system's random source.
std::string fresh_run_id();
// The run id launchers started apart agree on: "d" and 12 hexadecimal digits of a hash of
// `text` (a deployment file's contents).
std::string derived_run_id(const std::string& text);

}  // namespace quad
