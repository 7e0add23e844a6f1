// The additive disturbance ω(t) that corrupts every update.
//
// Random models are counter-based: the value of component i at sample k is a
// pure function of (seed, k, i), so a run is reproducible bit for bit however
// many threads share the model, and in whatever order samples are drawn.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tvsolve {

class Disturbance {
 public:
  virtual ~Disturbance() = default;
  // Adds ω(t_k) to `omega` (size m), component by component.
  virtual void accumulate(long k, double t, Eigen::Ref<Eigen::VectorXd> omega) const = 0;
  // Adds ω(t_k)'s components first_row, first_row + 1, … to `omega`: a rank's
  // block of the rows of a distributed problem (distribution.hpp). The default
  // serves first_row = 0 only and throws std::invalid_argument otherwise; the
  // models here serve any block, with the values the whole vector has there.
  virtual void accumulate_rows(long k, double t, Eigen::Index first_row,
                               Eigen::Ref<Eigen::VectorXd> omega) const;
  // A short text such as "constant:200" that parse_disturbance reads back.
  virtual std::string describe() const = 0;
  // True when ω is zero at every sample (lets callers skip the work).
  virtual bool is_zero() const { return false; }

  // omega = ω(t_k).
  void evaluate(long k, double t, Eigen::Ref<Eigen::VectorXd> omega) const {
    omega.setZero();
    accumulate(k, t, omega);
  }
  // omega = rows first_row, first_row + 1, … of ω(t_k).
  void evaluate_rows(long k, double t, Eigen::Index first_row,
                     Eigen::Ref<Eigen::VectorXd> omega) const {
    omega.setZero();
    accumulate_rows(k, t, first_row, omega);
  }
};

std::unique_ptr<Disturbance> make_zero_disturbance();
// ω = c in every component.
std::unique_ptr<Disturbance> make_constant_disturbance(double c);
// ω = λ t + v in every component.
std::unique_ptr<Disturbance> make_linear_disturbance(double lambda, double v);
// ω uniform in [center − half_width, center + half_width], independent per component and sample.
std::unique_ptr<Disturbance> make_uniform_disturbance(double center, double half_width,
                                                      std::uint64_t seed);
// ω ~ N(mean, sigma²), independent per component and sample.
std::unique_ptr<Disturbance> make_gaussian_disturbance(double mean, double sigma,
                                                       std::uint64_t seed);
// ω = amplitude · sin(2π · frequency · t) in every component.
std::unique_ptr<Disturbance> make_harmonic_disturbance(double amplitude, double frequency);
// The sum of its terms (an empty sum is zero).
std::unique_ptr<Disturbance> make_sum_disturbance(std::vector<std::unique_ptr<Disturbance>> terms);

// Specs by name (zero | constant:C | linear:LAMBDA,V | uniform:CENTER,HALFWIDTH |
// gaussian:MEAN,SIGMA | harmonic:AMP,FREQ) are read by Plugins::disturbance
// (plugins.hpp), so that a model a user registers is a spec like the others.

// Counter-based random numbers (splitmix64 finalizer): uniform in [0, 1) and
// standard normal, each a pure function of its arguments.
double counter_uniform(std::uint64_t seed, std::uint64_t k, std::uint64_t i);
double counter_normal(std::uint64_t seed, std::uint64_t k, std::uint64_t i);

}  // namespace tvsolve
