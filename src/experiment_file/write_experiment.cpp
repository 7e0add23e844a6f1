// Writing an Experiment as TOML that reads back to the same run (`tvsolve run … --dump`).
#include "tvsolve/experiment_file.hpp"

#include "tvsolve/version.hpp"

#include <cstdint>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tvsolve {
namespace {

// A TOML basic string: quotes, backslashes and control characters escaped.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// A TOML float that reads back as exactly v ("10.0", not the integer "10").
std::string real(double v) {
  std::string text = format_number(v);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // "inf" and "nan" hold an n
  return text;
}

std::string reals(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + real(values[i]);
  return out + "]";
}

// A setting's value typed as its schema declares it.
std::string setting_value(const Setting* s, const std::string& text) {
  if (!s) return quoted(text);
  switch (s->type) {
    case SettingType::Real: return real(parse_double(text, s->key));
    case SettingType::Integer: return std::to_string(parse_integer(text, s->key));
    case SettingType::RealList: return reals(parse_doubles(text, s->key));
    case SettingType::Text:
    case SettingType::Choice: return quoted(text);
  }
  return quoted(text);
}

// [TABLE] with the given settings, then the others as comments with their defaults.
template <class R>
void write_table(std::ostringstream& out, const std::string& table, const R& registry,
                 const std::string& name, const Config& given) {
  const Schema& schema = registry.schema(name);
  out << "\n[" << table << "]  # of " << registry.kind() << " '" << name << "'\n";
  for (const auto& [key, value] : given.entries())
    out << key << " = " << setting_value(schema.find(key), value) << "\n";
  for (const Setting& s : schema.settings()) {
    if (given.has(s.key)) continue;
    out << "# " << s.key << " = "
        << (s.default_text.empty() ? std::string("(none)") : setting_value(&s, s.default_text))
        << "  # " << s.help << "\n";
  }
}

}  // namespace

std::string experiment_to_toml(const Experiment& experiment, const Plugins& plugins) {
  const RunSpec& spec = experiment.spec;
  const SimulateOptions& o = spec.options;
  const RunOutputs& outputs = experiment.outputs;
  if (spec.seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    throw std::invalid_argument("seed " + std::to_string(spec.seed) +
                                " is beyond a TOML integer (at most 2^63 - 1)");
  std::ostringstream out;
  out << "# A tvsolve " << kVersion
      << " experiment (docs/toml.md); run it with `tvsolve run FILE`.\n"
      << "problem = " << quoted(spec.problem) << "\n"
      << "stepper = " << quoted(spec.stepper) << "\n"
      << "backend = " << quoted(spec.backend) << "\n"
      << "dt = " << real(o.dt) << "\n"
      << "t0 = " << real(o.t0) << "\n"
      << "tf = " << real(o.tf) << "\n";
  if (o.window_set)
    out << "window = " << reals({o.window.t_begin, o.window.t_end}) << "\n";
  else
    out << "# window = [T0, T1]  # default: the second half of [t0, tf)\n";
  out << "noise = [";
  for (std::size_t i = 0; i < spec.noise.size(); ++i)
    out << (i ? ", " : "") << quoted(spec.noise[i]);
  out << "]\n"
      << "injection = " << quoted(to_string(o.injection)) << "\n"
      << "seed = " << spec.seed << "\n";
  if (!spec.x0.empty()) out << "x0 = " << reals(spec.x0) << "\n";
  if (!outputs.trace.empty()) out << "trace = " << quoted(outputs.trace) << "\n";
  if (outputs.trace_state) out << "trace-state = true\n";
  if (!outputs.json.empty()) out << "json = " << quoted(outputs.json) << "\n";
  if (!outputs.plot.empty()) out << "plot = " << quoted(outputs.plot) << "\n";
  write_table(out, "settings", plugins.problems, spec.problem, spec.problem_settings);
  write_table(out, "gains", plugins.steppers, spec.stepper, spec.gains);
  write_table(out, "backend-settings", plugins.backends, spec.backend, spec.backend_settings);
  return out.str();
}

}  // namespace tvsolve
