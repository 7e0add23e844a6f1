// The check every rule's constructor makes.
#pragma once

#include "tvsolve/config.hpp"
#include "tvsolve/steppers/common_form.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tvsolve {

// Throws IsValid's message (which names the rule) unless the options are
// valid, or, unchecked, unless the gains are finite.
template <class Options>
void check_gains(const char* rule, const Options& options, GainCheck check,
                 std::initializer_list<double> gains) {
  for (double g : gains)
    if (!std::isfinite(g)) throw std::invalid_argument(std::string(rule) + ": gains must be finite");
  std::string why;
  if (check == GainCheck::StableRegion && !options.IsValid(&why))
    throw std::invalid_argument(why);
}

}  // namespace tvsolve
