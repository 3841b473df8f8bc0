#include "scenario_laws.h"

namespace quad::scenario_detail {
namespace {

// A number, a list of numbers, or a list of lists (rows), flattened row by row.
std::vector<double> numbers(const Field& f) {
  if (f.node().IsScalar()) return {f.number()};
  if (!f.node().IsSequence()) f.fail("must be a number or a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Field e = f.at(i);
    if (e.node().IsSequence()) {
      for (std::size_t j = 0; j < e.size(); ++j) out.push_back(e.at(j).number());
    } else {
      out.push_back(e.number());
    }
  }
  return out;
}

}  // namespace

AttitudeLawChoice parse_attitude_law(const Field& f, const VehicleConfig& v) {
  AttitudeLawChoice c;
  if (f.node().IsScalar()) {
    c.name = f.text();
  } else {
    if (!f.node().IsMap()) f.fail("must be a law's name or {type: name, its parameters}");
    c.name = f["type"].text();
    for (const std::string& key : f.keys())
      if (key != "type") c.params.values[key] = numbers(f.child(key));
  }
  try {
    make_attitude_law(c, v.attitude, v.attitude_initial);
  } catch (const LawParamError& e) {
    if (!e.key.empty() && f.node().IsMap()) f.child(e.key).fail(e.what());
    f.fail(e.what());
  }
  return c;
}

}  // namespace quad::scenario_detail
