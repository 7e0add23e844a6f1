#include "tvsolve/run_spec.hpp"

#include "tvsolve/printable.hpp"

#include <map>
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

std::vector<std::string> settings_owners(const Plugins& plugins, const RunSpec& spec,
                                         const std::string& key) {
  std::vector<std::string> owners;
  if (plugins.problems.schema(spec.problem).find(key)) owners.push_back("problem '" + spec.problem + "'");
  if (plugins.steppers.schema(spec.stepper).find(key)) owners.push_back("stepper '" + spec.stepper + "'");
  if (plugins.backends.schema(spec.backend).find(key)) owners.push_back("backend '" + spec.backend + "'");
  return owners;
}

void assign_settings(const Plugins& plugins, RunSpec& spec, const Config& flat) {
  struct Target {
    const char* kind;
    const std::string& name;
    const Schema& schema;
    Config& settings;
  };
  const Target targets[] = {
      {"problem", spec.problem, plugins.problems.schema(spec.problem), spec.problem_settings},
      {"stepper", spec.stepper, plugins.steppers.schema(spec.stepper), spec.gains},
      {"backend", spec.backend, plugins.backends.schema(spec.backend), spec.backend_settings}};
  std::map<std::string, std::string> placed;  // "kind.key" → the form it was given in
  auto place = [&placed](const Target& t, const std::string& key, const std::string& value,
                         const std::string& form) {
    const std::string full = std::string(t.kind) + "." + key;
    if (placed.count(full))
      throw std::invalid_argument("setting '" + key + "' of " + t.kind + " '" + t.name +
                                  "' is given twice ('" + placed[full] + "' and '" + form +
                                  "'); give it once");
    placed[full] = form;
    t.settings.set(key, value);
  };
  for (const auto& [form, value] : flat.entries()) {
    if (!valid_utf8(form) || !valid_utf8(value))  // as every text of a description (--dump, JSON)
      throw std::invalid_argument("setting '" + printable(form) + "=" + printable(value) +
                                  "' is not valid UTF-8, which an experiment file and the JSON "
                                  "summary cannot hold");
    const std::size_t dot = form.find('.');
    const Target* named = nullptr;
    for (const Target& t : targets)
      if (dot != std::string::npos && form.compare(0, dot, t.kind) == 0) named = &t;
    if (named) {  // the long form, KIND.KEY
      const std::string key = form.substr(dot + 1);
      if (!named->schema.find(key)) {
        std::vector<std::string> known;
        for (const Setting& s : named->schema.settings()) known.push_back(s.key);
        throw std::invalid_argument("setting '" + form + "': " + named->kind + " '" + named->name +
                                    "' has no setting '" + key + "'" + did_you_mean(key, known) +
                                    " (see `tvsolve list`)");
      }
      place(*named, key, value, form);
      continue;
    }
    std::vector<const Target*> owners;
    for (const Target& t : targets)
      if (t.schema.find(form)) owners.push_back(&t);
    if (owners.size() > 1) {
      std::string both, forms;
      for (const Target* t : owners) {
        both += (both.empty() ? "" : " and ") + std::string(t->kind) + " '" + t->name + "'";
        forms += (forms.empty() ? "" : " or ") + std::string(t->kind) + "." + form;
      }
      throw std::invalid_argument("setting '" + form + "' is ambiguous: both " + both +
                                  " declare it; write " + forms);
    }
    if (owners.size() == 1) {
      place(*owners.front(), form, value, form);
      continue;
    }
    std::vector<std::string> known;
    for (const Target& t : targets)
      for (const Setting& s : t.schema.settings()) known.push_back(s.key);
    std::string hint = did_you_mean(form, known);
    if (hint.empty()) hint = elsewhere(plugins, form);
    throw std::invalid_argument("setting '" + form + "' belongs to none of problem '" +
                                spec.problem + "', stepper '" + spec.stepper + "' and backend '" +
                                spec.backend + "'" + hint + " (see `tvsolve list`)");
  }
}

RunParts make_run(const Plugins& plugins, const RunSpec& spec) {
  std::string why;
  if (!spec.options.IsValid(&why)) throw std::invalid_argument(why);
  RunParts parts;
  const BackendMaker backend = plugins.backend(spec.backend, spec.backend_settings);
  try {
    parts.problem = plugins.problem(spec.problem, spec.problem_settings, backend);
  } catch (const OutOfMemory&) {
    throw;
  } catch (const std::bad_alloc& e) {  // what ran out, for the one line that reports it
    std::string settings;
    for (const auto& [key, value] : spec.problem_settings.entries())
      settings += (settings.empty() ? " with " : ", ") + key + "=" + value;
    throw OutOfMemory("out of memory (" + std::string(e.what()) + ") making problem '" +
                      spec.problem + "'" + settings);
  }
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
