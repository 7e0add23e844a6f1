// Property 3: a linear disturbance λt + v. Differencing the integral rules'
// error recursion removes v and leaves the increment of the injected term, so
// every component settles at −λΔ²/a2 under Δ·ω injection and at −λΔ/a2 under
// raw injection, whatever a1 and v (docs/theory.md §4). The raw value is the
// papers' λ/(βΔ) = λΔ/ϑ (seed 000 Theorem 3) and pl/a2 (seed 001 Theorem 2).
#include "test_properties_common.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve_properties;

namespace {

const double kDt = 0.01, kTf = 10.0, kLambda = 200.0;

tvsolve::StudyCase with(const Rule& rule, tvsolve::NoiseInjection injection, const std::string& noise) {
  tvsolve::StudyCase c = study(rule, kDt, kTf);
  c.options.injection = injection;
  if (!noise.empty()) c.noise = {noise};
  return c;
}

}  // namespace

TEST_CASE("MNI and NSN under lambda*t + v: offset -lambda*dt^2/a2 (scaled), -lambda*dt/a2 (raw)",
          "[property][noise]") {
  using tvsolve::NoiseInjection;
  const Rule rules[] = {mni(0.25), nsn(0.7, 0.3), nsn(1.5, 0.8)};
  for (NoiseInjection injection : {NoiseInjection::ScaledBySamplingPeriod, NoiseInjection::Raw})
    for (const auto& problem : property_problems(6))
      for (const Rule& rule : rules) {
        const double scale = injection == NoiseInjection::Raw ? 1.0 : kDt;
        const double offset = -kLambda * kDt * scale / rule.divisor;  // per component
        const double norm = std::abs(offset) * std::sqrt(problem->rows());
        const Eigen::VectorXd quiet = final_residual(*problem, with(rule, injection, ""));
        for (double v : {0.0, 200.0, -5000.0}) {
          const std::string noise = "linear:200," + std::to_string(v);
          INFO(problem->rows() << "x" << problem->cols() << ", " << rule.label << ", "
                               << tvsolve::to_string(injection) << ", " << noise);
          // The noise's own response, by superposition: the sign and size of every component.
          const Eigen::VectorXd response = final_residual(*problem, with(rule, injection, noise)) - quiet;
          CHECK((response - Eigen::VectorXd::Constant(response.size(), offset)).cwiseAbs().maxCoeff() <=
                0.01 * std::abs(offset));
          const tvsolve::Summary s = tvsolve::run_steady_state(tvsolve::builtin_plugins(), *problem, with(rule, injection, noise));
          CHECK(s.mssre == Approx(norm).epsilon(0.05));
        }
      }
}

TEST_CASE("NRI and ZNN under lambda*t + v: the residual grows with t", "[property][noise]") {
  // NRI: e_{k+1} = −Δω_k + O(Δ), so the window's maximum sits at its end: Δ(λt + v)√m.
  const auto problem = tvsolve::builtin_plugins().problem("rotation2x2");
  for (const Rule& rule : {nri(), znn(0.25)}) {
    tvsolve::StudyCase c = study(rule, kDt, kTf);
    c.noise = {"linear:200,200"};
    const double t_end = kTf - kDt;
    const double predicted = kDt * (kLambda * t_end + 200.0) * std::sqrt(2.0) / rule.divisor;
    INFO(rule.label);
    CHECK(tvsolve::run_steady_state(tvsolve::builtin_plugins(), *problem, c).mssre == Approx(predicted).epsilon(0.02));
  }
}
