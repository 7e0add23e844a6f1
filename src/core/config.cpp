#include "tvsolve/config.hpp"
#include "tvsolve/c_locale.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace tvsolve {

namespace {

bool blank(char c) { return c == ' ' || c == '\t'; }

// The text without surrounding blanks; throws when nothing is left.
std::string trimmed(const std::string& text, const std::string& what, const char* expected) {
  std::size_t b = 0, e = text.size();
  while (b < e && blank(text[b])) ++b;
  while (e > b && blank(text[e - 1])) --e;
  if (b == e) throw std::invalid_argument(what + ": expected " + expected + ", got nothing");
  return text.substr(b, e - b);
}

}  // namespace

std::string format_number(double v) {
  for (int digits = 6; digits <= 17; ++digits) {
    TextStream out;
    out.precision(digits);
    out << v;
    if (c_strtod(out.str().c_str(), nullptr) == v || digits == 17) return out.str();
  }
  return "";
}

double parse_double(const std::string& text, const std::string& what) {
  const std::string t = trimmed(text, what, "a number");
  char* end = nullptr;
  errno = 0;
  const double value = c_strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0')
    throw std::invalid_argument(what + ": '" + text + "' is not a number");
  if (errno == ERANGE && std::fabs(value) > 1.0)
    throw std::invalid_argument(what + ": '" + text + "' is too large for a double");
  if (!std::isfinite(value))
    throw std::invalid_argument(what + ": '" + text + "' is not a finite number");
  return value;
}

long parse_integer(const std::string& text, const std::string& what) {
  const std::string t = trimmed(text, what, "an integer");
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(t.c_str(), &end, 10);
  if (end != t.c_str() && *end == '\0') {
    if (errno == ERANGE)
      throw std::invalid_argument(what + ": '" + text + "' is out of the range of a 64-bit integer");
    return static_cast<long>(value);
  }
  // Not an integer literal: a number with a fraction, an exponent, or not a number at all.
  const double real = parse_double(text, what);
  if (real != std::floor(real))
    throw std::invalid_argument(what + ": '" + text + "' is not an integer");
  if (std::fabs(real) >= 9.2e18)
    throw std::invalid_argument(what + ": '" + text + "' is out of the range of a 64-bit integer");
  return static_cast<long>(real);
}

std::string count_fault(const std::string& text, std::uint64_t most, std::uint64_t& value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    return "'" + text + "' is not a count (an integer >= 0)";
  std::uint64_t v = 0;
  for (char c : text) {
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (digit > most || v > (most - digit) / 10) return "'" + text + "' is more than " + std::to_string(most);
    v = 10 * v + digit;
  }
  value = v;
  return "";
}

std::uint64_t parse_count(const std::string& text, const std::string& what, std::uint64_t most) {
  std::uint64_t value = 0;
  const std::string fault = count_fault(text, most, value);
  if (!fault.empty()) throw std::invalid_argument(what + ": " + fault);
  return value;
}

std::vector<double> parse_doubles(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                           : comma - start);
    out.push_back(parse_double(item, what + " (entry " + std::to_string(out.size() + 1) + ")"));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

Config& Config::set(const std::string& key, const std::string& value) {
  entries_[key] = value;
  return *this;
}

Config& Config::set(const std::string& key, double value) { return set(key, format_number(value)); }

bool Config::has(const std::string& key) const { return entries_.count(key) != 0; }

std::string Config::get_string(const std::string& key, const std::string& fallback) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? fallback : it->second;
}

double Config::get_double(const std::string& key, double fallback) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? fallback : parse_double(it->second, key);
}

long Config::get_int(const std::string& key, long fallback) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? fallback : parse_integer(it->second, key);
}

std::vector<double> Config::get_doubles(const std::string& key) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) return {};
  return parse_doubles(it->second, key);
}

}  // namespace tvsolve
