#include "leg_length_solver.hpp"

#include "tvsolve/backends/dense.hpp"
#include "tvsolve/steppers/rules.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tvsolve::detail {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// exp(φ + δ) = exp(J_l(φ) δ) exp(φ) to first order in δ.
Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  const Eigen::Matrix3d S = skew(phi);
  if (angle < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * S + S * S / 6.0;
  const double a2 = angle * angle;
  return Eigen::Matrix3d::Identity() + (1.0 - std::cos(angle)) / a2 * S +
         (angle - std::sin(angle)) / (a2 * angle) * S * S;
}

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

}  // namespace

namespace {

struct Target final : ProblemWorkspace {
  Vector6d b = Vector6d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

Target& target_of(ProblemWorkspace* ws) {
  auto* t = workspace_as<Target>(ws);
  if (t == nullptr) throw std::logic_error("stewart-leg-lengths: evaluation was not prepared for it");
  return *t;
}

}  // namespace

std::unique_ptr<ProblemWorkspace> LegLengthEquation::make_workspace() const {
  return std::make_unique<Target>();
}

void LegLengthEquation::aim(ProblemWorkspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& b,
                            const Eigen::Matrix3d& rotation) const {
  if (b.size() != 6)
    throw std::invalid_argument("stewart: forward kinematics needs 6 leg lengths, got " +
                                std::to_string(b.size()));
  Target& target = target_of(&workspace);
  target.b = b;
  target.rotation = rotation;
}

PlatformPose LegLengthEquation::pose(const Eigen::Ref<const Eigen::VectorXd>& x,
                                     const Eigen::Matrix3d& rotation) const {
  PlatformPose p;
  p.position = x.head<3>();
  p.rotation = unknowns_ == LegLengthUnknowns::Position ? rotation
                                                         : exp_so3(x.tail<3>()) * rotation;
  return p;
}

void LegLengthEquation::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double,
                                 const EvalRequest& request, Evaluation& out) const {
  const Target& target = target_of(out.workspace.get());
  Vector6d lengths;
  Matrix6d M;
  platform_.leg_lengths_and_inverse_jacobian(pose(x, target.rotation), lengths, M);
  out.f = lengths - target.b;
  if (!request.jacobian) return;
  out.J_f_x.leftCols<3>() = M.leftCols<3>();
  if (unknowns_ == LegLengthUnknowns::Pose)
    out.J_f_x.rightCols<3>() = M.rightCols<3>() * left_jacobian(x.tail<3>());
}

LegLengthSolver::LegLengthSolver(const StewartPlatform& platform, LegLengthUnknowns unknowns,
                                 std::unique_ptr<PseudoInverse> backend)
    : equation_(platform, unknowns),
      target_(equation_.make_workspace()),
      newton_(std::make_unique<Nri>(backend ? std::move(backend) : make_cod_pseudo_inverse())),
      x_(Eigen::VectorXd::Zero(equation_.cols())),
      no_disturbance_(Eigen::VectorXd::Zero(6)) {
  // Reset once; each solve then restores its warm start into the same
  // evaluation and workspace (a reset would make them anew, at every sample).
  newton_->reset(equation_, x_, target_);
  start_ = newton_->save();
}

ForwardKinematicsReport LegLengthSolver::solve(const Eigen::Ref<const Eigen::VectorXd>& b,
                                               PlatformPose& pose,
                                               const ForwardKinematicsOptions& options) {
  x_.setZero();
  x_.head<3>() = pose.position;  // φ = 0: the warm start's own rotation
  start_.x = x_;
  newton_->restore(start_);
  equation_.aim(*target_, b, pose.rotation);
  const bool held = equation_.cols() == 3;
  ForwardKinematicsReport report;
  for (;;) {
    const StepReport info = newton_->step(0.0, 1.0, no_disturbance_);
    const double step = (newton_->x() - x_).cwiseAbs().maxCoeff();
    x_ = newton_->x();
    if (!std::isfinite(info.residual_norm) || !x_.allFinite() || !info.updated) {
      report.residual = std::numeric_limits<double>::quiet_NaN();
      break;
    }
    ++report.iterations;
    report.residual = newton_->residual_norm(0.0);
    report.converged = held ? step <= options.tolerance : report.residual <= options.tolerance;
    if (report.converged || report.iterations >= options.max_iterations) break;
  }
  pose = equation_.pose(x_, pose.rotation);
  return report;
}

}  // namespace tvsolve::detail
