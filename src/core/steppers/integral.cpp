// The integral-enhanced Newton rules: u_k = a1 e_k + a2 Σ_{j≤k} e_j.
// NSN/DTNSN (seed 001 eq. 8) takes a1, a2; MNI (seed 000 eq. 8) is a1 = 1, a2 = ϑ.
// The accumulator is the plain sum of the residuals seen, e_k included.
#include "gain_check.hpp"
#include "tvsolve/stepper.hpp"

#include <sstream>
#include <stdexcept>

namespace tvsolve {

bool MniOptions::IsValid(std::string* why) const {
  return gain_in_open_interval("theta", theta, 0.0, 1.0,
                               "seed 000 defines MNI for 0 < theta = beta*Delta^2 < 1", why);
}

bool NsnOptions::IsValid(std::string* why) const {
  // Jury test of e_{k+1} = (2 − a1 − a2) e_k − (1 − a1) e_{k−1} (docs/theory.md).
  const bool finite = std::isfinite(a1) && std::isfinite(a2);
  if (finite && a1 > 0.0 && a1 < 2.0 && a2 > 0.0 && 2.0 * a1 + a2 < 4.0) return true;
  if (why) {
    std::ostringstream text;
    text << "a1 = " << a1 << ", a2 = " << a2
         << " is outside the stable region 0 < a1 < 2, a2 > 0, 2*a1 + a2 < 4";
    *why = text.str();
  }
  return false;
}

namespace {

class IntegralNewton final : public Stepper {
 public:
  IntegralNewton(std::unique_ptr<PseudoInverse> backend, std::string name, double a1, double a2)
      : Stepper(std::move(backend)), name_(std::move(name)), a1_(a1), a2_(a2) {}
  std::string name() const override { return name_; }

 protected:
  void observe_residual(const Eigen::VectorXd& e_k) override { sum_ += e_k; }
  void form_bracket(const Evaluation& eval, double, Eigen::VectorXd& u) override {
    u = a1_ * eval.f + a2_ * sum_;
  }
  void reset_state(int m, int) override { sum_.setZero(m); }
  void save_state(StepperState& state) const override { state.accumulator = sum_; }
  void restore_state(const StepperState& state) override {
    if (state.accumulator.size() != sum_.size())
      throw std::invalid_argument(name_ + ": a saved state needs an accumulator of size " +
                                  std::to_string(sum_.size()));
    sum_ = state.accumulator;
  }

 private:
  std::string name_;
  double a1_, a2_;
  Eigen::VectorXd sum_;  // Σ_{j≤k} e_j
};

}  // namespace

std::unique_ptr<Stepper> make_mni(std::unique_ptr<PseudoInverse> backend, const MniOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("mni: " + why);
  return std::make_unique<IntegralNewton>(std::move(backend), "mni", 1.0, options.theta);
}

std::unique_ptr<Stepper> make_nsn(std::unique_ptr<PseudoInverse> backend, const NsnOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("nsn: " + why);
  return std::make_unique<IntegralNewton>(std::move(backend), "nsn", options.a1, options.a2);
}

}  // namespace tvsolve
