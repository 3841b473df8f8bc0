#include "fault_desk.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "QuadPubSubTypes.h"
#include "quad/dds/fault_codec.h"
#include "quad/dds/topics.h"
#include "quad/runtime/fault_request.h"
#include "quad/runtime/service.h"

namespace quad {
namespace {

DashboardServer::Answer error(int status, const std::string& why) {
  return {status, nlohmann::json{{"error", why}}.dump()};
}

}  // namespace

FaultDesk::FaultDesk(dds::Node& node, Mode mode, std::string from, double answer_timeout_s)
    : out_(node.writer<quad_msgs::FaultCommand, quad_msgs::FaultCommandPubSubType>(
          dds::topics::kFaultCommand, dds::profile(mode, "config", true))),
      from_(std::move(from)),
      timeout_s_(answer_timeout_s) {}

DashboardServer::Answer FaultDesk::submit(const std::string& op, const std::string& body) {
  FaultRule rule;
  try {
    const nlohmann::json j = body.empty() ? nlohmann::json::object() : nlohmann::json::parse(body);
    rule = dds::rule_of(dds::fault_request_of(j), op == "set", dds::FieldNames::Json);
  } catch (const nlohmann::json::exception& e) {
    return error(400, std::string("the request is not JSON: ") + e.what());
  } catch (const dds::ConfigError& e) {
    return error(400, e.what());
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (out_.status().matched == 0)
    return error(503, "no launcher holds this run's faults (the recorder runs without one?)");
  const unsigned long long id = next_id_++;
  try {
    out_.write(dds::fault_command(op, rule, from_, id));
  } catch (const std::exception& e) {
    return error(503, std::string("the command could not be sent: ") + e.what());
  }
  spdlog::info("dashboard: fault {} {} sent to the launcher (request {})", op, dds::describe(rule),
               id);
  waiting_.insert(id);
  const bool got = answered_.wait_for(lock, std::chrono::duration<double>(timeout_s_),
                                      [&] { return answers_.count(id) > 0; });
  waiting_.erase(id);
  if (!got) {
    spdlog::warn("dashboard: no answer to fault request {} within {} s", id, timeout_s_);
    return error(504, "the launcher did not answer within " + fmt::format("{}", timeout_s_) + " s");
  }
  const quad_msgs::FaultTable answer = answers_.at(id);
  answers_.erase(id);
  if (answer.last_error().size() > 0)
    return error(400, "refused by the launcher: " + answer.last_error().to_string());
  return {200, dds::fault_table_json(answer).dump()};
}

void FaultDesk::on_table(const quad_msgs::FaultTable& t) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = t;
    if (t.last_from() == from_ && waiting_.count(t.last_id()))
      answers_[t.last_id()] = t;  // a request of ours waits for it
  }
  answered_.notify_all();
}

std::string FaultDesk::table_json() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_ ? dds::fault_table_json(*latest_).dump() : "";
}

}  // namespace quad
