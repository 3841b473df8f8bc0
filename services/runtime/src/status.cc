#include "quad/runtime/status.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <system_error>

#include "quad/dds/node.h"
#include "quad/process/process_log.h"

namespace quad::dds {

nlohmann::json status_of(const Node& node, const std::string& role, const std::string& name,
                         bool finished) {
  nlohmann::json j = node.counters();
  j["role"] = role;
  j["name"] = name;
  j["finished"] = finished;
  j["fastdds_log"] = fastdds_log_counts();  // Fast DDS's own warnings and errors (process_log.h)
  return j;
}

void write_status(const std::filesystem::path& path, const nlohmann::json& status) {
  if (path.empty()) return;
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << status.dump(2) << "\n";
    out.close();  // the write's last bytes go out here: a full disk shows now
    if (!out) {
      std::error_code rm;
      std::filesystem::remove(tmp, rm);  // no part file left behind
      spdlog::error("{}: cannot write the status file (disk full?)", path.string());
      return;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code rm;
    std::filesystem::remove(tmp, rm);
    spdlog::error("{}: cannot write the status file: {}", path.string(), ec.message());
  }
}

nlohmann::json percentiles(std::vector<double> us) {
  nlohmann::json j = {
      {"p50_us", nullptr}, {"p99_us", nullptr}, {"max_us", nullptr}, {"count", us.size()}};
  if (us.empty()) return j;
  std::sort(us.begin(), us.end());
  const auto q = [&](double f) {
    return us[static_cast<std::size_t>(f * static_cast<double>(us.size() - 1))];
  };
  j["p50_us"] = q(0.5);
  j["p99_us"] = q(0.99);
  j["max_us"] = us.back();
  return j;
}

nlohmann::json percentiles(const roles::LatencyHistogram& h) {
  nlohmann::json j = {
      {"p50_us", nullptr}, {"p99_us", nullptr}, {"max_us", nullptr}, {"count", h.count()}};
  if (h.count() == 0) return j;
  j["p50_us"] = h.quantile(0.5);
  j["p99_us"] = h.quantile(0.99);
  j["max_us"] = h.max();
  return j;
}

}  // namespace quad::dds
