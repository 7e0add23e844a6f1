#include "tvsolve/experiments/study.hpp"

#include <stdexcept>

namespace tvsolve::experiments {

void assign_study_settings(const Plugins& plugins, StudyOptions& o, const Config& flat) {
  const Schema& problem = plugins.problems.schema(o.problem);
  const Schema& backend = plugins.backends.schema(o.backend);
  auto a_gain = [&](const std::string& key) {
    for (const std::string& s : o.steppers)
      if (plugins.steppers.schema(s).find(key)) return true;
    return false;
  };
  for (const auto& [form, value] : flat.entries()) {
    const std::size_t dot = form.find('.');
    const std::string kind = dot == std::string::npos ? "" : form.substr(0, dot);
    const std::string key = kind.empty() ? form : form.substr(dot + 1);
    const bool to_problem = kind == "problem" || (kind.empty() && problem.find(key));
    const bool to_backend = kind == "backend" || (kind.empty() && !to_problem && backend.find(key));
    const bool to_gains = kind == "stepper" || (kind.empty() && !to_problem && !to_backend);
    if ((to_problem && !problem.find(key)) || (to_backend && !backend.find(key)) ||
        (to_gains && !a_gain(key))) {
      std::vector<std::string> known;
      for (const Setting& s : problem.settings()) known.push_back(s.key);
      for (const Setting& s : backend.settings()) known.push_back(s.key);
      for (const std::string& s : o.steppers)
        for (const Setting& g : plugins.steppers.schema(s).settings()) known.push_back(g.key);
      throw std::invalid_argument("setting '" + form + "' belongs to none of problem '" +
                                  o.problem + "', backend '" + o.backend +
                                  "' and the steppers of the study" + did_you_mean(key, known) +
                                  " (see `tvsolve list`)");
    }
    (to_problem ? o.problem_settings : to_backend ? o.backend_settings : o.gains).set(key, value);
  }
}

}  // namespace tvsolve::experiments
