// Plugins found by name. A Registry is an ordinary value: the built-in ones
// are made once, read-only, by the functions in builtin.hpp; a user who adds a
// plugin copies one and adds to the copy (no hidden mutable global state).
#pragma once

#include "tvsolve/config.hpp"

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tvsolve {

template <class T>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<T>(const Config&)>;

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  Registry& add(const std::string& name, const std::string& description, Factory factory) {
    if (entries_.count(name)) throw std::logic_error(kind_ + " '" + name + "' registered twice");
    entries_[name] = Entry{description, std::move(factory)};
    return *this;
  }

  bool contains(const std::string& name) const { return entries_.count(name) != 0; }

  // Throws std::invalid_argument naming the unknown plugin and the known ones.
  std::unique_ptr<T> create(const std::string& name, const Config& config = {}) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) {
      std::string known;
      for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.first;
      throw std::invalid_argument("unknown " + kind_ + " '" + name + "' (known: " + known + ")");
    }
    return it->second.factory(config);
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.first);
    return out;
  }
  const std::string& description(const std::string& name) const {
    return entries_.at(name).description;
  }
  const std::string& kind() const { return kind_; }

 private:
  struct Entry {
    std::string description;
    Factory factory;
  };
  std::string kind_;
  std::map<std::string, Entry> entries_;
};

}  // namespace tvsolve
