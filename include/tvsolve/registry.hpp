// Plugins found by name. A Registry is an ordinary value: builtin_plugins()
// makes the default set once, read-only; a user who adds a plugin copies a
// set and adds to the copy (no hidden mutable global state), then hands that
// set to whatever runs: run, batch, studies, reproductions, tuning.
//
// Each entry declares its settings (a Schema); create() checks the Config
// against it before the factory sees typed Settings, so an unknown key or a
// bad value is an error naming the plugin, the key and what is allowed.
#pragma once

#include "tvsolve/schema.hpp"

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tvsolve {

// `Args` are what a kind of plugin needs besides its settings (a stepper: a
// way to make its backend).
template <class T, class... Args>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<T>(const Settings&, Args...)>;
  // What maker() returns: create() of one name and config, for later.
  using Maker = std::function<std::unique_ptr<T>(Args...)>;

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  Registry& add(const std::string& name, const std::string& description, Schema schema,
                Factory factory) {
    if (entries_.count(name)) throw std::logic_error(kind_ + " '" + name + "' is registered already");
    absent_.erase(name);  // a plugin of one's own may fill a name this build left out
    entries_[name] = Entry{description, std::move(schema), std::move(factory)};
    return *this;
  }

  bool contains(const std::string& name) const { return entries_.count(name) != 0; }

  // A plugin this build left out (an optional dependency not compiled in):
  // asking for it by name is an error that says why, not "unknown".
  Registry& add_absent(const std::string& name, const std::string& why) {
    if (entries_.count(name)) throw std::logic_error(kind_ + " '" + name + "' is registered already");
    absent_[name] = why;
    return *this;
  }
  // The names left out, each with why.
  const std::map<std::string, std::string>& absent() const { return absent_; }

  // Throws std::invalid_argument naming an unknown plugin (and the nearest
  // known one) or the first bad setting.
  std::unique_ptr<T> create(const std::string& name, const Config& config, Args... args) const {
    const Entry& e = entry(name);
    e.schema.check(config, kind_ + " '" + name + "'");
    return e.factory(Settings(e.schema, config), args...);
  }

  // create(name, config, …) as a function to call later, the config checked
  // now (std::invalid_argument as create()). It holds copies of the entry's
  // settings and factory, no pointer into this registry: it keeps working
  // after the registry (and the plugin set holding it) is gone.
  Maker maker(const std::string& name, const Config& config) const {
    const Entry& e = entry(name);
    e.schema.check(config, kind_ + " '" + name + "'");
    return [settings = Settings(e.schema, config), factory = e.factory](Args... args) {
      return factory(settings, args...);
    };
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.first);
    return out;
  }
  const std::string& description(const std::string& name) const { return entry(name).description; }
  const Schema& schema(const std::string& name) const { return entry(name).schema; }
  const std::string& kind() const { return kind_; }

 private:
  struct Entry {
    std::string description;
    Schema schema;
    Factory factory;
  };
  const Entry& entry(const std::string& name) const {
    auto it = entries_.find(name);
    if (it == entries_.end() && absent_.count(name))
      throw std::invalid_argument(kind_ + " '" + name + "' is not compiled in: " + absent_.at(name));
    if (it == entries_.end()) {
      std::string known;
      for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.first;
      throw std::invalid_argument("unknown " + kind_ + " '" + name + "'" +
                                  did_you_mean(name, names()) + " (known: " + known + ")");
    }
    return it->second;
  }
  std::string kind_;
  std::map<std::string, Entry> entries_;
  std::map<std::string, std::string> absent_;
};

}  // namespace tvsolve
