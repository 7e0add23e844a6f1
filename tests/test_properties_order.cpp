// Property 1: the noise-free convergence order, measured as the slope of
// log MSSRE against log Δ over a geometric ladder (docs/theory.md §2).
// NRI is O(Δ); ZNN and the integral rules MNI/NSN are O(Δ²) (seed 000 Theorem 2,
// seed 001 Theorem 1); ZDT, for which the seeds claim no order, is O(Δ³).
#include "test_properties_common.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve_properties;

namespace {

struct Expected {
  Rule rule;
  double order;
};

const std::vector<double>& ladder() {
  static const std::vector<double> dts = tvsolve::geometric_ladder(0.04, 0.5, 5);  // 0.04 … 0.0025
  return dts;
}

}  // namespace

TEST_CASE("noise-free MSSRE is O(dt) for NRI, O(dt^2) for ZNN, MNI, NSN and O(dt^3) for ZDT",
          "[property][order]") {
  const Expected cases[] = {{nri(), 1.0},          {znn(), 2.0},          {zdt(), 3.0},
                            {mni(), 2.0},          {nsn(0.7, 0.3), 2.0},  {nsn(1.5, 0.8), 2.0}};
  const auto problems = property_problems(30);
  for (const auto& problem : problems)
    for (const Expected& e : cases) {
      const auto points = tvsolve::sweep_sampling_period(tvsolve::builtin_plugins(), *problem, study(e.rule, 0.01, 6.0), ladder());
      const tvsolve::LogLogFit fit = tvsolve::fit_points(points);
      INFO(problem->name() << " " << problem->rows() << "x" << problem->cols() << ", " << e.rule.label
                           << ": slope " << fit.slope << ", residual " << fit.residual);
      CHECK(fit.points == static_cast<int>(ladder().size()));
      CHECK(std::abs(fit.slope - e.order) <= 0.2);
    }
}

// On rotation2x2 every leading constant has a closed form (docs/theory.md §2):
// with x* = [−cos 3t; sin 3t], ‖ẋ*‖ = 3, ‖Pẍ*‖ = 9, ‖Px⃛*‖ = 27, ‖Ṗẋ* + Pẍ*‖ = 6.
TEST_CASE("rotation2x2: the leading constants of the error match their closed forms",
          "[property][order]") {
  const auto problem = tvsolve::builtin_plugins().problem("rotation2x2");
  const double dt = 0.0025;
  struct Case {
    Rule rule;
    double predicted;
  } cases[] = {
      {nri(), 3 * dt},                                 // ‖Δ f_t‖ = Δ‖ẋ*‖
      {znn(0.25), 9 * dt * dt / (2 * 0.25)},           // Δ²‖Pẍ*‖ / (2η)
      {zdt(0.25), 2 * 27 * dt * dt * dt / (3 * 0.25)}, // 2Δ³‖Px⃛*‖ / (3η)
      {mni(0.25), 6 * dt * dt / 0.25},                 // Δ²‖Ṗẋ* + Pẍ*‖ / ϑ
      {nsn(0.7, 0.3), 6 * dt * dt / 0.3},              // Δ²‖Ṗẋ* + Pẍ*‖ / a2, whatever a1
  };
  for (const Case& c : cases) {
    const tvsolve::Summary s = tvsolve::run_steady_state(tvsolve::builtin_plugins(), *problem, study(c.rule, dt, 6.0));
    INFO(c.rule.label << ": MSSRE " << s.mssre << ", closed form " << c.predicted);
    CHECK(s.mssre == Approx(c.predicted).epsilon(0.02));
  }
}
