// ZNN with the Taylor-type 3-step rule, seed 001 Table I (ZDT):
// x_{k+1} = 3/2 x_k − x_{k−1} + 1/2 x_{k−2} − J_k⁺ (Δ f_t + η e_k).
// Before two updates exist, the missing x_{k−1}, x_{k−2} are taken as x_0,
// so the first step is a plain ZNN (Euler) step.
#include "gain_check.hpp"
#include "tvsolve/stepper.hpp"

#include <stdexcept>

namespace tvsolve {

bool ZdtOptions::IsValid(std::string* why) const {
  return gain_in_open_interval(
      "eta", eta, 0.0, 1.0,
      "the 3-step error recursion then has a root on or outside the unit circle (docs/theory.md)",
      why);
}

namespace {

class Zdt final : public Stepper {
 public:
  Zdt(std::unique_ptr<PseudoInverse> backend, const ZdtOptions& options)
      : Stepper(std::move(backend)), eta_(options.eta) {}
  std::string name() const override { return "zdt"; }
  bool needs_time_derivative() const override { return true; }

 protected:
  void form_base(Eigen::VectorXd& base) const override {
    base = 1.5 * x_ - x_km1_ + 0.5 * x_km2_;
  }
  void form_bracket(const Evaluation& eval, double dt, Eigen::VectorXd& u) override {
    u = dt * eval.f_t + eta_ * eval.f;
  }
  void remember(const Eigen::VectorXd& x_k) override {
    x_km2_.swap(x_km1_);
    x_km1_ = x_k;
  }
  void reset_state(int, int) override {
    x_km1_ = x_;
    x_km2_ = x_;
  }
  void save_state(StepperState& state) const override { state.history = {x_km1_, x_km2_}; }
  void restore_state(const StepperState& state) override {
    if (state.history.size() != 2 || state.history[0].size() != x_.size() ||
        state.history[1].size() != x_.size())
      throw std::invalid_argument("zdt: a saved state needs x_{k-1} and x_{k-2} of the run's size");
    x_km1_ = state.history[0];
    x_km2_ = state.history[1];
  }

 private:
  double eta_;
  Eigen::VectorXd x_km1_, x_km2_;
};

}  // namespace

std::unique_ptr<Stepper> make_zdt(std::unique_ptr<PseudoInverse> backend, const ZdtOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("zdt: " + why);
  return std::make_unique<Zdt>(std::move(backend), options);
}

}  // namespace tvsolve
