// The platform position with the orientation held fixed: the least-squares
// fit of a pure translation to six leg lengths, and its derivative. This is
// the kinematics behind seed 001's L(b, E), whose rows are the leg directions.
#include "leg_length_solver.hpp"
#include "tvsolve/problems/stewart.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

// The fit's pieces at position c: A (rows u_iᵀ), the leg lengths ‖l_i‖ and
// the residuals r_i = ‖l_i‖ − b_i.
struct Fit {
  Eigen::Matrix<double, 6, 3> A;
  Vector6d lengths;
  Vector6d r;
};

Fit fit_at(const StewartPlatform& platform, const Eigen::Ref<const Eigen::VectorXd>& b,
           const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position) {
  Fit fit;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d leg =
        position + rotation * platform.platform_anchor(i) - platform.base_anchor(i);
    fit.lengths[i] = leg.norm();
    fit.A.row(i) = (leg / fit.lengths[i]).transpose();
    fit.r[i] = fit.lengths[i] - b[i];
  }
  return fit;
}

// The Hessian of ½‖r‖²: H = AᵀA + Σ r_i (I − u_i u_iᵀ)/‖l_i‖.
Eigen::Matrix3d hessian(const Fit& fit) {
  Eigen::Matrix3d H = fit.A.transpose() * fit.A;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d u = fit.A.row(i).transpose();
    H += fit.r[i] / fit.lengths[i] * (Eigen::Matrix3d::Identity() - u * u.transpose());
  }
  return H;
}

void check_size(const Eigen::Ref<const Eigen::VectorXd>& b) {
  if (b.size() != 6)
    throw std::invalid_argument("stewart: the held-orientation fit needs 6 leg lengths, got " +
                                std::to_string(b.size()));
}

}  // namespace

ForwardKinematicsReport held_orientation_position(const StewartPlatform& platform,
                                                  const Eigen::Ref<const Eigen::VectorXd>& b,
                                                  const Eigen::Matrix3d& rotation,
                                                  Eigen::Vector3d& position,
                                                  const ForwardKinematicsOptions& options) {
  // NRI's minimum-norm least-squares step on the 6 x 3 system is Gauss–Newton.
  detail::LegLengthSolver solver(platform, detail::LegLengthUnknowns::Position);
  PlatformPose pose;
  pose.position = position;
  pose.rotation = rotation;
  const ForwardKinematicsReport report = solver.solve(b, pose, options);
  position = pose.position;
  return report;
}

Eigen::Matrix<double, 3, 6> held_orientation_jacobian(const StewartPlatform& platform,
                                                      const Eigen::Ref<const Eigen::VectorXd>& b,
                                                      const Eigen::Matrix3d& rotation,
                                                      const Eigen::Vector3d& position) {
  check_size(b);
  // Differentiating the optimality condition Aᵀ r = 0 in b gives H ∂c/∂b = Aᵀ.
  const Fit fit = fit_at(platform, b, rotation, position);
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix3d> decomposition(hessian(fit));
  Eigen::Matrix<double, 3, 6> J;
  for (int i = 0; i < 6; ++i) J.col(i) = decomposition.solve(fit.A.row(i).transpose());
  return J;
}

}  // namespace tvsolve
