// The common form of the seed papers' rules (DESIGN.md),
//
//     x_{k+1} = base_k − J_k⁺ u_k,
//
// with d_k added to u_k. A concrete rule says what base_k and u_k are; this
// class does the rest: evaluation, factorization, the solve, and the
// bookkeeping of its state. J⁺ comes from a PseudoInverse backend.
#pragma once

#include "tvsolve/stepper.hpp"

#include <memory>

namespace tvsolve {

class CommonFormStepper : public Stepper {
 public:
  // Throws std::invalid_argument on a null backend.
  explicit CommonFormStepper(std::unique_ptr<PseudoInverse> backend);

  std::string backend_name() const override { return backend_->name(); }
  // The rules are elementwise: a distributed backend is all they need.
  bool serves_distributed(std::string* why) const override;
  // By inverse iteration with the backend's factorization (fold_watch.hpp).
  bool estimates_smallest_singular_value() const override { return true; }
  // x_{k+1} = base_k − J_k⁺ u_k, then the problem's limit_step (its bounds).
  bool applies_step_limits() const override { return true; }
  StepReport step(double t_k, double dt,
                  const Eigen::Ref<const Eigen::VectorXd>& disturbance_term) override;
  double residual_norm(double t) override;

  const Eigen::VectorXd& x() const override { return x_; }
  long steps() const override { return steps_; }
  StepperState save() const override;
  void restore(const StepperState& state) override;

  const PseudoInverse& backend() const { return *backend_; }

 protected:
  void bind(const Problem& problem, const Eigen::VectorXd& x0,
            std::shared_ptr<ProblemWorkspace> workspace) override;
  // base_k; the default is x_k.
  virtual void form_base(Eigen::VectorXd& base) const { base = x_; }
  // u_k without the disturbance term, from the evaluation at (x_k, t_k).
  virtual void form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) = 0;
  // Called before form_bracket with e_k, to update accumulators.
  virtual void observe_residual(const Eigen::VectorXd& /*e_k*/) {}
  // Called after x_{k+1} is known, with x_k, to update the history.
  virtual void remember(const Eigen::VectorXd& /*x_k*/) {}
  virtual void reset_state(int /*m*/, int /*n*/) {}
  // The rule's own part of the state, as named vectors (StepperState::parts).
  virtual void save_state(StepperState& /*state*/) const {}
  virtual void restore_state(const StepperState& /*state*/) {}

  // The part `key` of a saved state, checked to have `size` entries; throws
  // std::invalid_argument naming the rule and the part otherwise.
  const Eigen::VectorXd& saved_part(const StepperState& state, const std::string& key,
                                    Eigen::Index size) const;

  Eigen::VectorXd x_;

 private:
  std::unique_ptr<PseudoInverse> backend_;
  Evaluation eval_;
  JacobianStorage storage_ = JacobianStorage::Dense;
  Eigen::VectorXd base_, u_, dx_;
  FoldWatch watch_;               // the bound problem's
  Eigen::VectorXd fold_v_, fold_w_;  // the inverse iteration's vectors (fold watch only)
  long steps_ = 0;
  bool limits_ = false;  // the bound problem's limits_steps()
};

// Gains are checked against the stability region of the rule (docs/theory.md)
// unless a study of the boundary asks for them as they are; non-finite gains
// are refused either way.
enum class GainCheck { StableRegion, Unchecked };

}  // namespace tvsolve
