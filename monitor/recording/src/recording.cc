#include "quad/monitor/recording.h"

#include <charconv>
#include <cmath>
#include <fstream>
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
      "step",        "t",         "p_x",       "p_y",    "p_z",     "v_x",         "v_y",
      "v_z",         "pd_x",      "pd_y",      "pd_z",   "p_hat_x", "p_hat_y",     "p_hat_z",
      "v_hat_x",     "v_hat_y",   "v_hat_z",   "q_eta",  "q_x",     "q_y",         "q_z",
      "qd_eta",      "qd_x",      "qd_y",      "qd_z",   "w_x",     "w_y",         "w_z",
      "err_p",       "err_p_obs", "err_v_obs", "dq_eta", "dq_eps",  "theta_hat_1", "theta_hat_2",
      "theta_hat_3", "thrust",    "tau_x",     "tau_y",  "tau_z",   "tau_norm"};
  return columns;
}

CsvWriter::CsvWriter(const std::filesystem::path& path, long decimation)
    : path_(path), decimation_(decimation < 1 ? 1 : decimation) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot write " + path.string());
  std::string header;
  for (const auto& c : csv_columns()) header += c + ",";
  header.back() = '\n';
  std::fputs(header.c_str(), file_);
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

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
  line_.back() = '\n';
  std::fwrite(line_.data(), 1, line_.size(), file_);
}

void CsvWriter::close() {
  if (!file_) return;
  const bool failed = std::ferror(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || close_failed) throw std::runtime_error("error writing " + path_.string());
}

void write_summary(const std::filesystem::path& path, const RunInfo& info,
                   const std::vector<VehicleSummary>& vehicles) {
  nlohmann::json j;
  j["scenario"] = info.scenario;
  j["mode"] = info.mode;
  j["dt"] = info.dt;
  j["steps"] = info.steps;
  j["wall_time_s"] = info.wall_time;
  const double sim_time = static_cast<double>(info.steps) * info.dt;
  j["real_time_factor"] = info.wall_time > 0 ? sim_time / info.wall_time : 0.0;
  j["vehicles"] = nlohmann::json::array();
  for (const auto& v : vehicles) {
    const RunSummary& r = v.run;
    j["vehicles"].push_back(
        {{"id", v.id},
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
  }
  std::ofstream out(path);
  out << j.dump(2) << '\n';
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace quad
