// A rule's options whose settings are declared once (docs/extending.md shows this file).
#pragma once
#include "tvsolve/schema.hpp"

struct LeakyOptions {
  double gain = 0.5;
  double leak = 0.1;
  bool verbose = false;
  // Key, field, help and range: the schema, the factory's reading and IsValid.
  static const tvsolve::OptionsSchema<LeakyOptions>& settings() {
    static const auto schema =
        tvsolve::OptionsSchema<LeakyOptions>("leaky")
            .gain("gain", &LeakyOptions::gain, "its gain", tvsolve::Range::open(0, 2))
            .real("leak", &LeakyOptions::leak, "its leak", tvsolve::Range::at_least(0))
            .boolean("verbose", &LeakyOptions::verbose, "say more")
            .linear_rule({{"gain", 1.0}, {"leak", 1.0}}, 2.0, "is outside the stable region");
    return schema;
  }
  bool IsValid(std::string* why) const { return settings().valid(*this, why); }
};
