// A vehicle's `attitude_law` (services/scenario/src/scenario_laws.cc): the paper's adaptive law
// by default, another law of the table by name or with its parameters, and one clear error for
// each kind of mistake, naming the file, the line and the key.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "quad/scenario/scenario_loader.h"
#include "scenario_text.h"

namespace quad {
namespace {

// One vehicle; `law` goes into it (lines from 12 on).
std::string scenario(const std::string& law, const std::string& defaults = "") {
  return std::string("dt: 0.001\nduration: 1.0\n") + testing::kPaperVehicleDefaults + defaults +
         "vehicles:\n"
         "  - id: 0\n" +
         law;
}

std::string error_of(const std::string& text) { return testing::scenario_error(text, "law.yaml"); }

TEST(ScenarioLaws, TheDefaultIsThePapersAdaptiveLaw) {
  const Scenario s = parse_scenario(scenario(""), "law.yaml");
  EXPECT_EQ(s.vehicles[0].attitude_law.name, "adaptive");
  EXPECT_TRUE(s.vehicles[0].attitude_law.params.values.empty());
}

TEST(ScenarioLaws, ALawIsChosenByNameOrWithItsParameters) {
  EXPECT_EQ(parse_scenario(scenario("    attitude_law: geometric\n"), "law.yaml")
                .vehicles[0]
                .attitude_law.name,
            "geometric");
  const Scenario s =
      parse_scenario(scenario("    attitude_law:\n"
                              "      type: geometric\n"
                              "      k_R: [1, 1, 0.5]\n"
                              "      k_Omega: [[0.2, 0, 0], [0, 0.2, 0], [0, 0, 0.1]]\n"
                              "      inertia: [0.011, 0.05, 0.05]\n"),
                     "law.yaml");
  const AttitudeLawChoice& c = s.vehicles[0].attitude_law;
  EXPECT_EQ(c.name, "geometric");
  EXPECT_EQ(c.params.values.at("k_R"), (std::vector<double>{1, 1, 0.5}));
  EXPECT_EQ(c.params.values.at("k_Omega"), (std::vector<double>{0.2, 0, 0, 0, 0.2, 0, 0, 0, 0.1}));
  EXPECT_EQ(c.params.values.at("inertia"), (std::vector<double>{0.011, 0.05, 0.05}));
}

TEST(ScenarioLaws, AVehicleInheritsTheDefaultsLawAndItsParameters) {
  const Scenario s =
      parse_scenario(scenario("    attitude_law: {k_R: [2, 2, 1]}\n",
                              "  attitude_law: {type: geometric, k_Omega: [0.3, 0.3, 0.3]}\n"),
                     "law.yaml");
  const AttitudeLawChoice& c = s.vehicles[0].attitude_law;
  EXPECT_EQ(c.name, "geometric");
  EXPECT_EQ(c.params.values.at("k_R"), (std::vector<double>{2, 2, 1}));
  EXPECT_EQ(c.params.values.at("k_Omega"), (std::vector<double>{0.3, 0.3, 0.3}));
}

TEST(ScenarioLaws, EachMistakeGetsOneClearError) {
  const struct {
    const char* what;
    std::string text;
    const char* expected;
  } cases[] = {
      {"an unknown law", scenario("    attitude_law: pid\n"),
       R"(^law\.yaml:12: vehicles\[0\]\.attitude_law: unknown attitude law 'pid' )"
       R"(\(known: adaptive, geometric\)$)"},
      {"a key of no law", scenario("    attitude_law: {type: geometric, k_P: [1, 1, 1]}\n"),
       R"(^law\.yaml:12: vehicles\[0\]\.attitude_law\.k_P: not a parameter of the geometric )"
       R"(law$)"},
      {"a gain of the wrong shape", scenario("    attitude_law: {type: geometric, k_R: [1, 1]}\n"),
       R"(^law\.yaml:12: vehicles\[0\]\.attitude_law\.k_R: must be 3 numbers \(a diagonal\) )"
       R"(or 3 rows of 3 numbers$)"},
      {"a gain that is not positive definite",
       scenario("    attitude_law: {type: geometric, k_Omega: [0.1, -0.1, 0.1]}\n"),
       R"(^law\.yaml:12: vehicles\[0\]\.attitude_law\.k_Omega: must be symmetric positive )"
       R"(definite \(finite\)$)"},
      {"a law without its type", scenario("    attitude_law: {k_R: [1, 1, 1]}\n"),
       R"(^law\.yaml:12: vehicles\[0\]\.attitude_law: missing required key 'type'$)"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(c.text);
    EXPECT_TRUE(std::regex_match(msg, std::regex(c.expected)))
        << c.what << ": got \"" << msg << "\"";
  }
}

}  // namespace
}  // namespace quad
