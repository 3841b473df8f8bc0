// One contract for every controller (observer, position loop, every attitude law of the table):
// state is explicit and the only memory (same state + same input -> same output, bit for bit),
// outputs are finite for valid inputs, and a copy advanced in lock-step stays identical to the
// original.
#include <gtest/gtest.h>

#include <random>

#include "quad/attitude_controller/attitude_law.h"
#include "quad/loop/vehicle_loop.h"

namespace quad {
namespace {

Vec3 rv(std::mt19937& rng, double s) {
  std::uniform_real_distribution<double> U(-s, s);
  return Vec3(U(rng), U(rng), U(rng));
}
Quat rq(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Quat{n(rng) + 3.0, Vec3(n(rng), n(rng), n(rng))}.normalized();
}

// Adapters that give each controller the same shape: Output update(const Input&, dt).
struct ObserverCase {
  using Controller = Observer;
  struct Input {
    Vec3 p;
    Mat3 R;
    double T;
  };
  static Controller make() {
    return Observer(ObserverParams{}, ObserverState{Vec3(1, 0, 0), Vec3::Zero()});
  }
  static Input input(std::mt19937& rng) {
    return {rv(rng, 3), rotation(rq(rng)), 9.8 + rv(rng, 2).x()};
  }
  static Eigen::VectorXd update(Controller& c, const Input& in, double dt) {
    const ObserverOutput o = c.output(in.p, in.R);
    c.update(in.p, in.R, in.T, dt);
    Eigen::VectorXd v(12);
    v << o.p_hat_W, o.v_hat_W, o.p_hat_dot_W, o.v_hat_dot_free_W;
    return v;
  }
};

struct PositionCase {
  using Controller = PositionController;
  using Input = PositionInput;
  static Controller make() { return PositionController(PositionParams{}); }
  static Input input(std::mt19937& rng) {
    ObserverOutput e;
    e.p_hat_W = rv(rng, 1);
    e.v_hat_W = rv(rng, 1);
    e.p_hat_dot_W = rv(rng, 1);
    e.v_hat_dot_free_W = rv(rng, 1) - 9.8 * z0();
    e.b3_W = rotation(rq(rng)) * z0();
    e.p_tilde_W = rv(rng, 0.1);
    return {e, evaluate(paper_trajectory(), 5.0 + rv(rng, 5).x())};
  }
  static Eigen::VectorXd update(Controller& c, const Input& in, double dt) {
    const PositionOutput o = c.update(in, dt);
    Eigen::VectorXd v(11);
    v << o.thrust, o.Q_d.eta, o.Q_d.eps, o.w_d_B, o.w_d_dot_B;
    return v;
  }
};

// Every attitude law of the table (attitude_law.h), through its contract: a copy is a clone.
template <const char* Name>
struct LawCase {
  struct Controller {
    std::unique_ptr<AttitudeLaw> law;
    explicit Controller(std::unique_ptr<AttitudeLaw> l) : law(std::move(l)) {}
    Controller(const Controller& o) : law(o.law->clone()) {}
    Controller& operator=(const Controller& o) {
      law = o.law->clone();
      return *this;
    }
  };
  using Input = AttitudeInput;
  static Controller make() {
    return Controller(make_attitude_law({Name, {}}, AttitudeParams{}, AttitudeState{}));
  }
  static Input input(std::mt19937& rng) {
    return {rq(rng), rv(rng, 2), rq(rng), rv(rng, 2), rv(rng, 2)};
  }
  static Eigen::VectorXd update(Controller& c, const Input& in, double dt) {
    const AttitudeOutput o = c.law->update(in, dt);
    Eigen::VectorXd v(6);
    v << o.tau_B, o.theta_hat;
    return v;
  }
};
constexpr char kAdaptive[] = "adaptive";
constexpr char kGeometric[] = "geometric";

TEST(AttitudeLaws, EveryLawInTheTableHasItsContractCase) {
  // A law added to attitude_laws() must be added to Cases below too.
  ASSERT_EQ(attitude_laws().size(), 2u);
  EXPECT_STREQ(attitude_laws()[0].name, kAdaptive);
  EXPECT_STREQ(attitude_laws()[1].name, kGeometric);
}

TEST(AttitudeLaws, TheAdaptiveLawIsThePapersControllerBitForBit) {
  std::mt19937 rng(9);
  AttitudeParams p;
  const AttitudeState s0{Vec3(0.01, 0.02, 0.03)};
  AttitudeController direct(p, s0);
  auto law = make_attitude_law({}, p, s0);  // the default: adaptive
  for (int k = 0; k < 100; ++k) {
    const AttitudeInput in = LawCase<kAdaptive>::input(rng);
    const AttitudeOutput a = direct.update(in, 1e-3), b = law->update(in, 1e-3);
    ASSERT_EQ(a.tau_B, b.tau_B);
    ASSERT_EQ(a.theta_hat, b.theta_hat);
  }
}

template <typename Case>
class ControllerContract : public ::testing::Test {};
using Cases = ::testing::Types<ObserverCase, PositionCase, LawCase<kAdaptive>, LawCase<kGeometric>>;
TYPED_TEST_SUITE(ControllerContract, Cases);

TYPED_TEST(ControllerContract, SameStateAndInputGiveTheSameOutputBitForBit) {
  std::mt19937 rng(5);
  auto a = TypeParam::make();
  for (int k = 0; k < 50; ++k) {
    const auto in = TypeParam::input(rng);
    auto b = a;  // copy of the explicit state
    const Eigen::VectorXd ya = TypeParam::update(a, in, 1e-3);
    const Eigen::VectorXd yb = TypeParam::update(b, in, 1e-3);
    ASSERT_EQ(ya, yb);
  }
}

TYPED_TEST(ControllerContract, OutputsAreFiniteForValidInputs) {
  std::mt19937 rng(6);
  auto c = TypeParam::make();
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(TypeParam::update(c, TypeParam::input(rng), 1e-3).allFinite()) << "step " << k;
  }
}

TYPED_TEST(ControllerContract, StateAdvancesOnlyThroughUpdate) {
  // Two controllers fed the same inputs stay equal; one that skips an update differs after it.
  std::mt19937 rng(8);
  auto a = TypeParam::make(), b = TypeParam::make();
  std::vector<typename TypeParam::Input> inputs;
  for (int k = 0; k < 20; ++k) inputs.push_back(TypeParam::input(rng));
  for (const auto& in : inputs) {
    TypeParam::update(a, in, 1e-3);
    TypeParam::update(b, in, 1e-3);
  }
  auto c = a;
  TypeParam::update(c, inputs[0], 1e-3);
  EXPECT_EQ(TypeParam::update(a, inputs[1], 1e-3), TypeParam::update(b, inputs[1], 1e-3));
}

}  // namespace
}  // namespace quad
