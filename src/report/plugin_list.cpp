#include "tvsolve/report/plugin_list.hpp"
#include "tvsolve/c_locale.hpp"

#include <sstream>

namespace tvsolve::report {
namespace {

void print_schema(std::ostream& out, const Schema& schema) {
  if (schema.empty()) out << "      (no settings)\n";
  for (const Setting& s : schema.settings()) {
    out << "      " << s.key << " (" << to_string(s.type);
    if (s.type == SettingType::Choice) {
      std::string choices;
      for (const auto& c : s.choices) choices += (choices.empty() ? ": " : " | ") + c;
      out << choices;
    } else if (s.type != SettingType::Text && s.type != SettingType::Bool &&
               s.range.text() != "any") {
      out << " in " << s.range.text();
    }
    out << ", default " << (s.default_text.empty() ? "none" : s.default_text) << ") — " << s.help
        << "\n";
  }
  for (const Rule& rule : schema.rules()) out << "      rule: " << rule.description << "\n";
}

template <class R>
void print(std::ostream& out, const R& registry, const std::string& heading) {
  out << heading << ":\n";
  for (const auto& name : registry.names()) {
    out << "  " << name << " — " << registry.description(name) << "\n";
    print_schema(out, registry.schema(name));
  }
}

}  // namespace

std::string plugin_list_text(const Plugins& plugins, const PluginListHeadings& headings) {
  TextStream out;
  print(out, plugins.problems, headings.problems);
  print(out, plugins.steppers, headings.steppers);
  print(out, plugins.backends, headings.backends);
  print(out, plugins.disturbances, headings.disturbances);
  return out.str();
}

}  // namespace tvsolve::report
