#include "tvsolve/experiments/study.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/run_description.hpp"

#include <sstream>

#include <stdexcept>

namespace tvsolve::experiments {

RunSpec default_study_run() {
  RunSpec run;
  run.problem = "rotation2x2";
  run.gains = Config().set("theta", 0.25).set("eta", 0.25).set("a1", 1.0).set("a2", 0.25);
  return run;
}

void assign_study_settings(const Plugins& plugins, StudyOptions& o, const Config& flat) {
  const Schema& problem = plugins.problems.schema(o.run.problem);
  const Schema& backend = plugins.backends.schema(o.run.backend);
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
                                  o.run.problem + "', backend '" + o.run.backend +
                                  "' and the steppers of the study" + did_you_mean(key, known) +
                                  " (see `tvsolve list`)");
    }
    (to_problem   ? o.run.problem_settings
     : to_backend ? o.run.backend_settings
                  : o.run.gains)
        .set(key, value);
  }
}

const OptionsSchema<OrderStudyOptions>& order_study_settings() {
  static const OptionsSchema<OrderStudyOptions> settings = [] {
    OptionsSchema<OrderStudyOptions> s("study order");
    s.real("dt-max", &OrderStudyOptions::dt_max, "the largest dt of the ladder")
        .real("ratio", &OrderStudyOptions::ratio, "ratio between neighbouring dt, in (0, 1)")
        .integer("count", &OrderStudyOptions::count, "number of dt values, at least 5");
    return s;
  }();
  return settings;
}

const OptionsSchema<NoiseStudyOptions>& noise_study_settings() {
  static const OptionsSchema<NoiseStudyOptions> settings = [] {
    OptionsSchema<NoiseStudyOptions> s("study noise");
    s.real("dt", &NoiseStudyOptions::dt, "sampling period Delta")
        .text("noise-template", &NoiseStudyOptions::noise_template,
              "disturbance spec with {} for the magnitude: constant:{} | linear:{},0 | "
              "uniform:0,{} …")
        .real("magnitude-min", &NoiseStudyOptions::magnitude_min, "the smallest magnitude")
        .real("ratio", &NoiseStudyOptions::ratio, "ratio between neighbouring magnitudes, > 1")
        .integer("count", &NoiseStudyOptions::count, "number of magnitudes")
        .integer("seeds", &NoiseStudyOptions::seeds,
                 "random noise: seeds per magnitude (the worst is fitted)");
    return s;
  }();
  return settings;
}

const std::set<std::string>& study_unread_fields() {
  static const std::set<std::string> fields = {"stepper", "dt", "x0", "divergence-threshold",
                                                "divergence-growth"};
  return fields;
}

namespace {

template <class Options>
std::string command_line(const Plugins& plugins, const std::string& kind, const Options& o,
                         const OptionsSchema<Options>& ladder, const std::string& out) {
  Experiment e;
  e.spec = o.run;
  e.spec.gains = Config();  // those a stepper of the study takes: the others would be refused
  for (const auto& [key, value] : o.run.gains.entries())
    for (const std::string& stepper : o.steppers)
      if (plugins.steppers.schema(stepper).find(key)) e.spec.gains.set(key, value);
  std::set<std::string> unread;  // the flags of the fields a study refuses
  for (const RunField& f : run_fields())
    if (study_unread_fields().count(f.key)) unread.insert({"--" + f.key, "--" + f.long_flag});
  TextStream command;
  command << "tvsolve study " << kind;
  for (const std::string& flag : command_line_of(e))
    if (!unread.count(flag.substr(0, flag.find('=')))) command << ' ' << flag;
  for (const std::string& stepper : o.steppers) command << " --stepper " << stepper;
  const Config values = ladder.config(o);
  for (const Setting& setting : ladder.schema().settings())
    command << " --" << setting.key << ' ' << values.get_string(setting.key, "");
  command << " --out " << out << (o.name.empty() ? "" : " --name " + o.name);
  return command.str();
}

}  // namespace

std::string study_command_line(const Plugins& plugins, const OrderStudyOptions& options,
                               const std::string& out) {
  return command_line(plugins, "order", options, order_study_settings(), out);
}

std::string study_command_line(const Plugins& plugins, const NoiseStudyOptions& options,
                               const std::string& out) {
  return command_line(plugins, "noise", options, noise_study_settings(), out);
}

}  // namespace tvsolve::experiments
