// Named settings handed to plugin factories, so that the command line and
// config files reach every plugin without a switch on its name.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace tvsolve {

// key -> value text. Typed getters parse on use and throw std::invalid_argument
// with a one-line message naming the key and the bad value.
class Config {
 public:
  Config() = default;
  Config& set(const std::string& key, const std::string& value);
  Config& set(const std::string& key, double value);
  bool has(const std::string& key) const;

  std::string get_string(const std::string& key, const std::string& fallback) const;
  double get_double(const std::string& key, double fallback) const;
  long get_int(const std::string& key, long fallback) const;
  // A comma-separated list of numbers, e.g. "0,1.5,-2".
  std::vector<double> get_doubles(const std::string& key) const;

  const std::map<std::string, std::string>& entries() const { return entries_; }

 private:
  std::map<std::string, std::string> entries_;
};

// The shortest text that reads back as exactly v ("0.1", not "0.10000000000000001").
std::string format_number(double v);
// Parses a comma-separated list of numbers, every field non-blank (a trailing
// comma is an error); `what` names it in the error.
std::vector<double> parse_doubles(const std::string& text, const std::string& what);
// Parses one finite number (surrounding blanks allowed, nothing else); `what`
// names it in the error.
double parse_double(const std::string& text, const std::string& what);
// Parses one integer in [−2⁶³, 2⁶³); a number out of that range, or with a
// fraction, is refused with a message saying which.
long parse_integer(const std::string& text, const std::string& what);

// Counts — samples, runs, threads, seeds, evaluations — have one parser: decimal digits
// only (no sign, blank, exponent, or base prefix), at most `most`. A count beyond it is
// refused, never clamped to it. Empty where `text` is a count (set in `value`), otherwise why
// not: "'-1' is not a count (an integer >= 0)", "'99999999999999999999' is more than 4096".
std::string count_fault(const std::string& text, std::uint64_t most, std::uint64_t& value);
// The count of `text`; throws std::invalid_argument "WHAT: " + count_fault's reason.
std::uint64_t parse_count(const std::string& text, const std::string& what,
                          std::uint64_t most = std::numeric_limits<std::uint64_t>::max());

}  // namespace tvsolve
