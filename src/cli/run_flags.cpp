#include "run_flags.hpp"

namespace tvsolve::cli {

void RunFlags::add_to(CLI::App& cmd) {
  cmd.add_option("--problem", spec.problem, "problem name (see `tvsolve list`)")
      ->capture_default_str();
  cmd.add_option("--stepper", spec.stepper, "stepper name (see `tvsolve list`)")
      ->capture_default_str();
  cmd.add_option("--backend", spec.backend, "pseudo-inverse backend (see `tvsolve list`)")
      ->capture_default_str();
  // The numbers are judged by the library's strict parsers before CLI11 converts them.
  cmd.add_option("--dt", spec.options.dt, "sampling period Delta (s)")
      ->capture_default_str()
      ->check(finite_number());
  cmd.add_option("--t0", spec.options.t0, "first sample time")
      ->capture_default_str()
      ->check(finite_number());
  cmd.add_option("--tf", spec.options.tf, "samples k = 0, 1, ... while t_k < tf")
      ->capture_default_str()
      ->check(finite_number());
  cmd.add_option("--x0", x0, "initial state, comma-separated (default: the problem's)");
  cmd.add_option("--noise", spec.noise,
                 "disturbance spec, repeatable and summed, e.g. constant:200 (see `tvsolve list`)");
  cmd.add_option("--injection", injection,
                 "how noise enters the update: scaled (Delta*omega, default) | raw (omega)")
      ->capture_default_str();
  cmd.add_option("--seed", spec.seed, "seed of the random noise")
      ->capture_default_str()
      ->check(unsigned_integer());
  cmd.add_option("--window", window, "MSSRE window T0,T1 (default: second half of the run)");
}

RunSpec RunFlags::resolve(const Plugins& plugins, const CLI::App& cmd, RunSpec base) const {
  auto given = [&cmd](const char* flag) { return cmd.count(flag) > 0; };
  RunSpec& out = base;
  if (given("--problem")) out.problem = spec.problem;
  if (given("--stepper")) out.stepper = spec.stepper;
  if (given("--backend")) out.backend = spec.backend;
  if (given("--dt")) out.options.dt = spec.options.dt;
  if (given("--t0")) out.options.t0 = spec.options.t0;
  if (given("--tf")) out.options.tf = spec.options.tf;
  if (given("--noise")) out.noise = spec.noise;
  if (given("--seed")) out.seed = spec.seed;
  if (given("--injection")) out.options.injection = parse_noise_injection(injection);
  if (given("--x0")) out.x0 = parse_doubles(x0, "--x0");
  if (given("--window")) {
    out.options.window = parse_window(window);
    out.options.window_set = true;
  }
  assign_settings(plugins, out, settings.collect());
  return out;
}

}  // namespace tvsolve::cli
