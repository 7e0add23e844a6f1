#include "tvsolve/run_description.hpp"

#include "tvsolve/printable.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace tvsolve {
namespace {

using E = Experiment;
using V = FieldValue;

V text_value(std::string text) {
  V v;
  v.text = std::move(text);
  return v;
}
V real_value(double real) {
  V v;
  v.real = real;
  return v;
}
V reals_value(std::vector<double> reals) {
  V v;
  v.reals = std::move(reals);
  return v;
}
V flag_value(bool flag) {
  V v;
  v.flag = flag;
  return v;
}
V settings_value(const Config& settings) {
  V v;
  v.settings = settings;
  return v;
}

bool always(const E&) { return true; }

// Fields bound to one member.
RunField name_field(std::string key, PluginKind plugin, std::string help,
                    std::string RunSpec::*member) {
  return {std::move(key), FieldKind::Text, FieldRole::Description, plugin, std::move(help), always,
          [member](const E& e) { return text_value(e.spec.*member); },
          [member](E& e, const V& v) { e.spec.*member = v.text; }, ""};
}
RunField output_path(std::string key, std::string help, std::string RunOutputs::*member) {
  return {std::move(key), FieldKind::Text, FieldRole::Output, PluginKind::None, std::move(help),
          [member](const E& e) { return !(e.outputs.*member).empty(); },
          [member](const E& e) { return text_value(e.outputs.*member); },
          [member](E& e, const V& v) {
            if (v.text.empty()) throw std::invalid_argument("the path is empty");
            e.outputs.*member = v.text;
          }, ""};
}
// What one number of the run's options must be whatever the others are (nan, dt = 0): refused
// where it is given, so that a surface can say where (a TOML file's line and column). What
// depends on several (tf > t0, a window inside the run) is SimulateOptions::IsValid's, once
// every surface has given its values (a flag may complete a file).
using RealCheck = bool (*)(double);
bool finite(double v) { return std::isfinite(v); }
bool positive(double v) { return v > 0; }
bool finite_positive(double v) { return std::isfinite(v) && v > 0; }
bool growth_factor(double v) { return v == 0 || (std::isfinite(v) && v >= 1); }

RunField real_field(std::string key, std::string help, double SimulateOptions::*member,
                    RealCheck check, const char* rule) {
  const std::string name = key;
  return {std::move(key), FieldKind::Real, FieldRole::Description, PluginKind::None,
          std::move(help), always,
          [member](const E& e) { return real_value(e.spec.options.*member); },
          [member, check, rule, name](E& e, const V& v) {
            if (!check(v.real))
              throw std::invalid_argument(name + " = " + format_number(v.real) + " " + rule);
            e.spec.options.*member = v.real;
          }, ""};
}
RunField settings_field(std::string key, PluginKind plugin, std::string help,
                        Config RunSpec::*member) {
  return {std::move(key), FieldKind::Settings, FieldRole::Description, plugin, std::move(help),
          always, [member](const E& e) { return settings_value(e.spec.*member); },
          [member](E& e, const V& v) { e.spec.*member = v.settings; }, ""};
}

// Every text of a description must be UTF-8: the TOML file --dump writes and the JSON summary
// can hold nothing else (a path of other bytes would be written and then not read back).
std::function<void(E&, const V&)> utf8_only(std::function<void(E&, const V&)> set) {
  return [set = std::move(set)](E& e, const V& v) {
    const auto check = [](const std::string& text) {
      if (!valid_utf8(text))
        throw std::invalid_argument("'" + printable(text) +
                                    "' is not valid UTF-8, which an experiment file and the JSON "
                                    "summary cannot hold");
    };
    check(v.text);
    for (const std::string& text : v.texts) check(text);
    for (const auto& [key, value] : v.settings.entries()) check(key), check(value);
    set(e, v);
  };
}

std::vector<RunField> make_fields() {
  const auto D = FieldRole::Description;
  std::vector<RunField> f;
  // First: the plugins are loaded before any name is looked up. Its flag is the tool's
  // `--plugin PATH`, read before the flags are made (plugin_arguments).
  f.push_back({"plugins", FieldKind::Texts, D, PluginKind::None,
               "load the plugin file PATH (repeatable; before or after the command)",
               [](const E& e) { return !e.spec.plugins.empty(); },
               [](const E& e) {
                 V v;
                 v.texts = e.spec.plugins;
                 return v;
               },
               [](E& e, const V& v) { e.spec.plugins = v.texts; }, "plugin"});
  f.push_back(name_field("problem", PluginKind::Problem, "problem name (see `tvsolve list`)", &RunSpec::problem));
  f.push_back(name_field("stepper", PluginKind::Stepper, "stepper name (see `tvsolve list`)", &RunSpec::stepper));
  f.push_back(name_field("backend", PluginKind::Backend,
                         "pseudo-inverse backend (see `tvsolve list`)", &RunSpec::backend));
  f.push_back(real_field("dt", "sampling period Delta (s)", &SimulateOptions::dt, finite_positive,
                         "must be > 0"));
  f.push_back(real_field("t0", "first sample time", &SimulateOptions::t0, finite, "must be finite"));
  f.push_back(real_field("tf", "samples k = 0, 1, ... while t_k < tf", &SimulateOptions::tf, finite,
                         "must be finite"));
  f.push_back({"window", FieldKind::Reals, D, PluginKind::None,
               "MSSRE window T0,T1 (default: second half of the run)",
               [](const E& e) { return e.spec.options.window_set; },
               [](const E& e) {
                 const Window& w = e.spec.options.window;
                 return reals_value({w.t_begin, w.t_end});
               },
               [](E& e, const V& v) {
                 if (v.reals.size() != 2)
                   throw std::invalid_argument("expected T0,T1, got " +
                                               std::to_string(v.reals.size()) + " numbers");
                 if (!(std::isfinite(v.reals[0]) && std::isfinite(v.reals[1]) &&
                       v.reals[1] > v.reals[0]))
                   throw std::invalid_argument("window [" + format_number(v.reals[0]) + ", " +
                                               format_number(v.reals[1]) + ") is empty");
                 e.spec.options.window = Window{v.reals[0], v.reals[1]};
                 e.spec.options.window_set = true;
               }, ""});
  f.push_back({"noise", FieldKind::Texts, D, PluginKind::None,
               "disturbance spec, repeatable and summed, e.g. constant:200 (see `tvsolve list`)",
               always,
               [](const E& e) {
                 V v;
                 v.texts = e.spec.noise;
                 return v;
               },
               [](E& e, const V& v) { e.spec.noise = v.texts; }, ""});
  f.push_back({"injection", FieldKind::Text, D, PluginKind::None,
               "how noise enters the update: scaled (Delta*omega, default) | raw (omega) | squared "
               "(Delta^2*omega)", always,
               [](const E& e) { return text_value(to_string(e.spec.options.injection)); },
               [](E& e, const V& v) { e.spec.options.injection = parse_noise_injection(v.text); }, ""});
  f.push_back({"seed", FieldKind::Count, D, PluginKind::None, "seed of the random noise", always,
               [](const E& e) {
                 V v;
                 v.count = e.spec.seed;
                 return v;
               },
               [](E& e, const V& v) { e.spec.seed = v.count; }, "noise.seed"});
  f.push_back({"x0", FieldKind::Reals, D, PluginKind::None,
               "initial state, comma-separated (default: the problem's)",
               [](const E& e) { return !e.spec.x0.empty(); },
               [](const E& e) { return reals_value(e.spec.x0); },
               [](E& e, const V& v) { e.spec.x0 = v.reals; }, ""});
  f.push_back(real_field("divergence-threshold",
                         "a residual above this (or non-finite) stops the run as diverged",
                         &SimulateOptions::divergence_threshold, positive, "must be > 0"));
  f.push_back(real_field("divergence-growth",
                         "so does a residual above this many times the problem's scale, the "
                         "larger of |f(x0, t0)| and |f(0, t0)| (0: no such rule)",
                         &SimulateOptions::divergence_growth, growth_factor,
                         "must be 0 (no such rule) or a finite number >= 1"));
  f.push_back(output_path("trace", "write the trace as CSV (k,t,residual,iterations per sample)",
                          &RunOutputs::trace));
  f.push_back({"trace-state", FieldKind::Flag, FieldRole::Output, PluginKind::None,
               "also write x_k in the trace", [](const E& e) { return e.outputs.trace_state; },
               [](const E& e) { return flag_value(e.outputs.trace_state); },
               [](E& e, const V& v) { e.outputs.trace_state = v.flag; }, ""});
  f.push_back(output_path("json", "write the summary and the parameters as JSON",
                          &RunOutputs::json));
  f.push_back(output_path(
      "plot", "draw the residual against t (and a tracking problem's path): FILE.png | .svg",
      &RunOutputs::plot));
  f.push_back(settings_field("settings", PluginKind::Problem, "the problem's settings",
                             &RunSpec::problem_settings));
  f.push_back(settings_field("gains", PluginKind::Stepper, "the stepper's gains", &RunSpec::gains));
  f.push_back(settings_field("backend-settings", PluginKind::Backend, "the backend's settings",
                             &RunSpec::backend_settings));
  for (RunField& field : f) field.set = utf8_only(std::move(field.set));
  return f;
}

bool parse_flag(const std::string& text, const std::string& key) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  throw std::invalid_argument(key + ": '" + text + "' is neither true nor false");
}

std::string joined(const std::vector<double>& values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : ",") + format_number(v);
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

const std::vector<RunField>& run_fields() {
  static const std::vector<RunField> fields = make_fields();
  return fields;
}

const RunField* find_run_field(const std::string& key) {
  for (const RunField& f : run_fields())
    if (f.key == key) return &f;
  return nullptr;
}

std::vector<std::string> run_field_keys() {
  std::vector<std::string> keys;
  for (const RunField& f : run_fields()) keys.push_back(f.key);
  return keys;
}

const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::Problem: return "problem";
    case PluginKind::Stepper: return "stepper";
    case PluginKind::Backend: return "backend";
    case PluginKind::None: break;
  }
  return "plugin";
}

const std::string& plugin_name(const Experiment& e, PluginKind kind) {
  switch (kind) {
    case PluginKind::Problem: return e.spec.problem;
    case PluginKind::Stepper: return e.spec.stepper;
    case PluginKind::Backend: return e.spec.backend;
    case PluginKind::None: break;
  }
  throw std::logic_error("plugin_name: no plugin kind");
}

const Schema& plugin_schema(const Plugins& plugins, const Experiment& e, PluginKind kind) {
  const std::string& name = plugin_name(e, kind);
  switch (kind) {
    case PluginKind::Problem: return plugins.problems.schema(name);
    case PluginKind::Stepper: return plugins.steppers.schema(name);
    case PluginKind::Backend: return plugins.backends.schema(name);
    case PluginKind::None: break;
  }
  throw std::logic_error("plugin_schema: no plugin kind");
}

void check_plugin_name(const Plugins& plugins, PluginKind kind, const std::string& name) {
  Experiment e;
  if (kind == PluginKind::Problem) e.spec.problem = name;
  if (kind == PluginKind::Stepper) e.spec.stepper = name;
  if (kind == PluginKind::Backend) e.spec.backend = name;
  (void)plugin_schema(plugins, e, kind);  // the registry's message names the nearest one
}

FieldValue parse_field_text(const RunField& field, const std::vector<std::string>& items,
                            const std::string& what) {
  const std::string& name = what.empty() ? field.key : what;
  if (field.kind == FieldKind::Settings)
    throw std::logic_error("field '" + field.key + "' is not carried as text");
  V v;
  if (field.kind == FieldKind::Texts) {
    v.texts = items;
    return v;
  }
  if (items.size() != 1)
    throw std::invalid_argument(name + " is given " + std::to_string(items.size()) +
                                " times; give it once");
  const std::string& text = items.front();
  switch (field.kind) {
    case FieldKind::Text: v.text = text; break;
    case FieldKind::Real: v.real = parse_double(text, name); break;
    case FieldKind::Count: v.count = parse_count(text, name); break;
    case FieldKind::Flag: v.flag = parse_flag(text, name); break;
    case FieldKind::Reals: v.reals = parse_doubles(text, name); break;
    case FieldKind::Texts:
    case FieldKind::Settings: break;
  }
  return v;
}

std::vector<std::string> field_text(const RunField& field, const FieldValue& v) {
  switch (field.kind) {
    case FieldKind::Text: return {v.text};
    case FieldKind::Real: return {format_number(v.real)};
    case FieldKind::Count: return {std::to_string(v.count)};
    case FieldKind::Flag: return {v.flag ? "true" : "false"};
    case FieldKind::Reals: return {joined(v.reals)};
    case FieldKind::Texts: return v.texts;
    case FieldKind::Settings: break;
  }
  throw std::logic_error("field '" + field.key + "' is not carried as text");
}

std::vector<std::string> command_line_of(const Experiment& e) {
  std::vector<std::string> args;
  for (const RunField& f : run_fields()) {
    if (!f.given(e)) continue;
    const FieldValue v = f.get(e);
    if (f.kind == FieldKind::Settings) {
      for (const auto& [key, value] : v.settings.entries())
        args.push_back("--set=" + std::string(to_string(f.plugin)) + "." + key + "=" + value);
    } else if (f.kind == FieldKind::Flag) {
      args.push_back("--" + f.key);
    } else {
      // --KEY=VALUE, so that a value starting with '-' is not taken for a flag; the namespaced
      // flag where there is one, which no plugin setting can clash with
      const std::string flag = "--" + (f.long_flag.empty() ? f.key : f.long_flag);
      for (const std::string& text : field_text(f, v)) args.push_back(flag + "=" + text);
    }
  }
  return args;
}

bool same_value(const RunField& field, const FieldValue& a, const FieldValue& b) {
  switch (field.kind) {
    case FieldKind::Text: return a.text == b.text;
    case FieldKind::Real: return same_bits(a.real, b.real);
    case FieldKind::Count: return a.count == b.count;
    case FieldKind::Flag: return a.flag == b.flag;
    case FieldKind::Reals:
      if (a.reals.size() != b.reals.size()) return false;
      for (std::size_t i = 0; i < a.reals.size(); ++i)
        if (!same_bits(a.reals[i], b.reals[i])) return false;
      return true;
    case FieldKind::Texts: return a.texts == b.texts;
    case FieldKind::Settings: return a.settings.entries() == b.settings.entries();
  }
  return false;
}

std::string first_difference(const Experiment& a, const Experiment& b, bool outputs_too) {
  for (const RunField& f : run_fields()) {
    if (f.role == FieldRole::Output && !outputs_too) continue;
    const bool given = f.given(a);
    if (given != f.given(b) || (given && !same_value(f, f.get(a), f.get(b)))) return f.key;
  }
  return "";
}

}  // namespace tvsolve
