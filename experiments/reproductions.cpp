#include "tvsolve/experiments/reproductions.hpp"

#include "reproduction_data.hpp"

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

// An entry whose compute, assess and render are the experiment's own functions, and whose data
// is data_of its results (reproduction_data.hpp).
template <class Options, class Compute, class Assess, class Render, class Own = NoOwnSettings,
          class Status = FailuresAreResults>
Reproduction entry(std::string name, std::string description, std::string out, Schema settings,
                   Compute compute, Assess assess, Render render, Own own = {},
                   Status status = {}) {
  Reproduction r{std::move(name), std::move(description), std::move(out), std::move(settings), {}};
  r.run = [=](const Plugins& plugins, const Settings& s, const Progress& progress) {
    Options o = options_of<Options>(s);
    own(s, o);
    auto results = compute(plugins, o, progress);
    ReproductionOutcome outcome;
    outcome.claims = assess(results);
    outcome.report = render(results, outcome.claims);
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
      [](const Table1Results& r) { return r.first_failure(); }));
  all.push_back(entry<Puma560Options>(
      "puma560", "seed 000 Figs. 7-10 and Table II: PUMA 560 on the tricuspid path",
      "out/results", common_settings(), compute_puma560, assess_puma560, render_puma560));
  all.push_back(entry<PandaCloverOptions>(
      "panda-clover", "seed 000 Fig. 11 in simulation: Franka Panda, four-leaf clover, w = k*dt/T",
      "out/results", common_settings(), compute_panda_clover, assess_panda_clover,
      render_panda_clover));
  all.push_back(entry<SerialButterflyOptions>(
      "serial-butterfly", "seed 001 Figs. 1-2: redundant arm, butterfly path, constant bias 2",
      "out/results", common_settings(), compute_serial_butterfly, assess_serial_butterfly,
      render_serial_butterfly));
  all.push_back(entry<StewartOptions>(
      "stewart", "seed 001 Figs. 3-5: Gough-Stewart platform, cylindrical path, three noises",
      "out/results", common_settings(), compute_stewart, assess_stewart, render_stewart));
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
