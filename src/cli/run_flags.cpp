#include "run_flags.hpp"

#include "tvsolve/run_description.hpp"

namespace tvsolve::cli {

void RunFlags::add_to(CLI::App& cmd, bool outputs, const std::set<std::string>& skip) {
  const Experiment defaults;
  for (const RunField& f : run_fields()) {
    if (f.kind == FieldKind::Settings || (f.role == FieldRole::Output && !outputs) ||
        skip.count(f.key))
      continue;
    const std::string flag = "--" + f.key;
    if (f.kind == FieldKind::Flag) {
      cmd.add_flag(flag, flags_[f.key], f.help);
      continue;
    }
    for (const std::string& name : {f.key, f.long_flag}) {
      // `--plugin PATH`, the tool's, is loaded before the flags are made; here it is accepted.
      if (name.empty() || name == "plugins") continue;
      // Both names fill the same texts: given twice across them is "given twice".
      CLI::Option* option = cmd.add_option("--" + name, values_[f.key], f.help);
      if (f.kind != FieldKind::Texts) option->expected(1);
      if (f.key == "plugins") option->type_name("PATH");  // as the tool's own --plugin shows it
      if (f.given(defaults) && f.kind != FieldKind::Texts)
        option->default_str(field_text(f, f.get(defaults)).front());
      // The numbers are judged by the library's strict parsers before CLI11 sees them.
      if (f.kind == FieldKind::Real) option->check(finite_number());
      if (f.kind == FieldKind::Count) option->check(count_number());
    }
  }
}

Experiment RunFlags::resolve(const Plugins& plugins, const CLI::App& cmd, Experiment e) const {
  e = resolve_fields(cmd, std::move(e));
  e.spec.plugins = plugins.files;  // wherever they came from: --plugin, the environment, a file
  settings.check_clashes(cmd, plugins, e.spec);
  assign_settings(plugins, e.spec, settings.collect());
  return e;
}

Experiment RunFlags::resolve_fields(const CLI::App& cmd, Experiment e) const {
  for (const RunField& f : run_fields()) {
    const std::string flag = "--" + f.key;
    const std::string other = "--" + (f.long_flag.empty() ? f.key : f.long_flag);
    const bool ours = values_.count(f.key) || flags_.count(f.key);  // not a skipped field
    // The plugins come from the set they were loaded into (resolve), not from these texts.
    if (!ours || f.key == "plugins" || cmd.count(flag) + cmd.count(other) == 0) continue;
    const FieldValue v = f.kind == FieldKind::Flag ? parse_field_text(f, {"true"})
                                                   : parse_field_text(f, values_.at(f.key), flag);
    try {
      f.set(e, v);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(flag + ": " + error.what());
    }
  }
  return e;
}

RunSpec RunFlags::resolve_spec(const Plugins& plugins, const CLI::App& cmd, RunSpec base) const {
  Experiment e;
  e.spec = std::move(base);
  return resolve(plugins, cmd, std::move(e)).spec;
}

}  // namespace tvsolve::cli
