// What `tvsolve study order` and `tvsolve study noise` share: the options that
// choose the problem and the steppers, and the report — a table, one fitted
// slope per stepper, a log-log plot — written as CSV, Markdown and PNG.
#pragma once

#include "tvsolve/report/files.hpp"

#include "tvsolve/experiments/study.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tvsolve::cli {

using namespace ::tvsolve::report;

struct StudyArgs {
  std::string problem = "rotation2x2";
  std::vector<std::string> settings;  // problem or backend KEY=VALUE
  std::vector<std::string> steppers{"nri", "znn", "zdt", "mni", "nsn"};
  double theta = 0.25, eta = 0.25, a1 = 1.0, a2 = 0.25;
  std::string backend = "cod";
  double t0 = 0.0, tf = 10.0;
  std::string window, injection = "scaled";
  std::vector<std::string> noise;  // fixed disturbance specs, summed
  std::uint64_t seed = 1;
  std::string out = "out/study", name;
  bool plots = true;
};

// The options above, on `cmd`.
void add_study_options(CLI::App& cmd, StudyArgs& args);

std::unique_ptr<Problem> make_study_problem(const StudyArgs& args);
// The case of one stepper: its gains, the backend, horizon, window, injection, fixed noise.
StudyCase study_case(const StudyArgs& args, const std::string& stepper);
// "mni (theta = 0.25)".
std::string stepper_label(const StudyArgs& args, const std::string& stepper);
// "constant:200 + uniform:0,1", or "zero" for none.
std::string noise_text(const std::vector<std::string>& specs);
// The flags that reproduce these options, for the report.
std::string study_flags(const StudyArgs& args);

// One stepper's measurements along the swept parameter.
struct StudySeries {
  std::string stepper;
  std::vector<double> parameter;
  std::vector<double> mssre;  // the worst over the seeds; NaN where a run did not complete
  std::vector<double> mean;   // the mean over the seeds (equal to mssre for one seed)
  std::vector<RunStatus> status;
  LogLogFit fit;
};

struct StudyReport {
  std::string kind;            // "order" or "noise": the file stem is study-KIND-PROBLEM
  std::string title;
  std::string parameter;       // column heading, e.g. "Δ (s)"
  std::string parameter_key;   // CSV heading, e.g. "dt"
  std::string slope_meaning;   // one sentence: what the fitted slope says
  std::string key_position;    // where the legend stays clear of the curves (gnuplot words)
  std::string command;         // the command line that regenerates the report
  std::vector<std::string> settings;  // one line each
  int seeds = 1;
  std::vector<StudySeries> series;
};

// Writes OUT/STEM.csv, OUT/STEM.md and (with plots) OUT/STEM.png, prints the
// table and the fits, and returns the exit code: 0, or the status of the first
// run that did not complete.
int write_study_report(const StudyArgs& args, const StudyReport& report);

}  // namespace tvsolve::cli
