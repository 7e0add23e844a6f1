#include "tvsolve/constants.hpp"
#include "tvsolve/config.hpp"
#include "tvsolve/problems/path.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {

double Timing::phi(double t) const {
  if (profile == Profile::Linear) return phi_max * t / duration;
  if (t <= 0.0) return 0.0;
  if (t >= duration) return phi_max;
  const double s = std::sin(kPi * t / (2.0 * duration));
  return phi_max * s * s;
}

double Timing::phi_rate(double t) const {
  if (profile == Profile::Linear) return phi_max / duration;
  if (t <= 0.0 || t >= duration) return 0.0;
  // d/dt sin²(πt/2T) = (π/2T) sin(πt/T)
  return phi_max * kPi / (2.0 * duration) * std::sin(kPi * t / duration);
}

void Timing::validate(const std::string& who) const {
  if (!std::isfinite(duration) || duration <= 0.0)
    throw std::invalid_argument(who + ": the duration T must be a positive number, got " +
                                format_number(duration));
  if (!std::isfinite(phi_max))
    throw std::invalid_argument(who + ": phi_max must be finite");
}

Timing::Profile parse_timing_profile(const std::string& text) {
  if (text == "smooth") return Timing::Profile::Smooth;
  if (text == "linear") return Timing::Profile::Linear;
  throw std::invalid_argument("timing: '" + text + "' is not one of smooth, linear");
}

}  // namespace tvsolve
