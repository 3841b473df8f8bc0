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

}  // namespace quad
