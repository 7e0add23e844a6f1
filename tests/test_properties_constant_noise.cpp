// Property 2: a constant disturbance c. The integral rules reject it — their
// steady-state residual does not depend on c (seed 000 Theorem 3, seed 001
// Theorem 2) — while NRI, ZNN and ZDT settle at an offset Δ·c·√m/η that grows
// in proportion to c (η = 1 for NRI; docs/theory.md §3).
#include "test_properties_common.hpp"

#include "tvsolve/linear_problem.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve_properties;

namespace {

const double kDt = 0.01;
const double kMagnitudes[] = {2.0, 200.0, 2e4};

// Δ = 0.001 runs over [0, 2), Δ = 0.01 over [0, 10): MSSRE over the second half.
double mssre(const tvsolve::Problem& problem, const Rule& rule, const std::string& noise,
             double dt = kDt) {
  tvsolve::StudyCase c = study(rule, dt, dt < kDt ? 2.0 : 10.0);
  c.noise = {noise};
  const tvsolve::Summary s = tvsolve::run_steady_state(tvsolve::builtin_plugins(), problem, c);
  REQUIRE(s.status == tvsolve::RunStatus::Completed);
  return s.mssre;
}

}  // namespace

TEST_CASE("MNI and NSN: the same MSSRE for c = 2, 200 and 2e4", "[property][noise]") {
  // For m < n the rejection is exact only to O(c·Δ⁴) (the next test), so every
  // system is run at Δ = 0.001; the square ones also at Δ = 0.01.
  const Rule rules[] = {mni(0.25), nsn(0.7, 0.3), nsn(1.5, 0.8)};
  for (const auto& problem : property_problems(8))
    for (double dt : {0.001, 0.01}) {
      if (dt == 0.01 && problem->rows() != problem->cols()) continue;
      for (const Rule& rule : rules) {
        const double quiet = mssre(*problem, rule, "zero", dt);
        for (double c : kMagnitudes) {
          const double noisy = mssre(*problem, rule, "constant:" + std::to_string(c), dt);
          INFO(problem->rows() << "x" << problem->cols() << ", " << rule.label << ", dt = " << dt
                               << ", c = " << c << ": MSSRE " << noisy << ", noise-free " << quiet);
          CHECK(noisy == Approx(quiet).epsilon(0.02));
        }
      }
    }
}

TEST_CASE("NRI, ZNN and ZDT: the MSSRE grows in proportion to c", "[property][noise]") {
  const Rule rules[] = {nri(), znn(0.25), znn(1.0), zdt(0.25)};
  for (const auto& problem : property_problems(8))
    for (const Rule& rule : rules) {
      const double quiet = mssre(*problem, rule, "zero");
      const double per_unit = kDt * std::sqrt(problem->rows()) / rule.divisor;
      for (double c : kMagnitudes) {
        const double noisy = mssre(*problem, rule, "constant:" + std::to_string(c));
        INFO(problem->rows() << "x" << problem->cols() << ", " << rule.label << ", c = " << c
                             << ": MSSRE " << noisy << ", offset " << per_unit * c
                             << ", noise-free " << quiet);
        // e = e_noise-free + e_c by superposition, and e_c → −Δc/η in every component.
        CHECK(std::abs(noisy - per_unit * c) <= quiet + 0.02 * per_unit * c);
      }
    }
}

// Seed 000 Theorem 3 says "no matter how large" c is. That holds exactly for a
// square system. For m < n the transient leaves a displacement in the null
// space of P, of size O(c·Δ²), which the rotating P(t) turns back into a
// residual O(c·Δ⁴) (docs/theory.md §3).
TEST_CASE("MNI: any constant is rejected exactly when m = n, up to O(c dt^4) when m < n",
          "[property][noise]") {
  const Rule rule = mni(0.25);
  const auto square = tvsolve::builtin_plugins().problem(
      "random-smooth", tvsolve::Config().set("m", 4).set("n", 4).set("seed", 5));
  const auto wide = tvsolve::builtin_plugins().problem(
      "random-smooth", tvsolve::Config().set("m", 2).set("n", 3).set("seed", 5));
  auto final_state = [&](const tvsolve::Problem& problem, const std::string& noise, double dt) {
    auto stepper = tvsolve::builtin_plugins().stepper(rule.stepper, rule.gains);
    tvsolve::SimulateOptions o;
    o.dt = dt;
    o.tf = 10.0;
    o.divergence_growth = 0;  // c = 2e7 is far past the problem's scale on purpose
    o.keep_trace = false;
    return tvsolve::simulate(problem, *stepper, *tvsolve::builtin_plugins().disturbance(noise, 1),
                             problem.default_initial_state(), o)
        .x_final;
  };
  const double c = 2e4;
  CHECK(mssre(*square, rule, "constant:2e7") == Approx(mssre(*square, rule, "zero")).epsilon(1e-6));
  CHECK((final_state(*square, "constant:2e4", kDt) - final_state(*square, "zero", kDt)).norm() < 1e-9);

  // By superposition x(c) − x(0) is the response to c alone: it lies almost
  // entirely in the null space of P(t_end) (P·dx is the leaked residual, O(c·Δ⁴))
  // and shrinks as Δ² (4× per halving of Δ).
  double displacement[2];
  for (int i = 0; i < 2; ++i) {
    const double dt = i == 0 ? 0.02 : 0.01;
    const Eigen::VectorXd dx = final_state(*wide, "constant:2e4", dt) - final_state(*wide, "zero", dt);
    Eigen::MatrixXd P(wide->rows(), wide->cols());
    dynamic_cast<const tvsolve::LinearProblem&>(*wide).P(10.0 - dt, P);
    CHECK((P * dx).norm() < 1e-3 * dx.norm());
    displacement[i] = dx.norm();
  }
  CHECK(displacement[1] > 0.1 * c * 0.01 * 0.01);
  CHECK(displacement[0] / displacement[1] == Approx(4.0).epsilon(0.1));
  // What that costs in MSSRE: visible at Δ = 0.01 (c·Δ² = 2), negligible at Δ = 0.001.
  CHECK(mssre(*wide, rule, "constant:2e4") > 1.05 * mssre(*wide, rule, "zero"));
  CHECK(mssre(*wide, rule, "constant:2e4", 0.001) == Approx(mssre(*wide, rule, "zero", 0.001)).epsilon(0.02));
}
