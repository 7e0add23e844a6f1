#include "tvsolve/plugins.hpp"

#include <stdexcept>
#include <utility>

namespace tvsolve {
namespace {

template <class R>
void collect_keys(const R& registry, std::map<std::string, std::set<std::string>>& keys) {
  for (const std::string& name : registry.names())
    for (const Setting& s : registry.schema(name).settings()) {
      keys[s.key].insert(registry.kind() + " " + name);
      keys[registry.kind() + "." + s.key].insert(registry.kind() + " " + name);
    }
}

}  // namespace

std::map<std::string, std::set<std::string>> setting_keys(const Plugins& plugins) {
  std::map<std::string, std::set<std::string>> keys;
  collect_keys(plugins.problems, keys);
  collect_keys(plugins.steppers, keys);
  collect_keys(plugins.backends, keys);
  return keys;
}

BackendMaker Plugins::backend(const std::string& name, const Config& settings) const {
  backends.create(name, settings);  // checks the name and the settings now
  // Copies of the entry and a share of the cache, no pointer into this set: a
  // problem that keeps the maker (Stewart's inner solve) may outlive the set.
  BackendRegistry::Maker make = backends.maker(name, settings);
  return [make = std::move(make), cache = analyses] {
    std::unique_ptr<PseudoInverse> made = make();
    made->share_analyses(cache);
    return made;
  };
}

std::unique_ptr<Problem> Plugins::problem(const std::string& name, const Config& settings,
                                          const BackendMaker& inner) const {
  return problems.create(name, settings, inner);
}

std::unique_ptr<Stepper> Plugins::stepper(const std::string& name, const Config& gains,
                                          const std::string& backend_name,
                                          const Config& backend_settings) const {
  return steppers.create(name, gains, backend(backend_name, backend_settings));
}

std::unique_ptr<Disturbance> Plugins::disturbance(const std::string& spec, std::uint64_t seed,
                                                  int index) const {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string owner = "noise '" + spec + "'";
  const Schema& schema = disturbances.schema(kind);  // throws on an unknown model, naming the known
  std::vector<double> values;
  if (colon != std::string::npos) values = parse_doubles(spec.substr(colon + 1), owner);
  if (values.size() != schema.settings().size())
    throw std::invalid_argument(owner + ": " + kind + " takes " +
                                std::to_string(schema.settings().size()) + " value(s), got " +
                                std::to_string(values.size()));
  Config config;
  for (std::size_t i = 0; i < values.size(); ++i) config.set(schema.settings()[i].key, values[i]);
  // Each random term of a sum gets its own stream.
  const std::uint64_t term_seed = seed + 0x632be59bd9b4e019ULL * static_cast<std::uint64_t>(index);
  try {
    return disturbances.create(kind, config, term_seed);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(owner + ": " + e.what());
  }
}

std::unique_ptr<Disturbance> Plugins::disturbance_sum(const std::vector<std::string>& specs,
                                                      std::uint64_t seed) const {
  if (specs.size() == 1) return disturbance(specs[0], seed, 0);
  std::vector<std::unique_ptr<Disturbance>> terms;
  for (std::size_t i = 0; i < specs.size(); ++i)
    terms.push_back(disturbance(specs[i], seed, static_cast<int>(i)));
  return make_sum_disturbance(std::move(terms));
}

}  // namespace tvsolve
