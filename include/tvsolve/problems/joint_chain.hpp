// Serial chains as a URDF writes them: each movable joint has a fixed origin
// frame in its parent's frame and an axis in its own frame (no DH table). The
// URDF reader (problems/urdf, urdf.hpp) builds one from a file; the fixed
// joints between two movable ones are folded into the next one's origin.
//
// Like SerialChain, a JointChain is an immutable model; a JointChainWorkspace
// holds what one evaluation computes from it.
#pragma once

#include "tvsolve/problems/serial_chain.hpp"  // JointType

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <vector>

namespace tvsolve {

// One movable joint: the transform parent ← joint frame at q = 0, then the
// motion about (revolute) or along (prismatic) `axis`, a unit vector in the joint frame.
struct ChainJoint {
  std::string name;
  JointType type = JointType::Revolute;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();  // the URDF's velocity limit
};

class JointChain {
 public:
  // `tool`: last joint's frame → tip (the trailing fixed joints). Throws
  // std::invalid_argument on no joint, a non-finite frame or axis, a zero axis
  // (others are normalized), lower > upper or a home of the wrong size.
  JointChain(std::string name, std::vector<ChainJoint> joints,
             const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity(),
             Eigen::VectorXd home = Eigen::VectorXd());

  const std::string& name() const { return name_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  const Eigen::Isometry3d& tool() const { return tool_; }
  const Eigen::VectorXd& home() const { return home_; }
  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;

 private:
  std::string name_;
  std::vector<ChainJoint> joints_;
  Eigen::Isometry3d tool_;
  Eigen::VectorXd home_;
};

// What forward_kinematics computes for one configuration, kept for the Jacobians.
struct JointChainWorkspace {
  explicit JointChainWorkspace(const JointChain& chain);
  Eigen::Matrix3Xd joint_axes;     // unit axis of joint i, base frame
  Eigen::Matrix3Xd joint_origins;  // a point on the axis of joint i, base frame
  Eigen::Isometry3d end_effector = Eigen::Isometry3d::Identity();  // base ← tip
};

// Throws std::invalid_argument when q.size() != chain.dof() or ws was made for another size.
void forward_kinematics(const JointChain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                        JointChainWorkspace& ws);
// At the last forward_kinematics on ws, base frame, reference point at the tip:
// 3 x n ∂p/∂q, and 6 x n rows [v; ω] (KDL's layout). `J` must have that size.
void position_jacobian(const JointChain& chain, const JointChainWorkspace& ws,
                       Eigen::Ref<Eigen::MatrixXd> J);
void geometric_jacobian(const JointChain& chain, const JointChainWorkspace& ws,
                        Eigen::Ref<Eigen::MatrixXd> J);

// One-off conveniences (not for hot loops).
Eigen::Isometry3d end_effector_pose(const JointChain& chain,
                                    const Eigen::Ref<const Eigen::VectorXd>& q);
Eigen::MatrixXd geometric_jacobian(const JointChain& chain,
                                   const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace tvsolve
