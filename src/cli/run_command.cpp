// `tvsolve run`: one run, its summary on stdout, optionally its trace as CSV.
#include "commands.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/config.hpp"
#include "tvsolve/csv_trace.hpp"

#include <iostream>
#include <memory>
#include <stdexcept>

namespace tvsolve::cli {

int exit_code_for(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return 0;
    case RunStatus::Diverged: return 3;
    case RunStatus::NonFinite: return 4;
    case RunStatus::Singular: return 5;
  }
  return 1;
}

namespace {

struct RunArgs {
  std::string problem = "paper-linear";
  int m = 10, n = 11;
  std::string stepper = "mni";
  std::string backend = "cod";
  double theta = 0.25, eta = 0.25, a1 = 1.0, a2 = 0.25;
  double dt = 0.01, t0 = 0.0, tf = 10.0;
  std::string x0, window, trace, injection = "scaled";
  std::vector<std::string> noise, settings;
  std::uint64_t seed = 1;
  bool trace_state = false;
};

// Which stepper reads which gain flag.
bool gain_applies(const std::string& gain, const std::string& stepper) {
  if (gain == "theta") return stepper == "mni";
  if (gain == "eta") return stepper == "znn" || stepper == "zdt";
  return stepper == "nsn";  // a1, a2
}

void run(const RunArgs& a, CLI::App& cmd, int& exit_code) {
  Config problem_config;
  problem_config.set("m", static_cast<double>(a.m)).set("n", static_cast<double>(a.n));
  Config stepper_config;
  stepper_config.set("backend", a.backend);
  for (const std::string& s : a.settings) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--set '" + s + "': expected KEY=VALUE");
    problem_config.set(s.substr(0, eq), s.substr(eq + 1));
    stepper_config.set(s.substr(0, eq), s.substr(eq + 1));
  }
  const std::pair<const char*, double> gains[] = {
      {"theta", a.theta}, {"eta", a.eta}, {"a1", a.a1}, {"a2", a.a2}};
  for (const auto& [gain, value] : gains) {
    if (cmd.count(std::string("--") + gain) == 0) continue;
    if (!gain_applies(gain, a.stepper))
      std::cerr << "tvsolve: warning: --" << gain << " does not apply to stepper '" << a.stepper
                << "', ignored\n";
    stepper_config.set(gain, value);
  }

  const auto problem = builtin_problems().create(a.problem, problem_config);
  const auto stepper = builtin_steppers().create(a.stepper, stepper_config);
  const auto disturbance = parse_disturbances(a.noise, a.seed);

  SimulateOptions options;
  options.t0 = a.t0;
  options.tf = a.tf;
  options.dt = a.dt;
  options.injection = parse_noise_injection(a.injection);
  if (!a.window.empty()) {
    const auto w = parse_doubles(a.window, "--window");
    if (w.size() != 2) throw std::invalid_argument("--window: expected T0,T1");
    options.window_set = true;
    options.window = Window{w[0], w[1]};
  }
  Eigen::VectorXd x0 = problem->default_initial_state();
  if (!a.x0.empty()) {
    const auto v = parse_doubles(a.x0, "--x0");
    if (static_cast<int>(v.size()) != problem->cols())
      throw std::invalid_argument("--x0 has " + std::to_string(v.size()) + " values, problem '" +
                                  problem->name() + "' has " + std::to_string(problem->cols()) +
                                  " unknowns");
    x0 = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);

  std::unique_ptr<CsvTraceWriter> writer;
  std::vector<Observer*> observers;
  if (!a.trace.empty()) {
    writer = std::make_unique<CsvTraceWriter>(a.trace, a.trace_state);
    observers.push_back(writer.get());
  }
  options.keep_trace = false;  // the summary needs no trace in memory
  const Result result = simulate(*problem, *stepper, *disturbance, x0, options, observers);
  std::cout << result.summary.brief_report() << "\n";
  if (writer) std::cout << "  trace written to " << a.trace << "\n";
  exit_code = exit_code_for(result.summary.status);
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "one run of one stepper on one problem");
  cmd->add_option("--problem", args->problem, "problem name (see `tvsolve list`)")->capture_default_str();
  cmd->add_option("--m", args->m, "rows of paper-linear")->capture_default_str();
  cmd->add_option("--n", args->n, "columns of paper-linear")->capture_default_str();
  cmd->add_option("--stepper", args->stepper, "nri | znn | zdt | mni | nsn")->capture_default_str();
  cmd->add_option("--theta", args->theta, "MNI gain, 0 < theta < 1")->capture_default_str();
  cmd->add_option("--eta", args->eta, "ZNN / ZDT gain")->capture_default_str();
  cmd->add_option("--a1", args->a1, "NSN proportional gain")->capture_default_str();
  cmd->add_option("--a2", args->a2, "NSN integral gain")->capture_default_str();
  cmd->add_option("--backend", args->backend, "pseudo-inverse backend (see `tvsolve list`)")
      ->capture_default_str();
  cmd->add_option("--dt", args->dt, "sampling period Delta (s)")->capture_default_str();
  cmd->add_option("--t0", args->t0, "first sample time")->capture_default_str();
  cmd->add_option("--tf", args->tf, "samples k = 0, 1, ... while t_k < tf")->capture_default_str();
  cmd->add_option("--x0", args->x0, "initial state, comma-separated (default: the problem's, zero)");
  cmd->add_option("--noise", args->noise,
                  "disturbance spec, repeatable and summed: zero | constant:C | linear:LAMBDA,V | "
                  "uniform:CENTER,HALFWIDTH | gaussian:MEAN,SIGMA | harmonic:AMP,FREQ");
  cmd->add_option("--injection", args->injection,
                  "how noise enters the update: scaled (Delta*omega, default) | raw (omega)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the random noise")->capture_default_str();
  cmd->add_option("--window", args->window, "MSSRE window T0,T1 (default: second half of the run)");
  cmd->add_option("--trace", args->trace, "write the trace as CSV (k,t,residual per sample)");
  cmd->add_flag("--trace-state", args->trace_state, "also write x_k in the trace");
  cmd->add_option("--set", args->settings, "KEY=VALUE for a problem or backend setting, repeatable");
  cmd->callback([args, cmd, &exit_code] { run(*args, *cmd, exit_code); });
}

}  // namespace tvsolve::cli
