// Forward kinematics of the Gough–Stewart platform by Newton's method on the
// leg lengths. It has no closed form; from a nearby pose (the previous
// sample's) Newton converges in a few steps.
#include "tvsolve/problems/stewart.hpp"

#include <limits>
#include <stdexcept>

namespace tvsolve {

ForwardKinematicsReport forward_kinematics(const StewartPlatform& platform,
                                           const Eigen::Ref<const Eigen::VectorXd>& b,
                                           PlatformPose& pose,
                                           const ForwardKinematicsOptions& options) {
  if (b.size() != 6)
    throw std::invalid_argument("stewart: forward kinematics needs 6 leg lengths, got " +
                                std::to_string(b.size()));
  ForwardKinematicsReport report;
  Vector6d lengths, step;
  Matrix6d M;
  Eigen::CompleteOrthogonalDecomposition<Matrix6d> decomposition;
  for (;;) {
    platform.leg_lengths_and_inverse_jacobian(pose, lengths, M);
    const Vector6d residual = b - lengths;
    if (!residual.allFinite()) {
      report.residual = std::numeric_limits<double>::quiet_NaN();
      return report;
    }
    report.residual = residual.cwiseAbs().maxCoeff();
    report.converged = report.residual <= options.tolerance;
    if (report.converged || report.iterations >= options.max_iterations) return report;
    decomposition.compute(M);
    step = decomposition.solve(residual);
    pose.position += step.head<3>();
    const double angle = step.tail<3>().norm();
    if (angle > 0.0)
      pose.rotation = Eigen::AngleAxisd(angle, step.tail<3>() / angle).toRotationMatrix() *
                      pose.rotation;
    ++report.iterations;
  }
}

}  // namespace tvsolve
