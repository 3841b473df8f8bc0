// Small validation helpers shared by the parameter structs' check() methods.
// Pure: Eigen and std only.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace quad {

using Errors = std::vector<std::string>;

bool all_finite(const Eigen::MatrixXd& m);

// Symmetric (to 1e-12 relative) and positive definite (Cholesky succeeds).
bool is_symmetric_positive_definite(const Eigen::Matrix3d& m);

// Appends "<name> must be symmetric positive definite" when it is not.
void check_spd(const Eigen::Matrix3d& m, const std::string& name, Errors& errors);

// Appends "<name> must be a finite number > 0" when it is not.
void check_positive(double x, const std::string& name, Errors& errors);

// The classical RK4 step h on x' = -x / tau multiplies x by R(-h / tau), R(z) = 1 + z + z^2/2
// + z^3/6 + z^4/24, and |R| <= 1 only for h <= 2.7853 tau: R(z) = 1 at the real root of
// z^3 + 4 z^2 + 12 z + 24. Beyond it the step grows a lag's error instead of damping it.
constexpr double kRk4StableStepPerTimeConstant = 2.7852935634052822;

}  // namespace quad
