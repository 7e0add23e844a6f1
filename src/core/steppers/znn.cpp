// Zeroing neural network, Euler discretization, seed 000 eq. (9):
// x_{k+1} = x_k − J_k⁺ (Δ f_t + η e_k).
#include "gain_check.hpp"
#include "tvsolve/stepper.hpp"

#include <stdexcept>

namespace tvsolve {

bool ZnnOptions::IsValid(std::string* why) const {
  return gain_in_open_interval("eta", eta, 0.0, 2.0,
                               "the error recursion e_{k+1} = (1 - eta) e_k is unstable", why);
}

namespace {

class Znn final : public Stepper {
 public:
  Znn(std::unique_ptr<PseudoInverse> backend, const ZnnOptions& options)
      : Stepper(std::move(backend)), eta_(options.eta) {}
  std::string name() const override { return "znn"; }
  bool needs_time_derivative() const override { return true; }

 protected:
  void form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) override {
    u = dt * eval.f_t + eta_ * eval.f;
  }

 private:
  double eta_;
};

}  // namespace

std::unique_ptr<Stepper> make_znn(std::unique_ptr<PseudoInverse> backend, const ZnnOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("znn: " + why);
  return std::make_unique<Znn>(std::move(backend), options);
}

}  // namespace tvsolve
