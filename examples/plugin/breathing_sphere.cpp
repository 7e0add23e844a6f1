#include "breathing_sphere.hpp"

#include <cmath>

namespace breathing {

const tvsolve::OptionsSchema<Options>& Options::settings() {
  static const tvsolve::OptionsSchema<Options> schema =
      tvsolve::OptionsSchema<Options>("breathing-sphere")
          .real("radius", &Options::radius, "the sphere's mean radius", tvsolve::Range::above(0))
          .real("omega", &Options::omega, "rad/s, of the breathing and of the plane");
  return schema;
}

void BreathingSphere::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                               const tvsolve::EvalRequest& request,
                               tvsolve::Evaluation& out) const {
  const double s = std::sin(o_.omega * t), c = std::cos(o_.omega * t);
  const double r = o_.radius * (1 + s / 4), r_dot = o_.radius * o_.omega * c / 4;
  out.f[0] = x.squaredNorm() - r * r;
  out.f[1] = x.sum() - o_.radius * s;
  if (request.jacobian) {
    out.J_f_x.row(0) = 2 * x.transpose();
    out.J_f_x.row(1).setOnes();
  }
  if (request.time_derivative) {
    out.f_t[0] = -2 * r * r_dot;
    out.f_t[1] = -o_.radius * o_.omega * c;
  }
}

Eigen::VectorXd BreathingSphere::default_initial_state() const {
  return Eigen::Vector3d(o_.radius, 0, 0);
}

}  // namespace breathing
