#include "tvsolve/fold_watch.hpp"

#include "tvsolve/disturbance.hpp"

#include <cmath>
#include <limits>

namespace tvsolve {

bool serves_fold_watch(const PseudoInverse& backend, Eigen::Index rows, Eigen::Index cols,
                       std::string* why) {
  const auto no = [why](std::string text) {
    if (why) *why = std::move(text);
    return false;
  };
  if (rows != cols)
    return no("the fold watch needs a square J, this one is " + std::to_string(rows) + " x " +
              std::to_string(cols));
  if (!backend.exact())
    return no("backend " + backend.name() + " is regularized: its solve is not J^-1 near a fold");
  if (backend.iterative())
    return no("backend " + backend.name() +
              " is iterative: its solves are to a tolerance and carry its warm start");
  return true;
}

double estimate_smallest_singular_value(PseudoInverse& backend, int iterations,
                                        Eigen::VectorXd& v, Eigen::VectorXd& w) {
  constexpr std::uint64_t kSeed = 0x5eed, kStream = 0xf01d;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    v[i] = 0.5 + counter_uniform(kSeed, kStream, static_cast<std::uint64_t>(i));
  v /= v.norm();
  double estimate = std::numeric_limits<double>::infinity();
  for (int step = 0; step < iterations; ++step) {
    backend.solve(v, w);  // w = J⁻¹ v (‖v‖ = 1)
    const double growth = w.norm();
    if (!std::isfinite(growth)) return 0.0;  // J⁻¹ v overflowed: J is numerically singular
    if (growth == 0.0) return std::numeric_limits<double>::infinity();
    estimate = 1.0 / growth;
    v = w / growth;
  }
  return estimate;
}

}  // namespace tvsolve
