#include "quad/monitor/recording.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace quad {
namespace {

void append(std::string& line, double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  line.append(buf, res.ptr);
  line.push_back(',');
}

void append(std::string& line, const Vec3& v) {
  for (int i = 0; i < 3; ++i) append(line, v[i]);
}

void append(std::string& line, const Quat& q) {
  append(line, q.eta);
  append(line, q.eps);
}

nlohmann::json to_json(const SignalStats& s) {
  nlohmann::json j = {{"final", s.final}, {"rms", s.rms}, {"max", s.max}};
  j["settling_time"] =
      std::isnan(s.settling_time) ? nlohmann::json(nullptr) : nlohmann::json(s.settling_time);
  return j;
}

}  // namespace

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> columns = {
      "step", "t", "p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "pd_x", "pd_y", "pd_z", "p_hat_x",
      "p_hat_y", "p_hat_z", "v_hat_x", "v_hat_y", "v_hat_z", "q_eta", "q_x", "q_y", "q_z", "qd_eta",
      "qd_x", "qd_y", "qd_z", "w_x", "w_y", "w_z", "err_p", "err_p_obs", "err_v_obs", "dq_eta",
      "dq_eps", "theta_hat_1", "theta_hat_2", "theta_hat_3", "thrust", "tau_x", "tau_y", "tau_z",
      "tau_norm",
      // PlantTruth (plant_model.h): rotor speeds, the wrench acting on the body, the wind.
      "omega_1", "omega_2", "omega_3", "omega_4", "applied_thrust", "applied_tau_x",
      "applied_tau_y", "applied_tau_z", "wind_x", "wind_y", "wind_z"};
  return columns;
}

namespace {

std::string csv_header() {
  std::string h;
  for (const auto& c : csv_columns()) h += c + ",";
  h.back() = '\n';
  return h;
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& path, long decimation)
    : file_(path, csv_header()), decimation_(decimation < 1 ? 1 : decimation) {}

void CsvWriter::write(const VehicleSample& s) {
  if (s.step % decimation_ != 0) return;
  const SampleErrors e = errors(s);
  line_.clear();
  line_ += std::to_string(s.step);
  line_.push_back(',');
  append(line_, s.t);
  append(line_, s.truth.p_W);
  append(line_, s.truth.v_W);
  append(line_, s.reference.p_W);
  append(line_, s.estimate.p_hat_W);
  append(line_, s.estimate.v_hat_W);
  append(line_, s.truth.Q_WB);
  append(line_, s.setpoint.Q_d);
  append(line_, s.truth.w_B);
  for (double x : {e.err_p, e.err_p_obs, e.err_v_obs, e.dq_eta, e.dq_eps}) append(line_, x);
  append(line_, s.actuator.theta_hat);
  append(line_, e.thrust);
  append(line_, s.actuator.tau_B);
  append(line_, e.tau_norm);
  for (int i = 0; i < 4; ++i) append(line_, s.plant.rotor_speeds[i]);
  append(line_, s.plant.applied.thrust);
  append(line_, s.plant.applied.tau_B);
  append(line_, s.plant.wind_W);
  line_.back() = '\n';
  file_.append(line_);
}

long trim_torn_line(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error("cannot open " + path.string() + ": " + std::strerror(errno));
  const off_t size = ::lseek(fd, 0, SEEK_END);
  off_t end = size;
  char buf[4096];
  bool found = false;
  while (end > 0 && !found) {
    const off_t from =
        end > static_cast<off_t>(sizeof buf) ? end - static_cast<off_t>(sizeof buf) : 0;
    const ssize_t n = ::pread(fd, buf, static_cast<std::size_t>(end - from), from);
    if (n <= 0) break;
    for (ssize_t i = n - 1; i >= 0; --i)
      if (buf[i] == '\n') {
        end = from + i + 1;
        found = true;
        break;
      }
    if (!found) end = from;
  }
  const bool ok = end == size || ::ftruncate(fd, end) == 0;
  const int err = errno;
  ::close(fd);
  if (!ok) throw std::runtime_error("cannot trim " + path.string() + ": " + std::strerror(err));
  return static_cast<long>(size - end);
}

nlohmann::json summary_json(const RunInfo& info, const std::vector<VehicleSummary>& vehicles) {
  nlohmann::json j;
  j["scenario"] = info.scenario;
  j["mode"] = info.mode;
  j["dt"] = info.dt;
  j["steps"] = info.last_step;
  long first = -1, last = -1;
  bool complete = !vehicles.empty(), converged = !vehicles.empty();
  for (const auto& v : vehicles) {
    if (v.last_step < 0) continue;
    if (first < 0 || v.first_step < first) first = v.first_step;
    if (v.last_step > last) last = v.last_step;
  }
  const long flown = last >= 0 ? last - first : 0;
  j["steps_flown"] = flown;
  j["wall_time_s"] = info.wall_time;
  const double sim_time = static_cast<double>(flown) * info.dt;
  j["real_time_factor"] = info.wall_time > 0 ? sim_time / info.wall_time : 0.0;
  j["vehicles"] = nlohmann::json::array();
  for (const auto& v : vehicles) {
    const RunSummary& r = v.run;
    const bool settled = r.samples > 0 && r.err_p.final <= info.converge_within;
    const bool whole = v.complete && v.dropped == 0;
    complete = complete && whole;
    converged = converged && settled;
    j["vehicles"].push_back(
        {{"id", v.id},
         {"complete", whole},
         {"converged", settled},
         {"first_step", v.first_step},
         {"last_step", v.last_step},
         {"steps_recorded", r.samples},
         {"steps_dropped", v.dropped},
         {"samples", r.samples},
         {"t_end", r.t_end},
         {"err_p", to_json(r.err_p)},
         {"err_p_obs", to_json(r.err_p_obs)},
         {"err_v_obs", to_json(r.err_v_obs)},
         {"dq_eps", to_json(r.dq_eps)},
         {"thrust_peak", r.thrust.max},
         {"tau_norm_peak", r.tau_norm.max},
         {"theta_hat_final",
          {r.theta_hat_final.x(), r.theta_hat_final.y(), r.theta_hat_final.z()}}});
    if (v.saturated_steps >= 0) j["vehicles"].back()["saturated_steps"] = v.saturated_steps;
  }
  j["converge_within"] = info.converge_within;
  j["complete"] = complete;
  j["converged"] = converged;
  return j;
}

void write_summary(const std::filesystem::path& path, const RunInfo& info,
                   const std::vector<VehicleSummary>& vehicles) {
  write_file_atomically(path, summary_json(info, vehicles).dump(2) + "\n");
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0)
    throw RecordingWriteError("cannot write " + tmp.string() + ": " + std::strerror(errno));
  if (const int err = write_all(fd, text)) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw RecordingWriteError("cannot write " + path.string() + ": " + std::strerror(err));
  }
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;
  if (::close(fd) != 0 || !ok || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw RecordingWriteError("cannot write " + path.string() + ": " + std::strerror(err));
  }
}

}  // namespace quad
