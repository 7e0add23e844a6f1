#include "run_flags.hpp"

namespace tvsolve::cli {

void add_run_flags(CLI::App& cmd, RunFlags& flags) {
  RunSpec& spec = flags.spec;
  cmd.add_option("--problem", spec.problem, "problem name (see `tvsolve list`)")->capture_default_str();
  cmd.add_option("--stepper", spec.stepper, "stepper name (see `tvsolve list`)")->capture_default_str();
  cmd.add_option("--backend", spec.backend, "pseudo-inverse backend (see `tvsolve list`)")
      ->capture_default_str();
  cmd.add_option("--dt", spec.options.dt, "sampling period Delta (s)")->capture_default_str();
  cmd.add_option("--t0", spec.options.t0, "first sample time")->capture_default_str();
  cmd.add_option("--tf", spec.options.tf, "samples k = 0, 1, ... while t_k < tf")->capture_default_str();
  cmd.add_option("--x0", flags.x0, "initial state, comma-separated (default: the problem's)");
  cmd.add_option("--noise", spec.noise,
                 "disturbance spec, repeatable and summed, e.g. constant:200 (see `tvsolve list`)");
  cmd.add_option("--injection", flags.injection,
                 "how noise enters the update: scaled (Delta*omega, default) | raw (omega)")
      ->capture_default_str();
  cmd.add_option("--seed", spec.seed, "seed of the random noise")->capture_default_str();
  cmd.add_option("--window", flags.window, "MSSRE window T0,T1 (default: second half of the run)");
}

void read_run_flags(RunFlags& flags) {
  RunSpec& spec = flags.spec;
  spec.options.injection = parse_noise_injection(flags.injection);
  if (!flags.window.empty()) spec.options.window = parse_window(flags.window);
  spec.options.window_set = !flags.window.empty();
  if (!flags.x0.empty()) spec.x0 = parse_doubles(flags.x0, "--x0");
}

}  // namespace tvsolve::cli
