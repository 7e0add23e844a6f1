// The four-leaf clover (the rose r = cos 2φ) of seed 000's Panda experiment.
#include "tvsolve/problems/path.hpp"

#include <cmath>

namespace tvsolve {
namespace {

class FourLeafCloverCurve final : public Curve {
 public:
  std::string name() const override { return "four-leaf-clover"; }
  Eigen::Vector3d point(double phi) const override {
    const double r = std::cos(2.0 * phi);
    return {r * std::cos(phi), r * std::sin(phi), 0.0};
  }
  Eigen::Vector3d tangent(double phi) const override {
    const double r = std::cos(2.0 * phi), r_phi = -2.0 * std::sin(2.0 * phi);
    return {r_phi * std::cos(phi) - r * std::sin(phi), r_phi * std::sin(phi) + r * std::cos(phi),
            0.0};
  }
};

}  // namespace

std::shared_ptr<const Curve> four_leaf_clover_curve() {
  return std::make_shared<FourLeafCloverCurve>();
}

}  // namespace tvsolve
