// The region the tuner searches: a box of gains and linear inequalities
// g·x ≤ h, both already pulled inside the open stability region by a small
// margin, so that every point of it is a gain the stepper accepts. Private to
// experiments/tune*.cpp.
#pragma once

#include "tvsolve/experiments/tune.hpp"
#include "tvsolve/schema.hpp"

#include <string>
#include <vector>

namespace tvsolve::tune_detail {

struct LinearConstraint {
  std::vector<double> g;  // coefficients, in Region::names order
  double h = 0.0;         // g·x ≤ h (the margin applied)
  std::string text;       // the constraint as given, "2*a1 + a2 < 4"
};

struct Region {
  std::vector<std::string> names;
  std::vector<double> lo, hi;
  std::vector<LinearConstraint> constraints;

  std::size_t size() const { return names.size(); }
  bool feasible(const std::vector<double>& x) const;
  // The nearest point of the region (exact for one constraint; alternating
  // projections for several). Throws std::invalid_argument when it finds none.
  std::vector<double> project(const std::vector<double>& x) const;
  // "theta in [1e-06, 1)", "a1 in […], a2 in […]", for messages.
  std::string box_text() const;
};

// The region of `options` for `stepper`, whose settings `schema` declares;
// `fixed` holds the value of every real gain of the start (given or default),
// for the constraints on gains that are not tuned. Throws std::invalid_argument
// with one line on every bad input the header of tune() lists.
Region make_region(const std::string& stepper, const Schema& schema, const TuneOptions& options,
                   const std::map<std::string, double>& fixed);

}  // namespace tvsolve::tune_detail
