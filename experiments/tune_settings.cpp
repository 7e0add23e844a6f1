// What a user sets of a tuning beside its run, declared once (tune.hpp), and the texts of the
// settings that are lists: ranges and seeds.
#include "tvsolve/config.hpp"
#include "tvsolve/experiments/tune.hpp"

#include <sstream>
#include <stdexcept>

namespace tvsolve {
namespace {

// "a", "a and b", "a, b and c".
std::string spoken_list(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i)
    text += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return text;
}

}  // namespace

const OptionsSchema<TuneOptions>& tune_settings() {
  static const OptionsSchema<TuneOptions> settings = [] {
    OptionsSchema<TuneOptions> s("tune");
    s.choice("objective", &TuneOptions::objective,
             {{"mssre", TuneObjective::Mssre}, {"settling", TuneObjective::SettlingTime}},
             "mssre (over the run's window) | settling (time to stay within settle-tolerance)")
        .real("settle-tolerance", &TuneOptions::settling_tolerance,
              "tolerance of the settling time")
        .real("effort-weight", &TuneOptions::effort_weight,
              "adds W * sum ||x_{k+1} - x_k|| (the control effort) to the objective")
        .choice("algorithm", &TuneOptions::algorithm,
                {{"auto", TuneAlgorithm::Auto},
                 {"bobyqa", TuneAlgorithm::Bobyqa},
                 {"cobyla", TuneAlgorithm::Cobyla},
                 {"direct", TuneAlgorithm::Direct},
                 {"crs2", TuneAlgorithm::Crs2}},
                "auto (cobyla for mssre or a constrained region, else bobyqa) | bobyqa | cobyla "
                "| direct | crs2")
        .integer("max-evaluations", &TuneOptions::max_evaluations,
                 "calls of the objective by NLopt")
        .real("xtol", &TuneOptions::xtol_rel,
              "stop when a step moves every gain by less than this, relatively");
    return s;
  }();
  return settings;
}

std::string default_tuned_gains_text(const Plugins& plugins) {
  // The steppers that tune the same gains, in the order the registry lists them.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const std::string& name : plugins.steppers.names()) {
    const std::string gains = spoken_list(default_tuned_gains(plugins.steppers.schema(name)));
    if (gains.empty()) continue;
    auto group = groups.begin();
    while (group != groups.end() && group->first != gains) ++group;
    if (group == groups.end()) group = groups.insert(groups.end(), {gains, {}});
    group->second.push_back(name);
  }
  std::string text;
  for (const auto& [gains, steppers] : groups)
    text += (text.empty() ? "" : ", ") + gains + " for " + spoken_list(steppers);
  return text;
}

void parse_gain_range(const std::string& text, std::map<std::string, GainRange>& ranges,
                      const std::string& what) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(what + " '" + text + "': expected KEY=LO,HI");
  const std::vector<double> v = parse_doubles(text.substr(eq + 1), what + " " + text);
  if (v.size() != 2) throw std::invalid_argument(what + " '" + text + "': expected KEY=LO,HI");
  if (!ranges.emplace(text.substr(0, eq), GainRange{v[0], v[1]}).second)
    throw std::invalid_argument(what + ": '" + text.substr(0, eq) + "' is given twice");
}

std::vector<std::uint64_t> parse_seed_list(const std::string& text, const std::string& what) {
  std::vector<std::uint64_t> seeds;
  std::stringstream fields(text);
  for (std::string field; std::getline(fields, field, ',');) {
    seeds.push_back(parse_count(field, what));
  }
  if (seeds.empty() || text.back() == ',')
    throw std::invalid_argument(what + " '" + text + "': expected S1,S2,...");
  return seeds;
}

}  // namespace tvsolve
