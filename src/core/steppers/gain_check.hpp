// One-line messages for gains outside their valid range, and the check every
// rule's constructor makes.
#pragma once

#include "tvsolve/config.hpp"
#include "tvsolve/steppers/common_form.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tvsolve {

// True when lo < value < hi; otherwise writes "<name> = <value> is outside (lo, hi): <why>".
inline bool gain_in_open_interval(const char* name, double value, double lo, double hi,
                                  const char* reason, std::string* why) {
  if (std::isfinite(value) && value > lo && value < hi) return true;
  if (why) {
    *why = std::string(name) + " = " + format_number(value) + " is outside (" + format_number(lo) +
           ", " + format_number(hi) + "): " + reason;
  }
  return false;
}

// Throws "RULE: why" unless the options are valid (or, unchecked, the gains finite).
template <class Options>
void check_gains(const char* rule, const Options& options, GainCheck check,
                 std::initializer_list<double> gains) {
  for (double g : gains)
    if (!std::isfinite(g)) throw std::invalid_argument(std::string(rule) + ": gains must be finite");
  std::string why;
  if (check == GainCheck::StableRegion && !options.IsValid(&why))
    throw std::invalid_argument(std::string(rule) + ": " + why);
}

}  // namespace tvsolve
