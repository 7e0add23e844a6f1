// Writing an Experiment as TOML that reads back to the same run (`tvsolve run … --dump`).
#include "tvsolve/experiment_file.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/run_description.hpp"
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
          c_snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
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
    case SettingType::Bool: return bool_text(parse_bool(text, s->key));  // a TOML boolean
    case SettingType::Text:
    case SettingType::Choice: return quoted(text);
  }
  return quoted(text);
}

// [TABLE] with the given settings, then the others as comments with their defaults.
void write_table(TextStream& out, const RunField& field, const Schema& schema,
                 const std::string& name, const Config& given) {
  out << "\n[" << field.key << "]  # of " << to_string(field.plugin) << " '" << name << "'\n";
  for (const auto& [key, value] : given.entries())
    out << key << " = " << setting_value(schema.find(key), value) << "\n";
  for (const Setting& s : schema.settings()) {
    if (given.has(s.key)) continue;
    out << "# " << s.key << " = "
        << (s.default_text.empty() ? std::string("(none)") : setting_value(&s, s.default_text))
        << "  # " << s.help << "\n";
  }
}

// A top-level field's value in the TOML type of its kind.
std::string toml_value(const RunField& field, const FieldValue& v) {
  switch (field.kind) {
    case FieldKind::Text: return quoted(v.text);
    case FieldKind::Real: return real(v.real);
    case FieldKind::Count:
      if (v.count > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        throw std::invalid_argument(field.key + " " + std::to_string(v.count) +
                                    " is beyond a TOML integer (at most 2^63 - 1)");
      return std::to_string(v.count);
    case FieldKind::Flag: return v.flag ? "true" : "false";
    case FieldKind::Reals: return reals(v.reals);
    case FieldKind::Texts: {
      std::string out = "[";
      for (std::size_t i = 0; i < v.texts.size(); ++i) out += (i ? ", " : "") + quoted(v.texts[i]);
      return out + "]";
    }
    case FieldKind::Settings: break;
  }
  throw std::logic_error("toml_value: a table");
}

}  // namespace

// Every field of the run's field list (run_description.hpp): the keys, then the tables.
std::string experiment_to_toml(const Experiment& described, const Plugins& plugins) {
  Experiment experiment = described;  // without plugins of its own: those of the set it was made with
  if (experiment.spec.plugins.empty()) experiment.spec.plugins = plugins.files;
  TextStream out;
  out << "# A tvsolve " << kVersion
      << " experiment (docs/toml.md); run it with `tvsolve run FILE`.\n";
  for (const RunField& f : run_fields()) {
    if (f.kind == FieldKind::Settings) continue;
    if (f.given(experiment))
      out << f.key << " = " << toml_value(f, f.get(experiment)) << "\n";
    else if (f.role == FieldRole::Description)
      out << "# " << f.key << " unset: " << f.help << "\n";
  }
  for (const RunField& f : run_fields())
    if (f.kind == FieldKind::Settings)
      write_table(out, f, plugin_schema(plugins, experiment, f.plugin),
                  plugin_name(experiment, f.plugin), f.get(experiment).settings);
  return out.str();
}

}  // namespace tvsolve
