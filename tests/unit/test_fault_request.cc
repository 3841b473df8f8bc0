// A fault change as a user words it (quad/runtime/fault_request.h), from quadctl's options and from
// the dashboard's JSON alike: durations with their units, vehicles, the loss models; every
// wrong field refused by its name as the user wrote it.
#include <gtest/gtest.h>

#include "quad/dds/fault_codec.h"
#include "quad/runtime/fault_request.h"
#include "quad/runtime/service.h"

using quad::dds::ConfigError;
using quad::dds::fault_request_of;
using quad::dds::FaultRequest;
using quad::dds::FieldNames;
using quad::dds::parse_duration;
using quad::dds::rule_of;

namespace {

// The message of the ConfigError `f` throws ("" when it does not).
template <typename F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FaultRequest, DurationsTakeSecondsMillisecondsAndMicroseconds) {
  EXPECT_DOUBLE_EQ(parse_duration("20ms", "delay"), 0.020);
  EXPECT_DOUBLE_EQ(parse_duration("20 ms", "delay"), 0.020);
  EXPECT_DOUBLE_EQ(parse_duration("500us", "delay"), 500e-6);
  EXPECT_DOUBLE_EQ(parse_duration("0.02s", "delay"), 0.02);
  EXPECT_DOUBLE_EQ(parse_duration("0.02", "delay"), 0.02);
  EXPECT_NE(refusal([] {
              parse_duration("20 min", "--delay");
            }).find("--delay '20 min': unknown unit 'min'"),
            std::string::npos);
  EXPECT_NE(refusal([] { parse_duration("-1ms", "delay"); }).find("must be >= 0"),
            std::string::npos);
  EXPECT_NE(refusal([] { parse_duration("nan", "delay"); }).find("must be >= 0"),
            std::string::npos);
  EXPECT_NE(refusal([] { parse_duration("soon", "delay"); }).find("not a duration"),
            std::string::npos);
}

TEST(FaultRequest, TheDashboardsJsonBecomesTheRuleQuadctlWouldSend) {
  const auto j = nlohmann::json::parse(
      R"({"topic": "estimate", "reader": "position", "vehicle": 2, "delay": "20ms",
          "jitter": 0.005, "jitter_dist": "normal", "loss": 0.1})");
  const quad::FaultRule r = rule_of(fault_request_of(j), true, FieldNames::Json);
  FaultRequest q;  // the same, as quadctl's options give it
  q.topic = "estimate";
  q.reader = "position";
  q.vehicle = "2";
  q.delay = "20ms";
  q.jitter = "0.005s";
  q.jitter_dist = "normal";
  q.loss = 0.1;
  const quad::FaultRule same = rule_of(q, true);
  EXPECT_EQ(r.topic, "estimate");
  EXPECT_EQ(r.reader, "position");
  EXPECT_EQ(r.vehicle, 2);
  EXPECT_DOUBLE_EQ(r.fault.delay_s, 0.020);
  EXPECT_DOUBLE_EQ(r.fault.jitter_s, 0.005);
  EXPECT_EQ(r.fault.jitter, quad::LinkFault::Jitter::Normal);
  EXPECT_DOUBLE_EQ(r.fault.loss, 0.1);
  EXPECT_EQ(r.vehicle, same.vehicle);
  EXPECT_DOUBLE_EQ(r.fault.delay_s, same.fault.delay_s);
  EXPECT_DOUBLE_EQ(r.fault.jitter_s, same.fault.jitter_s);
  const quad::FaultRule all = rule_of(
      fault_request_of(nlohmann::json::parse(R"({"topic": "actuator"})")), true, FieldNames::Json);
  EXPECT_EQ(all.vehicle, -1);  // default: every vehicle, every reader, no fault yet
  EXPECT_EQ(all.reader, "");
}

TEST(FaultRequest, AWrongFieldIsNamedAsTheUserWroteIt) {
  const auto json_refusal = [](const char* text, bool set = true) {
    return refusal(
        [&] { rule_of(fault_request_of(nlohmann::json::parse(text)), set, FieldNames::Json); });
  };
  EXPECT_NE(json_refusal(R"({"topic": "estimate", "jitter_dist": "cauchy"})")
                .find("jitter_dist 'cauchy'"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"topic": "estimate", "vehicle": "two"})").find("vehicle 'two'"),
            std::string::npos);
  EXPECT_NE(
      json_refusal(R"({"topic": "estimate", "loss": 1.5})").find("loss: a probability in [0, 1]"),
      std::string::npos);
  EXPECT_NE(
      json_refusal(R"({"topic": "estimate", "loss": "lots"})").find("loss: a number expected"),
      std::string::npos);
  EXPECT_NE(json_refusal(R"({"topic": "estimate", "delay": [20]})").find("delay: text or a number"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"topic": "estimate", "dealy": "20ms"})").find("unknown field 'dealy'"),
            std::string::npos);
  EXPECT_NE(json_refusal(R"({"delay": "20ms"})").find("topic is required"), std::string::npos);
  EXPECT_NE(json_refusal(R"([1, 2])").find("a JSON object"), std::string::npos);
  EXPECT_NE(
      json_refusal(R"({"reader": "observer"})", false).find("clear: reader and vehicle need topic"),
      std::string::npos);
  FaultRequest q;
  q.topic = "estimate";
  q.jitter_dist = "cauchy";
  EXPECT_NE(refusal([&] { rule_of(q, true); }).find("--jitter-dist 'cauchy'"), std::string::npos);
  q.jitter_dist = "uniform";
  q.burst_exit = -0.5;
  EXPECT_NE(refusal([&] { rule_of(q, true); }).find("--burst-exit: a probability"),
            std::string::npos);
}

TEST(FaultRequest, TheTableAsJsonListsEveryRuleInWords) {
  quad_msgs::FaultTable t;
  t.version(3);
  t.seed(7);
  FaultRequest q;
  q.topic = "measurement";
  q.reader = "observer";
  q.delay = "5ms";
  t.rules().push_back(quad::dds::to_msg(rule_of(q, true)));
  t.last_from("recorder@host:1");
  t.last_id(4);
  const nlohmann::json j = quad::dds::fault_table_json(t);
  EXPECT_EQ(j["version"], 3);
  EXPECT_EQ(j["seed"], 7);
  ASSERT_EQ(j["rules"].size(), 1u);
  EXPECT_EQ(j["rules"][0]["topic"], "measurement");
  EXPECT_EQ(j["rules"][0]["vehicle"], -1);
  EXPECT_DOUBLE_EQ(j["rules"][0]["delay_s"].get<double>(), 0.005);
  EXPECT_NE(j["rules"][0]["text"].get<std::string>().find("5 ms"), std::string::npos) << j.dump();
  EXPECT_EQ(j["last_from"], "recorder@host:1");
  EXPECT_EQ(j["last_id"], 4);
}
