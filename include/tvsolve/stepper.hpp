// One update rule with its state. Every rule has the common form
//
//     x_{k+1} = base_k − J_k⁺ u_k,
//
// where u_k holds the disturbance term that simulate() injects (DESIGN.md).
// A concrete rule says what base_k and u_k are; this class does the rest:
// evaluation, factorization, the solve, and the bookkeeping of its state.
#pragma once

#include "tvsolve/problem.hpp"
#include "tvsolve/pseudo_inverse.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tvsolve {

struct StepInfo {
  double residual_norm = 0.0;  // ‖e_k‖₂ = ‖f(x_k, t_k)‖₂, noise-free, before the update
  int rank = 0;                // numerical rank of J_k
  FactorStatus factor_status = FactorStatus::NotFactorized;
  bool updated = false;        // false when the factorization failed and x stayed x_k
};

// Everything a stepper needs to continue a run exactly where it stopped.
struct StepperState {
  std::string stepper;                  // name() of the stepper that saved it
  Eigen::VectorXd x;                    // x_k
  std::vector<Eigen::VectorXd> history; // earlier iterates, newest first (ZDT: x_{k−1}, x_{k−2})
  Eigen::VectorXd accumulator;          // Σ e_i (MNI, NSN); empty otherwise
  long steps = 0;                       // updates made since reset
};

class Stepper {
 public:
  explicit Stepper(std::unique_ptr<PseudoInverse> backend);
  virtual ~Stepper() = default;
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;

  virtual std::string name() const = 0;
  // What the rule needs from the problem besides f and J.
  virtual bool needs_time_derivative() const { return false; }

  // Starts a run of `problem` at x0; throws std::invalid_argument on a size mismatch.
  void reset(const Problem& problem, const Eigen::VectorXd& x0);
  // One update from (x_k, t_k) with step dt. `disturbance_term` (size m) is
  // added to u_k as given: simulate() applies the injection convention.
  StepInfo step(const Problem& problem, double t_k, double dt,
                const Eigen::Ref<const Eigen::VectorXd>& disturbance_term);
  // ‖f(x_k, t)‖₂ at the current iterate, without updating anything.
  double residual_norm(const Problem& problem, double t);

  const Eigen::VectorXd& x() const { return x_; }
  long steps() const { return steps_; }
  const PseudoInverse& backend() const { return *backend_; }

  StepperState save() const;
  // Throws std::invalid_argument if the state was saved by another rule or has wrong sizes.
  void restore(const StepperState& state);

 protected:
  // base_k; the default is x_k.
  virtual void form_base(Eigen::VectorXd& base) const { base = x_; }
  // u_k without the disturbance term, from the evaluation at (x_k, t_k).
  virtual void form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) = 0;
  // Called before form_bracket with e_k, to update accumulators.
  virtual void observe_residual(const Eigen::VectorXd& /*e_k*/) {}
  // Called after x_{k+1} is known, with x_k, to update the history.
  virtual void remember(const Eigen::VectorXd& /*x_k*/) {}
  virtual void reset_state(int /*m*/, int /*n*/) {}
  // The rule's own part of the state.
  virtual void save_state(StepperState& /*state*/) const {}
  virtual void restore_state(const StepperState& /*state*/) {}

  Eigen::VectorXd x_;

 private:
  std::unique_ptr<PseudoInverse> backend_;
  Evaluation eval_;
  Eigen::VectorXd base_, u_, dx_, previous_x_;
  long steps_ = 0;
};

// ---- The rules and their options (Ceres style: defaults, IsValid) ---------

// NRI, seed 000 eq. (3): u_k = e_k.
struct NriOptions {
  bool IsValid(std::string* /*why*/) const { return true; }
};

// ZNN with Euler discretization, seed 000 eq. (9) ("ZDE" in seed 001): u_k = Δ f_t + η e_k.
struct ZnnOptions {
  double eta = 0.25;  // stable for 0 < η < 2 (error recursion e_{k+1} = (1 − η) e_k)
  bool IsValid(std::string* why) const;
};

// ZNN with the Taylor 3-step rule, seed 001 Table I (ZDT):
// base_k = 3/2 x_k − x_{k−1} + 1/2 x_{k−2}, u_k = Δ f_t + η e_k.
struct ZdtOptions {
  double eta = 0.25;  // stable for 0 < η < 1 (Jury test of its error recursion, docs/theory.md)
  bool IsValid(std::string* why) const;
};

// MNI, seed 000 eq. (8): u_k = e_k + ϑ Σ_{i≤k} e_i.
struct MniOptions {
  double theta = 0.25;  // the paper's domain 0 < ϑ < 1 (ϑ = βΔ²)
  bool IsValid(std::string* why) const;
};

// NSN / DTNSN, seed 001 eq. (8): u_k = a1 e_k + a2 Σ_{j≤k} e_j.
struct NsnOptions {
  double a1 = 1.0;   // a1 = lς
  double a2 = 0.25;  // a2 = lκ
  // Stable iff 0 < a1 < 2, a2 > 0 and 2 a1 + a2 < 4 (Jury test, docs/theory.md).
  bool IsValid(std::string* why) const;
};

// Each factory throws std::invalid_argument with the options' own message when invalid.
std::unique_ptr<Stepper> make_nri(std::unique_ptr<PseudoInverse> backend, const NriOptions& = {});
std::unique_ptr<Stepper> make_znn(std::unique_ptr<PseudoInverse> backend, const ZnnOptions& = {});
std::unique_ptr<Stepper> make_zdt(std::unique_ptr<PseudoInverse> backend, const ZdtOptions& = {});
std::unique_ptr<Stepper> make_mni(std::unique_ptr<PseudoInverse> backend, const MniOptions& = {});
std::unique_ptr<Stepper> make_nsn(std::unique_ptr<PseudoInverse> backend, const NsnOptions& = {});

}  // namespace tvsolve
