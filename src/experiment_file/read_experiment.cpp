// Reading a TOML experiment file into an Experiment: every key mirrors a flag
// of `tvsolve run`, every error names the place in the file.
#include "tvsolve/experiment_file.hpp"

#include <toml++/toml.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tvsolve {
namespace {

// The top-level keys, in the order docs/toml.md lists them.
const std::vector<std::string> kTopKeys = {
    "problem", "stepper", "backend", "dt", "t0", "tf", "x0", "noise", "injection", "seed",
    "window", "trace", "trace-state", "json", "plot", "settings", "gains", "backend-settings"};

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
    if (node.is_array()) {
      std::string out;
      for (double v : numbers(node, key)) out += (out.empty() ? "" : ",") + format_number(v);
      return out;
    }
    fail(&node, key + ": expected a number, text or an array of numbers, got " + type_name(node));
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
        schema.check(Config().set(k, config.get_string(k, "")), registry.kind() + " '" + name + "'");
      } catch (const std::invalid_argument& e) {
        fail_at(schema.find(k) ? value.source() : key.source(), "[" + table + "] " + e.what());
      }
    }
    return config;
  }

  // Why a top-level key is unknown: the nearest key, or the table a plugin setting belongs in.
  std::string unknown_key(const std::string& key, const RunSpec& spec) const {
    const std::string near = nearest_key(key, kTopKeys);
    if (!near.empty()) return " (did you mean '" + near + "'?)";
    auto declares = [&](const auto& registry, const std::string& name) {
      return registry.contains(name) && registry.schema(name).find(key) != nullptr;
    };
    if (declares(plugins_.problems, spec.problem))
      return " ('" + key + "' is a setting of problem '" + spec.problem + "': put it under [settings])";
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
    // The names first: the tables are checked against the plugins they name.
    if (const toml::node* n = root.get("problem")) spec.problem = plugin_name(*n, "problem", plugins_.problems);
    if (const toml::node* n = root.get("stepper")) spec.stepper = plugin_name(*n, "stepper", plugins_.steppers);
    if (const toml::node* n = root.get("backend")) spec.backend = plugin_name(*n, "backend", plugins_.backends);
    for (const auto& [key, node] : root) {
      const std::string k(key.str());
      if (k == "problem" || k == "stepper" || k == "backend") continue;
      if (k == "dt") o.dt = number(node, k);
      else if (k == "t0") o.t0 = number(node, k);
      else if (k == "tf") o.tf = number(node, k);
      else if (k == "x0") spec.x0 = numbers(node, k);
      else if (k == "noise") spec.noise = texts(node, k);
      else if (k == "injection") {
        try {
          o.injection = parse_noise_injection(text(node, k));
        } catch (const std::invalid_argument& err) {
          fail(&node, err.what());
        }
      } else if (k == "seed") {
        if (!node.is_integer() || node.as_integer()->get() < 0)
          fail(&node, "seed: expected an integer >= 0, got " +
                          (node.is_integer() ? std::to_string(node.as_integer()->get()) : type_name(node)));
        spec.seed = static_cast<std::uint64_t>(node.as_integer()->get());
      } else if (k == "window") {
        const std::vector<double> w = numbers(node, k);
        if (w.size() != 2) fail(&node, "window: expected [T0, T1], got " + std::to_string(w.size()) + " numbers");
        o.window = Window{w[0], w[1]};
        o.window_set = true;
      } else if (k == "trace") e.outputs.trace = text(node, k);
      else if (k == "trace-state") {
        if (!node.is_boolean()) fail(&node, "trace-state: expected true or false, got " + type_name(node));
        e.outputs.trace_state = node.as_boolean()->get();
      } else if (k == "json") e.outputs.json = text(node, k);
      else if (k == "plot") e.outputs.plot = text(node, k);
      else if (k == "settings") spec.problem_settings = settings(node, k, plugins_.problems, spec.problem);
      else if (k == "gains") spec.gains = settings(node, k, plugins_.steppers, spec.stepper);
      else if (k == "backend-settings") spec.backend_settings = settings(node, k, plugins_.backends, spec.backend);
      else fail_at(key.source(), "unknown key '" + k + "'" + unknown_key(k, spec));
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
