// The update rules of the seed papers, each a CommonFormStepper with its
// options (Ceres style: defaults and IsValid). Construct one directly to run
// it with a backend of your choice; the registry builds them by name. Each
// options struct's settings() is the one declaration of its settings: the
// registry's schema, the factory's reading and IsValid come from it, so a
// range or a stability rule is written once (docs/architecture.md).
//
// | rule | base_k                               | u_k (before d_k)     |
// |------|--------------------------------------|----------------------|
// | NRI  | x_k                                  | e_k                  |
// | ZNN  | x_k                                  | Δ f_t + η e_k        |
// | ZDT  | 3/2 x_k − x_{k−1} + 1/2 x_{k−2}      | Δ f_t + η e_k        |
// | NSN  | x_k                                  | a1 e_k + a2 Σ e_j    |
// | MNI  | x_k                                  | e_k + ϑ Σ e_j        |
#pragma once

#include "tvsolve/schema.hpp"
#include "tvsolve/steppers/common_form.hpp"

namespace tvsolve {

// NRI, seed 000 eq. (3): u_k = e_k.
struct NriOptions {
  bool IsValid(std::string* /*why*/) const { return true; }
};

// ZNN with Euler discretization, seed 000 eq. (9) ("ZDE" in seed 001): u_k = Δ f_t + η e_k.
struct ZnnOptions {
  double eta = 0.25;  // stable for 0 < η < 2 (error recursion e_{k+1} = (1 − η) e_k)
  static const OptionsSchema<ZnnOptions>& settings();
  bool IsValid(std::string* why) const { return settings().valid(*this, why); }
};

// ZNN with the Taylor 3-step rule, seed 001 Table I (ZDT):
// base_k = 3/2 x_k − x_{k−1} + 1/2 x_{k−2}, u_k = Δ f_t + η e_k.
struct ZdtOptions {
  double eta = 0.25;  // stable for 0 < η < 1 (Jury test of its error recursion, docs/theory.md)
  static const OptionsSchema<ZdtOptions>& settings();
  bool IsValid(std::string* why) const { return settings().valid(*this, why); }
};

// NSN / DTNSN, seed 001 eq. (8): u_k = a1 e_k + a2 Σ_{j≤k} e_j.
//
// Anti-windup (both integral rules): with accumulator_limit L > 0 each
// component of Σ e_j is clamped to [−L, L] after every sample, so that a long
// episode the rule cannot correct (a singular stretch, an unreachable target,
// a huge initial error) does not wind the integral up and leave a long
// overshoot behind it. The default 0 leaves Σ unbounded: the rule of the
// papers, bit for bit. What a bound costs the theorems: docs/theory.md §9.
struct NsnOptions {
  double a1 = 1.0;   // a1 = lς
  double a2 = 0.25;  // a2 = lκ
  double accumulator_limit = 0.0;  // L ≥ 0; 0: unbounded
  // Stable iff 0 < a1 < 2, a2 > 0 and 2 a1 + a2 < 4 (Jury test, docs/theory.md):
  // two ranges and a linear rule of settings().
  static const OptionsSchema<NsnOptions>& settings();
  bool IsValid(std::string* why) const { return settings().valid(*this, why); }
};

// MNI, seed 000 eq. (8): u_k = e_k + ϑ Σ_{i≤k} e_i, NSN with a1 = 1, a2 = ϑ.
struct MniOptions {
  double theta = 0.25;  // the paper's domain 0 < ϑ < 1 (ϑ = βΔ²)
  double accumulator_limit = 0.0;  // as NsnOptions'
  static const OptionsSchema<MniOptions>& settings();
  bool IsValid(std::string* why) const { return settings().valid(*this, why); }
};

// Each constructor throws std::invalid_argument with the options' own message
// when they are invalid (GainCheck::StableRegion) or not finite.

class Nri final : public CommonFormStepper {
 public:
  explicit Nri(std::unique_ptr<PseudoInverse> backend, const NriOptions& = {});
  std::string name() const override { return "nri"; }

 protected:
  void form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) override;
};

class Znn final : public CommonFormStepper {
 public:
  Znn(std::unique_ptr<PseudoInverse> backend, const ZnnOptions& options = {},
      GainCheck check = GainCheck::StableRegion);
  std::string name() const override { return "znn"; }
  bool needs_time_derivative() const override { return true; }

 protected:
  void form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) override;

 private:
  double eta_;
};

// Before two updates exist, the missing x_{k−1}, x_{k−2} are taken as x_0, so
// the first step is a plain ZNN (Euler) step.
class Zdt final : public CommonFormStepper {
 public:
  Zdt(std::unique_ptr<PseudoInverse> backend, const ZdtOptions& options = {},
      GainCheck check = GainCheck::StableRegion);
  std::string name() const override { return "zdt"; }
  bool needs_time_derivative() const override { return true; }

 protected:
  void form_base(Eigen::VectorXd& base) const override;
  void form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) override;
  void remember(const Eigen::VectorXd& x_k) override;
  void reset_state(int m, int n) override;
  void save_state(StepperState& state) const override;
  void restore_state(const StepperState& state) override;

 private:
  double eta_;
  Eigen::VectorXd x_km1_, x_km2_;
};

// The integral-enhanced rule u_k = a1 e_k + a2 Σ_{j≤k} e_j; the accumulator
// is the plain sum of the residuals seen, e_k included (clamped to ±L when an
// accumulator_limit L is set).
class Nsn : public CommonFormStepper {
 public:
  Nsn(std::unique_ptr<PseudoInverse> backend, const NsnOptions& options = {},
      GainCheck check = GainCheck::StableRegion);
  std::string name() const override { return "nsn"; }
  const Eigen::VectorXd& accumulator() const { return sum_; }

 protected:
  Nsn(std::unique_ptr<PseudoInverse> backend, double a1, double a2, double limit);
  void observe_residual(const Eigen::VectorXd& e_k) override;
  void form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) override;
  void reset_state(int m, int n) override;
  void save_state(StepperState& state) const override;
  void restore_state(const StepperState& state) override;

 private:
  double a1_, a2_, limit_;
  Eigen::VectorXd sum_;  // Σ_{j≤k} e_j
};

class Mni final : public Nsn {
 public:
  Mni(std::unique_ptr<PseudoInverse> backend, const MniOptions& options = {},
      GainCheck check = GainCheck::StableRegion);
  std::string name() const override { return "mni"; }
};

}  // namespace tvsolve
