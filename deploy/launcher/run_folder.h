// The output folder a run owns. A run takes <out>/.quad.lock (flock, shared by the launchers
// of one run: a deployment's hosts may write into one folder on a shared file system) and
// writes its run id in it; a launcher of another run is refused while a launcher of the run
// in it lives. The first launcher of a run into a folder needs it empty (but for the lock of
// a run that is over): with `force` it clears it first, else it is refused with what is in
// it. Files are not followed through symlinks: a symlink in the way of the lock is refused.
#pragma once

#include <filesystem>
#include <string>

#include "quad/runtime/service.h"

namespace quad::launch {

class RunFolder {
 public:
  // Takes `dir` (created if missing) for run `run_id`; throws dds::ConfigError naming the
  // folder and what stops it.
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
using dds::run_id_problem;  // quad/runtime/service.h

}  // namespace quad::launch
