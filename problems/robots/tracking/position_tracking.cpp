#include "tvsolve/problems/tracking.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

struct TrackingWorkspace final : ProblemWorkspace {
  explicit TrackingWorkspace(const SerialChain& model) : chain(model) {}
  ChainWorkspace chain;
};

}  // namespace

PositionTrackingProblem::PositionTrackingProblem(std::string name,
                                                 std::shared_ptr<const SerialChain> chain,
                                                 std::shared_ptr<const Path> path,
                                                 Eigen::VectorXd q0)
    : name_(std::move(name)), chain_(std::move(chain)), path_(std::move(path)), q0_(std::move(q0)) {
  if (!chain_ || !path_) throw std::invalid_argument(name_ + ": chain and path must be given");
  if (q0_.size() == 0) q0_ = chain_->home();
  if (q0_.size() != chain_->dof())
    throw std::invalid_argument(name_ + ": the initial configuration has " +
                                std::to_string(q0_.size()) + " entries, " + chain_->name() +
                                " has " + std::to_string(chain_->dof()) + " joints");
}

std::unique_ptr<ProblemWorkspace> PositionTrackingProblem::make_workspace() const {
  return std::make_unique<TrackingWorkspace>(*chain_);
}

void PositionTrackingProblem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                                       const EvalRequest& request, Evaluation& out) const {
  auto* ws = workspace_as<TrackingWorkspace>(out.workspace.get());
  if (ws == nullptr) throw std::logic_error(name_ + ": evaluation was not prepared for it");
  forward_kinematics(*chain_, x, ws->chain);
  out.f = ws->chain.end_effector.translation() - path_->position(t);
  if (request.jacobian) position_jacobian(*chain_, ws->chain, out.J_f_x);
  if (request.time_derivative) out.f_t = -path_->velocity(t);
}

}  // namespace tvsolve
