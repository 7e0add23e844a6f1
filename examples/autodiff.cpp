// Write your equation, pick a stepper, run.
//
// The equation: the point x = (x₀, x₁) where a breathing circle, radius
// r(t) = 1 + 0.3 sin t, meets the moving line x₁ = 0.5 cos t — one templated
// functor, whose Jacobian and time derivative come from automatic
// differentiation. Then every stepper tracks it under a constant disturbance.
#include "tvsolve/autodiff.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/simulate.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace {

struct CircleMeetsLine {
  template <class T>
  bool operator()(const T* x, const T& t, T* f) const {
    using std::cos;  // unqualified math: std:: for double, ceres:: for the Jets
    using std::sin;
    const T r = 1.0 + 0.3 * sin(t);
    f[0] = x[0] * x[0] + x[1] * x[1] - r * r;
    f[1] = x[1] - 0.5 * cos(t);
    return true;
  }
};

Eigen::VectorXd meeting_point(double t) {
  const double r = 1.0 + 0.3 * std::sin(t), y = 0.5 * std::cos(t);
  return Eigen::Vector2d(std::sqrt(r * r - y * y), y);
}

}  // namespace

int main() {
  // 1. The equation: 2 equations, 2 unknowns, fixed at compile time; start near the solution.
  auto problem = tvsolve::autodiff_problem<2, 2>("circle-meets-line", CircleMeetsLine{},
                                                 Eigen::Vector2d(0.8, 0.4));
  problem->set_exact_solution(meeting_point);

  // 2. The run: t in [0, 10) sampled every 0.01 s, a constant disturbance of 5 on each equation.
  const tvsolve::Plugins& plugins = tvsolve::builtin_plugins();
  const auto noise = plugins.disturbance("constant:5", /*seed=*/1);
  tvsolve::SimulateOptions options;
  options.tf = 10.0;
  options.dt = 0.01;

  // 3. Each stepper by name, with its gains (`tvsolve list` shows them all), backend cod.
  const std::pair<const char*, tvsolve::Config> rules[] = {
      {"nri", {}},
      {"znn", tvsolve::Config().set("eta", 0.5)},
      {"mni", tvsolve::Config().set("theta", 0.25)},
      {"nsn", tvsolve::Config().set("a1", 1.0).set("a2", 0.5)},
      {"ceres", {}},  // solves each sample to convergence
  };
  std::printf("%-6s %-12s %12s %14s %10s\n", "rule", "status", "MSSRE", "|x - x*| end",
              "ACTPU (s)");
  int failures = 0;
  for (const auto& [name, gains] : rules) {
    const auto stepper = plugins.stepper(name, gains);
    const tvsolve::Result result = tvsolve::simulate(*problem, *stepper, *noise,
                                                     problem->default_initial_state(), options);
    const tvsolve::Summary& s = result.summary;
    const double t_end = options.t0 + static_cast<double>(s.samples - 1) * options.dt;
    std::printf("%-6s %-12s %12.3e %14.3e %10.2e\n", name, tvsolve::to_string(s.status), s.mssre,
                (result.x_final - problem->exact_solution(t_end)).norm(), s.actpu);
    failures += s.status != tvsolve::RunStatus::Completed;
  }
  // The integral rules (mni, nsn) reject the constant disturbance; nri, znn and the
  // solve-to-convergence ceres follow the disturbed equation and keep an offset.
  return failures == 0 ? 0 : 1;
}
