// The butterfly of seed 001 (27), Fay's butterfly curve; its twelve-fold
// slow term sin⁵(φ/12) makes the whole curve take φ ∈ [0, 12π].
#include "tvsolve/problems/path.hpp"

#include <cmath>

namespace tvsolve {
namespace {

class ButterflyCurve final : public Curve {
 public:
  std::string name() const override { return "butterfly"; }
  Eigen::Vector3d point(double phi) const override {
    const double r = radius(phi);
    return {r * std::sin(phi), r * std::cos(phi), 0.0};
  }
  Eigen::Vector3d tangent(double phi) const override {
    const double r = radius(phi), r_phi = radius_rate(phi);
    return {r_phi * std::sin(phi) + r * std::cos(phi), r_phi * std::cos(phi) - r * std::sin(phi),
            0.0};
  }

 private:
  static double radius(double phi) {
    return std::exp(std::cos(phi)) - 2.0 * std::cos(4.0 * phi) + std::pow(std::sin(phi / 12.0), 5);
  }
  static double radius_rate(double phi) {
    const double s = std::sin(phi / 12.0);
    return -std::sin(phi) * std::exp(std::cos(phi)) + 8.0 * std::sin(4.0 * phi) +
           5.0 / 12.0 * s * s * s * s * std::cos(phi / 12.0);
  }
};

}  // namespace

std::shared_ptr<const Curve> butterfly_curve() { return std::make_shared<ButterflyCurve>(); }

}  // namespace tvsolve
