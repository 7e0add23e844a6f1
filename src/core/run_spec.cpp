#include "tvsolve/run_spec.hpp"

#include <stdexcept>

namespace tvsolve {

namespace {

// " (did you mean 'damping', a setting of backend 'dls'?)": the nearest key of any plugin.
std::string elsewhere(const Plugins& plugins, const std::string& key) {
  std::vector<std::string> keys, owners;
  auto gather = [&](const auto& registry) {
    for (const std::string& name : registry.names())
      for (const Setting& s : registry.schema(name).settings()) {
        keys.push_back(s.key);
        owners.push_back(registry.kind() + " '" + name + "'");
      }
  };
  gather(plugins.problems);
  gather(plugins.steppers);
  gather(plugins.backends);
  const std::string near = nearest_key(key, keys);
  if (near.empty()) return "";
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == near)
      return near == key ? " ('" + key + "' is a setting of " + owners[i] + ")"
                         : " (did you mean '" + near + "', a setting of " + owners[i] + "?)";
  return "";
}

}  // namespace

void assign_settings(const Plugins& plugins, RunSpec& spec, const Config& flat) {
  const Schema& problem = plugins.problems.schema(spec.problem);
  const Schema& stepper = plugins.steppers.schema(spec.stepper);
  const Schema& backend = plugins.backends.schema(spec.backend);
  for (const auto& [key, value] : flat.entries()) {
    bool placed = false;
    if (problem.find(key)) placed = (spec.problem_settings.set(key, value), true);
    if (stepper.find(key)) placed = (spec.gains.set(key, value), true);
    if (backend.find(key)) placed = (spec.backend_settings.set(key, value), true);
    if (placed) continue;
    std::vector<std::string> known;
    for (const Schema* schema : {&problem, &stepper, &backend})
      for (const Setting& s : schema->settings()) known.push_back(s.key);
    std::string hint = did_you_mean(key, known);
    if (hint.empty()) hint = elsewhere(plugins, key);
    throw std::invalid_argument("setting '" + key + "' belongs to none of problem '" + spec.problem +
                                "', stepper '" + spec.stepper + "' and backend '" + spec.backend +
                                "'" + hint + " (see `tvsolve list`)");
  }
}

RunParts make_run(const Plugins& plugins, const RunSpec& spec) {
  std::string why;
  if (!spec.options.IsValid(&why)) throw std::invalid_argument(why);
  RunParts parts;
  const BackendMaker backend = plugins.backend(spec.backend, spec.backend_settings);
  parts.problem = plugins.problem(spec.problem, spec.problem_settings, backend);
  parts.stepper = plugins.steppers.create(spec.stepper, spec.gains, backend);
  // Refused here, before any output is opened; simulate() would refuse it too.
  check_serves_distribution(*parts.problem, *parts.stepper);
  parts.disturbance = plugins.disturbance_sum(spec.noise, spec.seed);
  parts.x0 = parts.problem->default_initial_state();
  const Distribution* distribution = parts.problem->distribution();
  if (!spec.x0.empty() && distribution && distribution->ranks() > 1)
    // x0 lists the whole problem's unknowns; each rank holds its block, in its own numbering.
    throw std::invalid_argument("x0: problem '" + parts.problem->name() + "' is spread over " +
                                std::to_string(distribution->ranks()) +
                                " processes and starts from its default state");
  if (!spec.x0.empty()) {
    if (static_cast<Eigen::Index>(spec.x0.size()) != parts.problem->cols())
      throw std::invalid_argument("x0 has " + std::to_string(spec.x0.size()) + " values, problem '" +
                                  parts.problem->name() + "' has " +
                                  std::to_string(parts.problem->cols()) + " unknowns");
    parts.x0 = Eigen::Map<const Eigen::VectorXd>(spec.x0.data(),
                                                 static_cast<Eigen::Index>(spec.x0.size()));
  }
  return parts;
}

Result run(const Plugins& plugins, const RunSpec& spec, const std::vector<Observer*>& observers) {
  RunParts parts = make_run(plugins, spec);
  return simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0, spec.options,
                  observers);
}

}  // namespace tvsolve
