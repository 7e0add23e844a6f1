// Franka Emika Panda, modified DH (Craig) from Franka's documentation; the
// end effector is the flange (d = 0.107 along z7), without a hand.
#include "tvsolve/constants.hpp"
#include "tvsolve/problems/serial_chain.hpp"

namespace tvsolve {

SerialChain panda() {
  std::vector<DHJoint> joints = {
      revolute(0.0, 0.0, 0.333, -2.8973, 2.8973),
      revolute(0.0, -kPi / 2, 0.0, -1.7628, 1.7628),
      revolute(0.0, kPi / 2, 0.316, -2.8973, 2.8973),
      revolute(0.0825, kPi / 2, 0.0, -3.0718, -0.0698),
      revolute(-0.0825, -kPi / 2, 0.384, -2.8973, 2.8973),
      revolute(0.0, kPi / 2, 0.0, -0.0175, 3.7525),
      revolute(0.088, kPi / 2, 0.0, -2.8973, 2.8973),
  };
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
  flange.translation() << 0.0, 0.0, 0.107;
  Eigen::VectorXd ready(7);
  ready << 0.0, -0.3, 0.0, -2.2, 0.0, 2.0, kPi / 4;
  return SerialChain("panda", DHConvention::Modified, std::move(joints),
                     Eigen::Isometry3d::Identity(), flange, ready);
}

}  // namespace tvsolve
