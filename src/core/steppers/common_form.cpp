#include "tvsolve/steppers/common_form.hpp"

#include "tvsolve/fold_watch.hpp"

#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace {
// The backend's parts of a saved state (cg's warm start "backend.y").
const std::string kBackendPrefix = "backend.";
}  // namespace

namespace tvsolve {

CommonFormStepper::CommonFormStepper(std::unique_ptr<PseudoInverse> backend)
    : backend_(std::move(backend)) {
  if (!backend_) throw std::invalid_argument("a common-form stepper needs a PseudoInverse backend");
}

bool CommonFormStepper::serves_distributed(std::string* why) const {
  if (backend_->distributed()) return true;
  if (why) *why = "its backend " + backend_->name() + " solves in one process";
  return false;
}

void CommonFormStepper::bind(const Problem& problem, const Eigen::VectorXd& x0,
                             std::shared_ptr<ProblemWorkspace> workspace) {
  const int m = problem.rows(), n = problem.cols();
  if (x0.size() != n)
    throw std::invalid_argument("x0 has " + std::to_string(x0.size()) + " entries, problem '" +
                                problem.name() + "' has " + std::to_string(n) + " unknowns");
  storage_ = problem.storage();
  std::string why;
  if (!backend_->accepts(storage_, m, n, &why))
    throw std::invalid_argument("backend " + backend_->name() + " cannot serve problem '" +
                                problem.name() + "': " + why);
  check_serves_distribution(problem, *this);  // before the backend is told the distribution
  watch_ = problem.fold_watch();
  if (watch_.tolerance > 0) {
    const bool spread = problem.distribution() && problem.distribution()->ranks() > 1;
    if (spread) why = "the fold watch runs in one process";
    if (spread || !serves_fold_watch(*backend_, m, n, &why))
      throw std::invalid_argument("problem '" + problem.name() +
                                  "' asks for a fold watch (the smallest singular value of J): " +
                                  why + "; set the problem's fold tolerance to 0 to run without it");
    fold_v_.setZero(n);
    fold_w_.setZero(n);
  }
  limits_ = problem.limits_steps();
  if (limits_ && problem.distribution() && problem.distribution()->ranks() > 1)
    throw std::invalid_argument("problem '" + problem.name() +
                                "' has bounds on its unknowns, which are kept in one process only");
  backend_->set_distribution(problem.distribution());
  prepare_evaluation(problem, eval_, std::move(workspace));
  if (storage_ == JacobianStorage::Sparse) backend_->analyze(eval_.J_f_x_sparse);
  x_ = x0;
  base_.setZero(n);
  dx_.setZero(n);
  u_.setZero(m);
  steps_ = 0;
  reset_state(m, n);
}

StepReport CommonFormStepper::step(double t_k, double dt,
                                   const Eigen::Ref<const Eigen::VectorXd>& disturbance_term) {
  const Problem& problem = this->problem();  // throws before reset()
  EvalRequest request;
  request.jacobian = true;
  request.time_derivative = needs_time_derivative();
  eval_.failed = false;
  problem.evaluate(x_, t_k, request, eval_);

  StepReport report;
  report.residual_norm = problem.norm(eval_.f);
  // Each decision to stop is taken by all ranks of a distributed problem together.
  if (!on_all_ranks(problem, !eval_.failed)) {
    report.evaluation_failed = true;
    report.message = problem.name() + ": " +
                     (eval_.failed ? eval_.failure : "the evaluation failed on another rank");
    return report;
  }
  if (storage_ == JacobianStorage::Dense) {
    report.status = backend_->factorize(eval_.J_f_x);
  } else {
    // A problem that inserted entries leaves J uncompressed; the backends
    // read the compressed arrays (and re-analyze if the pattern changed).
    if (!eval_.J_f_x_sparse.isCompressed()) eval_.J_f_x_sparse.makeCompressed();
    report.status = backend_->factorize(eval_.J_f_x_sparse);
  }
  report.rank = backend_->rank();
  if (!on_all_ranks(problem, report.status == FactorStatus::Ok) &&
      report.status == FactorStatus::Ok)
    report.status = FactorStatus::Singular;  // another rank's factorization failed
  if (report.status != FactorStatus::Ok) {
    report.message = "backend " + backend_->name() + " could not factorize J (" +
                     to_string(report.status) + ")";
    if (!backend_->message().empty()) report.message += ": " + backend_->message();
    return report;
  }

  observe_residual(eval_.f);
  form_bracket(eval_, dt, u_);
  u_ += disturbance_term;
  form_base(base_);
  report.solve = backend_->solve(u_, dx_);
  if (!on_all_ranks(problem, dx_.allFinite())) {  // J⁺u overflowed, or u was not finite: no update, a clear reason
    report.status = FactorStatus::NonFinite;
    report.message = "backend " + backend_->name() + ": the correction J^+ u is not finite";
    return report;
  }
  if (!report.solve.converged) {
    // The correction is what the iteration reached; the run stops here, as on a failed factorization.
    report.status = FactorStatus::NotConverged;
    report.message = "backend " + backend_->name() + " did not converge (" +
                     std::to_string(report.solve.iterations) + " iterations)";
    if (!backend_->message().empty()) report.message += ": " + backend_->message();
    return report;
  }
  if (watch_.tolerance > 0)  // J_k's factorization serves a few more solves
    report.smallest_singular_value =
        estimate_smallest_singular_value(*backend_, watch_.iterations, fold_v_, fold_w_);
  base_ -= dx_;  // x_{k+1}
  if (limits_ && !problem.limit_step(x_, dt, eval_, base_, report.message)) {
    report.limit_blocked = true;  // x stays x_k; the message names the bound
    return report;
  }
  remember(x_);
  x_ = base_;
  ++steps_;
  report.updated = true;
  return report;
}

double CommonFormStepper::residual_norm(double t) {
  const Problem& problem = this->problem();
  eval_.failed = false;
  problem.evaluate(x_, t, EvalRequest{}, eval_);
  return problem.norm(eval_.f);
}

StepperState CommonFormStepper::save() const {
  StepperState state;
  state.stepper = name();
  state.x = x_;
  state.steps = steps_;
  save_state(state);
  std::map<std::string, Eigen::VectorXd> backend_parts;
  backend_->save_state(backend_parts);
  for (auto& [key, value] : backend_parts) state.parts[kBackendPrefix + key] = std::move(value);
  return state;
}

void CommonFormStepper::restore(const StepperState& state) {
  if (state.stepper != name())
    throw std::invalid_argument("cannot restore a '" + state.stepper + "' state into a '" + name() +
                                "' stepper");
  if (state.x.size() != x_.size())
    throw std::invalid_argument("saved state has " + std::to_string(state.x.size()) +
                                " unknowns, the stepper was reset with " +
                                std::to_string(x_.size()));
  restore_state(state);  // first: it throws before anything changed
  std::map<std::string, Eigen::VectorXd> backend_parts;
  for (const auto& [key, value] : state.parts)
    if (key.rfind(kBackendPrefix, 0) == 0) backend_parts[key.substr(kBackendPrefix.size())] = value;
  backend_->restore_state(backend_parts);
  x_ = state.x;
  steps_ = state.steps;
}

const Eigen::VectorXd& CommonFormStepper::saved_part(const StepperState& state,
                                                     const std::string& key,
                                                     Eigen::Index size) const {
  const auto it = state.parts.find(key);
  if (it == state.parts.end() || it->second.size() != size)
    throw std::invalid_argument(name() + ": a saved state needs '" + key + "' of size " +
                                std::to_string(size));
  return it->second;
}

}  // namespace tvsolve
