#include "verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace quad::launch {
namespace {

// The JSON in `path`, or a null one with `why` set.
nlohmann::json read_json(const std::filesystem::path& path, std::string& why) {
  std::ifstream in(path);
  if (!in) {
    why = path.string() + ": missing";
    return nullptr;
  }
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    why = path.string() + ": not readable JSON (" + e.what() + ")";
    return nullptr;
  }
}

}  // namespace

nlohmann::json Verdict::json() const {
  return {
      {"exit_code", exit_code}, {"failures", failures}, {"gaps", gaps}, {"unsettled", unsettled}};
}

void Verdict::merge_remote(const std::string& name, int remote) {
  if (remote == code(Exit::RecordingGaps))
    gaps.push_back(name + ": its share of the recording has gaps");
  if (remote == code(Exit::NotConverged))
    unsettled.push_back(name + ": a vehicle did not converge");
  // Ok < NotConverged < RecordingGaps; a failure (Failed, Interrupted, ...) stays.
  const auto rank = [](int c) {
    return c == code(Exit::Ok)              ? 0
           : c == code(Exit::NotConverged)  ? 1
           : c == code(Exit::RecordingGaps) ? 2
                                            : 3;
  };
  if (rank(remote) < 3 && rank(remote) > rank(exit_code)) exit_code = remote;
}

Verdict judge(int exit_code, const std::vector<std::filesystem::path>& plants,
              const std::filesystem::path& summary) {
  Verdict v;
  v.exit_code = exit_code;
  // A failure found here makes a completed run's status 1; a run that supervision already
  // ended (1, 130 when interrupted) keeps its status.
  const auto fail = [&v, exit_code](const std::string& why) {
    v.failures.push_back(why);
    if (exit_code == 0) v.exit_code = 1;
  };
  std::vector<long> crashed;  // vehicles whose recording ends at their crash, by design
  for (const auto& p : plants) {
    std::string why;
    const nlohmann::json st = read_json(p, why);
    if (st.is_null()) {
      if (exit_code == 0) fail(why);
      continue;
    }
    for (const auto& c : st.value("crashes", nlohmann::json::array()))
      fail(c.get<std::string>() + " (crashed)");
    for (const auto& veh : st.value("vehicles", nlohmann::json::array()))
      if (veh.value("crashed", false)) crashed.push_back(veh.value("id", -1L));
    for (const char* key : {"stall", "behind"})  // the loop stalled; it could not keep real time
      if (st.contains(key) && st[key].is_string()) fail(st[key].get<std::string>());
  }
  if (!summary.empty()) {
    std::string why;
    const nlohmann::json s = read_json(summary, why);
    if (s.is_null()) {
      // A run that already failed (the recorder itself, often) may leave none: its cause is
      // the failure said, not the file.
      if (exit_code == 0 || std::filesystem::exists(summary)) fail(why);
    } else {
      const long last = s.value("steps", 0L);
      for (const auto& veh : s.value("vehicles", nlohmann::json::array())) {
        const std::string name = "vehicle " + std::to_string(veh.value("id", -1));
        const bool was_crashed =
            std::find(crashed.begin(), crashed.end(), veh.value("id", -1L)) != crashed.end();
        if (was_crashed) continue;  // its failure is the crash, said above
        if (!veh.value("complete", false)) {
          v.gaps.push_back(
              name + ": recorded steps " + std::to_string(veh.value("first_step", -1L)) + " to " +
              std::to_string(veh.value("last_step", -1L)) + " of 0 to " + std::to_string(last) +
              ", " + std::to_string(veh.value("steps_dropped", 0L)) + " dropped");
        } else if (!veh.value("converged", false)) {
          const auto& e = veh["err_p"];
          const auto num = [](const nlohmann::json& x) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.3g", x.is_number() ? x.get<double>() : std::nan(""));
            return std::string(buf);
          };
          v.unsettled.push_back(name + ": ended " + num(e["final"]) +
                                " m from its reference, more than converge_within " +
                                num(s["converge_within"]) + " m");
        }
      }
    }
  }
  if (v.exit_code == 0 && !v.gaps.empty()) v.exit_code = code(Exit::RecordingGaps);
  if (v.exit_code == 0 && !v.unsettled.empty()) v.exit_code = code(Exit::NotConverged);
  return v;
}

}  // namespace quad::launch
