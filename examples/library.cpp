// The README's library example: MNI on seed 000's 10×11 system under the
// constant noise ω = 200, once with the pieces built by hand and once through
// the built-in plugin set by name. Both runs print their summary; they agree.
#include "tvsolve/backends/dense.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/steppers/rules.hpp"

#include <iostream>

int main() {
  // By hand: a problem, a rule with its backend, a disturbance, the driver.
  tvsolve::PaperLinearSystem problem(10, 11);
  tvsolve::MniOptions gains;
  gains.theta = 0.25;
  tvsolve::Mni stepper(tvsolve::make_cod_pseudo_inverse(), gains);
  const auto noise = tvsolve::builtin_plugins().disturbance("constant:200", /*seed=*/1);
  tvsolve::SimulateOptions options;  // t in [0, 10), dt = 0.01, noise injected as dt*omega
  options.window_set = true;
  options.window = {1.0, 4.0};  // MSSRE before P(t) nears singularity
  const tvsolve::Result by_hand =
      tvsolve::simulate(problem, stepper, *noise, Eigen::VectorXd::Zero(11), options);
  std::cout << by_hand.summary.brief_report() << "\n";

  // By name, as `tvsolve run` does: a RunSpec run with a plugin set (a copy of
  // builtin_plugins() with your own plugins added would do the same).
  tvsolve::RunSpec spec;
  spec.problem = "paper-linear";
  spec.stepper = "mni";
  spec.gains.set("theta", 0.25);
  spec.noise = {"constant:200"};
  spec.options = options;
  const tvsolve::Result by_name = tvsolve::run(tvsolve::builtin_plugins(), spec);
  std::cout << by_name.summary.brief_report() << "\n";

  const bool same = by_hand.summary.mssre == by_name.summary.mssre;
  std::cout << (same ? "the two runs agree\n" : "the two runs differ\n");
  return by_hand.summary.status == tvsolve::RunStatus::Completed && same ? 0 : 1;
}
