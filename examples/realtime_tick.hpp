// The body of examples/realtime_loop.cpp's control loop, as a class the
// allocation test links too (tests/test_allocations.cpp), so that what it
// counts is the loop's own tick: MNI steps a URDF arm (the UR5 by default)
// whose tip tracks a circle, position and orientation, under measurement noise.
//
// Everything is made in the constructor; tick() allocates nothing, takes no
// lock and makes no system call (the loop around it sleeps and reads the clock).
#pragma once

#include "tvsolve/builtin.hpp"
#include "tvsolve/disturbance.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/problem.hpp"
#include "tvsolve/stepper.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace realtime {

struct TrackerSetup {
  std::string urdf = "models/ur5.urdf";
  double rate_hz = 1000.0;  // one MNI update per tick: Δ = 1 / rate
  double seconds = 2.0;     // the circle takes this long (the path's T)
  // ω of each sample (docs/noise.md): a bias of 1 and a uniform part in [−1, 1], per row.
  std::string noise = "uniform:1,1";
  std::uint64_t seed = 1;
  // Joint values the circle starts from ("": the model's home). The UR5's URDF zero is a
  // stretched, singular arm; this bent pose is the one docs/robots.md's tracking command uses.
  std::string home = "0,-1.2,1.5,-1.9,-1.57,0";
  double radius = 0.05;  // m
};

class Tracker {
 public:
  explicit Tracker(const tvsolve::Plugins& plugins, const TrackerSetup& setup)
      : dt_(1.0 / setup.rate_hz) {
    if (!(setup.rate_hz > 0.0 && setup.seconds > 0.0))
      throw std::invalid_argument("realtime: the rate and the duration must be > 0");
    tvsolve::Config settings;
    settings.set("urdf", setup.urdf)
        .set("task", "pose")
        .set("path", "circle")
        .set("T", setup.seconds)
        .set("scale", setup.radius);
    if (!setup.home.empty()) settings.set("home", setup.home);
    problem_ = plugins.problem("urdf-tracking", settings);
    stepper_ = plugins.stepper("mni", tvsolve::Config().set("theta", 0.25));
    noise_ = plugins.disturbance(setup.noise, setup.seed);
    omega_ = Eigen::VectorXd::Zero(problem_->rows());
    stepper_->reset(*problem_, problem_->default_initial_state());
  }

  // Sample k at t_k = kΔ: the noise ω_k enters as Δ·ω_k (simulate()'s default
  // convention), then one update. Returns ‖f(x_k, t_k)‖ as the rule measured it.
  double tick(long k) {
    const double t = static_cast<double>(k) * dt_;
    noise_->evaluate(k, t, omega_);
    omega_ *= dt_;
    return stepper_->step(t, dt_, omega_).residual_norm;
  }

  const Eigen::VectorXd& joints() const { return stepper_->x(); }
  const tvsolve::Problem& problem() const { return *problem_; }
  double dt() const { return dt_; }

 private:
  double dt_;
  std::unique_ptr<tvsolve::Problem> problem_;
  std::unique_ptr<tvsolve::Stepper> stepper_;
  std::unique_ptr<tvsolve::Disturbance> noise_;
  Eigen::VectorXd omega_;
};

}  // namespace realtime
