// The integral-enhanced Newton rules: u_k = a1 e_k + a2 Σ_{j≤k} e_j.
// NSN/DTNSN (seed 001 eq. 8) takes a1, a2; MNI (seed 000 eq. 8) is a1 = 1, a2 = ϑ.
#include "gain_check.hpp"
#include "tvsolve/steppers/rules.hpp"

namespace tvsolve {

namespace {

// Shared by the two integral rules (docs/theory.md §9).
const char* const kLimitHelp =
    "anti-windup: clamp each component of the sum of e_j to [-L, L]; 0: unbounded (the papers')";
const Range kLimitRange = Range::at_least(0.0);

// The anti-windup bound is not a gain: it is checked whatever GainCheck says.
void check_limit(const char* rule, double limit) {
  if (!(std::isfinite(limit) && kLimitRange.contains(limit)))
    throw std::invalid_argument(std::string(rule) + ": accumulator_limit = " +
                                format_number(limit) + " must be finite and >= 0 (0: unbounded)");
}

}  // namespace

const OptionsSchema<MniOptions>& MniOptions::settings() {
  static const auto schema =
      OptionsSchema<MniOptions>("mni")
          .gain("theta", &MniOptions::theta,
                "integral gain theta = beta*Delta^2; seed 000: 0 < theta < 1",
                Range::open(0.0, 1.0))
          .real("accumulator_limit", &MniOptions::accumulator_limit, kLimitHelp, kLimitRange);
  return schema;
}

const OptionsSchema<NsnOptions>& NsnOptions::settings() {
  // Jury test of e_{k+1} = (2 − a1 − a2) e_k − (1 − a1) e_{k−1} (docs/theory.md):
  // the open triangle 0 < a1 < 2, a2 > 0, 2 a1 + a2 < 4.
  static const auto schema =
      OptionsSchema<NsnOptions>("nsn")
          .gain("a1", &NsnOptions::a1, "proportional gain; stable region 0 < a1 < 2, 2*a1 + a2 < 4",
                Range::open(0.0, 2.0))
          .gain("a2", &NsnOptions::a2, "integral gain; stable region a2 > 0, 2*a1 + a2 < 4",
                Range::above(0.0))
          .linear_rule({{"a1", 2.0}, {"a2", 1.0}}, 4.0,
                       "is outside the stable region (Jury's test, docs/theory.md)")
          .real("accumulator_limit", &NsnOptions::accumulator_limit, kLimitHelp, kLimitRange);
  return schema;
}

Nsn::Nsn(std::unique_ptr<PseudoInverse> backend, double a1, double a2, double limit)
    : CommonFormStepper(std::move(backend)), a1_(a1), a2_(a2), limit_(limit) {}

Nsn::Nsn(std::unique_ptr<PseudoInverse> backend, const NsnOptions& options, GainCheck check)
    : Nsn(std::move(backend), options.a1, options.a2, options.accumulator_limit) {
  check_limit("nsn", options.accumulator_limit);
  check_gains("nsn", options, check, {options.a1, options.a2});
}

Mni::Mni(std::unique_ptr<PseudoInverse> backend, const MniOptions& options, GainCheck check)
    : Nsn(std::move(backend), 1.0, options.theta, options.accumulator_limit) {
  check_limit("mni", options.accumulator_limit);
  check_gains("mni", options, check, {options.theta});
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
