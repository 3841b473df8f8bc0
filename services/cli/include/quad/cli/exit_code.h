// The exit codes of every quad_* program and quadctl, one table for the programs, the launcher's
// verdict and the tests (tests/lib.sh reads its EXIT_* names from this header).
#pragma once

namespace quad {

enum class Exit : int {
  Ok = 0,                 // done: flown whole and converged, or the command did what it said
  Failed = 1,             // failed: a process or a vehicle (diverged, crashed), a file, a signal
  BadInput = 2,           // a bad flag, file or argument, refused before anything ran
  StartupIncomplete = 3,  // a role process gave up its start-up (no match, no first command)
  NotConverged = 4,       // flown whole, but a vehicle ended farther than converge_within
  RecordingGaps = 5,      // flown, but the recording has steps missing
  RecordingFailed = 6,    // the recording could not be written (a full disk, a lost folder)
  Interrupted = 130,      // stopped by SIGINT or SIGTERM before it finished
};

constexpr int code(Exit e) { return static_cast<int>(e); }

// One line for a code, as the launcher names its children's exits.
constexpr const char* meaning(Exit e) {
  switch (e) {
    case Exit::Ok:
      return "done";
    case Exit::Failed:
      return "failed";
    case Exit::BadInput:
      return "bad input";
    case Exit::StartupIncomplete:
      return "start-up incomplete";
    case Exit::NotConverged:
      return "not converged";
    case Exit::RecordingGaps:
      return "recording with gaps";
    case Exit::RecordingFailed:
      return "recording failed";
    case Exit::Interrupted:
      return "interrupted";
  }
  return "?";
}

}  // namespace quad
