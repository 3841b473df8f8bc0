// quad_mcap_csv: the CSVs of a run made again from its run.mcap alone
// (quad/monitor/mcap_playback.h): OUT/vehicle_<id>.csv (the recorder's columns,
// quad/monitor/recording.h), OUT/links.csv (quad/monitor/links_csv.h) and OUT/events.jsonl (the
// event log), so that quad_figures can draw a run of which only the MCAP is left, also one whose
// recorder was killed (every whole chunk of it).
#include <spdlog/spdlog.h>

#include <filesystem>
#include <map>
#include <memory>
#include <system_error>

#include "quad/cli/cli.h"
#include "quad/monitor/line_file.h"
#include "quad/monitor/links_csv.h"
#include "quad/monitor/mcap_playback.h"
#include "quad/monitor/recording.h"
#include "quad/process/process_log.h"

using quad::code;
using quad::Exit;

namespace fs = std::filesystem;

namespace {

// OUT must be new or hold no CSV; --force removes the CSVs a run leaves there first.
bool prepare_out(const fs::path& out, bool force) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    spdlog::error("{}: cannot create the output folder: {}", out.string(), ec.message());
    return false;
  }
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    const bool ours = name == "links.csv" || name == "events.jsonl" ||
                      (name.rfind("vehicle_", 0) == 0 && e.path().extension() == ".csv");
    if (!ours) continue;
    if (!force) {
      spdlog::error("{}: the output folder has CSVs already ({}); --force replaces them",
                    out.string(), name);
      return false;
    }
    fs::remove(e.path(), ec);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The CSVs of a run made again from its run.mcap: OUT/vehicle_<id>.csv, OUT/links.csv and "
      "OUT/events.jsonl, as the recorder writes them.\nExit 0: the whole file exported; 1: a "
      "damaged file or a write error; 2: bad input (options, no such file, an output folder "
      "in use); 5: the file stops early (its recorder was killed): every whole chunk exported."};
  quad::cli::add_version(app);
  fs::path mcap_path, out_dir;
  bool force = false;
  std::string log_level = "info";
  app.add_option("mcap", mcap_path, "the run.mcap to read")->required();
  app.add_option("-o,--out", out_dir, "output folder (default: csv_from_mcap beside the file)");
  app.add_flag("--force", force, "replace the CSVs already in the output folder");
  quad::cli::add_log_level_option(app, log_level);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  quad::dds::setup_process_log("mcap_csv");
  spdlog::set_level(spdlog::level::from_str(log_level));

  if (!fs::is_regular_file(mcap_path)) {
    spdlog::error("{}: no such file", mcap_path.string());
    return code(Exit::BadInput);
  }
  if (out_dir.empty()) out_dir = fs::absolute(mcap_path).parent_path() / "csv_from_mcap";
  if (!prepare_out(out_dir, force)) return code(Exit::BadInput);

  try {
    std::map<unsigned, std::unique_ptr<quad::CsvWriter>> csv;
    quad::LinksCsvWriter links(out_dir / "links.csv");
    quad::LineFile events(out_dir / "events.jsonl", "");
    const quad::dds::PlaybackResult r = quad::dds::play_mcap(
        mcap_path, {[&](unsigned id, const quad::VehicleSample& s) {
                      auto& w = csv[id];
                      if (!w)
                        w = std::make_unique<quad::CsvWriter>(
                            out_dir / ("vehicle_" + std::to_string(id) + ".csv"), 1);
                      w->write(s);
                    },
                    [&](const quad::LinkRow& row) { links.write(row); },
                    [&](const std::string& json) { events.append(json + "\n"); }});
    for (auto& [id, w] : csv) w->close();
    links.close();
    events.close();
    for (const auto& [id, v] : r.vehicles)
      spdlog::info("vehicle {}: {} steps{}", id, v.steps,
                   v.dropped ? fmt::format(" ({} incomplete in the file, left out)", v.dropped)
                             : std::string());
    spdlog::info("{} messages, {} link rows, {} events from {} into {}", r.read.messages,
                 r.link_rows, r.events, mcap_path.string(), out_dir.string());
    if (!r.read.finished) {
      spdlog::warn(
          "{}: the file stops at byte {} without its footer (its writer was killed?): "
          "everything whole before it exported",
          mcap_path.string(), r.read.whole_bytes);
      return code(Exit::RecordingGaps);
    }
    return code(Exit::Ok);
  } catch (const quad::mcap::ReadError& e) {
    spdlog::error("{}", e.what());
  } catch (const quad::RecordingWriteError& e) {
    spdlog::error("{}", e.what());
  } catch (const std::exception& e) {  // e.g. a file system error in the output folder
    spdlog::error("{}: {}", out_dir.string(), e.what());
  }
  return code(Exit::Failed);
}
