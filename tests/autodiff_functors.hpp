// The built-in problems written once more as templated residual functors,
// for include/tvsolve/autodiff.hpp: the tests compare their derivatives with
// the hand-written ones, the benchmark their cost (bench/bench_autodiff.cpp).
// The Stewart legs' hand-written twin, AimedLegs, is here too.
#pragma once

#include "../problems/robots/stewart/leg_length_solver.hpp"

#include "tvsolve/constants.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/problems/serial_chain.hpp"
#include "tvsolve/problems/stewart.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace tvsolve_test {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

// Seed 000's P(t) x − q(t) (paper_linear.hpp), written once for double and Jets.
struct PaperLinear {
  int m, n;
  template <class T>
  bool operator()(const T* x, const T& t, T* f) const {
    using std::cos;
    using std::sin;
    const T s = sin(t), c = cos(t);
    for (int a = 0; a < m; ++a) {
      T sum = -(a % 2 == 0 ? c : s);
      for (int b = 0; b < n; ++b) {
        const T P = a == b ? static_cast<double>(a + 1) + s : (a > b ? c : s) / double(a - b);
        sum += P * x[b];
      }
      f[a] = sum;
    }
    return true;
  }
};

// The end-effector position of a DH chain (serial_chain.hpp), templated.
template <class T>
Vector3<T> chain_position(const tvsolve::SerialChain& chain, const T* q) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<T, 3, 3> R = chain.base().linear().cast<T>();
  Vector3<T> p = chain.base().translation().cast<T>();
  for (int i = 0; i < chain.dof(); ++i) {
    const tvsolve::DHJoint& joint = chain.joints()[i];
    const bool revolute = joint.type == tvsolve::JointType::Revolute;
    const T theta = revolute ? joint.theta + q[i] : T(joint.theta);
    const T d = revolute ? T(joint.d) : joint.d + q[i];
    const T ct = cos(theta), st = sin(theta);
    const double ca = std::cos(joint.alpha), sa = std::sin(joint.alpha);
    Eigen::Matrix<T, 3, 3> Ri;
    Vector3<T> ti;
    if (chain.convention() == tvsolve::DHConvention::Standard) {
      Ri << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, T(0.0), T(sa), T(ca);
      ti << joint.a * ct, joint.a * st, d;
    } else {
      Ri << ct, -st, T(0.0), st * ca, ct * ca, T(-sa), st * sa, ct * sa, T(ca);
      ti << T(joint.a), -sa * d, ca * d;
    }
    p += R * ti;
    R = R * Ri;
  }
  return p + R * chain.tool().translation().cast<T>();
}

// The built-in curves, templated (problems/robots/paths/).
struct Tricuspid {
  template <class T>
  Vector3<T> operator()(const T& phi) const {
    using std::cos;
    using std::sin;
    return {2.0 * cos(phi) + cos(2.0 * phi), 2.0 * sin(phi) - sin(2.0 * phi), T(0.0)};
  }
};
struct Clover {
  template <class T>
  Vector3<T> operator()(const T& phi) const {
    using std::cos;
    using std::sin;
    const T r = cos(2.0 * phi);
    return {r * cos(phi), r * sin(phi), T(0.0)};
  }
};

// f(θ, t) = p(θ) − r_d(t) with the path of CurvePath, smooth timing, 0 < t < T.
template <class Curve>
struct Tracking {
  const tvsolve::SerialChain& chain;
  const tvsolve::CurvePath& path;
  Curve curve;
  template <class T>
  bool operator()(const T* q, const T& t, T* f) const {
    using std::sin;
    const tvsolve::Timing& timing = path.timing();
    const tvsolve::Placement& place = path.placement();
    const T s = sin(tvsolve::kPi * t / (2.0 * timing.duration));
    const T phi = timing.phi_max * s * s;
    const Vector3<T> r = place.origin.cast<T>() +
                         place.scale * (place.rotation.cast<T>() *
                                        (curve(phi) - curve(0.0).template cast<T>()));
    const Vector3<T> e = chain_position(chain, q) - r;
    for (int i = 0; i < 3; ++i) f[i] = e[i];
    return true;
  }
};

inline const tvsolve::StewartPlatform& platform() {
  static const tvsolve::StewartPlatform p = tvsolve::symmetric_stewart();
  return p;
}
inline const Eigen::Matrix3d& reference_rotation() {
  static const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return R;
}

// The Stewart leg lengths over the full pose x = [c; φ], R = exp(φ) R_ref:
// f_i = ‖c + exp(φ) R_ref p_i − a_i‖ − b_i (Rodrigues' formula, φ ≠ 0).
struct LegLengths {
  Eigen::Matrix<double, 6, 1> b;
  template <class T>
  bool operator()(const T* x, const T& /*t*/, T* f) const {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const Vector3<T> c(x[0], x[1], x[2]), phi(x[3], x[4], x[5]);
    const T angle = sqrt(phi.squaredNorm());
    const Vector3<T> k = phi / angle;
    for (int i = 0; i < 6; ++i) {
      const Vector3<T> v = (reference_rotation() * platform().platform_anchor(i)).cast<T>();
      const Vector3<T> rotated =
          v * cos(angle) + k.cross(v) * sin(angle) + k * k.dot(v) * (1.0 - cos(angle));
      f[i] = sqrt((c + rotated - platform().base_anchor(i).cast<T>()).squaredNorm()) - b[i];
    }
    return true;
  }
};

// The hand-written leg-length equation (problems/robots/stewart/) over the
// full pose, which keeps its target in the workspace: aimed at b and
// reference_rotation() in every workspace it makes.
class AimedLegs final : public tvsolve::Problem {
 public:
  explicit AimedLegs(const Eigen::Matrix<double, 6, 1>& b)
      : equation_(platform(), tvsolve::detail::LegLengthUnknowns::Pose), b_(b) {}
  std::string name() const override { return equation_.name(); }
  int rows() const override { return 6; }
  int cols() const override { return 6; }
  std::unique_ptr<tvsolve::ProblemWorkspace> make_workspace() const override {
    auto ws = equation_.make_workspace();
    equation_.aim(*ws, b_, reference_rotation());
    return ws;
  }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                const tvsolve::EvalRequest& request, tvsolve::Evaluation& out) const override {
    equation_.evaluate(x, t, request, out);
  }

 private:
  tvsolve::detail::LegLengthEquation equation_;
  Eigen::Matrix<double, 6, 1> b_;
};

}  // namespace tvsolve_test
