#include "tvsolve/constants.hpp"
#include "tvsolve/problems/serial_chain.hpp"

namespace tvsolve {

SerialChain redundant5() {
  constexpr double limit = 170.0 * kPi / 180.0;
  std::vector<DHJoint> joints = {
      revolute(0.0, kPi / 2, 0.3, -limit, limit),
      revolute(0.3, 0.0, 0.0, -limit, limit),
      revolute(0.3, 0.0, 0.0, -limit, limit),
      revolute(0.15, kPi / 2, 0.0, -limit, limit),
      revolute(0.1, 0.0, 0.0, -limit, limit),
  };
  Eigen::VectorXd theta0(5);
  theta0 << 0.0, -kPi / 6, kPi / 2, -kPi / 4, 0.0;
  return SerialChain("redundant5", DHConvention::Standard, std::move(joints),
                     Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), theta0);
}

}  // namespace tvsolve
