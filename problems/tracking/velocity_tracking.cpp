#include "tvsolve/problems/velocity_tracking.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace tvsolve {

VelocitySnapshot::VelocitySnapshot(const PositionTrackingProblem& problem, double difference_step)
    : LinearProblem(3, problem.cols()),
      problem_(problem),
      h_(difference_step),
      ws_(problem.chain()) {
  if (!(std::isfinite(h_) && h_ > 0.0))
    throw std::invalid_argument(name() + ": the difference step must be > 0");
  const int n = problem.cols();
  P_.setZero(3, n);
  P_dot_.setZero(3, n);
  J_plus_.setZero(3, n);
  J_minus_.setZero(3, n);
  q_.setZero(3);
  q_dot_.setZero(3);
  theta_shifted_.setZero(n);
}

void VelocitySnapshot::update(const Eigen::Ref<const Eigen::VectorXd>& theta,
                              const Eigen::Ref<const Eigen::VectorXd>& theta_dot, double t,
                              bool with_rates) {
  const SerialChain& chain = problem_.chain();
  const Path& path = problem_.path();
  forward_kinematics(chain, theta, ws_);
  position_ = ws_.end_effector.translation();
  position_jacobian(chain, ws_, P_);
  q_ = path.velocity(t);
  if (!with_rates) {
    P_dot_.setZero();
    q_dot_.setZero();
    return;
  }
  // J̇ = d/dt J(θ + t θ̇) at t = 0, and r̈_d, by central differences (error O(h²)).
  theta_shifted_ = theta + h_ * theta_dot;
  forward_kinematics(chain, theta_shifted_, ws_);
  position_jacobian(chain, ws_, J_plus_);
  theta_shifted_ = theta - h_ * theta_dot;
  forward_kinematics(chain, theta_shifted_, ws_);
  position_jacobian(chain, ws_, J_minus_);
  P_dot_ = (J_plus_ - J_minus_) / (2.0 * h_);
  q_dot_ = (path.velocity(t + h_) - path.velocity(t - h_)) / (2.0 * h_);
}

void VelocitySnapshot::P(double, Eigen::Ref<Eigen::MatrixXd> out) const { out = P_; }
void VelocitySnapshot::q(double, Eigen::Ref<Eigen::VectorXd> out) const { out = q_; }
void VelocitySnapshot::P_dot(double, Eigen::Ref<Eigen::MatrixXd> out) const { out = P_dot_; }
void VelocitySnapshot::q_dot(double, Eigen::Ref<Eigen::VectorXd> out) const { out = q_dot_; }

Result simulate_velocity_level(const PositionTrackingProblem& problem, Stepper& stepper,
                               const Disturbance& disturbance, const Eigen::VectorXd& theta0,
                               const SimulateOptions& options,
                               const std::vector<Observer*>& observers, double difference_step) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("simulate_velocity_level: " + why);
  if (theta0.size() != problem.cols())
    throw std::invalid_argument("theta0 has " + std::to_string(theta0.size()) + " entries, " +
                                problem.name() + " has " + std::to_string(problem.cols()) +
                                " joints");
  VelocitySnapshot snapshot(problem, difference_step);
  stepper.reset(snapshot, Eigen::VectorXd::Zero(problem.cols()));
  Result result;
  Summary& s = result.summary;
  s.problem = problem.name() + " (velocity level)";
  s.stepper = stepper.name();
  s.backend = stepper.backend().name();
  s.disturbance = disturbance.describe();
  RunRecorder recorder(result, problem, options, observers);
  using Clock = RunRecorder::Clock;

  const long count = options.sample_count();
  const double scale = options.injection == NoiseInjection::Raw ? 1.0 : options.dt;
  const bool noisy = !disturbance.is_zero();
  const bool with_rates = stepper.needs_time_derivative();
  Eigen::VectorXd term = Eigen::VectorXd::Zero(3);
  Eigen::VectorXd theta = theta0;

  for (long k = 0; k < count; ++k) {
    const double t = options.t0 + static_cast<double>(k) * options.dt;
    const bool last = k + 1 == count;
    // The update's cost is the snapshot, the step and the integration; the
    // observers between them are not timed.
    auto start = Clock::now();
    snapshot.update(theta, stepper.x(), t, with_rates && !last);
    double update_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    const double residual = (snapshot.position() - problem.path().position(t)).norm();
    if (!recorder.record(k, t, residual, theta) || last) break;
    if (noisy) {
      disturbance.evaluate(k, t, term);
      term *= scale;
    }
    start = Clock::now();
    const StepInfo info = stepper.step(snapshot, t, options.dt, term);
    if (info.updated) theta += options.dt * stepper.x();
    update_seconds += std::chrono::duration<double>(Clock::now() - start).count();
    recorder.add_update_time(update_seconds);
    if (!recorder.check_update(k, t, info, stepper.backend())) break;
  }
  recorder.finish(stepper.steps());
  return result;
}

}  // namespace tvsolve
