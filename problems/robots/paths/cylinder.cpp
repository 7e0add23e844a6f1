// The cylindrical path of seed 001 (28), the Gough–Stewart platform's task:
// radius ρ(v), angle v and height z(v), with the curve parameter φ = v.
#include "tvsolve/problems/path.hpp"

#include <cmath>

namespace tvsolve {
namespace {

class CylindricalCurve final : public Curve {
 public:
  std::string name() const override { return "cylinder"; }
  Eigen::Vector3d point(double v) const override {
    const double s = std::sin(2.5 * v);
    const double r = 0.2 - 0.04 * s * s;
    const double rs = r * s;
    return {r * std::cos(v), r * std::sin(v), rs * rs + 1.0};
  }
  Eigen::Vector3d tangent(double v) const override {
    const double s = std::sin(2.5 * v), c = std::cos(2.5 * v);
    const double r = 0.2 - 0.04 * s * s;
    const double r_v = -0.2 * s * c;  // d/dv of −0.04 sin²(2.5v)
    // z = (ρ s)², dz/dv = 2 ρ s (ρ_v s + 2.5 ρ c)
    const double z_v = 2.0 * r * s * (r_v * s + 2.5 * r * c);
    return {r_v * std::cos(v) - r * std::sin(v), r_v * std::sin(v) + r * std::cos(v), z_v};
  }
};

}  // namespace

std::shared_ptr<const Curve> cylindrical_curve() { return std::make_shared<CylindricalCurve>(); }

}  // namespace tvsolve
