// Forward kinematics and Jacobians of a SerialChain: one recursive pass from
// the base stores each joint's axis in world coordinates; the Jacobian columns
// follow from those axes and the end-effector position, without allocation.
#include "tvsolve/problems/serial_chain.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {
namespace {

// The transform of DH row i at joint value q, in closed form; cos α and sin α
// are the chain's, computed once.
Eigen::Isometry3d link_transform(const SerialChain& chain, int i, double q) {
  const DHJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
  const bool revolute = joint.type == JointType::Revolute;
  const double theta = joint.theta + (revolute ? q : 0.0);
  const double d = joint.d + (revolute ? 0.0 : q);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = chain.cos_alpha(i), sa = chain.sin_alpha(i);
  Eigen::Isometry3d T;
  if (chain.convention() == DHConvention::Standard) {
    // Rz(θ) Tz(d) Tx(a) Rx(α)
    T.linear() << ct, -st * ca, st * sa,
                  st, ct * ca, -ct * sa,
                  0.0, sa, ca;
    T.translation() << joint.a * ct, joint.a * st, d;
  } else {
    // Rx(α) Tx(a) Rz(θ) Tz(d)
    T.linear() << ct, -st, 0.0,
                  st * ca, ct * ca, -sa,
                  st * sa, ct * sa, ca;
    T.translation() << joint.a, -sa * d, ca * d;
  }
  T.makeAffine();
  return T;
}

void check_sizes(const SerialChain& chain, const ChainWorkspace& ws, const char* what) {
  if (ws.joint_axes.cols() != chain.dof())
    throw std::invalid_argument(chain.name() + ": " + what + ": workspace was made for " +
                                std::to_string(ws.joint_axes.cols()) + " joints, the chain has " +
                                std::to_string(chain.dof()));
}

void check_jacobian_size(const SerialChain& chain, const Eigen::Ref<Eigen::MatrixXd>& J,
                         Eigen::Index rows, const char* what) {
  if (J.rows() != rows || J.cols() != chain.dof())
    throw std::invalid_argument(chain.name() + ": " + what + " is " + std::to_string(J.rows()) +
                                "x" + std::to_string(J.cols()) + ", expected " +
                                std::to_string(rows) + "x" + std::to_string(chain.dof()));
}

}  // namespace

ChainWorkspace::ChainWorkspace(const SerialChain& chain)
    : joint_axes(Eigen::Matrix3Xd::Zero(3, chain.dof())),
      joint_origins(Eigen::Matrix3Xd::Zero(3, chain.dof())) {}

void forward_kinematics(const SerialChain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                        ChainWorkspace& ws) {
  check_sizes(chain, ws, "forward_kinematics");
  if (q.size() != chain.dof())
    throw std::invalid_argument(chain.name() + ": q has " + std::to_string(q.size()) +
                                " entries, expected " + std::to_string(chain.dof()));
  const bool standard = chain.convention() == DHConvention::Standard;
  Eigen::Isometry3d T = chain.base();
  for (int i = 0; i < chain.dof(); ++i) {
    // Standard DH: joint i moves about z_{i−1}, the frame before its link
    // transform; modified DH: about z_i, the frame after it.
    if (standard) {
      ws.joint_axes.col(i) = T.linear().col(2);
      ws.joint_origins.col(i) = T.translation();
    }
    T = T * link_transform(chain, i, q[i]);
    if (!standard) {
      ws.joint_axes.col(i) = T.linear().col(2);
      ws.joint_origins.col(i) = T.translation();
    }
  }
  ws.end_effector = T * chain.tool();
}

void position_jacobian(const SerialChain& chain, const ChainWorkspace& ws,
                       Eigen::Ref<Eigen::MatrixXd> J) {
  check_sizes(chain, ws, "position_jacobian");
  check_jacobian_size(chain, J, 3, "position_jacobian");
  const Eigen::Vector3d p = ws.end_effector.translation();
  for (int i = 0; i < chain.dof(); ++i) {
    // Column i as a fixed-size vector: the dynamic J.col(i) costs a loop per column.
    Eigen::Map<Eigen::Vector3d> column(J.data() + i * J.outerStride());
    if (chain.joints()[i].type == JointType::Revolute)
      column = ws.joint_axes.col(i).cross(p - ws.joint_origins.col(i));
    else
      column = ws.joint_axes.col(i);
  }
}

void geometric_jacobian(const SerialChain& chain, const ChainWorkspace& ws,
                        Eigen::Ref<Eigen::MatrixXd> J) {
  check_sizes(chain, ws, "geometric_jacobian");
  check_jacobian_size(chain, J, 6, "geometric_jacobian");
  position_jacobian(chain, ws, J.topRows(3));
  for (int i = 0; i < chain.dof(); ++i) {
    if (chain.joints()[i].type == JointType::Revolute)
      J.col(i).tail<3>() = ws.joint_axes.col(i);
    else
      J.col(i).tail<3>().setZero();
  }
}

Eigen::Isometry3d end_effector_pose(const SerialChain& chain,
                                    const Eigen::Ref<const Eigen::VectorXd>& q) {
  ChainWorkspace ws(chain);
  forward_kinematics(chain, q, ws);
  return ws.end_effector;
}

Eigen::Vector3d end_effector_position(const SerialChain& chain,
                                      const Eigen::Ref<const Eigen::VectorXd>& q) {
  return end_effector_pose(chain, q).translation();
}

}  // namespace tvsolve
