// The Gough–Stewart platform: six legs of controllable lengths b ∈ R^6 join
// base anchors a_i (base frame) to platform anchors p_i (platform frame).
// (REFERENCE.md writes the base anchors b_i; here b is the leg lengths.)
//
// Inverse kinematics is closed form: for a pose (c, R), leg i's vector is
// l_i = c + R p_i − a_i and its length ‖l_i‖. Forward kinematics (the pose
// from the six lengths) is a Newton iteration, warm-started from a pose.
#pragma once

#include "tvsolve/constants.hpp"
#include "tvsolve/problem.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/pseudo_inverse.hpp"

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <memory>
#include <string>

namespace tvsolve {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Platform frame in the base frame: origin c and rotation R.
struct PlatformPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

class StewartPlatform {
 public:
  // Throws std::invalid_argument on non-finite anchors, a home rotation that
  // is not a rotation, or a leg of zero length at home.
  StewartPlatform(const std::array<Eigen::Vector3d, 6>& base_anchors,
                  const std::array<Eigen::Vector3d, 6>& platform_anchors, const PlatformPose& home);

  const Eigen::Vector3d& base_anchor(int leg) const { return base_anchors_[leg]; }
  const Eigen::Vector3d& platform_anchor(int leg) const { return platform_anchors_[leg]; }
  const PlatformPose& home() const { return home_; }

  // Inverse kinematics: the six leg lengths ‖c + R p_i − a_i‖.
  Vector6d leg_lengths(const PlatformPose& pose) const;
  // The inverse Jacobian M, rows [u_iᵀ, (R p_i × u_i)ᵀ] with u_i = l_i / ‖l_i‖:
  // ḃ = M [ċ; ω], ω the angular velocity in the base frame.
  Matrix6d inverse_jacobian(const PlatformPose& pose) const;
  // Both at once, for the forward-kinematics loop.
  void leg_lengths_and_inverse_jacobian(const PlatformPose& pose, Vector6d& lengths,
                                        Matrix6d& M) const;
  // Angle (rad) of the rotation from the home orientation to pose's, for reports.
  double rotation_from_home(const PlatformPose& pose) const;

 private:
  std::array<Eigen::Vector3d, 6> base_anchors_, platform_anchors_;
  PlatformPose home_;
};

// The symmetric geometry of docs/robots.md: anchors on circles, in pairs at
// ±pair_half_angle around 90°, 210°, 330° on the base and 60° further on the
// platform; each base anchor's leg reaches the nearer anchor of the platform
// pair beside it. Home: the platform parallel to the base at home_height.
struct SymmetricStewartGeometry {
  double base_radius = 0.2;                                        // m
  double platform_radius = 0.2;                                    // m
  double pair_half_angle = 12.0 * kPi / 180.0;  // rad
  double home_height = 0.26;                                       // m
};
// Throws std::invalid_argument unless the radii and height are positive and
// the half-angle lies in (0°, 30°).
StewartPlatform symmetric_stewart(const SymmetricStewartGeometry& geometry = {});

struct ForwardKinematicsOptions {
  double tolerance = 1e-13;  // metres: on the leg residual (full pose) or the step (held orientation)
  int max_iterations = 30;
};

struct ForwardKinematicsReport {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  // ‖(‖l_i‖ − b_i)_i‖₂ at the returned pose (NaN if not finite)
};

// The full pose from the leg lengths: the library's NRI stepper (backend cod)
// on IK(pose) = b over x = [c; φ], R = exp(φ) R_start, from the given pose,
// which it updates in place (problems/stewart/leg_length_solver.hpp). On
// failure the pose is the last iterate. Throws std::invalid_argument when
// b.size() != 6.
ForwardKinematicsReport forward_kinematics(const StewartPlatform& platform,
                                           const Eigen::Ref<const Eigen::VectorXd>& b,
                                           PlatformPose& pose,
                                           const ForwardKinematicsOptions& options = {});

// The position with the orientation held at `rotation`: the c that best fits
// the six lengths, argmin_c ½ Σ (‖c + R p_i − a_i‖ − b_i)², by the NRI stepper
// on the 6 x 3 system (its minimum-norm least-squares step is Gauss–Newton)
// from `position` (updated in place); converged when the step is below the tolerance. When b is reachable by a pure
// translation this is the forward kinematics' position, and the residual is 0.
ForwardKinematicsReport held_orientation_position(const StewartPlatform& platform,
                                                  const Eigen::Ref<const Eigen::VectorXd>& b,
                                                  const Eigen::Matrix3d& rotation,
                                                  Eigen::Vector3d& position,
                                                  const ForwardKinematicsOptions& options = {});
// ∂c/∂b of that fit at its solution `position`: H⁻¹ Aᵀ, with A the 6 x 3 rows
// u_iᵀ, r_i = ‖l_i‖ − b_i and H = AᵀA + Σ r_i (I − u_i u_iᵀ)/‖l_i‖. Where
// the residuals vanish it is (AᵀA)⁻¹Aᵀ = A⁺, so J⁺ = A: seed 001's L(b, E).
Eigen::Matrix<double, 3, 6> held_orientation_jacobian(const StewartPlatform& platform,
                                                      const Eigen::Ref<const Eigen::VectorXd>& b,
                                                      const Eigen::Matrix3d& rotation,
                                                      const Eigen::Vector3d& position);

// How the tracking problem reads a platform position off the leg lengths.
enum class PlatformOrientation {
  // The orientation is held at home (seed 001): c(b) is the held-orientation
  // fit, J = H⁻¹Aᵀ, and J⁺ = L(b, E) = [u_iᵀ] wherever b is a pure translation.
  HeldAtHome,
  // The orientation is whatever the legs give: c(b) is the forward
  // kinematics' position, J = [I₃ 0] M⁻¹, the position rows of the forward
  // Jacobian; J L = I₃, but J⁺ ≠ L, and minimum-norm steps turn the platform.
  Free,
};
// "held" or "free"; throws std::invalid_argument on anything else.
PlatformOrientation parse_platform_orientation(const std::string& text);

struct StewartTrackingOptions {
  PlatformOrientation orientation = PlatformOrientation::HeldAtHome;
  ForwardKinematicsOptions solver;
  // The backend of the forward kinematics' Newton steps, one per run (the
  // run's own --backend reaches it through the registry); empty: COD.
  std::function<std::unique_ptr<PseudoInverse>()> inner_backend;
};

// Tracking a path with the platform's position by its six leg lengths b:
//
//     f(b, t) = c(b) − r_d(t),  J_f_x = ∂c/∂b (3 x 6),  f_t = −ṙ_d(t),
//
// with c(b) as the orientation option says. Each evaluation warm-starts its
// Newton iteration from the pose of the last one made with the same
// Evaluation; if it fails to converge, the evaluation fails (Evaluation::fail:
// the run stops with RunStatus::EvaluationFailed) and the warm start is kept.
class StewartTrackingProblem final : public Problem {
 public:
  // Throws std::invalid_argument on a null platform or path.
  StewartTrackingProblem(std::string name, std::shared_ptr<const StewartPlatform> platform,
                         std::shared_ptr<const Path> path,
                         const StewartTrackingOptions& options = {});

  std::string name() const override { return name_; }
  int rows() const override { return 3; }
  int cols() const override { return 6; }

  // Holds the warm-start pose, initially home.
  std::unique_ptr<ProblemWorkspace> make_workspace() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;
  // The warm start of the forward kinematics, "last_position" and "last_rotation".
  void save_workspace(const ProblemWorkspace& workspace,
                      std::map<std::string, Eigen::VectorXd>& parts) const override;
  void restore_workspace(ProblemWorkspace& workspace,
                         const std::map<std::string, Eigen::VectorXd>& parts) const override;
  // The leg lengths at home.
  Eigen::VectorXd default_initial_state() const override;

  const StewartPlatform& platform() const { return *platform_; }
  const Path& path() const { return *path_; }
  const Path* tracked_path() const override { return path_.get(); }
  const StewartTrackingOptions& options() const { return options_; }

 private:
  std::string name_;
  std::shared_ptr<const StewartPlatform> platform_;
  std::shared_ptr<const Path> path_;
  StewartTrackingOptions options_;
};

}  // namespace tvsolve
