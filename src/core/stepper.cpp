#include "tvsolve/stepper.hpp"

#include <stdexcept>

namespace tvsolve {

Stepper::Stepper(std::unique_ptr<PseudoInverse> backend) : backend_(std::move(backend)) {
  if (!backend_) throw std::invalid_argument("a stepper needs a PseudoInverse backend");
}

void Stepper::reset(const Problem& problem, const Eigen::VectorXd& x0) {
  const int m = problem.rows(), n = problem.cols();
  if (x0.size() != n)
    throw std::invalid_argument("x0 has " + std::to_string(x0.size()) + " entries, problem '" +
                                problem.name() + "' has " + std::to_string(n) + " unknowns");
  prepare_evaluation(problem, eval_);
  if (problem.storage() == JacobianStorage::Sparse) backend_->analyze(eval_.J_f_x_sparse);
  x_ = x0;
  base_.setZero(n);
  dx_.setZero(n);
  u_.setZero(m);
  steps_ = 0;
  reset_state(m, n);
}

StepInfo Stepper::step(const Problem& problem, double t_k, double dt,
                       const Eigen::Ref<const Eigen::VectorXd>& disturbance_term) {
  if (x_.size() != problem.cols() || eval_.f.size() != problem.rows())
    throw std::logic_error(name() + ": step() before reset() with this problem");
  EvalRequest request;
  request.jacobian = true;
  request.time_derivative = needs_time_derivative();
  problem.evaluate(x_, t_k, request, eval_);

  StepInfo info;
  info.residual_norm = eval_.f.norm();
  info.factor_status = problem.storage() == JacobianStorage::Dense
                           ? backend_->factorize(eval_.J_f_x)
                           : backend_->factorize(eval_.J_f_x_sparse);
  info.rank = backend_->rank();
  if (info.factor_status != FactorStatus::Ok) return info;

  observe_residual(eval_.f);
  form_bracket(eval_, dt, u_);
  u_ += disturbance_term;
  form_base(base_);
  backend_->solve(u_, dx_);
  remember(x_);
  x_ = base_ - dx_;
  ++steps_;
  info.updated = true;
  return info;
}

double Stepper::residual_norm(const Problem& problem, double t) {
  problem.evaluate(x_, t, EvalRequest{}, eval_);
  return eval_.f.norm();
}

StepperState Stepper::save() const {
  StepperState state;
  state.stepper = name();
  state.x = x_;
  state.steps = steps_;
  save_state(state);
  return state;
}

void Stepper::restore(const StepperState& state) {
  if (state.stepper != name())
    throw std::invalid_argument("cannot restore a '" + state.stepper + "' state into a '" + name() +
                                "' stepper");
  if (state.x.size() != x_.size())
    throw std::invalid_argument("saved state has " + std::to_string(state.x.size()) +
                                " unknowns, the stepper was reset with " +
                                std::to_string(x_.size()));
  x_ = state.x;
  steps_ = state.steps;
  restore_state(state);
}

}  // namespace tvsolve
