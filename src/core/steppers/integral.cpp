// The integral-enhanced Newton rules: u_k = a1 e_k + a2 Σ_{j≤k} e_j.
// NSN/DTNSN (seed 001 eq. 8) takes a1, a2; MNI (seed 000 eq. 8) is a1 = 1, a2 = ϑ.
#include "gain_check.hpp"
#include "tvsolve/steppers/rules.hpp"

namespace tvsolve {

namespace {

// The anti-windup bound is not a gain: it is checked whatever GainCheck says.
void check_limit(const char* rule, double limit) {
  if (!(std::isfinite(limit) && limit >= 0.0))
    throw std::invalid_argument(std::string(rule) + ": accumulator_limit = " +
                                format_number(limit) + " must be finite and >= 0 (0: unbounded)");
}

}  // namespace

bool MniOptions::IsValid(std::string* why) const {
  return gain_in_open_interval("theta", theta, 0.0, 1.0,
                               "seed 000 defines MNI for 0 < theta = beta*Delta^2 < 1", why);
}

bool NsnOptions::IsValid(std::string* why) const {
  // Jury test of e_{k+1} = (2 − a1 − a2) e_k − (1 − a1) e_{k−1} (docs/theory.md).
  const bool finite = std::isfinite(a1) && std::isfinite(a2);
  if (finite && a1 > 0.0 && a1 < 2.0 && a2 > 0.0 && 2.0 * a1 + a2 < 4.0) return true;
  if (why) {
    *why = "a1 = " + format_number(a1) + ", a2 = " + format_number(a2) +
           " is outside the stable region 0 < a1 < 2, a2 > 0, 2*a1 + a2 < 4";
  }
  return false;
}

Nsn::Nsn(std::unique_ptr<PseudoInverse> backend, double a1, double a2, double limit)
    : CommonFormStepper(std::move(backend)), a1_(a1), a2_(a2), limit_(limit) {}

Nsn::Nsn(std::unique_ptr<PseudoInverse> backend, const NsnOptions& options, GainCheck check)
    : Nsn(std::move(backend), options.a1, options.a2, options.accumulator_limit) {
  check_gains("nsn", options, check, {options.a1, options.a2});
  check_limit("nsn", options.accumulator_limit);
}

Mni::Mni(std::unique_ptr<PseudoInverse> backend, const MniOptions& options, GainCheck check)
    : Nsn(std::move(backend), 1.0, options.theta, options.accumulator_limit) {
  check_gains("mni", options, check, {options.theta});
  check_limit("mni", options.accumulator_limit);
}

void Nsn::observe_residual(const Eigen::VectorXd& e_k) {
  sum_ += e_k;
  if (limit_ > 0.0) sum_ = sum_.cwiseMax(-limit_).cwiseMin(limit_);
}

void Nsn::form_bracket(const Evaluation& eval, double, Eigen::VectorXd& u) {
  u = a1_ * eval.f + a2_ * sum_;
}

void Nsn::reset_state(int m, int) { sum_.setZero(m); }

void Nsn::save_state(StepperState& state) const { state.parts["accumulator"] = sum_; }

void Nsn::restore_state(const StepperState& state) {
  sum_ = saved_part(state, "accumulator", sum_.size());
}

}  // namespace tvsolve
