#include "tvsolve/config.hpp"
#include "tvsolve/problems/path.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {

CurvePath::CurvePath(std::shared_ptr<const Curve> curve, Timing timing, Placement placement)
    : curve_(std::move(curve)), timing_(timing), placement_(placement) {
  if (!curve_) throw std::invalid_argument("CurvePath: the curve is null");
  timing_.validate(curve_->name());
  if (!placement_.origin.allFinite() || !placement_.rotation.allFinite())
    throw std::invalid_argument(curve_->name() + ": the placement must be finite");
  if (!std::isfinite(placement_.scale) || placement_.scale <= 0.0)
    throw std::invalid_argument(curve_->name() + ": the scale must be positive, got " +
                                format_number(placement_.scale));
  start_ = curve_->point(0.0);
}

Eigen::Vector3d CurvePath::position(double t) const {
  return placement_.origin +
         placement_.scale * (placement_.rotation * (curve_->point(timing_.phi(t)) - start_));
}

Eigen::Vector3d CurvePath::velocity(double t) const {
  return placement_.scale * timing_.phi_rate(t) *
         (placement_.rotation * curve_->tangent(timing_.phi(t)));
}

}  // namespace tvsolve
