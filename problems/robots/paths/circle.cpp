// The unit circle, the plainest closed path (the URDF task's default).
#include "tvsolve/problems/path.hpp"

#include <cmath>

namespace tvsolve {
namespace {

class CircleCurve final : public Curve {
 public:
  std::string name() const override { return "circle"; }
  Eigen::Vector3d point(double phi) const override { return {std::cos(phi), std::sin(phi), 0.0}; }
  Eigen::Vector3d tangent(double phi) const override {
    return {-std::sin(phi), std::cos(phi), 0.0};
  }
};

}  // namespace

std::shared_ptr<const Curve> circle_curve() { return std::make_shared<CircleCurve>(); }

}  // namespace tvsolve
