// Serial kinematic chains from Denavit–Hartenberg tables.
//
// A SerialChain is an immutable model; a ChainWorkspace holds what one run
// computes from it (Pinocchio's Model/Data split), so one model serves many
// runs at once. The algorithms are free functions over (model, workspace).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <vector>

namespace tvsolve {

enum class JointType { Revolute, Prismatic };

// Standard: link i's transform is Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i); joint i
// moves about z_{i−1}. Modified (Craig 1989): Rx(α_{i−1}) Tx(a_{i−1}) Rz(θ_i)
// Tz(d_i); joint i moves about z_i. In the modified table the row of joint i
// holds a_{i−1} and α_{i−1}, as in Craig's book and Franka's documentation.
enum class DHConvention { Standard, Modified };

// One row of a DH table. The joint variable q adds to theta (revolute) or to
// d (prismatic); theta and d are the offsets at q = 0.
struct DHJoint {
  JointType type = JointType::Revolute;
  double a = 0.0;
  double alpha = 0.0;
  double d = 0.0;
  double theta = 0.0;
  double lower = -std::numeric_limits<double>::infinity();  // joint limits on q
  double upper = std::numeric_limits<double>::infinity();
};

// A revolute row with zero offset, the shorthand of the built-in tables.
DHJoint revolute(double a, double alpha, double d, double lower, double upper);

class SerialChain {
 public:
  // `home` is the chain's initial configuration (zero when empty). Throws
  // std::invalid_argument on an empty table, a non-finite entry, lower > upper,
  // or a home of the wrong size.
  SerialChain(std::string name, DHConvention convention, std::vector<DHJoint> joints,
              const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity(),
              const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity(),
              Eigen::VectorXd home = Eigen::VectorXd());

  const std::string& name() const { return name_; }
  DHConvention convention() const { return convention_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<DHJoint>& joints() const { return joints_; }
  // cos α and sin α of row i, computed once: the kinematics needs them at every sample.
  double cos_alpha(int i) const { return cos_alpha_[static_cast<std::size_t>(i)]; }
  double sin_alpha(int i) const { return sin_alpha_[static_cast<std::size_t>(i)]; }
  // World ← link 0 (base) and last link → end effector (tool).
  const Eigen::Isometry3d& base() const { return base_; }
  const Eigen::Isometry3d& tool() const { return tool_; }
  const Eigen::VectorXd& home() const { return home_; }
  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;

 private:
  std::string name_;
  DHConvention convention_;
  std::vector<DHJoint> joints_;
  std::vector<double> cos_alpha_, sin_alpha_;
  Eigen::Isometry3d base_, tool_;
  Eigen::VectorXd home_;
};

// What forward_kinematics computes for one configuration, kept for the
// Jacobians. Sized once by the constructor; no allocation afterwards.
struct ChainWorkspace {
  explicit ChainWorkspace(const SerialChain& chain);
  Eigen::Matrix3Xd joint_axes;     // unit axis of joint i, world frame
  Eigen::Matrix3Xd joint_origins;  // a point on the axis of joint i, world frame
  Eigen::Isometry3d end_effector = Eigen::Isometry3d::Identity();  // world ← end effector
};

// The recursive pass: fills ws with the joint axes and the end-effector pose at q.
// Throws std::invalid_argument when q.size() != chain.dof().
void forward_kinematics(const SerialChain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                        ChainWorkspace& ws);

// The Jacobians at the configuration of the last forward_kinematics on ws,
// in the world frame, reference point at the end effector.
// position_jacobian: 3 x n, ∂p/∂q. geometric_jacobian: 6 x n, rows [v; ω]
// (KDL's ChainJntToJacSolver layout). `J` must already have that size.
void position_jacobian(const SerialChain& chain, const ChainWorkspace& ws,
                       Eigen::Ref<Eigen::MatrixXd> J);
void geometric_jacobian(const SerialChain& chain, const ChainWorkspace& ws,
                        Eigen::Ref<Eigen::MatrixXd> J);

// One-off conveniences that make their own workspace (not for hot loops).
Eigen::Isometry3d end_effector_pose(const SerialChain& chain,
                                    const Eigen::Ref<const Eigen::VectorXd>& q);
Eigen::Vector3d end_effector_position(const SerialChain& chain,
                                      const Eigen::Ref<const Eigen::VectorXd>& q);

// Indices (0-based) of the joints whose q lies outside [lower, upper], for reports.
std::vector<int> joints_outside_limits(const SerialChain& chain,
                                       const Eigen::Ref<const Eigen::VectorXd>& q);

// Built-in models (docs/robots.md gives the tables and the reasons).
// PUMA 560, standard DH as in Corke's toolbox and KDL's models/puma560.cpp;
// no pedestal (d1 = 0), no tool; limits from Corke; home qn = [0, π/4, −π, 0, π/4, 0].
SerialChain puma560();
// Franka Emika Panda, modified DH, 7 joints, tool = flange (d = 0.107);
// Franka's joint limits; home = ready pose [0, −0.3, 0, −2.2, 0, 2.0, π/4].
SerialChain panda();
// The 5-joint spatial redundant arm for seed 001's butterfly task, standard DH;
// home θ0 = [0, −π/6, π/2, −π/4, 0].
SerialChain redundant5();

}  // namespace tvsolve
