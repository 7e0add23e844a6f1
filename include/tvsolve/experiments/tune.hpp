// Automatic gain tuning (seed 001: the gains "must be tuned, often
// iteratively"): the gains of a stepper — ϑ for MNI, a1 and a2 for NSN, η for
// ZNN and ZDT, or any real setting of a user's rule — that minimize an
// objective of its runs, found by a derivative-free method of NLopt, always
// inside the rule's stability region (docs/tuning.md).
//
// The search region is a box, from the stepper schema's ranges (open ends
// pulled in by 1e-6 of the width; an unbounded end bounded by the schema's
// linear rules where they can, NSN's a2 < 4 − 2·a1) or narrower ranges given,
// and the schema's linear rules (NSN: 2·a1 + a2 < 4) handed to NLopt as
// inequality constraints. No run is ever made outside the region: a method
// that probes an infeasible point (COBYLA, DIRECT) is given the objective at
// that point's projection onto the region. A point that breaks a rule of the
// schema that is not linear is refused by the stepper's schema check (a
// failed point, scored as such: TuneEvaluation::refused), never run.
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/experiments/progress.hpp"
#include "tvsolve/run_spec.hpp"

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace tvsolve {

enum class TuneObjective {
  Mssre,         // the run's MSSRE over its window
  SettlingTime,  // the time from t0 after which ‖e_k‖ stays within the tolerance
};
enum class TuneAlgorithm {
  Auto,    // COBYLA for MSSRE or a constrained region, BOBYQA otherwise
  Bobyqa,  // local, bounds only (NLopt LN_BOBYQA)
  Cobyla,  // local, bounds and constraints (LN_COBYLA)
  Direct,  // global, bounds and constraints (GN_ORIG_DIRECT_L)
  Crs2,    // global, bounds only (GN_CRS2_LM)
};
const char* to_string(TuneObjective objective);
const char* to_string(TuneAlgorithm algorithm);
// "mssre", "settling"; "auto", "bobyqa", "cobyla", "direct", "crs2". Throw std::invalid_argument.
TuneObjective parse_tune_objective(const std::string& text);
TuneAlgorithm parse_tune_algorithm(const std::string& text);

// A linear inequality on the gains: Σ coefficients[gain] · gain < bound.
struct GainConstraint {
  std::map<std::string, double> coefficients;
  double bound = 0.0;
  std::string text;  // "2*a1 + a2 < 4", for messages
};

struct GainRange {
  double lo = 0.0, hi = 0.0;
};

struct TuneOptions {
  // The run to tune: problem, stepper, backend, Δ, span, MSSRE window, noise,
  // seed, x0; its gains are the starting point (unset ones: the schema's defaults).
  RunSpec base;
  std::vector<std::string> gains;           // the gains to tune; empty: the rule's own
  std::map<std::string, GainRange> ranges;  // narrower than the stability region
  std::vector<GainConstraint> constraints;  // beside the schema's own (stability_constraints)
  TuneObjective objective = TuneObjective::Mssre;
  double settling_tolerance = 1e-3;  // SettlingTime: ‖e_k‖ ≤ this from then on
  double effort_weight = 0.0;        // adds weight · Σ_k ‖x_{k+1} − x_k‖ to the objective
  // Robust tuning: the worst case over the scenarios, each the base noise plus
  // one of these specs, run with each of the seeds (empty: base.noise alone,
  // base.seed alone).
  std::vector<std::string> robust_noise;
  std::vector<std::uint64_t> robust_seeds;
  TuneAlgorithm algorithm = TuneAlgorithm::Auto;
  int max_evaluations = 200;  // calls of the objective by the optimizer
  double xtol_rel = 1e-6;     // stop when a step changes every gain by less than this, relatively
  // After each call of the objective: the calls made and their bound
  // (max_evaluations + 1, the start included; the search may stop sooner).
  experiments::Progress progress;
};

// One point the tuner evaluated: all its scenarios were run.
struct TuneEvaluation {
  std::vector<double> gains;  // in TuneResult::names order
  double objective = std::numeric_limits<double>::quiet_NaN();
  bool failed = false;        // a run did not complete (or the stepper refused the gains)
  RunStatus status = RunStatus::Completed;  // of the first run that did not complete
  bool refused = false;       // the stepper refused the gains (a rule stricter than its schema)
  std::string failure;        // what stopped it, one line
};

struct TuneResult {
  std::string problem, stepper;
  std::vector<std::string> names;    // the tuned gains
  std::vector<double> start, gains;  // the starting point and the best point evaluated
  double objective_start = std::numeric_limits<double>::quiet_NaN();
  double objective = std::numeric_limits<double>::quiet_NaN();
  int evaluations = 0;  // distinct points evaluated, the start included (each: all scenarios)
  long runs = 0;        // simulations made
  int optimizer_calls = 0;  // calls of the objective by NLopt (repeated points are not rerun)
  std::vector<TuneEvaluation> history;  // every distinct point, in the order evaluated
  std::string objective_text;           // "MSSRE over t in [1, 4)", "… worst case over 6 scenarios"
  std::string algorithm;                // the NLopt algorithm that ran
  std::string stop_reason;              // why it stopped
  bool start_moved = false;             // the given start lay outside the region: moved inside
  bool every_point_failed = false;      // no evaluated point completed all its runs
  const TuneEvaluation& best() const;   // the history entry of `gains`
};

// A failed run scores this · (2 − the fraction of its samples computed):
// worse than any completed run (their residuals stay below the divergence
// threshold), better the longer it lasted.
inline constexpr double kFailedRunScore = 1e10;

// The gains a stepper's schema marks as tuned by default (Schema::gain: mni's
// theta, nsn's a1 and a2, eta of znn and zdt), and its linear rules as
// constraints (nsn: 2*a1 + a2 < 4). Nothing here knows a stepper by name.
std::vector<std::string> default_tuned_gains(const Schema& schema);
std::vector<GainConstraint> stability_constraints(const Schema& schema);

// "theta for mni, a1 and a2 for nsn, …": the gains each stepper of `plugins` tunes by default,
// the steppers that tune the same gains together, in the registry's order (a help text).
std::string default_tuned_gains_text(const Plugins& plugins);

// The settings of a tuning beside its run and its gains — objective, settle-tolerance,
// effort-weight, algorithm, max-evaluations, xtol — declared once and bound to TuneOptions'
// fields: a front end makes its options from the schema (help, default) and reads them with
// read(). tune() checks their values.
const OptionsSchema<TuneOptions>& tune_settings();

// "KEY=LO,HI" → ranges[KEY]; "S1,S2,..." → seeds. Throw std::invalid_argument naming `what` (the
// option as the caller names it) on a malformed text, a key given twice or a negative seed.
void parse_gain_range(const std::string& text, std::map<std::string, GainRange>& ranges,
                      const std::string& what = "range");
std::vector<std::uint64_t> parse_seed_list(const std::string& text,
                                           const std::string& what = "robust-seeds");

// False when tvsolve was built without NLopt; tune() then throws std::runtime_error.
bool tune_available();

// Throws std::invalid_argument, one line, before any run, on bad input: a
// gain the stepper does not declare or that is not real, a range outside the
// stability region (the schema's range), a region no point of which meets the
// constraints, an algorithm that cannot take the constraints, an invalid base
// run. Runs that fail are results (TuneEvaluation::failed), not errors; when
// SimulateOptions::interrupt is raised the search stops with the best point so far.
TuneResult tune(const Plugins& plugins, const TuneOptions& options);

// The result as JSON: keys gains (an object, gain → value), objective_start,
// objective, evaluations, and start, improvement, runs, objective_text,
// algorithm, stop_reason, every_point_failed, problem, stepper, history.
std::string tune_json(const TuneResult& result);

}  // namespace tvsolve
