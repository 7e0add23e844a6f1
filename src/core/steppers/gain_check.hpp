// One-line messages for gains outside their valid range.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace tvsolve {

// True when lo < value < hi; otherwise writes "<name> = <value> is outside (lo, hi): <why>".
inline bool gain_in_open_interval(const char* name, double value, double lo, double hi,
                                  const char* reason, std::string* why) {
  if (std::isfinite(value) && value > lo && value < hi) return true;
  if (why) {
    std::ostringstream text;
    text << name << " = " << value << " is outside (" << lo << ", " << hi << "): " << reason;
    *why = text.str();
  }
  return false;
}

}  // namespace tvsolve
