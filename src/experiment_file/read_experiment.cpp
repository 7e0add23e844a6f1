// Reading a TOML experiment file into an Experiment: every key mirrors a flag
// of `tvsolve run`, every error names the place in the file.
#include "tvsolve/experiment_file.hpp"

#include <toml++/toml.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace tvsolve {
namespace {

class Reader {
 public:
  Reader(std::string source, const Plugins& plugins)
      : source_(std::move(source)), plugins_(plugins) {}

  // "SOURCE:LINE:COLUMN: what" for a node (or the file alone when it has no place).
  [[noreturn]] void fail(const toml::node* at, const std::string& what) const {
    fail_at(at ? at->source() : toml::source_region{}, what);
  }
  [[noreturn]] void fail_at(const toml::source_region& at, const std::string& what) const {
    std::ostringstream out;
    out << source_;
    if (at.begin.line > 0) out << ':' << at.begin.line << ':' << at.begin.column;
    throw std::invalid_argument(out.str() + ": " + what);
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

  NoiseInjection injection(const toml::node& node) const {
    try {
      return parse_noise_injection(text(node, "injection"));
    } catch (const std::invalid_argument& e) {
      fail(&node, e.what());
    }
  }

  std::uint64_t seed(const toml::node& node) const {
    if (!node.is_integer()) fail(&node, "seed: expected an integer >= 0, got " + type_name(node));
    const std::int64_t v = node.as_integer()->get();
    if (v < 0) fail(&node, "seed: expected an integer >= 0, got " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
  }

  Window window(const toml::node& node) const {
    const std::vector<double> w = numbers(node, "window");
    if (w.size() != 2)
      fail(&node, "window: expected [T0, T1], got " + std::to_string(w.size()) + " numbers");
    return Window{w[0], w[1]};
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
      case SettingType::Text:
      case SettingType::Choice: return text;
    }
    return text;
  }

  // A table of settings, checked against the schema of the plugin it belongs to.
  template <class R>
  Config settings(const toml::node& node, const std::string& table, const R& registry,
                  const std::string& name) const {
    const toml::table* t = node.as_table();
    if (!t) fail(&node, table + ": expected a table [" + table + "], got " + type_name(node));
    Config config;
    const Schema& schema = registry.schema(name);
    for (const auto& [key, value] : *t) {
      const std::string k(key.str());
      config.set(k, setting_text(value, "[" + table + "] " + k));
      try {
        schema.check(Config().set(k, config.get_string(k, "")),
                     registry.kind() + " '" + name + "'");
      } catch (const std::invalid_argument& e) {
        fail_at(schema.find(k) ? value.source() : key.source(), "[" + table + "] " + e.what());
      }
      // A typed setting is held in its one canonical text (a real given as the integer
      // 52222222222222221 as 5.222222222222222e+16, an integer given as "05" as 5), so that
      // the file experiment_to_toml writes reads back as the same text.
      if (const Setting* setting = schema.find(k))
        config.set(k, canonical_text(*setting, config.get_string(k, "")));
    }
    return config;
  }

  // Why a top-level key is unknown: the nearest key, or the table a plugin setting belongs in.
  std::string unknown_key(const std::string& key, const std::vector<std::string>& known,
                          const RunSpec& spec) const {
    const std::string near = nearest_key(key, known);
    if (!near.empty()) return " (did you mean '" + near + "'?)";
    auto declares = [&](const auto& registry, const std::string& name) {
      return registry.contains(name) && registry.schema(name).find(key) != nullptr;
    };
    if (declares(plugins_.problems, spec.problem))
      return " ('" + key + "' is a setting of problem '" + spec.problem +
             "': put it under [settings])";
    if (declares(plugins_.steppers, spec.stepper))
      return " ('" + key + "' is a gain of stepper '" + spec.stepper + "': put it under [gains])";
    if (declares(plugins_.backends, spec.backend))
      return " ('" + key + "' is a setting of backend '" + spec.backend +
             "': put it under [backend-settings])";
    return "";
  }

  template <class R>
  std::string plugin_name(const toml::node& node, const std::string& key, const R& registry) const {
    const std::string name = text(node, key);
    if (!registry.contains(name)) {
      try {
        registry.schema(name);  // its message names the nearest known plugin
      } catch (const std::invalid_argument& e) {
        fail(&node, e.what());
      }
    }
    return name;
  }

  Experiment read(const toml::table& root) const {
    Experiment e;
    RunSpec& spec = e.spec;
    SimulateOptions& o = spec.options;
    RunOutputs& out = e.outputs;
    // The names first: the tables are checked against the plugins they name.
    if (const toml::node* n = root.get("problem"))
      spec.problem = plugin_name(*n, "problem", plugins_.problems);
    if (const toml::node* n = root.get("stepper"))
      spec.stepper = plugin_name(*n, "stepper", plugins_.steppers);
    if (const toml::node* n = root.get("backend"))
      spec.backend = plugin_name(*n, "backend", plugins_.backends);
    using Node = const toml::node&;
    const std::map<std::string, std::function<void(Node)>> keys = {
        {"problem", [](Node) {}},
        {"stepper", [](Node) {}},
        {"backend", [](Node) {}},
        {"dt", [&](Node n) { o.dt = number(n, "dt"); }},
        {"t0", [&](Node n) { o.t0 = number(n, "t0"); }},
        {"tf", [&](Node n) { o.tf = number(n, "tf"); }},
        {"x0", [&](Node n) { spec.x0 = numbers(n, "x0"); }},
        {"noise", [&](Node n) { spec.noise = texts(n, "noise"); }},
        {"injection", [&](Node n) { o.injection = injection(n); }},
        {"seed", [&](Node n) { spec.seed = seed(n); }},
        {"window", [&](Node n) { o.window = window(n), o.window_set = true; }},
        {"trace", [&](Node n) { out.trace = text(n, "trace"); }},
        {"trace-state", [&](Node n) { out.trace_state = boolean(n, "trace-state"); }},
        {"json", [&](Node n) { out.json = text(n, "json"); }},
        {"plot", [&](Node n) { out.plot = text(n, "plot"); }},
        {"settings",
         [&](Node n) {
           spec.problem_settings = settings(n, "settings", plugins_.problems, spec.problem);
         }},
        {"gains",
         [&](Node n) { spec.gains = settings(n, "gains", plugins_.steppers, spec.stepper); }},
        {"backend-settings", [&](Node n) {
           spec.backend_settings = settings(n, "backend-settings", plugins_.backends, spec.backend);
         }}};
    for (const auto& [key, node] : root) {
      const std::string k(key.str());
      const auto it = keys.find(k);
      if (it == keys.end()) {
        std::vector<std::string> known;
        for (const auto& entry : keys) known.push_back(entry.first);
        fail_at(key.source(), "unknown key '" + k + "'" + unknown_key(k, known, spec));
      }
      it->second(node);
    }
    return e;
  }

 private:
  std::string source_;
  const Plugins& plugins_;
};

}  // namespace

Experiment parse_experiment(const std::string& text, const std::string& source,
                            const Plugins& plugins) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream out;
    out << source << ':' << e.source().begin.line << ':' << e.source().begin.column << ": "
        << e.description();
    throw std::invalid_argument(out.str());
  }
  return Reader(source, plugins).read(root);
}

Experiment read_experiment_file(const std::string& path, const Plugins& plugins) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read experiment file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_experiment(text.str(), path, plugins);
}

}  // namespace tvsolve
