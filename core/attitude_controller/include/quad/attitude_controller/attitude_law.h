// The contract of an attitude (inner-loop) law, and the table of the laws there are.
//
// A law turns, once per control step t_k, the measured attitude and body rate and the position
// loop's setpoint into a body torque:
//
//   AttitudeOutput update(const AttitudeInput& in, double dt)
//     in:  Q_WB, w_B (measured at t_k), Q_d, w_d_B, w_d_dot_B (the setpoint of step k)
//     out: tau_B [N m] (held by the plant over [t_k, t_k + dt)), theta_hat (the inertia the law
//          used, [kg m^2]: estimated, nominal or 0), dQ = Q^-1 (x) Q_d, xi (a rate error)
//     then advances the law's own state, if it has any, to t_k + dt.
//
// update is the law's only memory: the same law in the same state given the same input gives
// the same output, bit for bit (the reference runner and the distributed attitude service run
// the same law object, and test_controller_contract checks every law in the table for it).
// A law reads nothing else: no clock, no randomness, no I/O.
//
// To add a law: write a class with that update (see geometric_attitude.h), wrap it as an
// AttitudeLaw, write a factory that reads its parameters from an AttitudeLawSetup, and add one
// row to attitude_laws() (attitude_law.cc) and one case to test_controller_contract.
// The scenario then selects it per vehicle (`attitude_law: {type: <name>, <its keys>}`) and
// every runner flies it; docs/design.md, "Adding an attitude law", walks through it.
// Pure: Eigen and std only.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "quad/attitude_controller/attitude_controller.h"

namespace quad {

class AttitudeLaw {
 public:
  virtual ~AttitudeLaw() = default;
  virtual AttitudeOutput update(const AttitudeInput& in, double dt) = 0;
  // A copy in the same state (the state is the law's only memory).
  virtual std::unique_ptr<AttitudeLaw> clone() const = 0;
};

// A law's own parameters as the scenario gives them: key -> 1, 3 or 9 numbers.
struct LawParams {
  std::map<std::string, std::vector<double>> values;
};

// A parameter that a factory refuses: which key and why (the loader names file and line).
struct LawParamError : std::runtime_error {
  LawParamError(std::string key_, const std::string& why)
      : std::runtime_error(why), key(std::move(key_)) {}
  std::string key;  // "" for the law as a whole
};

// Readers for factories; each throws LawParamError naming the key on a value of the wrong
// shape. A key that is absent gives the default.
double law_number(const LawParams& p, const std::string& key, double fallback);
Vec3 law_vec3(const LawParams& p, const std::string& key, const Vec3& fallback);
// 3 numbers (a diagonal) or 9 (row by row).
Mat3 law_mat3(const LawParams& p, const std::string& key, const Mat3& fallback);

// What a factory builds a law from: the paper's gains (gains: K_xi, k_eps, Gamma and
// theta_hat_initial, which the adaptive law uses) and the chosen law's own parameters.
struct AttitudeLawSetup {
  AttitudeParams paper;
  AttitudeState paper_initial;
  LawParams params;
};

struct AttitudeLawEntry {
  const char* name;               // as the scenario selects it
  const char* description;        // one line, for docs and errors
  std::vector<std::string> keys;  // the parameters it reads (others are refused)
  std::unique_ptr<AttitudeLaw> (*make)(const AttitudeLawSetup&);  // throws LawParamError
};

// Every law, the paper's adaptive law first (the default).
const std::vector<AttitudeLawEntry>& attitude_laws();

// The entry named `name`, or nullptr.
const AttitudeLawEntry* find_attitude_law(const std::string& name);

// Which law a vehicle flies, with its parameters.
struct AttitudeLawChoice {
  std::string name = "adaptive";
  LawParams params;
};

// Builds the chosen law; throws LawParamError (an unknown name: key "type").
std::unique_ptr<AttitudeLaw> make_attitude_law(const AttitudeLawChoice& choice,
                                               const AttitudeParams& paper,
                                               const AttitudeState& paper_initial);

}  // namespace quad
