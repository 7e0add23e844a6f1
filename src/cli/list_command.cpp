// `tvsolve list`: every registered plugin, by kind.
#include "commands.hpp"

#include "tvsolve/builtin.hpp"

#include <iostream>

namespace tvsolve::cli {
namespace {

template <class T>
void print(const Registry<T>& registry) {
  std::cout << registry.kind() << "s:\n";
  for (const auto& name : registry.names())
    std::cout << "  " << name << " — " << registry.description(name) << "\n";
}

}  // namespace

void add_list_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("list", "list the registered problems, steppers and backends");
  cmd->callback([&exit_code] {
    print(builtin_problems());
    print(builtin_steppers());
    print(builtin_backends());
    std::cout << "noise specs: zero, constant:C, linear:LAMBDA,V, uniform:CENTER,HALFWIDTH, "
                 "gaussian:MEAN,SIGMA, harmonic:AMP,FREQ\n";
    exit_code = 0;
  });
}

}  // namespace tvsolve::cli
