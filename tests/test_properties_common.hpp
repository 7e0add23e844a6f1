// Shared by the property tests (test_properties_*.cpp): the well-conditioned
// problems they run on, and small helpers over the public API.
#pragma once

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/study.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace tvsolve_properties {

// random-smooth number `seed`, with a size that cycles through 1 <= m <= 4, m <= n <= m + 3.
inline std::unique_ptr<tvsolve::Problem> random_system(int seed) {
  const int m = 1 + seed % 4, n = m + (seed / 4) % 4;
  return tvsolve::builtin_plugins().problem(
      "random-smooth", tvsolve::Config().set("m", m).set("n", n).set("seed", seed));
}

// rotation2x2, then random systems 1 … count.
inline std::vector<std::unique_ptr<tvsolve::Problem>> property_problems(int count) {
  std::vector<std::unique_ptr<tvsolve::Problem>> out;
  out.push_back(tvsolve::builtin_plugins().problem("rotation2x2"));
  for (int seed = 1; seed <= count; ++seed) out.push_back(random_system(seed));
  return out;
}

// A stepper with its gains, and the gain that divides its noise offsets:
// η for ZNN/ZDT, 1 for NRI, a2 (ϑ) for the integral rules.
struct Rule {
  std::string label;
  std::string stepper;
  tvsolve::Config gains;
  double divisor;
};

inline Rule nri() { return {"nri", "nri", {}, 1.0}; }
inline Rule znn(double eta = 0.25) { return {"znn", "znn", tvsolve::Config().set("eta", eta), eta}; }
inline Rule zdt(double eta = 0.25) { return {"zdt", "zdt", tvsolve::Config().set("eta", eta), eta}; }
inline Rule mni(double theta = 0.25) {
  return {"mni theta " + std::to_string(theta), "mni", tvsolve::Config().set("theta", theta), theta};
}
inline Rule nsn(double a1, double a2) {
  return {"nsn a1 " + std::to_string(a1) + " a2 " + std::to_string(a2), "nsn",
          tvsolve::Config().set("a1", a1).set("a2", a2), a2};
}

inline tvsolve::StudyCase study(const Rule& rule, double dt, double tf) {
  tvsolve::StudyCase c;
  c.stepper = rule.stepper;
  c.gains = rule.gains;
  c.options.dt = dt;
  c.options.tf = tf;
  // The properties hold for any noise, far past the problem's own scale (c = 2e7, v = -5000):
  // the growth rule, which would call those runs diverged, is off, as in the studies.
  c.options.divergence_growth = 0;
  return c;
}

// e = f(x, t) at the last sample of a run, as a vector.
inline Eigen::VectorXd final_residual(const tvsolve::Problem& problem, const tvsolve::StudyCase& c) {
  auto stepper = tvsolve::builtin_plugins().stepper(c.stepper, c.gains);
  const auto noise = tvsolve::builtin_plugins().disturbance_sum(c.noise, c.seed);
  tvsolve::SimulateOptions options = c.options;
  options.keep_trace = false;
  const tvsolve::Result r =
      tvsolve::simulate(problem, *stepper, *noise, problem.default_initial_state(), options);
  tvsolve::Evaluation eval;
  tvsolve::prepare_evaluation(problem, eval);
  const double t_last = options.t0 + static_cast<double>(options.sample_count() - 1) * options.dt;
  problem.evaluate(r.x_final, t_last, {}, eval);
  return eval.f;
}

}  // namespace tvsolve_properties
