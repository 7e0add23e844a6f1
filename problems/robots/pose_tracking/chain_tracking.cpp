#include "tvsolve/problems/pose_tracking.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

struct ChainTrackingWorkspace final : ProblemWorkspace {
  ChainTrackingWorkspace(const JointChain& model, int rows)
      : chain(model), jacobian(6, model.dof()), limits(rows, model.dof()) {}
  JointChainWorkspace chain;
  Eigen::MatrixXd jacobian;  // 6 x n geometric Jacobian, for the pose task
  JointLimitWorkspace limits;
};

class ConstantOrientation final : public OrientationPath {
 public:
  explicit ConstantOrientation(const Eigen::Matrix3d& R) : R_(R) {}
  Eigen::Matrix3d orientation(double) const override { return R_; }
  Eigen::Vector3d angular_velocity(double) const override { return Eigen::Vector3d::Zero(); }

 private:
  Eigen::Matrix3d R_;
};

}  // namespace

std::shared_ptr<const OrientationPath> constant_orientation(const Eigen::Matrix3d& R) {
  if (!R.allFinite()) throw std::invalid_argument("constant_orientation: R is not finite");
  return std::make_shared<ConstantOrientation>(R);
}

ChainTrackingProblem::ChainTrackingProblem(std::string name, std::shared_ptr<const JointChain> chain,
                                           TrackingTask task, std::shared_ptr<const Path> path,
                                           std::shared_ptr<const OrientationPath> orientation,
                                           Eigen::VectorXd q0, const JointLimitOptions& limits)
    : name_(std::move(name)),
      chain_(chain ? std::move(chain)
                   : throw std::invalid_argument(name_ + ": chain and path must be given")),
      task_(task),
      path_(std::move(path)),
      orientation_(std::move(orientation)),
      q0_(std::move(q0)),
      limiter_(*chain_, task == TrackingTask::Pose ? 6 : 3, limits) {
  if (!chain_ || !path_) throw std::invalid_argument(name_ + ": chain and path must be given");
  if (task_ == TrackingTask::Pose && !orientation_)
    throw std::invalid_argument(name_ + ": the pose task needs a desired orientation");
  if (q0_.size() == 0) q0_ = chain_->home();
  if (q0_.size() != chain_->dof())
    throw std::invalid_argument(name_ + ": the initial configuration has " +
                                std::to_string(q0_.size()) + " entries, " + chain_->name() +
                                " has " + std::to_string(chain_->dof()) + " movable joints");
  if (limiter_.active()) limiter_.check_inside(q0_, name_ + ": the initial configuration");
}

std::unique_ptr<ProblemWorkspace> ChainTrackingProblem::make_workspace() const {
  return std::make_unique<ChainTrackingWorkspace>(*chain_, rows());
}

void ChainTrackingProblem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                                    const EvalRequest& request, Evaluation& out) const {
  auto* ws = workspace_as<ChainTrackingWorkspace>(out.workspace.get());
  if (ws == nullptr) throw std::logic_error(name_ + ": evaluation was not prepared for it");
  forward_kinematics(*chain_, x, ws->chain);
  const Eigen::Isometry3d& tip = ws->chain.end_effector;
  out.f.head<3>() = tip.translation() - path_->position(t);
  if (request.time_derivative) out.f_t.head<3>() = -path_->velocity(t);
  if (task_ == TrackingTask::Position) {
    if (request.jacobian) position_jacobian(*chain_, ws->chain, out.J_f_x);
    return;
  }
  const Eigen::Matrix3d R_e = tip.linear() * orientation_->orientation(t).transpose();
  const Eigen::Vector3d e = rotation_log(R_e);
  out.f.tail<3>() = e;
  if (!request.jacobian && !request.time_derivative) return;
  // d/dt log(R_e) = J_l⁻¹(e) ω_e with ω_e = ω − R_e ω_d, the error's angular velocity.
  const Eigen::Matrix3d Jinv = so3_left_jacobian_inverse(e);
  if (request.jacobian) {
    geometric_jacobian(*chain_, ws->chain, ws->jacobian);
    out.J_f_x.topRows(3) = ws->jacobian.topRows(3);
    out.J_f_x.bottomRows(3).noalias() = Jinv * ws->jacobian.bottomRows(3);
  }
  if (request.time_derivative)
    out.f_t.tail<3>() = -(Jinv * (R_e * orientation_->angular_velocity(t)));
}

bool ChainTrackingProblem::limit_step(const Eigen::Ref<const Eigen::VectorXd>& x_k, double dt,
                                      const Evaluation& eval, Eigen::Ref<Eigen::VectorXd> x_next,
                                      std::string& why) const {
  auto* ws = workspace_as<ChainTrackingWorkspace>(eval.workspace.get());
  if (ws == nullptr) throw std::logic_error(name_ + ": evaluation was not prepared for it");
  return limiter_.apply(x_k, dt, eval.J_f_x, x_next, ws->limits, why);
}

std::vector<ResidualPart> ChainTrackingProblem::residual_parts() const {
  std::vector<ResidualPart> parts{{"position_error", 0, 3}};
  if (task_ == TrackingTask::Pose) parts.push_back({"orientation_error", 3, 3});
  return parts;
}

}  // namespace tvsolve
