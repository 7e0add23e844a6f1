// Forward kinematics and Jacobians of a JointChain: one pass from the base
// stores each joint's axis and origin in base coordinates; the Jacobian
// columns follow from them and the tip position, without allocation.
#include "tvsolve/problems/joint_chain.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

void check_sizes(const JointChain& chain, const JointChainWorkspace& ws, const char* what) {
  if (ws.joint_axes.cols() != chain.dof())
    throw std::invalid_argument(chain.name() + ": " + what + ": workspace was made for " +
                                std::to_string(ws.joint_axes.cols()) + " joints, the chain has " +
                                std::to_string(chain.dof()));
}

void check_jacobian_size(const JointChain& chain, const Eigen::Ref<Eigen::MatrixXd>& J,
                         Eigen::Index rows, const char* what) {
  if (J.rows() != rows || J.cols() != chain.dof())
    throw std::invalid_argument(chain.name() + ": " + what + " is " + std::to_string(J.rows()) +
                                "x" + std::to_string(J.cols()) + ", expected " +
                                std::to_string(rows) + "x" + std::to_string(chain.dof()));
}

}  // namespace

JointChainWorkspace::JointChainWorkspace(const JointChain& chain)
    : joint_axes(Eigen::Matrix3Xd::Zero(3, chain.dof())),
      joint_origins(Eigen::Matrix3Xd::Zero(3, chain.dof())) {}

void forward_kinematics(const JointChain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                        JointChainWorkspace& ws) {
  check_sizes(chain, ws, "forward_kinematics");
  if (q.size() != chain.dof())
    throw std::invalid_argument(chain.name() + ": q has " + std::to_string(q.size()) +
                                " entries, expected " + std::to_string(chain.dof()));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
    T = T * joint.origin;
    ws.joint_axes.col(i) = T.linear() * joint.axis;
    ws.joint_origins.col(i) = T.translation();
    if (joint.type == JointType::Revolute)
      T.linear() = T.linear() * Eigen::AngleAxisd(q[i], joint.axis).toRotationMatrix();
    else
      T.translation() += q[i] * ws.joint_axes.col(i);
  }
  ws.end_effector = T * chain.tool();
}

void position_jacobian(const JointChain& chain, const JointChainWorkspace& ws,
                       Eigen::Ref<Eigen::MatrixXd> J) {
  check_sizes(chain, ws, "position_jacobian");
  check_jacobian_size(chain, J, 3, "position_jacobian");
  const Eigen::Vector3d p = ws.end_effector.translation();
  for (int i = 0; i < chain.dof(); ++i) {
    if (chain.joints()[static_cast<std::size_t>(i)].type == JointType::Revolute)
      J.col(i) = ws.joint_axes.col(i).cross(p - ws.joint_origins.col(i));
    else
      J.col(i) = ws.joint_axes.col(i);
  }
}

void geometric_jacobian(const JointChain& chain, const JointChainWorkspace& ws,
                        Eigen::Ref<Eigen::MatrixXd> J) {
  check_sizes(chain, ws, "geometric_jacobian");
  check_jacobian_size(chain, J, 6, "geometric_jacobian");
  position_jacobian(chain, ws, J.topRows(3));
  for (int i = 0; i < chain.dof(); ++i) {
    if (chain.joints()[static_cast<std::size_t>(i)].type == JointType::Revolute)
      J.col(i).tail<3>() = ws.joint_axes.col(i);
    else
      J.col(i).tail<3>().setZero();
  }
}

Eigen::Isometry3d end_effector_pose(const JointChain& chain,
                                    const Eigen::Ref<const Eigen::VectorXd>& q) {
  JointChainWorkspace ws(chain);
  forward_kinematics(chain, q, ws);
  return ws.end_effector;
}

Eigen::MatrixXd geometric_jacobian(const JointChain& chain,
                                   const Eigen::Ref<const Eigen::VectorXd>& q) {
  JointChainWorkspace ws(chain);
  forward_kinematics(chain, q, ws);
  Eigen::MatrixXd J(6, chain.dof());
  geometric_jacobian(chain, ws, J);
  return J;
}

}  // namespace tvsolve
