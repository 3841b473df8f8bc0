// What a run that ended came to, from what its processes left in the output folder: the
// plants' status files (crashed vehicles, a stalled loop) and the recorder's summary.json
// (every vehicle recorded to the end, nothing dropped; every vehicle settled). The
// launcher's exit status follows from it (docs/operations.md, "Exit status"):
//   0  every vehicle flew to the end, was recorded whole and converged;
//   1  a failure: a process failed, a vehicle crashed, the loop stalled, the machine could
//      not keep real time (the plant's loop keeping), the run timed out;
//   4  flown and recorded whole, but a vehicle ended farther from its reference than the
//      scenario's converge_within (summary.json: converged false);
//   5  flown to the end, but the recording has gaps: steps missing or dropped (real time:
//      a process killed or frozen, a link cut; summary.json: complete false).
// 130 (interrupted) and the other statuses of supervision are kept.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quad/cli/exit_code.h"

namespace quad::launch {

struct Verdict {
  int exit_code = 0;
  std::vector<std::string> failures;   // why it failed, one line each
  std::vector<std::string> gaps;       // vehicles whose recording is incomplete
  std::vector<std::string> unsettled;  // vehicles that did not converge
  nlohmann::json json() const;
  // Another host's launcher ended with `code` (0, 4 or 5; others are failures already).
  void merge_remote(const std::string& name, int remote);
};

// `exit_code`: what supervision ended with (0: the run completed); `plants`: the plants'
// status files of this launcher; `summary`: the recording's summary.json (empty path: none
// here). A file that is missing or unreadable is itself a failure.
Verdict judge(int exit_code, const std::vector<std::filesystem::path>& plants,
              const std::filesystem::path& summary);

}  // namespace quad::launch
