// Measured properties of the steppers: sweeps of one parameter (the sampling
// period Δ, or the magnitude of a disturbance), each run to steady state, and
// the least-squares slope of log MSSRE against the log of that parameter —
// the convergence order for a Δ sweep, the noise sensitivity for a magnitude
// sweep (0: independent of the magnitude, 1: in proportion to it).
#pragma once

#include "tvsolve/experiments/progress.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/report/report.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/simulate.hpp"

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace tvsolve {

// `count` values first, first·ratio, first·ratio², …; throws std::invalid_argument
// unless first > 0, ratio > 0, ratio ≠ 1 and count >= 2.
std::vector<double> geometric_ladder(double first, double ratio, int count);

// log10 y ≈ intercept + slope · log10 x over the points with finite x, y > 0.
struct LogLogFit {
  double slope = std::numeric_limits<double>::quiet_NaN();
  double intercept = std::numeric_limits<double>::quiet_NaN();
  double residual = std::numeric_limits<double>::quiet_NaN();  // RMS of the log10 residuals
  int points = 0;                                              // fewer than 2: no fit, NaN
};
LogLogFit fit_log_log(const std::vector<double>& x, const std::vector<double>& y);

// One run of a registered stepper from the problem's default initial state.
struct StudyCase {
  std::string stepper = "mni";
  Config gains;  // the stepper's settings
  std::string backend = "cod";
  Config backend_settings;
  std::vector<std::string> noise;  // disturbance specs, summed (none: zero)
  std::uint64_t seed = 1;          // of the random noise
  SimulateOptions options;         // Δ, horizon, MSSRE window, injection
};
Summary run_steady_state(const Plugins& plugins, const Problem& problem, const StudyCase& study);

struct StudyPoint {
  double parameter = 0.0;  // Δ, or the noise magnitude
  Summary summary;
};

// One run per Δ; the MSSRE window stays the same interval of time for every Δ.
std::vector<StudyPoint> sweep_sampling_period(const Plugins& plugins, const Problem& problem,
                                              const StudyCase& study,
                                              const std::vector<double>& dts);
// One run per magnitude, the noise `noise_template` with every "{}" replaced by
// it (e.g. "constant:{}", "linear:{},0", "uniform:0,{}"), added to study.noise.
// Throws std::invalid_argument when the template has no "{}".
std::vector<StudyPoint> sweep_noise_magnitude(const Plugins& plugins, const Problem& problem,
                                              const StudyCase& study,
                                              const std::string& noise_template,
                                              const std::vector<double>& magnitudes);
// The template with every "{}" replaced by `magnitude`.
std::string instantiate_noise(const std::string& noise_template, double magnitude);

// The fit over the points whose run completed.
LogLogFit fit_points(const std::vector<StudyPoint>& points);

}  // namespace tvsolve

// The two studies as experiments, split as the reproductions are:
//   compute_order_study / compute_noise_study  options → every run's MSSRE, in memory
//   assess_study                               results → the fitted slope of each stepper
//   render_study                               results and slopes → the report
namespace tvsolve::experiments {

// The description a study's runs start from: problem rotation2x2, the gains each stepper
// takes below, the defaults of a run otherwise.
RunSpec default_study_run();

// What both studies share: the run description and the steppers compared.
struct StudyOptions {
  // Every run's description: the problem and its settings, the backend and its settings, the
  // gains (each stepper takes those its schema declares), span, MSSRE window (unset: the second
  // half of [t0, tf)), injection, noise (fixed specs, summed), seed (the first, with several
  // seeds). Its stepper and Δ are not read — the study's are `steppers` and its ladder — and
  // every run starts from the problem's default initial state.
  RunSpec run = default_study_run();
  std::vector<std::string> steppers{"nri", "znn", "zdt", "mni", "nsn"};
  std::string name;     // the report's file stem; empty: study-KIND-PROBLEM
  std::string command;  // the command line that regenerates the report, quoted in it
};

// Where each key of a flat settings map belongs in a study (the command line's --set and
// --KEY): `problem.k`, `backend.k` and `stepper.k` (a gain of each stepper that declares it) in
// the long form; a short key to the problem, else the backend, else the steppers' gains, as
// their schemas declare it. Throws std::invalid_argument naming the key and the nearest one.
void assign_study_settings(const Plugins& plugins, StudyOptions& options, const Config& flat);

// MSSRE against the ladder Δ = dt_max·ratio^i, i < count: the convergence order.
struct OrderStudyOptions : StudyOptions {
  double dt_max = 0.04;
  double ratio = 0.5;  // in (0, 1)
  int count = 6;       // at least 5
};

// MSSRE against the ladder of magnitudes magnitude_min·ratio^i, i < count, of
// `noise_template` ("constant:{}"), at a fixed Δ: the noise sensitivity.
struct NoiseStudyOptions : StudyOptions {
  double dt = 0.01;
  std::string noise_template = "constant:{}";
  double magnitude_min = 2.0;
  double ratio = 10.0;  // > 1
  int count = 5;        // at least 2
  int seeds = 1;        // random noise: seeds per magnitude, the worst MSSRE is fitted
};

// The settings of each study beside its run description — its ladder — declared once and
// bound to the options' fields: a front end makes its options from the schema (help, default)
// and reads them with read(); compute_order_study and compute_noise_study check their values.
const OptionsSchema<OrderStudyOptions>& order_study_settings();
const OptionsSchema<NoiseStudyOptions>& noise_study_settings();

// The fields of the run description a study does not read from StudyOptions::run: the stepper
// and Δ (its steppers and its ladder), x0 and the divergence threshold.
const std::set<std::string>& study_unread_fields();

// `tvsolve study order|noise …` with the flags that compute `options` again, the report going to
// the folder `out`: what a report quotes (StudyOptions::command). The run's fields as
// command_line_of writes them (less study_unread_fields), the gains some stepper of the study
// takes, the steppers, the ladder, the name.
std::string study_command_line(const Plugins& plugins, const OrderStudyOptions& options,
                               const std::string& out);
std::string study_command_line(const Plugins& plugins, const NoiseStudyOptions& options,
                               const std::string& out);

// One stepper's measurements along the swept parameter.
struct StudySeries {
  std::string stepper;
  std::string label;  // "mni (theta = 0.25)": the stepper with the gains it took
  std::vector<double> parameter;
  std::vector<double> mssre;  // the worst over the seeds; NaN where a run did not complete
  std::vector<double> mean;   // the mean over the seeds (equal to mssre for one seed)
  std::vector<RunStatus> status;
};

struct StudyResults {
  std::string kind;         // "order" or "noise"
  OrderStudyOptions order;  // kind "order"
  NoiseStudyOptions noise;  // kind "noise"
  std::string problem;      // the problem's name, rows and columns
  int rows = 0, cols = 0;
  Window window;  // the MSSRE window of the runs
  std::vector<StudySeries> series;

  const StudyOptions& common() const;
  std::string stem() const;  // the report's file stem
  // The first status of a run that did not complete (Completed when all did).
  RunStatus first_failure() const;
};

// The fitted power law of one series, over the runs that completed.
struct SlopeFinding {
  std::string stepper, label;
  LogLogFit fit;
  double local_min = 0.0, local_max = 0.0;  // slopes between neighbouring points (NaN: none)
};

// Throw std::invalid_argument, naming the option, on a ladder they cannot
// make, an unknown plugin or bad gains — before any run. `progress` is told
// after each sweep of the ladder, with the runs done so far.
StudyResults compute_order_study(const Plugins& plugins, const OrderStudyOptions& options,
                                 const Progress& progress = {});
StudyResults compute_noise_study(const Plugins& plugins, const NoiseStudyOptions& options,
                                 const Progress& progress = {});
std::vector<SlopeFinding> assess_study(const StudyResults& results);
// The report; `with_figure` links the log-log plot from the Markdown (the
// figure itself is always in the report; the writer may skip drawing it).
report::Report render_study(const StudyResults& results, const std::vector<SlopeFinding>& slopes,
                            bool with_figure);

}  // namespace tvsolve::experiments
