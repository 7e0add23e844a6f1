// The tricuspid (deltoid) of seed 000's PUMA 560 task, a curve with three cusps.
#include "tvsolve/problems/path.hpp"

#include <cmath>

namespace tvsolve {
namespace {

class TricuspidCurve final : public Curve {
 public:
  std::string name() const override { return "tricuspid"; }
  Eigen::Vector3d point(double phi) const override {
    return {2.0 * std::cos(phi) + std::cos(2.0 * phi), 2.0 * std::sin(phi) - std::sin(2.0 * phi),
            0.0};
  }
  Eigen::Vector3d tangent(double phi) const override {
    return {-2.0 * std::sin(phi) - 2.0 * std::sin(2.0 * phi),
            2.0 * std::cos(phi) - 2.0 * std::cos(2.0 * phi), 0.0};
  }
};

}  // namespace

std::shared_ptr<const Curve> tricuspid_curve() { return std::make_shared<TricuspidCurve>(); }

}  // namespace tvsolve
