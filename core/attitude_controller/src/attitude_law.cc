#include "quad/attitude_controller/attitude_law.h"

#include "quad/attitude_controller/geometric_attitude.h"

namespace quad {
namespace {

// The paper's adaptive quaternion law (attitude_controller.h).
class AdaptiveLaw final : public AttitudeLaw {
 public:
  AdaptiveLaw(const AttitudeParams& p, const AttitudeState& s) : c_(p, s) {}
  AttitudeOutput update(const AttitudeInput& in, double dt) override { return c_.update(in, dt); }
  std::unique_ptr<AttitudeLaw> clone() const override {
    return std::make_unique<AdaptiveLaw>(*this);
  }

 private:
  AttitudeController c_;
};

// Geometric control on SO(3) (geometric_attitude.h).
class GeometricLaw final : public AttitudeLaw {
 public:
  explicit GeometricLaw(const GeometricAttitudeParams& p) : c_(p) {}
  AttitudeOutput update(const AttitudeInput& in, double dt) override { return c_.update(in, dt); }
  std::unique_ptr<AttitudeLaw> clone() const override {
    return std::make_unique<GeometricLaw>(*this);
  }

 private:
  GeometricAttitude c_;
};

std::unique_ptr<AttitudeLaw> make_adaptive(const AttitudeLawSetup& s) {
  return std::make_unique<AdaptiveLaw>(s.paper, s.paper_initial);
}

std::unique_ptr<AttitudeLaw> make_geometric(const AttitudeLawSetup& s) {
  GeometricAttitudeParams p;
  p.k_R = law_mat3(s.params, "k_R", p.k_R);
  p.k_Omega = law_mat3(s.params, "k_Omega", p.k_Omega);
  p.inertia = law_vec3(s.params, "inertia", p.inertia);
  for (const std::string& e : p.check())
    throw LawParamError(e.substr(0, e.find(' ')), e.substr(e.find(' ') + 1));
  return std::make_unique<GeometricLaw>(p);
}

const std::vector<double>* find_param(const LawParams& p, const std::string& key) {
  const auto it = p.values.find(key);
  return it == p.values.end() ? nullptr : &it->second;
}

}  // namespace

double law_number(const LawParams& p, const std::string& key, double fallback) {
  const auto* v = find_param(p, key);
  if (!v) return fallback;
  if (v->size() != 1) throw LawParamError(key, "must be a number");
  return (*v)[0];
}

Vec3 law_vec3(const LawParams& p, const std::string& key, const Vec3& fallback) {
  const auto* v = find_param(p, key);
  if (!v) return fallback;
  if (v->size() != 3) throw LawParamError(key, "must be a list of 3 numbers");
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

Mat3 law_mat3(const LawParams& p, const std::string& key, const Mat3& fallback) {
  const auto* v = find_param(p, key);
  if (!v) return fallback;
  if (v->size() == 3) return Vec3((*v)[0], (*v)[1], (*v)[2]).asDiagonal();
  if (v->size() != 9)
    throw LawParamError(key, "must be 3 numbers (a diagonal) or 3 rows of 3 numbers");
  Mat3 m;
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = (*v)[static_cast<std::size_t>(i)];
  return m;
}

const std::vector<AttitudeLawEntry>& attitude_laws() {
  static const std::vector<AttitudeLawEntry> laws = {
      {"adaptive",
       "the paper's adaptive quaternion law, eqs. (13)-(19): gains K_xi, k_eps, Gamma and "
       "theta_hat_initial from the vehicle's gains",
       {},
       make_adaptive},
      {"geometric",
       "geometric control on SO(3) (Lee, Leok, McClamroch 2010) with a fixed nominal inertia",
       {"k_R", "k_Omega", "inertia"},
       make_geometric},
  };
  return laws;
}

const AttitudeLawEntry* find_attitude_law(const std::string& name) {
  for (const AttitudeLawEntry& e : attitude_laws())
    if (name == e.name) return &e;
  return nullptr;
}

std::unique_ptr<AttitudeLaw> make_attitude_law(const AttitudeLawChoice& choice,
                                               const AttitudeParams& paper,
                                               const AttitudeState& paper_initial) {
  const AttitudeLawEntry* e = find_attitude_law(choice.name);
  if (!e) {
    std::string names;
    for (const AttitudeLawEntry& l : attitude_laws())
      names += (names.empty() ? "" : ", ") + std::string(l.name);
    throw LawParamError("type",
                        "unknown attitude law '" + choice.name + "' (known: " + names + ")");
  }
  for (const auto& [key, v] : choice.params.values) {
    bool known = false;
    for (const std::string& k : e->keys) known = known || k == key;
    if (!known) throw LawParamError(key, std::string("not a parameter of the ") + e->name + " law");
  }
  return e->make({paper, paper_initial, choice.params});
}

}  // namespace quad
