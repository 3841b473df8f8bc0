#include "quad/common/checks.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace quad {

bool all_finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

bool is_symmetric_positive_definite(const Eigen::Matrix3d& m) {
  if (!m.allFinite()) return false;
  const double scale = m.cwiseAbs().maxCoeff();
  if (!((m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale)) return false;
  Eigen::LLT<Eigen::Matrix3d> llt(m);
  return llt.info() == Eigen::Success;
}

void check_spd(const Eigen::Matrix3d& m, const std::string& name, Errors& errors) {
  if (!is_symmetric_positive_definite(m))
    errors.push_back(name + " must be symmetric positive definite (finite)");
}

void check_positive(double x, const std::string& name, Errors& errors) {
  if (!(std::isfinite(x) && x > 0.0)) errors.push_back(name + " must be a finite number > 0");
}

}  // namespace quad
