// Desired end-effector paths r_d(t) with analytic velocities, built from a
// curve c(φ), a timing φ(t) and a placement in the world.
#pragma once

#include "tvsolve/constants.hpp"
#include <Eigen/Dense>

#include <memory>
#include <string>

namespace tvsolve {

// A desired position r_d(t) in R^3 and its velocity dr_d/dt.
class Path {
 public:
  virtual ~Path() = default;
  virtual std::string name() const = 0;
  virtual Eigen::Vector3d position(double t) const = 0;
  virtual Eigen::Vector3d velocity(double t) const = 0;
};

// How a path runs through its curve parameter φ.
struct Timing {
  enum class Profile {
    // φ = φ_max sin²(π t / 2T) on [0, T]: starts and ends at rest; φ is held at
    // 0 before t = 0 and at φ_max after T, so a run longer than T waits at the end.
    Smooth,
    // φ = φ_max t / T for every t (seed 001 writes its cylinder as v = 0.6 t).
    Linear,
  };
  Profile profile = Profile::Smooth;
  double phi_max = 2.0 * kPi;
  double duration = 5.0;  // T, seconds

  double phi(double t) const;
  double phi_rate(double t) const;  // dφ/dt
  // Throws std::invalid_argument, naming `who`, unless T > 0 and both numbers are finite.
  void validate(const std::string& who) const;
};

// "smooth" or "linear"; throws std::invalid_argument on anything else.
Timing::Profile parse_timing_profile(const std::string& text);

// A curve c(φ) in its own frame, at unit scale.
class Curve {
 public:
  virtual ~Curve() = default;
  virtual std::string name() const = 0;
  virtual Eigen::Vector3d point(double phi) const = 0;
  virtual Eigen::Vector3d tangent(double phi) const = 0;  // dc/dφ
};

// Where a curve is drawn: r_d(t) = origin + scale · rotation · (c(φ(t)) − c(0)),
// so that r_d(0) = origin, the arm's initial end-effector position.
struct Placement {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // world ← curve frame
  double scale = 1.0;
};

class CurvePath final : public Path {
 public:
  // Throws std::invalid_argument on a null curve, an invalid timing, a
  // non-finite placement or a scale that is not positive.
  CurvePath(std::shared_ptr<const Curve> curve, Timing timing, Placement placement);

  std::string name() const override { return curve_->name(); }
  Eigen::Vector3d position(double t) const override;
  Eigen::Vector3d velocity(double t) const override;

  const Curve& curve() const { return *curve_; }
  const Timing& timing() const { return timing_; }
  const Placement& placement() const { return placement_; }

 private:
  std::shared_ptr<const Curve> curve_;
  Timing timing_;
  Placement placement_;
  Eigen::Vector3d start_;  // c(0)
};

// The curves, in the plane z = 0 of their frame except the cylinder
// (docs/robots.md gives the formulas and the chosen parameters).
// Circle: x = cos φ, y = sin φ; one lap is φ ∈ [0, 2π].
std::shared_ptr<const Curve> circle_curve();
// Tricuspid (deltoid): x = 2 cos φ + cos 2φ, y = 2 sin φ − sin 2φ; one lap is φ ∈ [0, 2π].
std::shared_ptr<const Curve> tricuspid_curve();
// Four-leaf clover (rose): x = cos 2φ cos φ, y = cos 2φ sin φ; one lap is φ ∈ [0, 2π].
std::shared_ptr<const Curve> four_leaf_clover_curve();
// Butterfly, seed 001 (27): ρ = e^{cos φ} − 2 cos 4φ + sin⁵(φ/12), x = ρ sin φ,
// y = ρ cos φ; the whole curve is φ ∈ [0, 12π].
std::shared_ptr<const Curve> butterfly_curve();
// Seed 001 (28) in cylindrical coordinates with φ = v: ρ = 0.2 − (0.2 sin 2.5v)²,
// x = ρ cos v, y = ρ sin v, z = (ρ sin 2.5v)² + 1 (metres at scale 1).
std::shared_ptr<const Curve> cylindrical_curve();

}  // namespace tvsolve
