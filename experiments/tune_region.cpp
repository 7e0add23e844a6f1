#include "tune_region.hpp"

#include "tvsolve/config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>

namespace tvsolve::tune_detail {
namespace {

// Open ends of a range are pulled in by this fraction of its width, and a
// constraint's bound by this fraction of max(1, |bound|): the rules refuse
// their boundary, and a run at it would not be stable anyway.
constexpr double kMargin = 1e-6;

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

std::string interval(double lo, double hi) {
  return "[" + format_number(lo) + ", " + format_number(hi) + "]";
}

std::string owner(const std::string& stepper) { return "stepper '" + stepper + "'"; }

// A finite end for an unbounded side of a gain's schema range, from the
// schema's linear rules: from Σ c·x < h, with every other term bounded (a
// tuned gain by its range, an untuned one at its value), c_i·x_i < h − the
// least of the others (NSN: a2 < 4 − 2·a1 < 4). Open, as the rule is strict.
Range derived_range(const Setting& s, const Schema& schema, const std::vector<std::string>& tuned,
                    const TuneOptions& options, const std::map<std::string, double>& fixed) {
  Range valid = s.range;
  for (const Rule& rule : schema.rules()) {
    if (!rule.linear()) continue;
    double own = 0.0, rest = 0.0;
    for (const auto& [key, c] : rule.terms) {
      if (key == s.key) {
        own += c;
        continue;
      }
      double lo = 0.0, hi = 0.0;
      if (std::find(tuned.begin(), tuned.end(), key) != tuned.end()) {
        const auto given = options.ranges.find(key);
        const Range& r = schema.find(key)->range;
        lo = given != options.ranges.end() ? given->second.lo : r.min;
        hi = given != options.ranges.end() ? given->second.hi : r.max;
      } else if (fixed.count(key)) {
        lo = hi = fixed.at(key);
      } else {
        rest = std::numeric_limits<double>::quiet_NaN();  // unset: no bound from this rule
      }
      rest += c * (c > 0 ? lo : hi);
    }
    if (own == 0.0 || !std::isfinite(rest)) continue;
    const double end = (rule.bound - rest) / own;
    if (own > 0 && std::isinf(valid.max) && end < valid.max) valid.max = end, valid.max_open = true;
    if (own < 0 && std::isinf(valid.min) && end > valid.min) valid.min = end, valid.min_open = true;
  }
  return valid;
}

// The box of one gain: the given range or the schema's (its unbounded ends
// bounded by the linear rules where they can be), inside the schema's.
void add_gain(Region& region, const std::string& stepper, const Setting& s, const Range& derived,
              const TuneOptions& options) {
  const Range& declared = s.range;
  Range valid = declared;
  double lo = valid.min, hi = valid.max;
  const auto given = options.ranges.find(s.key);
  if (given != options.ranges.end()) {
    lo = given->second.lo;
    hi = given->second.hi;
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      throw std::invalid_argument("tune: range " + s.key + " = " + interval(lo, hi) +
                                  " is empty or not finite: expected LO < HI");
    if (lo < valid.min || hi > valid.max)
      throw std::invalid_argument("tune: range " + s.key + " = " + interval(lo, hi) +
                                  " leaves the stability region of " + owner(stepper) + ": " +
                                  s.key + " must lie in " + valid.text());
  } else {
    valid = derived;
    lo = valid.min;
    hi = valid.max;
    if (!std::isfinite(lo) || !std::isfinite(hi))
      throw std::invalid_argument("tune: gain '" + s.key + "' of " + owner(stepper) +
                                  " is unbounded, " + valid.text() + ": give its range (ranges: " +
                                  s.key + "=LO,HI)");
    if (!(lo < hi))
      throw std::invalid_argument("tune: gain '" + s.key + "' of " + owner(stepper) +
                                  " has no value its rules allow, with the other gains as given");
  }
  const double pull = kMargin * (hi - lo);
  if (valid.min_open && lo <= valid.min) lo = valid.min + pull;
  if (valid.max_open && hi >= valid.max) hi = valid.max - pull;
  region.names.push_back(s.key);
  region.lo.push_back(lo);
  region.hi.push_back(hi);
}

// A constraint on the tuned gains, the untuned ones fixed at their values.
void add_constraint(Region& region, const std::string& stepper, const Schema& schema,
                    const GainConstraint& c, const std::map<std::string, double>& fixed) {
  LinearConstraint linear;
  linear.g.assign(region.size(), 0.0);
  linear.h = c.bound;
  linear.text = c.text;
  bool touches = false;
  for (const auto& [key, coefficient] : c.coefficients) {
    const auto at = std::find(region.names.begin(), region.names.end(), key);
    if (at != region.names.end()) {
      linear.g[static_cast<std::size_t>(at - region.names.begin())] = coefficient;
      touches = touches || coefficient != 0.0;
      continue;
    }
    const auto value = fixed.find(key);
    if (!schema.find(key) || value == fixed.end())
      throw std::invalid_argument("tune: the constraint " + c.text + " names '" + key +
                                  "', which is not a real gain of " + owner(stepper));
    linear.h -= coefficient * value->second;
  }
  if (!touches) {
    if (!(linear.h > 0.0))
      throw std::invalid_argument("tune: the fixed gains of " + owner(stepper) + " violate " +
                                  c.text);
    return;  // holds whatever the tuned gains are
  }
  linear.h -= kMargin * std::max(1.0, std::abs(linear.h));
  double lowest = 0.0;  // the smallest g·x over the box
  for (std::size_t i = 0; i < region.size(); ++i)
    lowest += linear.g[i] * (linear.g[i] > 0 ? region.lo[i] : region.hi[i]);
  if (!(lowest <= linear.h))
    throw std::invalid_argument("tune: no point of the range " + region.box_text() +
                                " satisfies " + c.text + " (the stability region of " +
                                owner(stepper) + ")");
  region.constraints.push_back(std::move(linear));
}

// The nearest point of {box, g·x ≤ h} to y: clamp(y − λg) for the λ ≥ 0 that
// makes the constraint hold with equality (g·clamp(y − λg) falls as λ grows).
std::vector<double> project_one(const Region& r, const LinearConstraint& c, std::vector<double> y) {
  auto at = [&](double lambda) {
    std::vector<double> x(y.size());
    for (std::size_t i = 0; i < y.size(); ++i)
      x[i] = std::clamp(y[i] - lambda * c.g[i], r.lo[i], r.hi[i]);
    return x;
  };
  if (dot(c.g, at(0.0)) <= c.h) return at(0.0);
  double below = 0.0, above = 1.0;
  while (dot(c.g, at(above)) > c.h && above < 1e300) above *= 2.0;
  for (int i = 0; i < 200 && above - below > 1e-15 * above; ++i) {
    const double mid = 0.5 * (below + above);
    (dot(c.g, at(mid)) > c.h ? below : above) = mid;
  }
  return at(above);  // the feasible side
}

}  // namespace

bool Region::feasible(const std::vector<double>& x) const {
  for (std::size_t i = 0; i < size(); ++i)
    if (!(x[i] >= lo[i] && x[i] <= hi[i])) return false;
  for (const LinearConstraint& c : constraints)
    if (!(dot(c.g, x) <= c.h)) return false;
  return true;
}

std::vector<double> Region::project(const std::vector<double>& x) const {
  std::vector<double> p(x.size());
  for (std::size_t i = 0; i < size(); ++i) p[i] = std::clamp(x[i], lo[i], hi[i]);
  for (int sweep = 0; sweep < 1000 && !feasible(p); ++sweep)
    for (const LinearConstraint& c : constraints) p = project_one(*this, c, p);
  if (!feasible(p))
    throw std::invalid_argument("tune: the constraints have no common point in " + box_text());
  return p;
}

std::string Region::box_text() const {
  std::string text;
  for (std::size_t i = 0; i < size(); ++i)
    text += (i ? ", " : "") + names[i] + " in " + interval(lo[i], hi[i]);
  return text;
}

Region make_region(const std::string& stepper, const Schema& schema, const TuneOptions& options,
                   const std::map<std::string, double>& fixed) {
  const std::vector<std::string> names =
      options.gains.empty() ? default_tuned_gains(schema) : options.gains;
  std::vector<std::string> reals;
  for (const Setting& s : schema.settings())
    if (s.type == SettingType::Real) reals.push_back(s.key);
  if (names.empty()) {
    std::string known;
    for (const auto& k : reals) known += (known.empty() ? "" : ", ") + k;
    throw std::invalid_argument("tune: " + owner(stepper) + " has no gains to tune by default" +
                                (known.empty() ? std::string(" (it declares no real settings)")
                                               : "; name them in gains (its real settings: " +
                                                     known + ")"));
  }
  Region region;
  std::set<std::string> seen;
  for (const std::string& key : names) {
    const Setting* s = schema.find(key);
    if (!s)
      throw std::invalid_argument("tune: " + owner(stepper) + " has no gain '" + key + "'" +
                                  did_you_mean(key, reals));
    if (s->type != SettingType::Real)
      throw std::invalid_argument("tune: setting '" + key + "' of " + owner(stepper) + " is " +
                                  to_string(s->type) + ": only real gains can be tuned");
    if (!seen.insert(key).second)
      throw std::invalid_argument("tune: gain '" + key + "' is named twice");
  }
  for (const std::string& key : names) {
    const Setting& s = *schema.find(key);
    add_gain(region, stepper, s, derived_range(s, schema, names, options, fixed), options);
  }
  for (const auto& [key, range] : options.ranges)
    if (!seen.count(key))
      throw std::invalid_argument("tune: a range is given for '" + key +
                                  "', which is not tuned (tuned: " + region.box_text() + ")");
  std::vector<GainConstraint> all = stability_constraints(schema);
  all.insert(all.end(), options.constraints.begin(), options.constraints.end());
  for (const GainConstraint& c : all) add_constraint(region, stepper, schema, c, fixed);
  return region;
}

}  // namespace tvsolve::tune_detail
