// `tvsolve list`: every registered plugin, by kind, with its settings.
#include "commands.hpp"

#include "tvsolve/builtin.hpp"

#include <iostream>

namespace tvsolve::cli {
namespace {

void print_schema(const Schema& schema) {
  if (schema.empty()) std::cout << "      (no settings)\n";
  for (const Setting& s : schema.settings()) {
    std::cout << "      " << s.key << " (" << to_string(s.type);
    if (s.type == SettingType::Choice) {
      std::string choices;
      for (const auto& c : s.choices) choices += (choices.empty() ? ": " : " | ") + c;
      std::cout << choices;
    } else if (s.type != SettingType::Text && s.range.text() != "any") {
      std::cout << " in " << s.range.text();
    }
    std::cout << ", default " << (s.default_text.empty() ? "none" : s.default_text) << ") — "
              << s.help << "\n";
  }
}

template <class R>
void print(const R& registry, const std::string& heading) {
  std::cout << heading << ":\n";
  for (const auto& name : registry.names()) {
    std::cout << "  " << name << " — " << registry.description(name) << "\n";
    print_schema(registry.schema(name));
  }
}

}  // namespace

void add_list_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd =
      app.add_subcommand("list", "list the registered problems, steppers, backends and noise models");
  cmd->callback([&exit_code] {
    const Plugins& plugins = builtin_plugins();
    print(plugins.problems, "problems (--problem NAME, settings --set KEY=VALUE)");
    print(plugins.steppers, "steppers (--stepper NAME, gains --set KEY=VALUE)");
    print(plugins.backends, "backends (--backend NAME, settings --set KEY=VALUE)");
    print(plugins.disturbances, "noise models (--noise NAME:V1,V2,... with the values in this order)");
    exit_code = 0;
  });
}

}  // namespace tvsolve::cli
