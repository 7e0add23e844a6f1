// Reading a TOML experiment file into an Experiment: every key mirrors a flag
// of `tvsolve run`, every error names the place in the file.
#include "tvsolve/experiment_file.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/input_file.hpp"
#include "tvsolve/plugin_loader.hpp"
#include "tvsolve/run_description.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace tvsolve {
namespace {

class Reader {
 public:
  // `folder`: where the file lies, which its plugin paths are relative to ("": the working one).
  // `complete`: what completes the file's run before the rules across values (read_run).
  Reader(std::string source, const Plugins& plugins, std::string folder = "",
         ExperimentCompletion complete = {})
      : source_(std::move(source)),
        plugins_(plugins),
        folder_(std::move(folder)),
        complete_(std::move(complete)) {}

  // The files of `plugins = [...]` as paths to open, each with its node.
  std::vector<std::pair<std::string, const toml::node*>> plugin_files(const toml::table& root) const {
    std::vector<std::pair<std::string, const toml::node*>> out;
    const toml::node* node = root.get("plugins");
    if (!node) return out;
    const toml::array* array = node->as_array();
    if (!array) fail(node, "plugins: expected an array of paths, got " + type_name(*node));
    for (const toml::node& item : *array) {
      const std::filesystem::path given = text(item, "plugins");
      out.emplace_back(given.is_absolute() || folder_.empty()
                           ? given.string()
                           : (std::filesystem::path(folder_) / given).string(),
                       &item);
    }
    return out;
  }

  // Loads the files of `plugins = [...]` into `into`, a refusal placed at its path.
  void load_plugins(const toml::table& root, Plugins& into) const {
    for (const auto& [file, node] : plugin_files(root)) {
      try {
        load_plugin(into, file);
      } catch (const std::invalid_argument& e) {
        fail(node, std::string("plugins: ") + e.what());
      }
    }
  }

  // The files of `plugins = [...]` must be in the set already (read_experiment_file's callers
  // with a set they cannot grow: load them first, or call load_experiment_file).
  void check_plugins_loaded(const toml::table& root) const {
    for (const auto& [file, node] : plugin_files(root)) {
      std::error_code error;
      const std::string canonical = std::filesystem::canonical(file, error).string();
      if (error || std::find(plugins_.files.begin(), plugins_.files.end(), canonical) ==
                       plugins_.files.end())
        fail(node, "plugins: '" + file + "' is not loaded into this plugin set (load it first, "
                   "or read the file with load_experiment_file)");
    }
  }

  // "SOURCE:LINE:COLUMN: what" for a node (or the file alone when it has no place).
  [[noreturn]] void fail(const toml::node* at, const std::string& what) const {
    fail_at(at ? at->source() : toml::source_region{}, what);
  }
  [[noreturn]] void fail_at(const toml::source_region& at, const std::string& what) const {
    TextStream out;
    out << source_;
    if (at.begin.line > 0) out << ':' << at.begin.line << ':' << at.begin.column;
    throw std::invalid_argument(out.str() + ": " + what);
  }

  // True when `check` throws no std::invalid_argument.
  template <typename Check>
  static bool passes(Check check) {
    try {
      check();
      return true;
    } catch (const std::invalid_argument&) {
      return false;
    }
  }

  static std::string type_name(const toml::node& node) {
    switch (node.type()) {
      case toml::node_type::string: return "text";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a number";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date or time";
    }
  }

  std::string text(const toml::node& node, const std::string& key) const {
    if (!node.is_string()) fail(&node, key + ": expected text in quotes, got " + type_name(node));
    return node.as_string()->get();
  }

  double number(const toml::node& node, const std::string& key) const {
    if (node.is_integer()) return static_cast<double>(node.as_integer()->get());
    if (node.is_floating_point()) return node.as_floating_point()->get();
    fail(&node, key + ": expected a number, got " + type_name(node));
  }

  std::vector<double> numbers(const toml::node& node, const std::string& key) const {
    const toml::array* array = node.as_array();
    if (!array) fail(&node, key + ": expected an array of numbers, got " + type_name(node));
    std::vector<double> out;
    for (const toml::node& item : *array) out.push_back(number(item, key));
    return out;
  }

  bool boolean(const toml::node& node, const std::string& key) const {
    if (!node.is_boolean()) fail(&node, key + ": expected true or false, got " + type_name(node));
    return node.as_boolean()->get();
  }

  std::uint64_t count(const toml::node& node, const std::string& key) const {
    if (!node.is_integer()) fail(&node, key + ": expected an integer >= 0, got " + type_name(node));
    const std::int64_t v = node.as_integer()->get();
    if (v < 0) fail(&node, key + ": expected an integer >= 0, got " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
  }

  // A string or an array of strings.
  std::vector<std::string> texts(const toml::node& node, const std::string& key) const {
    if (node.is_string()) return {node.as_string()->get()};
    const toml::array* array = node.as_array();
    if (!array) fail(&node, key + ": expected text or an array of texts, got " + type_name(node));
    std::vector<std::string> out;
    for (const toml::node& item : *array) out.push_back(text(item, key));
    return out;
  }

  // A setting's value as the text a Config holds: numbers exactly, lists comma-separated.
  std::string setting_text(const toml::node& node, const std::string& key) const {
    if (node.is_string()) return node.as_string()->get();
    if (node.is_integer()) return std::to_string(node.as_integer()->get());
    if (node.is_floating_point()) return format_number(node.as_floating_point()->get());
    if (node.is_boolean()) return node.as_boolean()->get() ? "true" : "false";
    if (node.is_array()) return joined(numbers(node, key));
    fail(&node, key + ": expected a number, text or an array of numbers, got " + type_name(node));
  }

  // A list of numbers as a Config holds it: comma-separated, each exactly.
  static std::string joined(const std::vector<double>& values) {
    std::string out;
    for (double v : values) out += (out.empty() ? "" : ",") + format_number(v);
    return out;
  }

  static std::string canonical_text(const Setting& setting, const std::string& text) {
    switch (setting.type) {
      case SettingType::Real: return format_number(parse_double(text, setting.key));
      case SettingType::Integer: return std::to_string(parse_integer(text, setting.key));
      case SettingType::RealList: return joined(parse_doubles(text, setting.key));
      case SettingType::Bool: return bool_text(parse_bool(text, setting.key));
      case SettingType::Text:
      case SettingType::Choice: return text;
    }
    return text;
  }

  // A table of settings, checked against the schema of the plugin it belongs to.
  Config settings(const toml::node& node, const std::string& table, const Schema& schema,
                  const std::string& owner) const {
    const toml::table* t = node.as_table();
    if (!t) fail(&node, table + ": expected a table [" + table + "], got " + type_name(node));
    Config config;
    for (const auto& [key, value] : *t) {
      const std::string k(key.str());
      config.set(k, setting_text(value, "[" + table + "] " + k));
      try {  // the value alone; the rules across the table's values once all are read
        schema.check_values(Config().set(k, config.get_string(k, "")), owner);
      } catch (const std::invalid_argument& e) {
        fail_at(schema.find(k) ? value.source() : key.source(), "[" + table + "] " + e.what());
      }
      // A typed setting is held in its one canonical text (a real given as the integer
      // 52222222222222221 as 5.222222222222222e+16, an integer given as "05" as 5), so that
      // the file experiment_to_toml writes reads back as the same text.
      if (const Setting* setting = schema.find(k))
        config.set(k, canonical_text(*setting, config.get_string(k, "")));
    }
    try {
      schema.check(config, owner);
    } catch (const std::invalid_argument& e) {
      // Placed at the value whose leaving out satisfies the rule, else at the table.
      const toml::node* at = &node;
      for (const auto& [key, value] : *t) {
        Config without;
        for (const auto& [other, text] : config.entries())
          if (other != key.str()) without.set(other, text);
        if (passes([&] { schema.check(without, owner); })) at = &value;
      }
      fail(at, "[" + table + "] " + e.what());
    }
    return config;
  }

  // Why a top-level key is unknown: the nearest key, or the table a plugin setting belongs in.
  std::string unknown_key(const std::string& key, const Experiment& e) const {
    const std::string near = nearest_key(key, run_field_keys());
    if (!near.empty()) return " (did you mean '" + near + "'?)";
    for (const RunField& f : run_fields()) {
      if (f.kind != FieldKind::Settings) continue;
      const std::string& name = plugin_name(e, f.plugin);
      try {
        if (plugin_schema(plugins_, e, f.plugin).find(key))
          return " ('" + key + "' is a setting of " + to_string(f.plugin) + " '" + name +
                 "': put it under [" + f.key + "])";
      } catch (const std::invalid_argument&) {
      }
    }
    return "";
  }

  // A field's value from its node, in the TOML type of its kind.
  FieldValue value(const RunField& f, const toml::node& node, const Experiment& e) const {
    FieldValue v;
    switch (f.kind) {
      case FieldKind::Text: v.text = text(node, f.key); break;
      case FieldKind::Real: v.real = number(node, f.key); break;
      case FieldKind::Count: v.count = count(node, f.key); break;
      case FieldKind::Flag: v.flag = boolean(node, f.key); break;
      case FieldKind::Reals: v.reals = numbers(node, f.key); break;
      case FieldKind::Texts: v.texts = texts(node, f.key); break;
      case FieldKind::Settings: {
        const std::string owner = std::string(to_string(f.plugin)) + " '" + plugin_name(e, f.plugin) + "'";
        v.settings = settings(node, f.key, plugin_schema(plugins_, e, f.plugin), owner);
        break;
      }
    }
    return v;
  }

  // The file's run: each value, then the rules across values (tf > t0, a window inside the
  // run, x0's length) of the run `complete_` makes of it, each placed at the file's value whose
  // leaving out satisfies it.
  Experiment read_run(const toml::table& root) const {
    const Experiment e = completed(read_values(root));
    std::string why;
    if (!e.spec.options.IsValid(&why)) {
      const toml::node* at = culprit(root, [](const Experiment& without) {
        return without.spec.options.IsValid(nullptr);
      });
      if (!at) throw std::invalid_argument(why);  // the completion's doing, not the file's
      fail(at, why);
    }
    const toml::node* x0 = root.get("x0");
    if (x0 && e.spec.x0 == numbers(*x0, "x0")) check_x0_length(*x0, e);
    return e;
  }

  Experiment completed(Experiment e) const { return complete_ ? complete_(std::move(e)) : e; }

  // The value of `root` without which `holds` is true of the completed run (the last such in
  // the file, as `tf` in `t0 = 5` then `tf = 1`), else nullptr (the file as a whole).
  template <typename Holds>
  const toml::node* culprit(const toml::table& root, Holds holds) const {
    const toml::node* at = nullptr;
    const auto later = [](const toml::source_position& a, const toml::source_position& b) {
      return a.line != b.line ? a.line > b.line : a.column > b.column;
    };
    for (const auto& [key, value] : root) {
      toml::table without = root;
      without.erase(key);
      try {
        if (holds(completed(read_values(without))) &&
            (!at || later(value.source().begin, at->source().begin)))
          at = &value;
      } catch (const std::invalid_argument&) {
      }
    }
    return at;
  }

  // The file's x0 against the problem's unknowns: the problem is made to count them (the run
  // makes it again); any other refusal is left to the run, which names it. Not for a
  // distributed backend, whose problem is made by every rank together (the run refuses an x0).
  void check_x0_length(const toml::node& x0, const Experiment& e) const {
    try {
      if (plugins_.backend(e.spec.backend, e.spec.backend_settings)()->distributed()) return;
      (void)make_run(plugins_, e.spec);
    } catch (const std::invalid_argument& error) {
      const std::string what = error.what();
      if (what.rfind("x0", 0) == 0) fail(&x0, what);
    } catch (const std::exception&) {
    }
  }

  // Every key through the run's field list (run_description.hpp); the plugins' names first,
  // so that their tables are checked against the plugins they name.
  Experiment read_values(const toml::table& root) const {
    check_plugins_loaded(root);
    Experiment e;
    for (const bool tables : {false, true}) {
      if (tables) check_keys(root, e);  // once the plugins are named
      for (const RunField& f : run_fields()) {
        if ((f.kind == FieldKind::Settings) != tables) continue;
        const toml::node* node = root.get(f.key);
        if (!node) continue;
        const FieldValue v = value(f, *node, e);
        const bool names_plugin = f.kind == FieldKind::Text && f.plugin != PluginKind::None;
        try {
          if (names_plugin) check_plugin_name(plugins_, f.plugin, v.text);
          f.set(e, v);
        } catch (const std::invalid_argument& error) {
          fail(node, names_plugin ? std::string(error.what()) : f.key + ": " + error.what());
        }
      }
    }
    // The field's paths as loaded (canonical), not as written (relative to the file's folder).
    if (root.get("plugins")) e.spec.plugins.clear();
    for (const auto& [file, node] : plugin_files(root))
      e.spec.plugins.push_back(std::filesystem::canonical(file).string());
    check_noise(root, e);
    return e;
  }

  // Each disturbance spec against the plugin set, at its own place in the file.
  void check_noise(const toml::table& root, const Experiment& e) const {
    const toml::node* node = root.get("noise");
    if (!node) return;
    const toml::array* items = node->as_array();
    for (std::size_t i = 0; i < e.spec.noise.size(); ++i) {
      try {
        (void)plugins_.disturbance(e.spec.noise[i], e.spec.seed, static_cast<int>(i));
      } catch (const std::invalid_argument& error) {
        fail(items && i < items->size() ? items->get(i) : node, "noise: " + std::string(error.what()));
      }
    }
  }

  void check_keys(const toml::table& root, const Experiment& e) const {
    for (const auto& [key, node] : root) {
      const std::string k(key.str());
      if (!find_run_field(k)) fail_at(key.source(), "unknown key '" + k + "'" + unknown_key(k, e));
    }
  }

 private:
  std::string source_;
  const Plugins& plugins_;
  std::string folder_;
  ExperimentCompletion complete_;
};

toml::table parse_root(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    TextStream out;
    out << source << ':' << e.source().begin.line << ':' << e.source().begin.column << ": "
        << e.description();
    throw std::invalid_argument(out.str());
  }
}

std::string folder_of(const std::string& path) {
  return std::filesystem::path(path).parent_path().string();
}

}  // namespace

Experiment parse_experiment(const std::string& text, const std::string& source,
                            const Plugins& plugins) {
  return Reader(source, plugins).read_values(parse_root(text, source));
}

Experiment parse_experiment_run(const std::string& text, const std::string& source,
                                const Plugins& plugins, const ExperimentCompletion& complete) {
  return Reader(source, plugins, "", complete).read_run(parse_root(text, source));
}

Experiment read_experiment_file(const std::string& path, const Plugins& plugins) {
  const toml::table root = parse_root(read_file(path, kMaxExperimentBytes, "experiment file"), path);
  return Reader(path, plugins, folder_of(path)).read_values(root);
}

Experiment load_experiment_file(const std::string& path, Plugins& plugins,
                                const ExperimentCompletion& complete) {
  const toml::table root = parse_root(read_file(path, kMaxExperimentBytes, "experiment file"), path);
  Reader(path, plugins, folder_of(path)).load_plugins(root, plugins);
  return Reader(path, plugins, folder_of(path), complete).read_run(root);
}

}  // namespace tvsolve
