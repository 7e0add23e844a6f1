// The Gough–Stewart model: anchors, closed-form inverse kinematics and the
// inverse Jacobian.
#include "tvsolve/constants.hpp"
#include "tvsolve/problems/stewart.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {

StewartPlatform::StewartPlatform(const std::array<Eigen::Vector3d, 6>& base_anchors,
                                 const std::array<Eigen::Vector3d, 6>& platform_anchors,
                                 const PlatformPose& home)
    : base_anchors_(base_anchors), platform_anchors_(platform_anchors), home_(home) {
  for (int i = 0; i < 6; ++i)
    if (!base_anchors_[i].allFinite() || !platform_anchors_[i].allFinite())
      throw std::invalid_argument("stewart: anchor " + std::to_string(i + 1) + " is not finite");
  const Eigen::Matrix3d& R = home_.rotation;
  if (!home_.position.allFinite() || !R.allFinite() ||
      !(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-12) || R.determinant() < 0.0)
    throw std::invalid_argument("stewart: the home pose needs a finite position and a rotation");
  const Vector6d lengths = leg_lengths(home_);
  for (int i = 0; i < 6; ++i)
    if (!(lengths[i] > 0.0))
      throw std::invalid_argument("stewart: leg " + std::to_string(i + 1) +
                                  " has zero length at home");
}

Vector6d StewartPlatform::leg_lengths(const PlatformPose& pose) const {
  Vector6d lengths;
  for (int i = 0; i < 6; ++i)
    lengths[i] = (pose.position + pose.rotation * platform_anchors_[i] - base_anchors_[i]).norm();
  return lengths;
}

void StewartPlatform::leg_lengths_and_inverse_jacobian(const PlatformPose& pose, Vector6d& lengths,
                                                       Matrix6d& M) const {
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d arm = pose.rotation * platform_anchors_[i];  // R p_i
    const Eigen::Vector3d leg = pose.position + arm - base_anchors_[i];
    lengths[i] = leg.norm();
    const Eigen::Vector3d u = leg / lengths[i];
    M.row(i).head<3>() = u.transpose();
    M.row(i).tail<3>() = arm.cross(u).transpose();
  }
}

Matrix6d StewartPlatform::inverse_jacobian(const PlatformPose& pose) const {
  Vector6d lengths;
  Matrix6d M;
  leg_lengths_and_inverse_jacobian(pose, lengths, M);
  return M;
}

double StewartPlatform::rotation_from_home(const PlatformPose& pose) const {
  return Eigen::AngleAxisd(home_.rotation.transpose() * pose.rotation).angle();
}

StewartPlatform symmetric_stewart(const SymmetricStewartGeometry& geometry) {
  constexpr double deg = kPi / 180.0;
  if (!(geometry.base_radius > 0.0) || !(geometry.platform_radius > 0.0) ||
      !(geometry.pair_half_angle > 0.0 && geometry.pair_half_angle < 30.0 * deg) ||
      !(geometry.home_height > 0.0))
    throw std::invalid_argument(
        "stewart: radii and home height must be positive and the pair half-angle in (0°, 30°)");
  std::array<Eigen::Vector3d, 6> base, platform;
  auto on_circle = [](double radius, double angle) {
    return Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.0);
  };
  const double delta = geometry.pair_half_angle;
  for (int k = 0; k < 3; ++k) {
    const double center = (90.0 + 120.0 * k) * deg;
    // The base pair sits at center ∓ δ; each of its legs reaches the nearer
    // anchor of the platform pairs centred 60° to either side.
    base[2 * k] = on_circle(geometry.base_radius, center - delta);
    base[2 * k + 1] = on_circle(geometry.base_radius, center + delta);
    platform[2 * k] = on_circle(geometry.platform_radius, center - 60.0 * deg + delta);
    platform[2 * k + 1] = on_circle(geometry.platform_radius, center + 60.0 * deg - delta);
  }
  PlatformPose home;
  home.position = Eigen::Vector3d(0.0, 0.0, geometry.home_height);
  return StewartPlatform(base, platform, home);
}

}  // namespace tvsolve
