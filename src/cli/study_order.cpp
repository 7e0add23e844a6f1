// `tvsolve study order`: the convergence order. Sweeps Δ down a geometric
// ladder, runs each stepper to steady state at every Δ (the MSSRE window is the
// same interval of time for all), and fits the slope of log MSSRE against log Δ.
#include "commands.hpp"
#include "tvsolve/builtin.hpp"
#include "study_report.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

struct OrderArgs {
  StudyArgs common;
  double dt_max = 0.04;
  double ratio = 0.5;
  int count = 6;
};

void run_order(const OrderArgs& a, int& exit_code) {
  if (a.count < 5)
    throw std::invalid_argument("--count " + std::to_string(a.count) + ": an order needs at least 5 values of dt");
  if (!(a.ratio > 0 && a.ratio < 1))
    throw std::invalid_argument("--ratio must be in (0, 1): the ladder goes down from --dt-max");
  const auto dts = geometric_ladder(a.dt_max, a.ratio, a.count);
  const auto problem = make_study_problem(a.common);

  StudyReport r;
  r.kind = "order";
  r.title = "Convergence order on " + problem->name() + " (" + std::to_string(problem->rows()) + "x" +
            std::to_string(problem->cols()) + ")";
  r.parameter = "Δ (s)";
  r.key_position = "bottom right";
  r.parameter_key = "dt";
  r.slope_meaning =
      "The slope is the measured order p of MSSRE = O(Δ^p); the residual is the RMS distance of the "
      "points from the fitted line, in decades. Slopes between neighbours that drift show where the "
      "power law stops: at large Δ a transient not yet over or a Δ not yet small against the time "
      "scale of x*(t) (near a singular P(t)), at small Δ round-off.";
  const Window w = study_case(a.common, a.common.steppers.front()).options.effective_window();
  std::ostringstream ladder, window;
  ladder << "Δ from " << a.dt_max << " down by " << a.ratio << ", " << a.count << " values";
  window << "t0 = " << a.common.t0 << ", tf = " << a.common.tf << ", MSSRE over t in [" << w.t_begin
         << ", " << w.t_end << "); x0 = the problem's default (zero)";
  r.settings = {ladder.str(), window.str(),
                "noise: " + noise_text(a.common.noise) + ", injection " + a.common.injection +
                    ", seed " + std::to_string(a.common.seed),
                "backend " + a.common.backend};
  std::ostringstream command;
  command << "tvsolve study order " << study_flags(a.common) << " --dt-max " << a.dt_max << " --ratio "
          << a.ratio << " --count " << a.count << " --out " << a.common.out;
  if (!a.common.name.empty()) command << " --name " << a.common.name;
  r.command = command.str();

  for (const auto& stepper : a.common.steppers) {
    StudySeries s;
    s.stepper = stepper;
    for (const StudyPoint& p : sweep_sampling_period(builtin_plugins(), *problem, study_case(a.common, stepper), dts)) {
      const bool done = p.summary.status == RunStatus::Completed;
      s.parameter.push_back(p.parameter);
      s.mssre.push_back(done ? p.summary.mssre : NAN);
      s.mean.push_back(s.mssre.back());
      s.status.push_back(p.summary.status);
    }
    s.fit = fit_log_log(s.parameter, s.mssre);
    r.series.push_back(s);
  }
  exit_code = write_study_report(a.common, r);
}

}  // namespace

void add_study_order_command(CLI::App& study, int& exit_code) {
  auto args = std::make_shared<OrderArgs>();
  CLI::App* cmd = study.add_subcommand("order", "fitted convergence order: MSSRE against a ladder of dt");
  add_study_options(*cmd, args->common);
  cmd->add_option("--dt-max", args->dt_max, "the largest dt of the ladder")->capture_default_str();
  cmd->add_option("--ratio", args->ratio, "ratio between neighbouring dt, in (0, 1)")->capture_default_str();
  cmd->add_option("--count", args->count, "number of dt values, at least 5")->capture_default_str();
  cmd->callback([args, &exit_code] { run_order(*args, exit_code); });
}

}  // namespace tvsolve::cli
