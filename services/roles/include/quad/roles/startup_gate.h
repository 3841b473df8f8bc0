// The start-up gate of every process (quad/runtime/startup.h waits on it): what it still misses
// (its matches, the ready processes, the missions, ...) against the time it has waited. It is
// open once nothing is missing; while something is, it says so after 5 s and every 10 s
// after; past the timeout it gives up (the process exits 3, StartupIncomplete, and the
// launcher may start it again).
// Pure: std only.
#pragma once

#include <string>

namespace quad::roles {

class StartupGate {
 public:
  enum class Verdict { Open, Wait, Note, GiveUp };
  explicit StartupGate(double timeout_s, double first_note_s = 5.0, double note_every_s = 10.0)
      : timeout_s_(timeout_s), next_note_s_(first_note_s), every_s_(note_every_s) {}

  // `missing`: what is still missing ("" for nothing), after `waited_s` seconds.
  Verdict check(const std::string& missing, double waited_s) {
    if (missing.empty()) return Verdict::Open;
    if (waited_s > timeout_s_) return Verdict::GiveUp;
    if (waited_s >= next_note_s_) {
      while (next_note_s_ <= waited_s) next_note_s_ += every_s_;
      return Verdict::Note;
    }
    return Verdict::Wait;
  }

 private:
  double timeout_s_, next_note_s_, every_s_;
};

}  // namespace quad::roles
