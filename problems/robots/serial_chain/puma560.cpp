// PUMA 560, standard DH (Corke's Robotics Toolbox mdl_puma560; Orocos KDL's
// models/puma560.cpp). Link 0 sits at the shoulder: the 0.672 m pedestal is
// not in d1, as in both references; a tracking task is relative to the
// initial end-effector position, so the pedestal would only shift everything.
#include "tvsolve/constants.hpp"
#include "tvsolve/problems/serial_chain.hpp"

namespace tvsolve {

SerialChain puma560() {
  constexpr double deg = kPi / 180.0;
  std::vector<DHJoint> joints = {
      revolute(0.0, kPi / 2, 0.0, -160 * deg, 160 * deg),
      revolute(0.4318, 0.0, 0.0, -45 * deg, 225 * deg),
      revolute(0.0203, -kPi / 2, 0.15005, -225 * deg, 45 * deg),
      revolute(0.0, kPi / 2, 0.4318, -110 * deg, 170 * deg),
      revolute(0.0, -kPi / 2, 0.0, -100 * deg, 100 * deg),
      revolute(0.0, 0.0, 0.0, -266 * deg, 266 * deg),
  };
  // Corke's nominal pose qn = [0, π/4, π, 0, π/4, 0] with q3 = π written as
  // −π (the same pose), because Corke's own limit on q3 is [−225°, 45°].
  Eigen::VectorXd qn(6);
  qn << 0.0, kPi / 4, -kPi, 0.0, kPi / 4, 0.0;
  return SerialChain("puma560", DHConvention::Standard, std::move(joints),
                     Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), qn);
}

}  // namespace tvsolve
