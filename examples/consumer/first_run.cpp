// MNI on the 10x11 system of seed 000 under constant noise: one row of Table I.
#include <tvsolve/builtin.hpp>
#include <tvsolve/run_spec.hpp>

#include <iostream>

int main() {
  tvsolve::RunSpec spec;  // what `tvsolve run` and a TOML file describe
  spec.problem = "paper-linear";
  spec.problem_settings.set("m", 10).set("n", 11);
  spec.stepper = "mni";
  spec.gains.set("theta", 0.25);
  spec.noise = {"constant:200"};
  spec.options.dt = 0.01;
  spec.options.tf = 10.0;
  spec.options.window_set = true;
  spec.options.window = {1.0, 4.0};
  const tvsolve::Result result = tvsolve::run(tvsolve::builtin_plugins(), spec);
  std::cout << result.summary.brief_report() << "\n";
  return result.summary.status == tvsolve::RunStatus::Completed ? 0 : 1;
}
