// `tvsolve study noise`: the noise sensitivity. At a fixed Δ, sweeps the
// magnitude of a disturbance up a geometric ladder (a template such as
// constant:{} takes each value), runs each stepper to steady state, and fits
// the slope of log MSSRE against log magnitude: 0 when the stepper rejects
// the disturbance, 1 when its residual grows in proportion to it. Random
// disturbances can be drawn for several seeds; the worst MSSRE is fitted.
#include "commands.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/report/files.hpp"
#include "study_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

struct NoiseArgs {
  StudyArgs common;
  double dt = 0.01;
  std::string noise_template = "constant:{}";
  double magnitude_min = 2.0;
  double ratio = 10.0;
  int count = 5;
  int seeds = 1;
};

void run_noise(const NoiseArgs& a, int& exit_code) {
  if (a.count < 2) throw std::invalid_argument("--count must be at least 2");
  if (!(a.ratio > 1)) throw std::invalid_argument("--ratio must be > 1: the ladder goes up from --magnitude-min");
  if (a.seeds < 1) throw std::invalid_argument("--seeds must be at least 1");
  instantiate_noise(a.noise_template, 1.0);  // refuses a template without {} before any run
  const auto magnitudes = geometric_ladder(a.magnitude_min, a.ratio, a.count);
  const auto problem = make_study_problem(a.common);

  StudyReport r;
  r.kind = "noise";
  r.seeds = a.seeds;
  r.title = "Noise sensitivity on " + problem->name() + " (" + std::to_string(problem->rows()) + "x" +
            std::to_string(problem->cols()) + "), " + a.noise_template + ", dt = " + sci(a.dt, 2);
  r.parameter = "magnitude in " + a.noise_template;
  r.key_position = "top left";
  r.parameter_key = "magnitude";
  r.slope_meaning =
      "A slope near 0: the steady-state residual does not depend on the magnitude (the disturbance "
      "is rejected). A slope near 1: it grows in proportion to the magnitude. The residual is the "
      "RMS distance of the points from the fitted line, in decades.";
  StudyCase first = study_case(a.common, a.common.steppers.front());
  first.options.dt = a.dt;
  const Window w = first.options.effective_window();
  std::ostringstream ladder, window;
  ladder << "magnitude from " << a.magnitude_min << " up by " << a.ratio << ", " << a.count
         << " values, in " << a.noise_template << " (added to " << noise_text(a.common.noise) << ")";
  window << "Δ = " << a.dt << ", t0 = " << a.common.t0 << ", tf = " << a.common.tf
         << ", MSSRE over t in [" << w.t_begin << ", " << w.t_end << "); x0 = the problem's default (zero)";
  r.settings = {ladder.str(), window.str(),
                "injection " + a.common.injection + ", " +
                    (a.seeds == 1 ? "seed " + std::to_string(a.common.seed)
                                  : "seeds " + std::to_string(a.common.seed) + " … " +
                                        std::to_string(a.common.seed + a.seeds - 1)),
                "backend " + a.common.backend};
  std::ostringstream command;
  command << "tvsolve study noise " << study_flags(a.common) << " --dt " << a.dt << " --noise-template "
          << a.noise_template << " --magnitude-min " << a.magnitude_min << " --ratio " << a.ratio
          << " --count " << a.count << " --seeds " << a.seeds << " --out " << a.common.out;
  if (!a.common.name.empty()) command << " --name " << a.common.name;
  r.command = command.str();

  for (const auto& stepper : a.common.steppers) {
    StudyCase c = study_case(a.common, stepper);
    c.options.dt = a.dt;
    StudySeries s;
    s.stepper = stepper;
    s.parameter = magnitudes;
    s.mssre.assign(magnitudes.size(), 0.0);
    s.mean.assign(magnitudes.size(), 0.0);
    s.status.assign(magnitudes.size(), RunStatus::Completed);
    for (int k = 0; k < a.seeds; ++k) {
      c.seed = a.common.seed + static_cast<std::uint64_t>(k);
      const auto points = sweep_noise_magnitude(builtin_plugins(), *problem, c, a.noise_template, magnitudes);
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Summary& run = points[i].summary;
        if (run.status != RunStatus::Completed) s.status[i] = run.status;
        s.mssre[i] = std::max(s.mssre[i], run.mssre);
        s.mean[i] += run.mssre / a.seeds;
      }
    }
    for (std::size_t i = 0; i < magnitudes.size(); ++i)
      if (s.status[i] != RunStatus::Completed) s.mssre[i] = s.mean[i] = NAN;
    s.fit = fit_log_log(s.parameter, s.mssre);
    r.series.push_back(s);
  }
  exit_code = write_study_report(a.common, r);
}

}  // namespace

void add_study_noise_command(CLI::App& study, int& exit_code) {
  auto args = std::make_shared<NoiseArgs>();
  CLI::App* cmd = study.add_subcommand("noise", "noise sensitivity: MSSRE against a ladder of noise magnitudes");
  add_study_options(*cmd, args->common);
  cmd->add_option("--dt", args->dt, "sampling period Delta")->capture_default_str();
  cmd->add_option("--noise-template", args->noise_template,
                  "disturbance spec with {} for the magnitude: constant:{} | linear:{},0 | uniform:0,{} …")
      ->capture_default_str();
  cmd->add_option("--magnitude-min", args->magnitude_min, "the smallest magnitude")->capture_default_str();
  cmd->add_option("--ratio", args->ratio, "ratio between neighbouring magnitudes, > 1")->capture_default_str();
  cmd->add_option("--count", args->count, "number of magnitudes")->capture_default_str();
  cmd->add_option("--seeds", args->seeds, "random noise: seeds per magnitude (the worst is fitted)")
      ->capture_default_str();
  cmd->callback([args, &exit_code] { run_noise(*args, exit_code); });
}

}  // namespace tvsolve::cli
