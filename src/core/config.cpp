#include "tvsolve/config.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace tvsolve {

double parse_double(const std::string& text, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  while (end && *end == ' ') ++end;
  if (text.empty() || end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(value))
    throw std::invalid_argument(what + ": '" + text + "' is not a finite number");
  return value;
}

std::vector<double> parse_doubles(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) out.push_back(parse_double(item, what));
  if (out.empty()) throw std::invalid_argument(what + ": expected a comma-separated list of numbers");
  return out;
}

Config& Config::set(const std::string& key, const std::string& value) {
  entries_[key] = value;
  return *this;
}

Config& Config::set(const std::string& key, double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return set(key, text.str());
}

bool Config::has(const std::string& key) const { return entries_.count(key) != 0; }

std::string Config::get_string(const std::string& key, const std::string& fallback) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? fallback : it->second;
}

double Config::get_double(const std::string& key, double fallback) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? fallback : parse_double(it->second, key);
}

int Config::get_int(const std::string& key, int fallback) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) return fallback;
  const double value = parse_double(it->second, key);
  if (value != std::floor(value) || std::fabs(value) > 1e9)
    throw std::invalid_argument(key + ": '" + it->second + "' is not an integer");
  return static_cast<int>(value);
}

std::vector<double> Config::get_doubles(const std::string& key) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) return {};
  return parse_doubles(it->second, key);
}

}  // namespace tvsolve
