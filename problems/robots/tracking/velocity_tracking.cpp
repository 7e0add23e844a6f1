#include "tvsolve/problems/velocity_tracking.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {
namespace {

// θ_k, the position problem's evaluation (for J at θ_k and at θ_k ± hθ̇) and the two J's.
struct VelocityWorkspace final : ProblemWorkspace {
  explicit VelocityWorkspace(const Problem& problem)
      : theta(Eigen::VectorXd::Zero(problem.cols())),
        shifted(problem.cols()),
        J_plus(3, problem.cols()),
        J_minus(3, problem.cols()) {
    prepare_evaluation(problem, position);
  }
  Evaluation position;
  Eigen::VectorXd theta, shifted;
  Eigen::MatrixXd J_plus, J_minus;
};

// The name is made only for the error: it is longer than a short string's buffer.
VelocityWorkspace& workspace_of(ProblemWorkspace* ws, const Problem& equation) {
  auto* v = workspace_as<VelocityWorkspace>(ws);
  if (v == nullptr) throw std::logic_error(equation.name() + ": evaluation was not prepared for it");
  return *v;
}

// J(θ) = ∂p/∂θ into `J`: the position problem's J_f_x (its f, computed beside it, is unused).
void jacobian_at(const Problem& problem, VelocityWorkspace& ws,
                 const Eigen::Ref<const Eigen::VectorXd>& theta, double t,
                 Eigen::Ref<Eigen::MatrixXd> J) {
  EvalRequest request;
  request.jacobian = true;
  problem.evaluate(theta, t, request, ws.position);
  J = ws.position.J_f_x;
}

}  // namespace

VelocityEquation::VelocityEquation(const Problem& problem, double difference_step)
    : problem_(problem), h_(difference_step) {
  if (!(std::isfinite(h_) && h_ > 0.0))
    throw std::invalid_argument(name() + ": the difference step must be > 0");
  if (problem_.rows() != 3 || problem_.tracked_path() == nullptr)
    throw std::invalid_argument(problem_.name() +
                                ": the velocity level needs a position-tracking problem (3 rows, "
                                "a tracked path)");
}

std::unique_ptr<ProblemWorkspace> VelocityEquation::make_workspace() const {
  return std::make_unique<VelocityWorkspace>(problem_);
}

void VelocityEquation::set_joint_angles(ProblemWorkspace& workspace,
                                        const Eigen::Ref<const Eigen::VectorXd>& theta) const {
  workspace_of(&workspace, *this).theta = theta;
}

void VelocityEquation::evaluate(const Eigen::Ref<const Eigen::VectorXd>& theta_dot, double t,
                                const EvalRequest& request, Evaluation& out) const {
  VelocityWorkspace& ws = workspace_of(out.workspace.get(), *this);
  const Path& path = *problem_.tracked_path();
  jacobian_at(problem_, ws, ws.theta, t, out.J_f_x);
  out.f.noalias() = out.J_f_x * theta_dot;  // in place: the one expression would allocate
  out.f -= path.velocity(t);
  if (!request.time_derivative) return;
  // J̇ = d/ds J(θ + s θ̇) at s = 0, and r̈_d, by central differences (error O(h²)).
  ws.shifted = ws.theta + h_ * theta_dot;
  jacobian_at(problem_, ws, ws.shifted, t, ws.J_plus);
  ws.shifted = ws.theta - h_ * theta_dot;
  jacobian_at(problem_, ws, ws.shifted, t, ws.J_minus);
  ws.J_plus = (ws.J_plus - ws.J_minus) / (2.0 * h_);  // J̇, in place: no allocation
  out.f_t.noalias() = ws.J_plus * theta_dot;
  out.f_t -= (path.velocity(t + h_) - path.velocity(t - h_)) / (2.0 * h_);
}

VelocityLevel::VelocityLevel(const Problem& problem, double difference_step)
    : problem_(problem), equation_(problem, difference_step) {
  prepare_evaluation(problem_, position_);
}

void VelocityLevel::start(Stepper& stepper, const Eigen::VectorXd& theta0) {
  if (theta0.size() != problem_.cols())
    throw std::invalid_argument("theta0 has " + std::to_string(theta0.size()) + " entries, " +
                                problem_.name() + " has " + std::to_string(problem_.cols()) +
                                " joints");
  workspace_ = equation_.make_workspace();
  stepper.reset(equation_, Eigen::VectorXd::Zero(problem_.cols()), workspace_);
  theta_ = theta0;
  state_ = theta0;
}

StepReport VelocityLevel::advance(Stepper& stepper, long, double t, double dt,
                                  const Eigen::Ref<const Eigen::VectorXd>& d_k, bool last) {
  state_ = theta_;
  problem_.evaluate(theta_, t, EvalRequest{}, position_);
  const double error = position_.f.norm();
  StepReport report;
  if (!last) {
    equation_.set_joint_angles(*workspace_, theta_);  // what the stepper's evaluation reads
    report = stepper.step(t, dt, d_k);
    if (report.updated) theta_ += dt * stepper.x();
  }
  report.residual_norm = error;
  return report;
}

}  // namespace tvsolve
