#include "tvsolve/schema.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tvsolve {

const char* to_string(SettingType type) {
  switch (type) {
    case SettingType::Real: return "number";
    case SettingType::Integer: return "integer";
    case SettingType::Text: return "text";
    case SettingType::Choice: return "choice";
    case SettingType::RealList: return "list of numbers";
    case SettingType::Bool: return "boolean";
  }
  return "?";
}

bool parse_bool(const std::string& text, const std::string& what) {
  if (text == "true") return true;
  if (text == "false") return false;
  const std::string hint = text == "yes" ? " (write true)" : text == "no" ? " (write false)" : "";
  throw std::invalid_argument(what + " = '" + text + "' is not a boolean: true or false" + hint);
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above_min = min_open ? v > min : v >= min;
  const bool below_max = max_open ? v < max : v <= max;
  return above_min && below_max;
}

std::string Range::text() const {
  if (std::isinf(min) && std::isinf(max)) return "any";
  return std::string(min_open || std::isinf(min) ? "(" : "[") +
         (std::isinf(min) ? "-inf" : format_number(min)) + ", " +
         (std::isinf(max) ? "inf" : format_number(max)) + (max_open || std::isinf(max) ? ")" : "]");
}

namespace {

std::string number_text(double v) { return format_number(v); }

// Levenshtein distance, for suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearest_key(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(key, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  // Close means: at most a third of the longer name changed (and at least one edit allowed).
  const std::size_t allowed = std::max<std::size_t>(1, std::max(key.size(), best.size()) / 3);
  return best_distance <= allowed ? best : "";
}

std::string did_you_mean(const std::string& key, const std::vector<std::string>& known) {
  const std::string near = nearest_key(key, known);
  return near.empty() ? "" : " (did you mean '" + near + "'?)";
}

Schema& Schema::add(Setting setting) {
  if (find(setting.key)) throw std::logic_error("setting '" + setting.key + "' declared twice");
  settings_.push_back(std::move(setting));
  return *this;
}

Schema& Schema::real(const std::string& key, double fallback, const std::string& help, Range range) {
  return add({key, SettingType::Real, number_text(fallback), range, {}, help});
}

Schema& Schema::integer(const std::string& key, long fallback, const std::string& help,
                        Range range) {
  return add({key, SettingType::Integer, std::to_string(fallback), range, {}, help});
}

Schema& Schema::text(const std::string& key, const std::string& fallback, const std::string& help) {
  return add({key, SettingType::Text, fallback, {}, {}, help});
}

Schema& Schema::choice(const std::string& key, const std::string& fallback,
                       std::vector<std::string> choices, const std::string& help) {
  return add({key, SettingType::Choice, fallback, {}, std::move(choices), help});
}

Schema& Schema::gain(const std::string& key, double fallback, const std::string& help, Range range) {
  Setting s{key, SettingType::Real, number_text(fallback), range, {}, help};
  s.tuned = true;
  return add(std::move(s));
}

Schema& Schema::boolean(const std::string& key, bool fallback, const std::string& help) {
  return add({key, SettingType::Bool, bool_text(fallback), {}, {}, help});
}

Schema& Schema::rule(std::string description, std::function<std::string(const Settings&)> check) {
  rules_.push_back(Rule{std::move(description), std::move(check), {}, 0.0});
  return *this;
}

Schema& Schema::linear_rule(std::vector<std::pair<std::string, double>> terms, double bound,
                            const std::string& reason) {
  std::string text;
  for (const auto& [key, c] : terms) {
    const Setting* s = find(key);
    if (!s || s->type != SettingType::Real)
      throw std::logic_error("linear rule on '" + key + "', which is no real setting declared before it");
    text += (text.empty() ? "" : " + ") + (c == 1.0 ? key : format_number(c) + "*" + key);
  }
  text += " < " + format_number(bound);
  auto check = [terms, bound, reason](const Settings& s) -> std::string {
    double sum = 0.0;
    std::string values;
    for (const auto& [key, c] : terms) {
      if (!s.has_value(key)) return "";  // an optional setting left unset: nothing to check
      const double v = s.real(key);
      sum += c * v;
      values += (values.empty() ? "" : ", ") + key + " = " + format_number(v);
    }
    return sum < bound ? "" : values + " " + reason;
  };
  rules_.push_back(Rule{text, check, std::move(terms), bound});
  return *this;
}

Schema& Schema::real_list(const std::string& key, const std::string& help, Range range) {
  return add({key, SettingType::RealList, "", range, {}, help});
}

Schema& Schema::include(const Schema& other) {
  for (const Setting& s : other.settings_) add(s);
  rules_.insert(rules_.end(), other.rules_.begin(), other.rules_.end());
  return *this;
}

const Setting* Schema::find(const std::string& key) const {
  for (const Setting& s : settings_)
    if (s.key == key) return &s;
  return nullptr;
}

namespace {

// Parses and range-checks one value; throws "OWNER: KEY = 'TEXT' ...".
void check_value(const Setting& s, const std::string& text, const std::string& owner) {
  const std::string what = owner + ": " + s.key;
  auto check_range = [&](double v) {
    if (!s.range.contains(v))
      throw std::invalid_argument(what + " = " + number_text(v) + " is outside " + s.range.text());
  };
  switch (s.type) {
    case SettingType::Real: check_range(parse_double(text, what)); break;
    case SettingType::Integer: check_range(static_cast<double>(parse_integer(text, what))); break;
    case SettingType::RealList:
      for (double v : parse_doubles(text, what)) check_range(v);
      break;
    case SettingType::Choice:
      if (std::find(s.choices.begin(), s.choices.end(), text) == s.choices.end()) {
        std::string known;
        for (const auto& c : s.choices) known += (known.empty() ? "" : ", ") + c;
        throw std::invalid_argument(what + " = '" + text + "' is not one of " + known +
                                    did_you_mean(text, s.choices));
      }
      break;
    case SettingType::Text:
      if (text.empty()) throw std::invalid_argument(what + " is empty");
      break;
    case SettingType::Bool: parse_bool(text, what); break;
  }
}

}  // namespace

void Schema::check_values(const Config& config, const std::string& owner) const {
  std::vector<std::string> known;
  for (const Setting& s : settings_) known.push_back(s.key);
  for (const auto& [key, value] : config.entries()) {
    const Setting* s = find(key);
    if (!s) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument(owner + " has no setting '" + key + "'" +
                                  did_you_mean(key, known) +
                                  (list.empty() ? "; it takes none" : "; it takes: " + list));
    }
    check_value(*s, value, owner);
  }
}

void Schema::check(const Config& config, const std::string& owner) const {
  check_values(config, owner);
  if (rules_.empty()) return;
  const Settings settings(*this, config);
  for (const Rule& rule : rules_) {
    const std::string why = rule.check(settings);
    if (!why.empty())
      throw std::invalid_argument(owner + ": " + why + " (rule: " + rule.description + ")");
  }
}

std::string Schema::problem(const Config& config, const std::string& owner) const {
  try {
    check(config, owner);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

Settings::Settings(const Schema& schema, const Config& config) : schema_(schema), config_(config) {
  for (const Setting& s : schema_.settings())
    if (!s.default_text.empty()) values_[s.key] = s.default_text;
  for (const auto& [key, value] : config.entries()) values_[key] = value;
}

const Setting& Settings::setting(const std::string& key, SettingType type) const {
  const Setting* s = schema_.find(key);
  const bool text_like = type == SettingType::Text || type == SettingType::Choice;
  const bool matches = s && (s->type == type || (text_like && (s->type == SettingType::Text ||
                                                                 s->type == SettingType::Choice)));
  if (!matches)
    throw std::logic_error("setting '" + key + "' read as a " + to_string(type) +
                           " but not declared so");
  return *s;
}

double Settings::real(const std::string& key) const {
  setting(key, SettingType::Real);
  return parse_double(values_.at(key), key);
}

long Settings::integer(const std::string& key) const {
  setting(key, SettingType::Integer);
  return parse_integer(values_.at(key), key);
}

const std::string& Settings::text(const std::string& key) const {
  setting(key, SettingType::Text);
  static const std::string none;  // a text setting whose default is empty, left unset
  const auto it = values_.find(key);
  return it == values_.end() ? none : it->second;
}

bool Settings::boolean(const std::string& key) const {
  setting(key, SettingType::Bool);
  return parse_bool(values_.at(key), key);
}

std::vector<double> Settings::reals(const std::string& key) const {
  setting(key, SettingType::RealList);
  const auto it = values_.find(key);
  return it == values_.end() ? std::vector<double>{} : parse_doubles(it->second, key);
}

}  // namespace tvsolve
