#include "tvsolve/report/summary_json.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/report/json.hpp"
#include "tvsolve/run_description.hpp"
#include "tvsolve/version.hpp"

#include <sstream>

namespace tvsolve::report {
namespace {

// A plugin's settings, typed as its schema declares them.
std::string json_settings(const Schema& schema, const Config& config) {
  std::string out = "{";
  for (const auto& [key, value] : config.entries()) {
    const Setting* s = schema.find(key);
    std::string v = json_string(value);
    if (s && s->type == SettingType::Real) v = json_number(parse_double(value, key));
    if (s && s->type == SettingType::Integer) v = std::to_string(parse_integer(value, key));
    if (s && s->type == SettingType::RealList) v = json_numbers(parse_doubles(value, key));
    if (s && s->type == SettingType::Bool) v = bool_text(parse_bool(value, key));
    out += (out.size() > 1 ? ", " : "") + json_string(key) + ": " + v;
  }
  return out + "}";
}

// A field's value in the JSON type of its kind; an unset field is null.
std::string json_value(const RunField& f, const Experiment& e, const Plugins& plugins) {
  if (!f.given(e) && f.kind != FieldKind::Flag) return "null";
  const FieldValue v = f.get(e);
  switch (f.kind) {
    case FieldKind::Text: return json_string(v.text);
    case FieldKind::Real: return json_number(v.real);
    case FieldKind::Count: return std::to_string(v.count);
    case FieldKind::Flag: return v.flag ? "true" : "false";
    case FieldKind::Reals: return json_numbers(v.reals);
    case FieldKind::Texts: {
      std::string out = "[";
      for (std::size_t i = 0; i < v.texts.size(); ++i)
        out += (i ? ", " : "") + json_string(v.texts[i]);
      return out + "]";
    }
    case FieldKind::Settings: return json_settings(plugin_schema(plugins, e, f.plugin), v.settings);
  }
  return "null";
}

}  // namespace

std::string experiment_json(const Experiment& e, const Plugins& plugins,
                            const std::string& indent) {
  std::string out = "{";
  const char* comma = "\n";
  for (const RunField& f : run_fields()) {
    out += comma + indent + "  " + json_string(f.key) + ": " + json_value(f, e, plugins);
    comma = ",\n";
  }
  return out + "\n" + indent + "}";
}

std::string summary_json(const Experiment& e, const Summary& s, const Plugins& plugins) {
  TextStream out;
  out << "{\n"
      << "  \"tvsolve_version\": " << json_string(kVersion) << ",\n"
      << "  \"status\": " << json_string(to_string(s.status)) << ",\n"
      << "  \"exit_code\": " << process_exit_code(s.status) << ",\n"
      << "  \"message\": " << json_string(s.message) << ",\n"
      << "  \"mssre\": " << json_number(s.mssre) << ",\n"
      << "  \"window\": " << json_numbers({s.window.t_begin, s.window.t_end}) << ",\n"
      << "  \"window_samples\": " << s.window_samples << ",\n"
      << "  \"actpu\": " << json_number(s.actpu) << ",\n"
      << "  \"wall_seconds\": " << json_number(s.wall_seconds) << ",\n"
      << "  \"samples\": " << s.samples << ",\n"
      << "  \"steps\": " << s.steps << ",\n"
      << "  \"solver_iterations\": " << s.solver_iterations << ",\n"
      << "  \"max_solver_iterations\": " << s.max_solver_iterations << ",\n"
      << "  \"disturbance\": " << json_string(s.disturbance) << ",\n"
      << "  \"parameters\": " << experiment_json(e, plugins, "  ") << "\n"
      << "}\n";
  return out.str();
}

}  // namespace tvsolve::report
