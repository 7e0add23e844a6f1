// ZNN with the Taylor-type 3-step rule, seed 001 Table I (ZDT):
// x_{k+1} = 3/2 x_k − x_{k−1} + 1/2 x_{k−2} − J_k⁺ (Δ f_t + η e_k).
#include "gain_check.hpp"
#include "tvsolve/steppers/rules.hpp"

namespace tvsolve {

const OptionsSchema<ZdtOptions>& ZdtOptions::settings() {
  static const auto schema = OptionsSchema<ZdtOptions>("zdt").gain(
      "eta", &ZdtOptions::eta,
      "gain; stable for 0 < eta < 1 (Jury test of the 3-step error recursion, docs/theory.md)",
      Range::open(0.0, 1.0));
  return schema;
}

Zdt::Zdt(std::unique_ptr<PseudoInverse> backend, const ZdtOptions& options, GainCheck check)
    : CommonFormStepper(std::move(backend)), eta_(options.eta) {
  check_gains("zdt", options, check, {options.eta});
}

void Zdt::form_base(Eigen::VectorXd& base) const { base = 1.5 * x_ - x_km1_ + 0.5 * x_km2_; }

void Zdt::form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) {
  u = dt * eval.f_t + eta_ * eval.f;
}

void Zdt::remember(const Eigen::VectorXd& x_k) {
  x_km2_.swap(x_km1_);
  x_km1_ = x_k;
}

void Zdt::reset_state(int, int) {
  x_km1_ = x_;
  x_km2_ = x_;
}

void Zdt::save_state(StepperState& state) const {
  state.parts["x_km1"] = x_km1_;
  state.parts["x_km2"] = x_km2_;
}

void Zdt::restore_state(const StepperState& state) {
  const Eigen::VectorXd& km1 = saved_part(state, "x_km1", x_.size());
  const Eigen::VectorXd& km2 = saved_part(state, "x_km2", x_.size());
  x_km1_ = km1;
  x_km2_ = km2;
}

}  // namespace tvsolve
