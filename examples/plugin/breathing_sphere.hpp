// A time-varying 2×3 problem with two settings, outside the tvsolve tree: the circle where a
// sphere of breathing radius meets a moving plane,
//     f₁(x, t) = |x|² − r(t)²,  r(t) = radius (1 + sin(ω t) / 4)
//     f₂(x, t) = x₁ + x₂ + x₃ − radius sin(ω t)
// Two equations, three unknowns: a stepper settles on one point of the circle.
#pragma once

#include <tvsolve/problem.hpp>
#include <tvsolve/schema.hpp>

namespace breathing {

// The problem's settings, each declared once (settings()): from that declaration come the
// registry's schema, the factory's reading and what `tvsolve list` shows.
struct Options {
  double radius = 1.0;  // the sphere's mean radius
  double omega = 1.0;   // rad/s, of the breathing and of the plane
  static const tvsolve::OptionsSchema<Options>& settings();
};

class BreathingSphere final : public tvsolve::Problem {
 public:
  explicit BreathingSphere(const Options& options) : o_(options) {}

  std::string name() const override { return "breathing-sphere"; }
  int rows() const override { return 2; }
  int cols() const override { return 3; }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                const tvsolve::EvalRequest& request, tvsolve::Evaluation& out) const override;
  // On the sphere at t = 0, where J has full rank (at x = 0 its first row vanishes).
  Eigen::VectorXd default_initial_state() const override;

 private:
  Options o_;
};

}  // namespace breathing
