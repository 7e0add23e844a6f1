// The optional bound on the MNI/NSN accumulator (anti-windup, docs/theory.md
// §9): off by default and then bit-identical to the rule of the papers; when
// set, it caps the overshoot that a wound-up sum causes, and it
// costs the constant-noise rejection exactly when the bound is below the
// accumulator's steady state Δ|c|/a2.
#include "tvsolve/builtin.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/steppers/rules.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

using namespace tvsolve;

std::unique_ptr<PseudoInverse> cod() { return builtin_plugins().backends.create("cod", {}); }

// The integral rule as it was before the bound existed: Σ e_j unclamped.
class PlainIntegral final : public CommonFormStepper {
 public:
  PlainIntegral(double a1, double a2) : CommonFormStepper(cod()), a1_(a1), a2_(a2) {}
  std::string name() const override { return "plain-integral"; }

 protected:
  void observe_residual(const Eigen::VectorXd& e_k) override { sum_ += e_k; }
  void form_bracket(const Evaluation& eval, double, Eigen::VectorXd& u) override {
    u = a1_ * eval.f + a2_ * sum_;
  }
  void reset_state(int m, int) override { sum_.setZero(m); }

 private:
  double a1_, a2_;
  Eigen::VectorXd sum_;
};

Result run(Stepper& stepper, const Problem& problem, const std::string& noise, double t_begin,
           double t_end, double tf, Eigen::VectorXd x0 = {}) {
  SimulateOptions o;
  o.tf = tf;
  o.dt = 0.01;
  o.window_set = true;
  o.window = {t_begin, t_end};
  if (x0.size() == 0) x0 = problem.default_initial_state();
  return simulate(problem, stepper, *builtin_plugins().disturbance_sum({noise}, 3), x0, o);
}

}  // namespace

TEST_CASE("without a bound the integral rules are bit-identical to the unbounded rule",
          "[stepper][anti-windup]") {
  const auto problem =
      builtin_plugins().problem("random-smooth", Config().set("m", "3").set("n", "5"));
  for (const auto& [a1, a2] : {std::pair{1.0, 0.25}, std::pair{0.7, 0.3}}) {
    PlainIntegral before(a1, a2);
    const Result reference = run(before, *problem, "uniform:200,50", 5, 10, 10);
    const bool mni = a1 == 1.0;
    auto rule = mni ? builtin_plugins().stepper("mni", Config().set("theta", a2))
                    : builtin_plugins().stepper("nsn", Config().set("a1", a1).set("a2", a2));
    const Result now = run(*rule, *problem, "uniform:200,50", 5, 10, 10);
    CHECK(now.x_final == reference.x_final);
    CHECK(now.summary.mssre == reference.summary.mssre);
    // A bound that never binds changes nothing either.
    auto loose = mni ? builtin_plugins().stepper(
                           "mni", Config().set("theta", a2).set("accumulator_limit", 1e300))
                     : builtin_plugins().stepper("nsn", Config().set("a1", a1).set("a2", a2).set(
                                                            "accumulator_limit", 1e300));
    CHECK(run(*loose, *problem, "uniform:200,50", 5, 10, 10).x_final == reference.x_final);
  }
}

TEST_CASE("a bound caps the overshoot after a large initial error", "[stepper][anti-windup]") {
  // rotation2x2 from x*(0) + (100, 100): e_0 = P(0)(100, 100) = (100, −100). MNI's first
  // update overshoots to e_1 = −ϑ Σ_0 = −ϑ e_0; clamped at L, Σ_0 = (L, −L) and
  // e_1 = −ϑ (L, −L): the overshoot is ϑ·L·√2 instead of ϑ·‖e_0‖.
  const auto problem = builtin_plugins().problem("rotation2x2");
  const Eigen::VectorXd x0 = problem->exact_solution(0.0) + Eigen::Vector2d(100.0, 100.0);
  const double theta = 0.25;
  Mni wound(cod(), MniOptions{theta, 0.0});
  Mni bounded(cod(), MniOptions{theta, 2.0});
  // MSSRE over [Δ, 1): the largest residual after the first sample.
  const Result a = run(wound, *problem, "zero", 0.01, 1.0, 3.0, x0);
  const Result b = run(bounded, *problem, "zero", 0.01, 1.0, 3.0, x0);
  CHECK(a.summary.mssre == Approx(theta * 100.0 * std::sqrt(2.0)).epsilon(0.01));
  CHECK(b.summary.mssre == Approx(theta * 2.0 * std::sqrt(2.0)).epsilon(0.05));
  // Both then converge to the same noise-free steady state.
  CHECK((a.x_final - b.x_final).norm() < 1e-9);
}

TEST_CASE(
    "a bound below the steady-state sum costs the constant-noise rejection, by the closed form",
    "[stepper][anti-windup]") {
  // rotation2x2 under ω = c: the unbounded sum settles at −Δc/a2 in every component
  // (docs/theory.md §5) and the disturbance leaves the residual. Clamped at L < Δc/a2,
  // the steady state is e = (a2 L − Δc)/a1 in every component instead.
  const auto problem = builtin_plugins().problem("rotation2x2");
  const double c = 200.0, dt = 0.01;
  for (const auto& [a1, a2] : {std::pair{1.0, 0.25}, std::pair{0.7, 0.3}}) {
    INFO("a1 = " << a1 << ", a2 = " << a2);
    const double settle = dt * c / a2;
    Nsn free_sum(cod(), NsnOptions{a1, a2, 0.0});
    Nsn above(cod(), NsnOptions{a1, a2, 2.0 * settle});
    Nsn below(cod(), NsnOptions{a1, a2, 0.5 * settle});
    const std::string noise = "constant:200";
    const double rejected = run(free_sum, *problem, noise, 5, 10, 10).summary.mssre;
    CHECK(rejected < 1e-2);  // the noise-free O(Δ²) part only
    CHECK(run(above, *problem, noise, 5, 10, 10).summary.mssre == Approx(rejected).epsilon(1e-6));
    const double offset = std::sqrt(2.0) * (dt * c - a2 * 0.5 * settle) / a1;
    CHECK(run(below, *problem, noise, 5, 10, 10).summary.mssre == Approx(offset).epsilon(0.05));
    CHECK(below.accumulator().cwiseAbs().maxCoeff() == 0.5 * settle);  // held at the bound
  }
}

TEST_CASE("the bound is a setting of mni and nsn, refused when negative",
          "[stepper][anti-windup]") {
  const Plugins& plugins = builtin_plugins();
  for (const std::string rule : {"mni", "nsn"}) {
    CHECK(plugins.steppers.schema(rule).find("accumulator_limit") != nullptr);
    CHECK_NOTHROW(plugins.stepper(rule, Config().set("accumulator_limit", 4.0)));
    CHECK_THROWS_WITH(plugins.stepper(rule, Config().set("accumulator_limit", -1.0)),
                      Catch::Contains("accumulator_limit = -1 is outside [0, inf)"));
  }
  CHECK_THROWS_WITH(Mni(cod(), MniOptions{0.25, -2.0}),
                    Catch::Contains("accumulator_limit = -2 must be"));
  CHECK_THROWS_WITH(Nsn(cod(), NsnOptions{1.0, 0.25, std::nan("")}, GainCheck::Unchecked),
                    Catch::Contains("must be finite and >= 0"));
}
