#include "run_end.h"

#include <spdlog/spdlog.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "quad/monitor/recording.h"

namespace quad::launch {

namespace fs = std::filesystem;

namespace {

// The figures of the recording (quad_figures), its output in logs/figures.log and its
// progress on the console every 2 s (a fleet's figures take minutes); false when they failed.
bool render_figures(const fs::path& bin_dir, const fs::path& out_dir) {
  const fs::path log = out_dir / "logs" / "figures.log";
  const std::string cmd =
      "'" + (bin_dir / "quad_figures").string() + "' '" + out_dir.string() + "' 2>&1";
  std::ofstream out(log);
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) {
    spdlog::error("figures: cannot start {}", (bin_dir / "quad_figures").string());
    return false;
  }
  spdlog::info("drawing the figures into {} (log: {})", (out_dir / "figures").string(),
               log.string());
  auto last = std::chrono::steady_clock::now();
  std::string progress;  // the newest progress line not yet shown
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) {
    out << buf;
    const std::string line(buf);
    if (line.find("] vehicle ") == std::string::npos) continue;
    progress = line.substr(0, line.find_last_not_of('\n') + 1);
    if (std::chrono::steady_clock::now() - last >= std::chrono::seconds(2)) {
      spdlog::info("{}", progress);
      progress.clear();
      last = std::chrono::steady_clock::now();
    }
  }
  const int rc = ::pclose(p);
  if (rc != 0) {
    spdlog::error("figures failed (log: {})", log.string());
    return false;
  }
  spdlog::info("figures in {}", (out_dir / "figures").string());
  return true;
}

// A recorder killed by a signal may have died inside a write: its CSVs are cut back to their
// last whole line (quad/monitor/recording.h).
void repair_recording(const std::vector<Child>& children, const fs::path& out_dir) {
  bool killed = false;
  for (const auto& ch : children)
    killed |= ch.role == Role::Recorder && ch.exited && WIFSIGNALED(ch.status);
  if (!killed) return;
  for (const auto& e : fs::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("vehicle_", 0) != 0 || e.path().extension() != ".csv" || e.is_symlink())
      continue;
    if (const long cut = trim_torn_line(e.path()); cut > 0)
      spdlog::warn("{}: the killed recorder left a part line: {} byte(s) cut", e.path().string(),
                   cut);
  }
}

// The run's end: what it says, the figures, the verdict (verdict.h); the exit status.
}  // namespace

Verdict finish_run(const SuperviseResult& run, const std::vector<Child>& children,
                   const LaunchOptions& o, const LaunchConfig& c) {
  repair_recording(children, c.out_dir);
  bool recorded_here = false;
  std::vector<fs::path> plants;
  for (const auto& ch : children) {
    recorded_here |= ch.role == Role::Recorder;
    if (ch.role == Role::Plant) plants.push_back(c.out_dir / "logs" / (ch.name + ".status.json"));
  }
  int supervised = run.exit_code >= 0 ? run.exit_code : code(Exit::Ok);
  if (run.exit_code < 0) {
    if (run.monitor_failed) {
      spdlog::error(
          "run finished in {:.2f} s, but the monitor failed: the recording in {} is "
          "incomplete",
          run.elapsed_s, c.out_dir.string());
      supervised = code(Exit::Failed);
    } else {
      spdlog::info("run finished in {:.2f} s; recording in {}", run.elapsed_s, c.out_dir.string());
    }
    if (!run.failed_over.empty()) {
      spdlog::error("{} died during the run; the hot standby flew on (exit 1)", run.failed_over);
      supervised = code(Exit::Failed);
    }
  }
  const bool summary_here = recorded_here && !o.no_recorder && !run.monitor_failed;
  Verdict v = judge(supervised, plants, summary_here ? c.out_dir / "summary.json" : fs::path());
  // The other hosts' launchers (--all) judged their shares: the worst verdict is the run's.
  for (const auto& ch : children)
    if (ch.role == Role::Launcher && ch.exited && WIFEXITED(ch.status))
      v.merge_remote(ch.name, WEXITSTATUS(ch.status));
  for (const auto& f : v.failures) spdlog::error("{}", f);
  for (const auto& g : v.gaps) spdlog::error("{}", g);
  for (const auto& u : v.unsettled) spdlog::warn("{}", u);
  if (v.exit_code == code(Exit::RecordingGaps))
    spdlog::error("flown to the end, but the recording of {} vehicle(s) has gaps (exit {})",
                  v.gaps.size(), code(Exit::RecordingGaps));
  if (v.exit_code == code(Exit::NotConverged))
    spdlog::warn("flown and recorded whole, but {} vehicle(s) did not converge (exit {})",
                 v.unsettled.size(), code(Exit::NotConverged));
  if (run.exit_code < 0 && !o.no_figures && recorded_here && !run.monitor_failed &&
      !render_figures(c.bin_dir, c.out_dir) && v.exit_code != code(Exit::Failed)) {
    v.failures.push_back("the figures failed");
    v.exit_code = code(Exit::Failed);
  }
  return v;
}

}  // namespace quad::launch
