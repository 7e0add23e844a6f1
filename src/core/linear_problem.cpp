#include "tvsolve/linear_problem.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

// Ṗ, q̇ and the products J x, Ṗ x live here so that an evaluation makes no
// allocation: `f = P x − q` as one expression would evaluate P x into a
// temporary first.
struct LinearWorkspace final : ProblemWorkspace {
  Eigen::MatrixXd P_dot;
  Eigen::VectorXd q_dot;
  Eigen::VectorXd product;
};

std::string size_text(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

}  // namespace

std::unique_ptr<ProblemWorkspace> LinearProblem::make_workspace() const {
  auto ws = std::make_unique<LinearWorkspace>();
  ws->P_dot.setZero(m_, n_);
  ws->q_dot.setZero(m_);
  ws->product.setZero(m_);
  return ws;
}

void LinearProblem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                             const EvalRequest& request, Evaluation& out) const {
  // J_f_x = P is needed for f anyway, so it is always filled.
  P(t, out.J_f_x);
  q(t, out.f);
  auto* ws = workspace_as<LinearWorkspace>(out.workspace.get());
  if (ws == nullptr) {
    // An Evaluation not made by prepare_evaluation: f is still right, with a temporary.
    if (request.time_derivative)
      throw std::logic_error(name() + ": evaluation was not prepared for it");
    out.f = out.J_f_x * x - out.f;
    return;
  }
  // The product into its buffer, then the difference: the same operations,
  // in the same order, as the one expression, without its temporary.
  ws->product.noalias() = out.J_f_x * x;
  out.f = ws->product - out.f;
  if (request.time_derivative) {
    P_dot(t, ws->P_dot);
    q_dot(t, ws->q_dot);
    ws->product.noalias() = ws->P_dot * x;
    out.f_t = ws->product - ws->q_dot;
  }
}

FunctionLinearProblem::FunctionLinearProblem(std::string name, int m, int n, MatrixFn P, VectorFn q,
                                             MatrixFn P_dot, VectorFn q_dot)
    : LinearProblem(m, n),
      name_(std::move(name)),
      P_(std::move(P)),
      P_dot_(std::move(P_dot)),
      q_(std::move(q)),
      q_dot_(std::move(q_dot)) {
  if (m <= 0 || n <= 0)
    throw std::invalid_argument(name_ + ": dimensions must be positive, got m = " +
                                std::to_string(m) + ", n = " + std::to_string(n));
  if (!P_ || !q_ || !P_dot_ || !q_dot_)
    throw std::invalid_argument(name_ + ": P, q, P_dot and q_dot must all be given");
}

namespace {
template <class Value, class Out>
void copy_checked(const std::string& problem, const char* what, const Value& value, Out& out) {
  if (value.rows() != out.rows() || value.cols() != out.cols())
    throw std::invalid_argument(problem + ": " + what + " is " + size_text(value.rows(), value.cols()) +
                                ", expected " + size_text(out.rows(), out.cols()));
  out = value;
}
}  // namespace

void FunctionLinearProblem::P(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  copy_checked(name_, "P(t)", P_(t), out);
}
void FunctionLinearProblem::q(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  copy_checked(name_, "q(t)", q_(t), out);
}
void FunctionLinearProblem::P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  copy_checked(name_, "P_dot(t)", P_dot_(t), out);
}
void FunctionLinearProblem::q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  copy_checked(name_, "q_dot(t)", q_dot_(t), out);
}

Eigen::VectorXd LinearProblem::minimum_norm_solution(double t) const {
  Eigen::MatrixXd Pt(rows(), cols());
  Eigen::VectorXd qt(rows());
  P(t, Pt);
  q(t, qt);
  return Pt.completeOrthogonalDecomposition().solve(qt);
}

}  // namespace tvsolve
