// Tracking by a JointChain (a URDF's): the joint values q that put the tip on
// the desired path, its position only (task = position, 3 rows) or its
// position and orientation (task = pose, 6 rows):
//
//     f(q, t) = [ p(q) − p_d(t) ;  log(R(q) R_d(t)ᵀ) ],
//
// the orientation error as the rotation vector of the error rotation in the base
// frame. Its Jacobian is J_l⁻¹(e) J_ω(q), J_l the left Jacobian of SO(3), and
// f_t = −[ ṗ_d ; J_l⁻¹(e) R_e ω_d ] (docs/robots.md derives both).
#pragma once

#include "tvsolve/problem.hpp"
#include "tvsolve/problems/joint_chain.hpp"
#include "tvsolve/problems/joint_limits.hpp"
#include "tvsolve/problems/path.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tvsolve {

// A desired orientation R_d(t) (base ← tip) and its angular velocity ω_d in the base frame.
class OrientationPath {
 public:
  virtual ~OrientationPath() = default;
  virtual Eigen::Matrix3d orientation(double t) const = 0;
  virtual Eigen::Vector3d angular_velocity(double t) const = 0;
};

// R_d(t) = R for every t: the built-in paths hold the initial orientation.
std::shared_ptr<const OrientationPath> constant_orientation(const Eigen::Matrix3d& R);

// A path sampled at times t_0 < t_1 < …: positions interpolated linearly,
// orientations by the geodesic (slerp) between samples; held before t_0 and after
// the last sample (velocities zero there).
class SampledPath final : public Path, public OrientationPath {
 public:
  struct Row {
    double t;
    Eigen::Vector3d position;
    Eigen::Quaterniond orientation;  // identity when the file gives none
  };
  // Throws std::invalid_argument with fewer than 2 rows, times not increasing,
  // non-finite values or a zero quaternion (others are normalized).
  SampledPath(std::string name, std::vector<Row> rows, bool has_orientation);

  std::string name() const override { return name_; }
  Eigen::Vector3d position(double t) const override;
  Eigen::Vector3d velocity(double t) const override;
  Eigen::Matrix3d orientation(double t) const override;
  Eigen::Vector3d angular_velocity(double t) const override;
  bool has_orientation() const { return has_orientation_; }
  const std::vector<Row>& rows() const { return rows_; }

 private:
  // The interval [t_i, t_{i+1}) holding t, and s ∈ [0, 1] within it; i = −1 before
  // the first sample, i = last after it.
  long interval(double t, double& s) const;
  std::string name_;
  std::vector<Row> rows_;
  std::vector<Eigen::Vector3d> turn_;  // log(R_{i+1} R_iᵀ), base frame
  bool has_orientation_;
};

// A CSV file of rows t,x,y,z or t,x,y,z,qw,qx,qy,qz (an optional header line
// first), read through read_file (at most kMaxPathBytes). Throws
// std::invalid_argument naming the file and the line at fault.
std::shared_ptr<const SampledPath> read_csv_path(const std::string& file);
constexpr std::uint64_t kMaxPathBytes = 1ull << 26;

// log: SO(3) → R³, the rotation vector (angle ≤ π).
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R);
// J_l⁻¹(φ), the inverse of SO(3)'s left Jacobian at the rotation vector φ.
Eigen::Matrix3d so3_left_jacobian_inverse(const Eigen::Vector3d& phi);

enum class TrackingTask { Position, Pose };
// "position" or "pose"; throws std::invalid_argument on anything else.
TrackingTask parse_tracking_task(const std::string& text);

class ChainTrackingProblem final : public Problem {
 public:
  // `orientation` is needed for TrackingTask::Pose (ignored otherwise); `q0`
  // empty: the chain's home. `limits`: how the joint limits are kept
  // (joint_limits.hpp; off by default). Throws std::invalid_argument on null
  // parts, a q0 of the wrong size, invalid limit options, or, with limits on, a
  // q0 outside the limits.
  ChainTrackingProblem(std::string name, std::shared_ptr<const JointChain> chain,
                       TrackingTask task, std::shared_ptr<const Path> path,
                       std::shared_ptr<const OrientationPath> orientation,
                       Eigen::VectorXd q0 = Eigen::VectorXd(),
                       const JointLimitOptions& limits = {});

  std::string name() const override { return name_; }
  int rows() const override { return task_ == TrackingTask::Pose ? 6 : 3; }
  int cols() const override { return chain_->dof(); }
  std::unique_ptr<ProblemWorkspace> make_workspace() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;
  Eigen::VectorXd default_initial_state() const override { return q0_; }
  const Path* tracked_path() const override { return path_.get(); }
  // position_error (rows 0–2) and, for the pose task, orientation_error (rows 3–5).
  std::vector<ResidualPart> residual_parts() const override;
  // With limits on: every update kept inside the joint limits (JointLimiter).
  bool limits_steps() const override { return limiter_.active(); }
  bool limit_step(const Eigen::Ref<const Eigen::VectorXd>& x_k, double dt, const Evaluation& eval,
                  Eigen::Ref<Eigen::VectorXd> x_next, std::string& why) const override;
  const JointLimiter& limiter() const { return limiter_; }

  const JointChain& chain() const { return *chain_; }
  TrackingTask task() const { return task_; }

 private:
  std::string name_;
  std::shared_ptr<const JointChain> chain_;
  TrackingTask task_;
  std::shared_ptr<const Path> path_;
  std::shared_ptr<const OrientationPath> orientation_;
  Eigen::VectorXd q0_;
  JointLimiter limiter_;
};

}  // namespace tvsolve
