// The declared settings of a plugin: key, type, default, range, one line of
// help. A Config (key → text, as the command line, a TOML file or Python give
// it) is checked against its plugin's schema before the plugin is made:
// an unknown key is an error naming the nearest valid one, a value of the
// wrong type or outside its range an error naming the key and the range.
// The factory then reads typed values, defaults filled in, from Settings.
#pragma once

#include "tvsolve/config.hpp"

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace tvsolve {

enum class SettingType { Real, Integer, Text, Choice, RealList };
const char* to_string(SettingType type);

// An interval with open or closed ends; ±inf for none.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
  static Range at_least(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false};
  }
  bool contains(double v) const;
  std::string text() const;  // "(0, 1)", "[1, inf)", "any"
};

struct Setting {
  std::string key;
  SettingType type = SettingType::Real;
  std::string default_text;  // empty: no default (the setting is optional)
  Range range;               // Real, Integer, and each entry of RealList
  std::vector<std::string> choices;  // Choice
  std::string help;
};

class Schema {
 public:
  Schema() = default;
  // Builders, in the order the settings should be listed (and, for
  // disturbances, the order of their positional parameters).
  Schema& real(const std::string& key, double fallback, const std::string& help, Range range = {});
  Schema& integer(const std::string& key, long fallback, const std::string& help,
                  Range range = {});
  Schema& text(const std::string& key, const std::string& fallback, const std::string& help);
  Schema& choice(const std::string& key, const std::string& fallback,
                 std::vector<std::string> choices, const std::string& help);
  // A comma-separated list of numbers with no default.
  Schema& real_list(const std::string& key, const std::string& help, Range range = {});
  // Another schema's settings after these (a stepper's gains, say).
  Schema& include(const Schema& other);

  const std::vector<Setting>& settings() const { return settings_; }
  const Setting* find(const std::string& key) const;
  bool empty() const { return settings_.empty(); }

  // Throws std::invalid_argument on the first unknown key or bad value, one
  // line naming `owner` ("stepper 'mni'"), the key and what is allowed.
  void check(const Config& config, const std::string& owner) const;

 private:
  Schema& add(Setting setting);
  std::vector<Setting> settings_;
};

// The key among `known` nearest to `key` (edit distance), or "" when none is close.
std::string nearest_key(const std::string& key, const std::vector<std::string>& known);
// " (did you mean 'damping'?)" or "".
std::string did_you_mean(const std::string& key, const std::vector<std::string>& known);

// A Config resolved against its schema: typed values with defaults filled in.
// Made by Schema::check's caller (Registry::create); reading a key the schema
// does not declare is a programming error (std::logic_error).
class Settings {
 public:
  Settings(const Schema& schema, const Config& config);

  double real(const std::string& key) const;
  long integer(const std::string& key) const;
  const std::string& text(const std::string& key) const;  // Text and Choice
  std::vector<double> reals(const std::string& key) const;
  // True when the Config gave the key (not only the default).
  bool given(const std::string& key) const { return config_.has(key); }
  const Config& config() const { return config_; }

 private:
  const Setting& setting(const std::string& key, SettingType type) const;
  std::map<std::string, std::string> values_;  // key → text, defaults filled in
  Schema schema_;
  Config config_;
};

}  // namespace tvsolve
