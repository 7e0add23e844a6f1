// The tuner: the region and the objective (tune_region.*, tune_objective.*)
// handed to an NLopt method, every point it asks for evaluated once and kept.
#include "tvsolve/experiments/tune.hpp"
#include "tvsolve/c_locale.hpp"

#include "tune_objective.hpp"
#include "tune_region.hpp"

#include "tvsolve/config.hpp"
#include "tvsolve/report/json.hpp"
#include "tvsolve/work_budget.hpp"

#ifdef TVSOLVE_HAVE_NLOPT
#include <nlopt.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <sstream>
#include <stdexcept>

namespace tvsolve {

const char* to_string(TuneObjective objective) {
  return objective == TuneObjective::SettlingTime ? "settling" : "mssre";
}

const char* to_string(TuneAlgorithm algorithm) {
  switch (algorithm) {
    case TuneAlgorithm::Auto: return "auto";
    case TuneAlgorithm::Bobyqa: return "bobyqa";
    case TuneAlgorithm::Cobyla: return "cobyla";
    case TuneAlgorithm::Direct: return "direct";
    case TuneAlgorithm::Crs2: return "crs2";
  }
  return "?";
}

TuneObjective parse_tune_objective(const std::string& text) {
  if (text == "mssre") return TuneObjective::Mssre;
  if (text == "settling") return TuneObjective::SettlingTime;
  throw std::invalid_argument("tune: objective '" + text + "' is not one of mssre, settling");
}

TuneAlgorithm parse_tune_algorithm(const std::string& text) {
  for (auto a : {TuneAlgorithm::Auto, TuneAlgorithm::Bobyqa, TuneAlgorithm::Cobyla,
                 TuneAlgorithm::Direct, TuneAlgorithm::Crs2})
    if (text == to_string(a)) return a;
  throw std::invalid_argument("tune: algorithm '" + text +
                              "' is not one of auto, bobyqa, cobyla, direct, crs2");
}

std::vector<std::string> default_tuned_gains(const Schema& schema) {
  std::vector<std::string> names;
  for (const Setting& s : schema.settings())
    if (s.tuned) names.push_back(s.key);
  return names;
}

std::vector<GainConstraint> stability_constraints(const Schema& schema) {
  std::vector<GainConstraint> out;
  for (const Rule& rule : schema.rules()) {
    if (!rule.linear()) continue;  // a rule the tuner cannot project onto: its points are refused
    GainConstraint c;
    for (const auto& [key, coefficient] : rule.terms) c.coefficients[key] += coefficient;
    c.bound = rule.bound;
    c.text = rule.description;
    out.push_back(std::move(c));
  }
  return out;
}

bool tune_available() {
#ifdef TVSOLVE_HAVE_NLOPT
  return true;
#else
  return false;
#endif
}

const TuneEvaluation& TuneResult::best() const {
  for (const TuneEvaluation& e : history)
    if (e.gains == gains) return e;
  throw std::logic_error("tune: the best point is not in the history");
}

namespace {

// Every point the search asks for, evaluated once; the best so far.
class Search {
 public:
  Search(const tune_detail::Region& region, tune_detail::Scorer& scorer,
         const experiments::Progress& progress, long max_calls)
      : region_(region), scorer_(scorer), progress_(progress), max_calls_(max_calls) {}

  // The evaluation of x, or of its projection when x lies outside the region:
  // no run is made outside it. `terms`: the terms whose maximum is its objective.
  const TuneEvaluation& at(const std::vector<double>& x,
                           const std::vector<double>** terms = nullptr) {
    ++calls;
    const std::vector<double> point = region_.feasible(x) ? x : region_.project(x);
    auto known = index_.find(point);
    if (known == index_.end()) {
      std::vector<double> t;
      history.push_back(scorer_.evaluate(point, t));
      known = index_.emplace(point, Entry{history.size() - 1, std::move(t)}).first;
      const TuneEvaluation& e = history.back();
      if (best < 0 || e.objective < best_objective()) best = static_cast<long>(history.size()) - 1;
      interrupted = interrupted || e.status == RunStatus::Interrupted;
    }
    if (terms) *terms = &known->second.terms;
    if (progress_) progress_(calls, std::max<long>(calls, max_calls_));
    return history[known->second.index];
  }

  double best_objective() const { return history[static_cast<std::size_t>(best)].objective; }
  const std::vector<double>& best_point() const {
    return history[static_cast<std::size_t>(best)].gains;
  }

  std::vector<TuneEvaluation> history;
  long best = -1;
  int calls = 0;
  bool interrupted = false;

 private:
  struct Entry {
    std::size_t index;
    std::vector<double> terms;
  };
  const tune_detail::Region& region_;
  tune_detail::Scorer& scorer_;
  const experiments::Progress& progress_;
  long max_calls_;
  std::map<std::vector<double>, Entry> index_;
};

// Auto: COBYLA where it has constraints to take — the region's, or the
// epigraph of MSSRE's maximum over samples (optimize()) — BOBYQA otherwise.
TuneAlgorithm resolve(const TuneOptions& options, const tune_detail::Region& region) {
  const TuneAlgorithm asked = options.algorithm;
  const std::string& stepper = options.base.stepper;
  const bool constrained = !region.constraints.empty();
  if (asked == TuneAlgorithm::Auto)
    return constrained || options.objective == TuneObjective::Mssre ? TuneAlgorithm::Cobyla
                                                                     : TuneAlgorithm::Bobyqa;
  if (constrained && (asked == TuneAlgorithm::Bobyqa || asked == TuneAlgorithm::Crs2))
    throw std::invalid_argument(std::string("tune: ") + to_string(asked) +
                                " takes bounds only, and the region of stepper '" + stepper +
                                "' has the constraint " + region.constraints.front().text +
                                ": use cobyla (the default) or direct");
  return asked;
}

#ifdef TVSOLVE_HAVE_NLOPT

nlopt::algorithm nlopt_algorithm(TuneAlgorithm algorithm) {
  switch (algorithm) {
    case TuneAlgorithm::Cobyla: return nlopt::LN_COBYLA;
    case TuneAlgorithm::Direct: return nlopt::GN_ORIG_DIRECT_L;  // the DIRECT with constraints
    case TuneAlgorithm::Crs2: return nlopt::GN_CRS2_LM;
    default: return nlopt::LN_BOBYQA;
  }
}

std::string stop_text(nlopt::result result) {
  switch (result) {
    case nlopt::STOPVAL_REACHED: return "the objective reached its stop value";
    case nlopt::FTOL_REACHED: return "the objective stopped improving (ftol)";
    case nlopt::XTOL_REACHED: return "the gains stopped moving (xtol)";
    case nlopt::MAXEVAL_REACHED: return "the evaluation budget is spent";
    case nlopt::MAXTIME_REACHED: return "the time budget is spent";
    default: return "converged";
  }
}

struct Callback {
  Search& search;
  nlopt::opt& opt;
  const tune_detail::Region& region;
  bool epigraph;             // the point is (gains, z): minimize z subject to every term ≤ z
  std::exception_ptr error;  // kept whole: NLopt's wrapper would reduce it to a code
  // The search asked for a point with a NaN or an infinity (COBYLA's linear model breaks down
  // in rounding when the terms are huge, e.g. under noise uniform:200,2): no run can be made
  // there, and no projection finds a point near it. A stop from rounding, not an error: the
  // best point found so far stands.
  bool non_finite_probe = false;

  bool finite(unsigned n, const double* x) {
    for (unsigned i = 0; i < n; ++i)
      if (!std::isfinite(x[i])) {
        non_finite_probe = true;
        opt.force_stop();
        return false;
      }
    return true;
  }

  // Runs `body`, turning an exception into a stop of the search that rethrows after it.
  template <class Body>
  double guarded(Body body) {
    try {
      const double v = body();
      if (search.interrupted) opt.force_stop();
      return v;
    } catch (...) {
      error = std::current_exception();
      opt.force_stop();
      return 2.0 * kFailedRunScore;
    }
  }
  std::vector<double> gains(const double* x) const { return {x, x + region.size()}; }
};

double objective(unsigned n, const double* x, double* /*gradient: derivative-free*/, void* data) {
  auto& call = *static_cast<Callback*>(data);
  if (!call.finite(n, x)) return 2.0 * kFailedRunScore;
  if (call.epigraph) return x[n - 1];  // z
  return call.guarded([&] { return call.search.at(call.gains(x)).objective; });
}

// The epigraph's constraints: term_j(gains) − z ≤ 0.
void terms_below_z(unsigned m, double* result, unsigned n, const double* x, double* /*gradient*/,
                   void* data) {
  auto& call = *static_cast<Callback*>(data);
  if (!call.finite(n, x)) {
    for (unsigned j = 0; j < m; ++j) result[j] = 0.0;
    return;
  }
  call.guarded([&] {
    const std::vector<double>* terms = nullptr;
    call.search.at(call.gains(x), &terms);
    for (unsigned j = 0; j < m; ++j) result[j] = (*terms)[j] - x[n - 1];
    return 0.0;
  });
  if (call.error)
    for (unsigned j = 0; j < m; ++j) result[j] = 0.0;
}

struct Linear {
  const tune_detail::LinearConstraint& c;
};

double constraint(unsigned /*n*/, const double* x, double* /*gradient*/, void* data) {
  const auto& c = static_cast<const Linear*>(data)->c;
  double value = -c.h;
  for (std::size_t i = 0; i < c.g.size(); ++i) value += c.g[i] * x[i];  // z, if any, is not in it
  return value;  // ≤ 0 inside
}

// MSSRE is a maximum over samples: its kinks stall a local method that models
// the objective itself. COBYLA is given the epigraph instead — minimize z
// subject to ‖e_k‖ (+ effort) ≤ z for every window sample and scenario —
// whose constraints are as smooth as the residuals. BOBYQA and the global
// methods see the objective itself.
std::string optimize(TuneAlgorithm algorithm, const tune_detail::Region& region, Search& search,
                     std::size_t term_count, const TuneOptions& options) {
  const bool epigraph = algorithm == TuneAlgorithm::Cobyla;
  const unsigned n = static_cast<unsigned>(region.size()) + (epigraph ? 1 : 0);
  nlopt::opt opt(nlopt_algorithm(algorithm), n);
  std::vector<double> lo = region.lo, hi = region.hi, step(n);
  for (std::size_t i = 0; i < region.size(); ++i) step[i] = 0.1 * (hi[i] - lo[i]);
  if (epigraph) {
    lo.push_back(0.0);  // every term is a norm or a time (plus a weighted norm)
    hi.push_back(HUGE_VAL);
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  Callback call{search, opt, region, epigraph, nullptr};
  opt.set_min_objective(objective, &call);
  std::vector<Linear> linear;
  for (const tune_detail::LinearConstraint& c : region.constraints) linear.push_back({c});
  for (Linear& l : linear) opt.add_inequality_constraint(constraint, &l, 0.0);
  if (epigraph)
    opt.add_inequality_mconstraint(terms_below_z, &call, std::vector<double>(term_count, 0.0));
  opt.set_xtol_rel(options.xtol_rel);
  // A local method also stalls where the max over scenarios changes hands;
  // started again from its best point with a fresh simplex of another size it
  // often moves on. So it restarts while a round improves the best point and
  // budget is left.
  const bool local = algorithm == TuneAlgorithm::Bobyqa || algorithm == TuneAlgorithm::Cobyla;
  const int first_call = search.calls;
  std::string reason;
  int rounds = 0;
  for (;; ++rounds) {
    const double before = search.best_objective();
    const int left = options.max_evaluations - (search.calls - first_call);
    if (left <= 0) break;
    std::vector<double> x = search.best_point();
    if (epigraph) {
      x.push_back(before);
      step.back() = std::max(0.1 * before, 1e-12);
    }
    opt.set_initial_step(step);
    opt.set_maxeval(left);
    double value = 0.0;
    try {
      reason = stop_text(opt.optimize(x, value));
    } catch (const nlopt::forced_stop&) {
      reason = "interrupted";
    } catch (const nlopt::roundoff_limited&) {
      reason = "rounding errors limited the progress";
    } catch (const std::exception& e) {
      reason = std::string("NLopt stopped: ") + e.what();
    }
    if (call.non_finite_probe) {
      reason = "rounding errors limited the progress (the search asked for a non-finite point)";
      break;
    }
    if (call.error || search.interrupted || !local) break;
    if (!(search.best_objective() < before * (1.0 - 1e-9))) break;  // the round gained nothing
    for (std::size_t i = 0; i < region.size(); ++i) step[i] *= (rounds % 2 == 0 ? 0.2 : 5.0);
  }
  if (call.error) std::rethrow_exception(call.error);
  if (rounds > 0) reason += " (after " + std::to_string(rounds) + " restarts from the best point)";
  return reason;
}

#endif

void check_options(const TuneOptions& o) {
  if (o.max_evaluations < 1)
    throw std::invalid_argument("tune: max_evaluations = " + std::to_string(o.max_evaluations) +
                                " must be >= 1");
  if (!(std::isfinite(o.xtol_rel) && o.xtol_rel >= 0.0))
    throw std::invalid_argument("tune: xtol = " + format_number(o.xtol_rel) + " must be >= 0");
  if (!(std::isfinite(o.settling_tolerance) && o.settling_tolerance > 0.0))
    throw std::invalid_argument("tune: the settling tolerance " +
                                format_number(o.settling_tolerance) + " must be > 0");
  if (!(std::isfinite(o.effort_weight) && o.effort_weight >= 0.0))
    throw std::invalid_argument("tune: the effort weight " + format_number(o.effort_weight) +
                                " must be >= 0");
}

// A tune is refused up front when its runs together exceed the work budget that batch and
// study apply (work_budget.hpp): the start and each evaluation run every scenario.
void check_tune_work(const TuneOptions& o) {
  std::string why;
  if (!o.base.options.IsValid(&why)) throw std::invalid_argument("tune: " + why);
  WorkEstimate w;
  w.runs = (static_cast<double>(o.max_evaluations) + 1.0) *
           static_cast<double>(std::max<std::size_t>(1, o.robust_noise.size())) *
           static_cast<double>(std::max<std::size_t>(1, o.robust_seeds.size()));
  w.samples_per_run = static_cast<double>(o.base.options.sample_count());
  check_work_budget("tune (" + format_number(static_cast<double>(o.max_evaluations) + 1.0) +
                        " evaluations at most)",
                    w);
}

// The value of every real gain of the start: given in the base run, or the schema's default.
std::map<std::string, double> start_gains(const Schema& schema, const RunSpec& base) {
  schema.check_values(base.gains, "stepper '" + base.stepper + "'");  // the rules: make_region
  const Settings settings(schema, base.gains);
  std::map<std::string, double> values;
  for (const Setting& s : schema.settings())
    if (s.type == SettingType::Real && (!s.default_text.empty() || settings.given(s.key)))
      values[s.key] = settings.real(s.key);
  return values;
}

}  // namespace

TuneResult tune(const Plugins& plugins, const TuneOptions& options) {
  if (!tune_available())
    throw std::runtime_error("tune: tvsolve was built without NLopt (libnlopt-cxx-dev): "
                             "no gain tuning");
  check_options(options);
  const RunSpec& base = options.base;
  const Schema& schema = plugins.steppers.schema(base.stepper);
  const std::map<std::string, double> fixed = start_gains(schema, base);
  const tune_detail::Region region = tune_detail::make_region(base.stepper, schema, options, fixed);
  const TuneAlgorithm algorithm = resolve(options, region);

  TuneResult result;
  result.problem = base.problem;
  result.stepper = base.stepper;
  result.names = region.names;
  for (std::size_t i = 0; i < region.size(); ++i) {
    const auto given = fixed.find(region.names[i]);
    result.start.push_back(given != fixed.end() ? given->second
                                                : 0.5 * (region.lo[i] + region.hi[i]));
  }
  const std::vector<double> start = region.project(result.start);
  result.start_moved = start != result.start;
  result.start = start;
  check_tune_work(options);  // before the scenarios are built: --robust-seeds 1e6 is a slip
  tune_detail::Scorer scorer(plugins, options, region.names, start);
  result.objective_text = scorer.describe();

  Search search(region, scorer, options.progress, options.max_evaluations + 1L);
  search.at(start);  // first, whatever the method: the baseline of the improvement
  result.algorithm = to_string(algorithm);
  if (search.interrupted) {
    result.stop_reason = "interrupted";
  } else {
#ifdef TVSOLVE_HAVE_NLOPT
    result.stop_reason = optimize(algorithm, region, search, scorer.term_count(), options);
#endif
  }
  result.history = std::move(search.history);
  const TuneEvaluation& best = result.history[static_cast<std::size_t>(search.best)];
  result.gains = best.gains;
  result.objective = best.objective;
  result.objective_start = result.history.front().objective;
  result.evaluations = static_cast<int>(result.history.size());
  result.runs = scorer.runs();
  result.optimizer_calls = search.calls - 1;
  result.every_point_failed = std::all_of(result.history.begin(), result.history.end(),
                                          [](const TuneEvaluation& e) { return e.failed; });
  return result;
}

namespace {

using report::json_number;
using report::json_string;

std::string json_gains(const std::vector<std::string>& names, const std::vector<double>& values) {
  std::string out = "{";
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i ? ", " : "") + json_string(names[i]) + ": " + json_number(values[i]);
  return out + "}";
}

}  // namespace

std::string tune_json(const TuneResult& r) {
  TextStream out;
  const double improvement = 1.0 - r.objective / r.objective_start;
  out << "{\n"
      << "  \"problem\": " << json_string(r.problem) << ",\n"
      << "  \"stepper\": " << json_string(r.stepper) << ",\n"
      << "  \"gains\": " << json_gains(r.names, r.gains) << ",\n"
      << "  \"objective_start\": " << json_number(r.objective_start) << ",\n"
      << "  \"objective\": " << json_number(r.objective) << ",\n"
      << "  \"evaluations\": " << r.evaluations << ",\n"
      << "  \"start\": " << json_gains(r.names, r.start) << ",\n"
      << "  \"start_moved\": " << (r.start_moved ? "true" : "false") << ",\n"
      << "  \"improvement\": " << json_number(improvement) << ",\n"
      << "  \"runs\": " << r.runs << ",\n"
      << "  \"optimizer_calls\": " << r.optimizer_calls << ",\n"
      << "  \"objective_text\": " << json_string(r.objective_text) << ",\n"
      << "  \"algorithm\": " << json_string(r.algorithm) << ",\n"
      << "  \"stop_reason\": " << json_string(r.stop_reason) << ",\n"
      << "  \"every_point_failed\": " << (r.every_point_failed ? "true" : "false") << ",\n"
      << "  \"history\": [";
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    const TuneEvaluation& e = r.history[i];
    out << (i ? ",\n" : "\n") << "    {\"gains\": " << json_gains(r.names, e.gains)
        << ", \"objective\": " << json_number(e.objective)
        << ", \"failed\": " << (e.failed ? "true" : "false");
    if (e.failed)
      out << ", \"status\": "
          << json_string(e.refused ? "refused" : to_string(e.status))
          << ", \"failure\": " << json_string(e.failure);
    out << "}";
  }
  out << (r.history.empty() ? "]\n" : "\n  ]\n") << "}\n";
  return out.str();
}

}  // namespace tvsolve
