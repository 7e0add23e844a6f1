// The logarithm of SO(3) and the inverse of its left Jacobian, for the pose
// task's orientation error and its derivative.
#include "tvsolve/problems/pose_tracking.hpp"

#include <cmath>

namespace tvsolve {
namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  // Through the quaternion: 2 atan2(‖v‖, |w|) keeps its accuracy at small angles.
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(R).normalized());
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d so3_left_jacobian_inverse(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d P = hat(phi);
  // 1/θ² − (1 + cos θ)/(2θ sin θ), by its series below 1e-4 rad (cancellation).
  const double c = theta < 1e-4
                       ? 1.0 / 12.0 + theta * theta / 720.0
                       : 1.0 / (theta * theta) -
                             (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() - 0.5 * P + c * P * P;
}

TrackingTask parse_tracking_task(const std::string& text) {
  if (text == "position") return TrackingTask::Position;
  if (text == "pose") return TrackingTask::Pose;
  throw std::invalid_argument("task must be 'position' or 'pose', got '" + text + "'");
}

}  // namespace tvsolve
