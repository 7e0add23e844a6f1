// What an update rule is to a driver: the Stepper interface.
//
// A stepper holds the iterate x_k and whatever state its rule keeps. reset()
// binds it to a problem; at each sample it is handed t_k, Δ and the
// disturbance term d_k of the sample, and makes x_{k+1}. How it does so is
// its own business: the rules of the seed papers share the common form
// x_{k+1} = base_k − J_k⁺ u_k
// (steppers/common_form.hpp); a solve-to-convergence baseline or a distributed
// rule implements this interface directly.
#pragma once

#include "tvsolve/problem.hpp"
#include "tvsolve/pseudo_inverse.hpp"

#include <map>
#include <memory>
#include <string>

namespace tvsolve {

// What one step did. `residual_norm` is the measurement of the sample and is
// filled whether or not an update was made.
struct StepReport {
  double residual_norm = 0.0;  // ‖e_k‖₂ = ‖f(x_k, t_k)‖₂, noise-free, before the update
  bool updated = false;        // false: x stayed x_k, and `status` says why
  // Why no update was made: the factorization's status (Singular, NonFinite,
  // Unsupported, NotConverged), or Ok with `evaluation_failed`.
  FactorStatus status = FactorStatus::Ok;
  bool evaluation_failed = false;  // the problem could not be evaluated at (x_k, t_k)
  bool limit_blocked = false;      // the problem's bounds block the update (Problem::limit_step)
  int rank = -1;                   // numerical rank of J_k; -1 where the solver does not know it
  SolveReport solve;               // the linear solve (iterations for iterative backends)
  // σ_min(J_k) as estimated for the problem's fold watch (Problem::fold_watch); −1 where
  // the problem asks for none or no update was made.
  double smallest_singular_value = -1.0;
  std::string message;             // one line when not updated; empty otherwise
};

// Everything a stepper needs to continue a run exactly where it stopped:
// named vectors, so that any rule can save its own and a checkpoint can write
// them without knowing the rule.
struct StepperState {
  std::string stepper;                           // name() of the stepper that saved it
  Eigen::VectorXd x;                             // x_k
  long steps = 0;                                // updates made since reset
  std::map<std::string, Eigen::VectorXd> parts;  // the rule's own state, e.g. "accumulator"
};

class Stepper {
 public:
  virtual ~Stepper() = default;
  Stepper() = default;
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;

  virtual std::string name() const = 0;
  // What solves the linear systems, for summaries ("cod", "ceres-dense-qr").
  virtual std::string backend_name() const = 0;
  // True when the rule reads f_t = ∂f/∂t.
  virtual bool needs_time_derivative() const { return false; }
  // True when step() estimates σ_min(J_k) for a problem that asks for a fold watch
  // (StepReport::smallest_singular_value). The driver refuses such a problem with a
  // stepper that does not.
  virtual bool estimates_smallest_singular_value() const { return false; }
  // True when step() hands each update to the problem's limit_step (Problem::limits_steps)
  // before it takes it. The driver refuses a problem with bounds and a stepper that does not.
  virtual bool applies_step_limits() const { return false; }
  // True when the stepper can run a problem spread over several processes
  // (distribution.hpp): every rank then makes the same collective calls in the
  // same order. The default is no: a solver that iterates on its own (Ceres)
  // would stop on one rank while another waits. `why` gets one line when not.
  virtual bool serves_distributed(std::string* why) const {
    if (why) *why = "it solves in one process";
    return false;
  }

  // Binds the stepper to `problem` and starts a run of it at x0; step() and
  // residual_norm() then evaluate that problem. Lifetimes: the stepper keeps
  // a reference to `problem`, which the caller keeps alive (and in place) until
  // the stepper is reset for another problem or destroyed. `workspace` is the
  // run's ProblemWorkspace (made by problem.make_workspace(); null when the
  // problem needs none): the stepper evaluates with it and shares it, so that
  // the caller may set per-sample parameters in it between steps (the velocity
  // level's θ_k) and save it for a checkpoint. Throws std::invalid_argument on a
  // size mismatch, or when the stepper cannot serve the problem (a dense backend
  // given a sparse problem beyond its limit, say) — before any sample; the
  // stepper is then bound to nothing.
  void reset(const Problem& problem, const Eigen::VectorXd& x0,
             std::shared_ptr<ProblemWorkspace> workspace);
  // The same with a workspace of the stepper's own, problem.make_workspace().
  void reset(const Problem& problem, const Eigen::VectorXd& x0);

  // One update from (x_k, t_k) with step dt. `disturbance_term` (size m) is d_k,
  // the disturbance of this sample as the driver injects it (simulate() applies
  // the convention, Δ·ω_k by default): the rule sees the equation f + d_k.
  // Common-form rules add d_k to u_k. Throws std::logic_error before reset().
  virtual StepReport step(double t_k, double dt,
                          const Eigen::Ref<const Eigen::VectorXd>& disturbance_term) = 0;
  // ‖f(x_k, t)‖₂ at the current iterate, without updating anything.
  virtual double residual_norm(double t) = 0;

  // The problem of the last successful reset(); throws std::logic_error when
  // there is none.
  const Problem& problem() const;
  bool bound() const { return problem_ != nullptr; }

  virtual const Eigen::VectorXd& x() const = 0;
  virtual long steps() const = 0;

  virtual StepperState save() const = 0;
  // Throws std::invalid_argument if the state was saved by another rule or has wrong sizes.
  virtual void restore(const StepperState& state) = 0;

 protected:
  // What reset() does for the rule: check, size and start its state, keeping
  // `problem` and `workspace` as reset() documents. reset() records the
  // binding (problem()) after this returns.
  virtual void bind(const Problem& problem, const Eigen::VectorXd& x0,
                    std::shared_ptr<ProblemWorkspace> workspace) = 0;

 private:
  const Problem* problem_ = nullptr;
};

// Throws std::invalid_argument, one line naming the stepper and the problem, when
// `problem` is spread over several processes and `stepper` cannot run it
// (Stepper::serves_distributed). It makes no collective call, and every rank
// of one run answers alike: they all refuse, before any sample.
void check_serves_distribution(const Problem& problem, const Stepper& stepper);

}  // namespace tvsolve
