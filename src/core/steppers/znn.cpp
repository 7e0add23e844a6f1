// Zeroing neural network, Euler discretization, seed 000 eq. (9):
// x_{k+1} = x_k − J_k⁺ (Δ f_t + η e_k).
#include "gain_check.hpp"
#include "tvsolve/steppers/rules.hpp"

namespace tvsolve {

bool ZnnOptions::IsValid(std::string* why) const {
  return gain_in_open_interval("eta", eta, 0.0, 2.0,
                               "the error recursion e_{k+1} = (1 - eta) e_k is unstable", why);
}

Znn::Znn(std::unique_ptr<PseudoInverse> backend, const ZnnOptions& options, GainCheck check)
    : CommonFormStepper(std::move(backend)), eta_(options.eta) {
  check_gains("znn", options, check, {options.eta});
}

void Znn::form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) {
  u = dt * eval.f_t + eta_ * eval.f;
}

}  // namespace tvsolve
