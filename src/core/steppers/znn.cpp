// Zeroing neural network, Euler discretization, seed 000 eq. (9):
// x_{k+1} = x_k − J_k⁺ (Δ f_t + η e_k).
#include "gain_check.hpp"
#include "tvsolve/steppers/rules.hpp"

namespace tvsolve {

const OptionsSchema<ZnnOptions>& ZnnOptions::settings() {
  static const auto schema = OptionsSchema<ZnnOptions>("znn").gain(
      "eta", &ZnnOptions::eta,
      "gain; stable for 0 < eta < 2 (the error recursion e_{k+1} = (1 - eta) e_k)",
      Range::open(0.0, 2.0));
  return schema;
}

Znn::Znn(std::unique_ptr<PseudoInverse> backend, const ZnnOptions& options, GainCheck check)
    : CommonFormStepper(std::move(backend)), eta_(options.eta) {
  check_gains("znn", options, check, {options.eta});
}

void Znn::form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) {
  u = dt * eval.f_t + eta_ * eval.f;
}

}  // namespace tvsolve
