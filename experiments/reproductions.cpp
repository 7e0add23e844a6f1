#include "tvsolve/experiments/reproductions.hpp"

#include "reproduction_data.hpp"

#include "tvsolve/experiments/baseline.hpp"
#include "tvsolve/experiments/conventions.hpp"

#include <stdexcept>

namespace tvsolve::experiments {
namespace {

// The methods setting, LABEL=STEPPER,LABEL=STEPPER: the rows a reproduction runs instead of its
// own. Throws std::invalid_argument naming the entry that is not of that form.
std::vector<Method> parse_methods(const std::string& text) {
  std::vector<Method> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == item.size() ||
        item.find('=', equals + 1) != std::string::npos)
      throw std::invalid_argument("methods: '" + item + "' is not LABEL=STEPPER");
    out.push_back(Method{item.substr(0, equals), item.substr(equals + 1)});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// The settings every reproduction has.
Schema common_settings() {
  const ReproductionOptions defaults;
  return Schema()
      .text("backend", defaults.backend, "pseudo-inverse backend of the rules")
      .integer("seed", static_cast<long>(defaults.seed), "seed of the random noise",
               Range::at_least(0))
      .text("methods", "",
            "the rows to run instead of the reproduction's own, LABEL=STEPPER,... (the labels "
            "its assessment reads must be there; empty: its own)")
      .boolean("conventions", true,
               "also run the paper's claims under each open convention (docs/papers.md) and "
               "add the conventions table to the report")
      .rule("methods is LABEL=STEPPER,...", [](const Settings& s) -> std::string {
        if (s.text("methods").empty()) return "";
        try {
          parse_methods(s.text("methods"));
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
        return "";
      });
}

template <class Options>
Options options_of(const Settings& s) {
  Options o;
  o.backend = s.text("backend");
  o.seed = static_cast<std::uint64_t>(s.integer("seed"));
  if (!s.text("methods").empty()) o.methods = parse_methods(s.text("methods"));
  return o;
}

// The arms' reproductions may run through a URDF file of the same arm instead of the DH plugin
// (models/puma560.urdf, models/panda.urdf: the same numbers to 1e-10, docs/robots.md).
Schema arm_settings(const std::string& shipped) {
  return common_settings().text(
      "urdf", "",
      "run the arm through this URDF file (urdf-tracking, e.g. " + shipped +
          ") instead of its DH plugin; empty: the DH plugin");
}
struct ArmSettings {
  template <class Options>
  void operator()(const Settings& s, Options& o) const {
    o.urdf = s.text("urdf");
  }
};

// The tracking tasks' failed runs are results of the experiment, not errors.
struct FailuresAreResults {
  template <class Results>
  RunStatus operator()(const Results&) const {
    return RunStatus::Completed;
  }
};
// Table I's settings beyond the common ones.
struct NoOwnSettings {
  template <class Options>
  void operator()(const Settings&, Options&) const {}
};

// The conventions both papers leave open that every reproduction can vary (docs/papers.md):
// the injection, and ZNN's η where a row runs the znn rule.
template <class Options>
std::vector<ConventionVariant<Options>> common_variants() {
  return {
      {"raw", "injection raw (ω)",
       [](Options& o) { return o.injection = NoiseInjection::Raw, true; }},
      {"squared", "injection squared (Δ²·ω)",
       [](Options& o) { return o.injection = NoiseInjection::Squared, true; }},
      {"znn-eta-1", "ZNN (znn rows) with η = 1",
       [](Options& o) {
         bool any = false;
         for (Method& m : o.methods)
           if (m.stepper == "znn") m.settings.set("eta", 1.0), any = true;
         return any;
       }},
  };
}

// Table I's own: the MSSRE window, which the paper does not give (both windows of the
// assessment set to it).
std::vector<ConventionVariant<Table1Options>> table1_variants() {
  auto all = common_variants<Table1Options>();
  const auto window = [](double t0, double t1) {
    return [t0, t1](Table1Options& o) {
      o.steady_state = o.well_conditioned = Window{t0, t1};
      return true;
    };
  };
  all.push_back({"window-1-10", "MSSRE over t ∈ [1, 10)", window(1.0, 10.0)});
  all.push_back({"window-5-10", "MSSRE over t ∈ [5, 10), the second half", window(5.0, 10.0)});
  return all;
}

// The zoo's: the common ones, without the Δ ladder (zero noise: no injection changes it).
std::vector<ConventionVariant<ZooOptions>> zoo_variants() {
  auto all = common_variants<ZooOptions>();
  for (ConventionVariant<ZooOptions>& v : all)
    v.apply = [apply = v.apply](ZooOptions& o) { return o.ladder.clear(), apply(o); };
  return all;
}

// How many of `variants` apply to `options`.
template <class Options>
long applicable(const std::vector<ConventionVariant<Options>>& variants, const Options& options) {
  long n = 0;
  for (const ConventionVariant<Options>& v : variants) {
    Options o = options;
    n += v.apply(o) ? 1 : 0;
  }
  return n;
}

// The paper's claims under each variant that applies (the solve-to-convergence baseline left
// out: its claims are not the paper's), as the conventions table; `progress` counts the runs
// of the defaults and of every variant, `phases` computes in all.
template <class Options, class Compute, class Assess>
ConventionsTable run_conventions(const Plugins& plugins, const Options& defaults,
                                 const std::vector<Claim>& default_claims,
                                 const std::vector<ConventionVariant<Options>>& variants,
                                 Compute compute, Assess assess, const Progress& progress,
                                 long phases) {
  std::vector<std::string> keys, labels;
  std::vector<std::vector<Claim>> claims;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    Options o = defaults;
    if (!variants[i].apply(o)) continue;
    std::vector<Method> paper;
    for (const Method& m : o.methods)
      if (m.label != kBaselineLabel) paper.push_back(m);
    o.methods = paper;
    const long phase = static_cast<long>(claims.size() + 1);
    const Progress told = [&progress, phase, phases](long done, long total) {
      if (progress) progress(phase * total + done, phases * total);
    };
    claims.push_back(assess(compute(plugins, o, told)));
    keys.push_back(variants[i].key);
    labels.push_back(variants[i].label);
  }
  return conventions_table("as above, injection scaled (Δ·ω)", default_claims, keys, labels,
                           claims);
}

// An entry whose compute, assess and render are the experiment's own functions, and whose data
// is data_of its results (reproduction_data.hpp).
template <class Options, class Compute, class Assess, class Render, class Own = NoOwnSettings,
          class Status = FailuresAreResults>
Reproduction entry(std::string name, std::string description, std::string out, Schema settings,
                   Compute compute, Assess assess, Render render, Own own = {},
                   Status status = {},
                   std::vector<ConventionVariant<Options>> variants = common_variants<Options>()) {
  Reproduction r{std::move(name), std::move(description), std::move(out), std::move(settings), {}};
  r.run = [=](const Plugins& plugins, const Settings& s, const Progress& progress) {
    Options o = options_of<Options>(s);
    own(s, o);
    const bool conventions = s.boolean("conventions");
    const long phases = 1 + (conventions ? applicable(variants, o) : 0);
    const Progress first = [&progress, phases](long done, long total) {
      if (progress) progress(done, phases * total);
    };
    auto results = compute(plugins, o, first);
    ReproductionOutcome outcome;
    outcome.claims = assess(results);
    outcome.report = render(results, outcome.claims);
    if (conventions) {
      outcome.conventions =
          run_conventions(plugins, o, outcome.claims, variants, compute, assess, progress, phases);
      outcome.report.markdown += "\n" + conventions_markdown(outcome.conventions);
    }
    outcome.status = status(results);
    outcome.data = data_of(std::move(results));  // last: it takes the traces
    return outcome;
  };
  return r;
}

std::vector<Reproduction> make_reproductions() {
  std::vector<Reproduction> all;
  all.push_back(entry<Table1Options>(
      "table1", "seed 000 Table I and Figs. 3-6", "out/table1",
      common_settings().real("gain", Table1Options{}.gain, "theta = eta"), compute_table1,
      assess_table1, render_table1,
      [](const Settings& s, Table1Options& o) { o.gain = s.real("gain"); },
      [](const Table1Results& r) { return r.first_failure(); }, table1_variants()));
  all.push_back(entry<Puma560Options>(
      "puma560", "seed 000 Figs. 7-10 and Table II: PUMA 560 on the tricuspid path",
      "out/results", arm_settings("models/puma560.urdf"), compute_puma560, assess_puma560,
      render_puma560, ArmSettings{}));
  all.push_back(entry<PandaCloverOptions>(
      "panda-clover", "seed 000 Fig. 11 in simulation: Franka Panda, four-leaf clover, w = k*dt/T",
      "out/results", arm_settings("models/panda.urdf"), compute_panda_clover,
      assess_panda_clover, render_panda_clover, ArmSettings{}));
  all.push_back(entry<SerialButterflyOptions>(
      "serial-butterfly", "seed 001 Figs. 1-2: redundant arm, butterfly path, constant bias 2",
      "out/results", common_settings(), compute_serial_butterfly, assess_serial_butterfly,
      render_serial_butterfly));
  all.push_back(entry<StewartOptions>(
      "stewart", "seed 001 Figs. 3-5: Gough-Stewart platform, cylindrical path, three noises",
      "out/results", common_settings(), compute_stewart, assess_stewart, render_stewart));
  all.push_back(entry<ZooOptions>(
      "zoo", "issue 20: every rule on every zoo problem, two dt, four noises, orders and the fold",
      "out/results",
      common_settings()
          .text("problems", "",
                "the zoo problems to run, by the report's names, comma-separated (empty: all)")
          .real("tf", ZooOptions{}.tf, "t in [0, tf); bratu-classic's ramp is set to it",
                Range::open(0.0, 1e4))
          .rule("problems are the zoo's", [](const Settings& s) -> std::string {
            if (s.text("problems").empty()) return "";
            try {
              select_zoo_problems(s.text("problems"));
            } catch (const std::invalid_argument& e) {
              return e.what();
            }
            return "";
          }),
      compute_zoo, assess_zoo, render_zoo,
      [](const Settings& s, ZooOptions& o) {
        if (!s.text("problems").empty()) o.problems = select_zoo_problems(s.text("problems"));
        o.tf = s.real("tf");
      },
      FailuresAreResults{}, zoo_variants()));
  return all;
}

}  // namespace

const std::vector<Reproduction>& reproductions() {
  static const std::vector<Reproduction> all = make_reproductions();
  return all;
}

const Reproduction& find_reproduction(const std::string& name) {
  std::vector<std::string> names;
  for (const Reproduction& r : reproductions()) {
    if (r.name == name) return r;
    names.push_back(r.name);
  }
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown reproduction '" + name + "'" + did_you_mean(name, names) +
                              " (known: " + known + ")");
}

ReproductionOutcome reproduce(const Plugins& plugins, const std::string& name,
                              const Config& settings, const Progress& progress) {
  const Reproduction& r = find_reproduction(name);
  r.settings.check(settings, "reproduction '" + name + "'");
  return r.run(plugins, Settings(r.settings, settings), progress);
}

}  // namespace tvsolve::experiments
