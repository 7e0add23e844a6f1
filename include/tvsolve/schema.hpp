// The declared settings of a plugin: key, type, default, range, one line of
// help. A Config (key → text, as the command line, a TOML file or Python give
// it) is checked against its plugin's schema before the plugin is made:
// an unknown key is an error naming the nearest valid one, a value of the
// wrong type or outside its range an error naming the key and the range.
// The factory then reads typed values, defaults filled in, from Settings.
// Rules across settings (NSN's 2*a1 + a2 < 4) are declared in the schema
// too, checked after the per-key checks. OptionsSchema binds a schema to the
// fields of an options struct, so that a setting is declared once: the
// plugin's schema, its factory's reading and the struct's IsValid all come
// from that one line (docs/architecture.md, "Settings: one declaration").
#pragma once

#include "tvsolve/config.hpp"

#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tvsolve {

enum class SettingType { Real, Integer, Text, Choice, RealList, Bool };
const char* to_string(SettingType type);

// "true" → true, "false" → false; anything else throws std::invalid_argument
// naming `what` ("yes"/"no" are refused with a hint: one spelling, so that a
// setting reads back as it was written).
bool parse_bool(const std::string& text, const std::string& what);
inline const char* bool_text(bool v) { return v ? "true" : "false"; }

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
  bool tuned = false;  // a gain the tuner tunes by default (Schema::gain)
};

class Settings;

// A condition on several settings. `check` returns "" when it holds, else the
// reason ("a1 = 1, a2 = 2 is outside the stable region"). A linear rule
// Σ terms[i].second · key_i < bound also keeps its terms, so that the tuner
// can hand it to its optimizer as a constraint instead of only refusing
// points.
struct Rule {
  std::string description;  // "2*a1 + a2 < 4"
  std::function<std::string(const Settings&)> check;
  std::vector<std::pair<std::string, double>> terms;  // empty: not linear
  double bound = 0.0;
  bool linear() const { return !terms.empty(); }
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
  // A real setting that the tuner tunes by default (a stepper's gain).
  Schema& gain(const std::string& key, double fallback, const std::string& help, Range range = {});
  // "true" or "false" (TOML and JSON booleans).
  Schema& boolean(const std::string& key, bool fallback, const std::string& help);
  // A comma-separated list of numbers with no default.
  Schema& real_list(const std::string& key, const std::string& help, Range range = {});
  // A rule across settings, checked after each value's own check.
  Schema& rule(std::string description, std::function<std::string(const Settings&)> check);
  // The linear rule Σ c·key < bound over real settings; refused points are
  // reported as "KEY = V, ... " + `reason` ("is outside the stable region").
  Schema& linear_rule(std::vector<std::pair<std::string, double>> terms, double bound,
                      const std::string& reason);
  // Another schema's settings and rules after these (a stepper's gains, say).
  Schema& include(const Schema& other);

  const std::vector<Setting>& settings() const { return settings_; }
  const std::vector<Rule>& rules() const { return rules_; }
  const Setting* find(const std::string& key) const;
  bool empty() const { return settings_.empty(); }

  // Throws std::invalid_argument on the first unknown key, bad value or
  // broken rule, one line naming `owner` ("stepper 'mni'"), the key and what
  // is allowed, or the rule.
  void check(const Config& config, const std::string& owner) const;
  // Each key and value alone, the rules left out (a tuner's start, which may
  // lie outside the rules and is moved inside them).
  void check_values(const Config& config, const std::string& owner) const;
  // As check, but returns the message ("" when the config is valid).
  std::string problem(const Config& config, const std::string& owner) const;

 private:
  Schema& add(Setting setting);
  std::vector<Setting> settings_;
  std::vector<Rule> rules_;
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
  bool boolean(const std::string& key) const;
  // True when the key has a value, given or default.
  bool has_value(const std::string& key) const { return values_.count(key) != 0; }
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

// A Schema bound to the fields of an options struct: each builder declares
// the setting (its default is the struct's, Options{}.*field) and how it is
// read into and written from the struct. From the one declaration come the
// plugin's schema (schema()), the factory's reading (read()) and the struct's
// check (valid(): its fields as a Config, through the schema's checks).
template <class Options>
class OptionsSchema {
 public:
  // `owner` names the options in valid()'s messages ("nsn", "cg").
  explicit OptionsSchema(std::string owner) : owner_(std::move(owner)) {}

  OptionsSchema& real(const std::string& key, double Options::*field, const std::string& help,
                      Range range = {}) {
    schema_.real(key, defaults_.*field, help, range);
    return bind_number(key, field);
  }
  OptionsSchema& gain(const std::string& key, double Options::*field, const std::string& help,
                      Range range = {}) {
    schema_.gain(key, defaults_.*field, help, range);
    return bind_number(key, field);
  }
  template <class Int>
  OptionsSchema& integer(const std::string& key, Int Options::*field, const std::string& help,
                         Range range = {}) {
    schema_.integer(key, static_cast<long>(defaults_.*field), help, range);
    bindings_.push_back(
        {[key, field](const Settings& s, Options& o) { o.*field = static_cast<Int>(s.integer(key)); },
         [key, field](const Options& o, Config& c) {
           c.set(key, std::to_string(static_cast<long>(o.*field)));
         }});
    return *this;
  }
  OptionsSchema& boolean(const std::string& key, bool Options::*field, const std::string& help) {
    schema_.boolean(key, defaults_.*field, help);
    bindings_.push_back(
        {[key, field](const Settings& s, Options& o) { o.*field = s.boolean(key); },
         [key, field](const Options& o, Config& c) { c.set(key, bool_text(o.*field)); }});
    return *this;
  }
  // A choice stored as an enum (or any value): `names` pairs each text with its value.
  template <class E>
  OptionsSchema& choice(const std::string& key, E Options::*field,
                        std::vector<std::pair<std::string, E>> names, const std::string& help) {
    std::vector<std::string> texts;
    std::string fallback;
    for (const auto& [text, value] : names) {
      texts.push_back(text);
      if (value == defaults_.*field) fallback = text;
    }
    schema_.choice(key, fallback, texts, help);
    bindings_.push_back({[key, field, names](const Settings& s, Options& o) {
                           for (const auto& [text, value] : names)
                             if (text == s.text(key)) o.*field = value;
                         },
                         [key, field, names](const Options& o, Config& c) {
                           std::string text = "?";  // no name: refused by the check
                           for (const auto& [t, value] : names)
                             if (value == o.*field) text = t;
                           c.set(key, text);
                         }});
    return *this;
  }
  OptionsSchema& text(const std::string& key, std::string Options::*field, const std::string& help) {
    schema_.text(key, defaults_.*field, help);
    bindings_.push_back({[key, field](const Settings& s, Options& o) { o.*field = s.text(key); },
                         [key, field](const Options& o, Config& c) {
                           if (!(o.*field).empty()) c.set(key, o.*field);
                         }});
    return *this;
  }
  OptionsSchema& rule(std::string description, std::function<std::string(const Settings&)> check) {
    schema_.rule(std::move(description), std::move(check));
    return *this;
  }
  OptionsSchema& linear_rule(std::vector<std::pair<std::string, double>> terms, double bound,
                             const std::string& reason) {
    schema_.linear_rule(std::move(terms), bound, reason);
    return *this;
  }

  const Schema& schema() const { return schema_; }
  // The struct of checked Settings (Registry::create checked them).
  Options read(const Settings& settings) const {
    Options o;
    for (const Binding& b : bindings_) b.read(settings, o);
    return o;
  }
  // Every bound field, as text.
  Config config(const Options& options) const {
    Config c;
    for (const Binding& b : bindings_) b.write(options, c);
    return c;
  }
  // The schema's verdict on the struct's fields: what IsValid returns.
  bool valid(const Options& options, std::string* why) const {
    const std::string problem = schema_.problem(config(options), owner_);
    if (why && !problem.empty()) *why = problem;
    return problem.empty();
  }

 private:
  struct Binding {
    std::function<void(const Settings&, Options&)> read;
    std::function<void(const Options&, Config&)> write;
  };
  OptionsSchema& bind_number(const std::string& key, double Options::*field) {
    bindings_.push_back({[key, field](const Settings& s, Options& o) { o.*field = s.real(key); },
                         [key, field](const Options& o, Config& c) {
                           c.set(key, format_number(o.*field));
                         }});
    return *this;
  }
  std::string owner_;
  Options defaults_{};
  Schema schema_;
  std::vector<Binding> bindings_;
};

}  // namespace tvsolve
