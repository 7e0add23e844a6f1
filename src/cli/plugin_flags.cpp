#include "plugin_flags.hpp"

#include "tvsolve/run_description.hpp"

#include <set>
#include <stdexcept>

namespace tvsolve::cli {

void PluginFlags::add_to(CLI::App& cmd, const Plugins& plugins) {
  cmd.add_option("--set", set_,
                 "KEY=VALUE for a problem, stepper or backend setting (KEY or problem.KEY, "
                 "stepper.KEY, backend.KEY), repeatable")
      ->group("Plugin settings");
  for (const auto& [key, owners] : setting_keys(plugins)) {
    const std::string flag = "--" + key;
    if (cmd.get_option_no_throw(flag) != nullptr) {  // the command's own: --seed is the noise's
      clashes_.insert(key);
      continue;
    }
    std::string help = "setting of ";
    for (const auto& o : owners) help += (help.size() > 11 ? ", " : "") + o;
    cmd.add_option(flag, flags_[key], help)->group("Plugin settings")->expected(1);
  }
}

Config PluginFlags::collect() const {
  Config out;
  auto put = [&out](const std::string& key, const std::string& value, const std::string& form) {
    if (out.has(key))
      throw std::invalid_argument("setting '" + key + "' is given twice (" + form +
                                  "); give it once");
    out.set(key, value);
  };
  for (const std::string& s : set_) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--set '" + s + "': expected KEY=VALUE");
    put(s.substr(0, eq), s.substr(eq + 1), "--set " + s);
  }
  for (const auto& [key, values] : flags_)
    for (const std::string& v : values) put(key, v, "--" + key + " " + v);
  return out;
}

void PluginFlags::check_clashes(const CLI::App& cmd, const Plugins& plugins,
                                const RunSpec& spec) const {
  const Config given = collect();
  for (const std::string& key : clashes_) {
    if (cmd.count("--" + key) == 0) continue;
    // The setting given in another form (--set seed=1, --problem.seed): --KEY is the option.
    bool setting_given = given.has(key);
    for (const char* kind : {"problem.", "stepper.", "backend."})
      setting_given = setting_given || given.has(kind + key);
    if (setting_given) continue;
    const RunField* field = find_run_field(key);
    const std::string option_form = field && !field->long_flag.empty()
                                        ? ", --" + field->long_flag + " for the option"
                                        : "";
    for (const std::string& owner : settings_owners(plugins, spec, key))
      throw std::invalid_argument("--" + key + " is both an option of `" + cmd.get_name() +
                                  "` and a setting of " + owner + ": write --" +
                                  owner.substr(0, owner.find(' ')) + "." + key +
                                  " for the setting" + option_form);
  }
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          parse_double(text, "");
        } catch (const std::invalid_argument& e) {
          return std::string(e.what()).substr(2);  // CLI11 puts the flag's name before it
        }
        return std::string();
      },
      "NUMBER", "finite number");
}

CLI::Validator count_number(std::uint64_t most) {
  return CLI::Validator(
      [most](std::string& text) {
        std::uint64_t value = 0;
        const std::string fault = count_fault(text, most, value);
        // Canonical digits for CLI11, whose own conversion reads "010" as octal.
        if (fault.empty()) text = std::to_string(value);
        return fault;
      },
      "COUNT", "count");
}

}  // namespace tvsolve::cli
