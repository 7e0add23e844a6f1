#include "tvsolve/sparse_linear_problem.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

struct SparseLinearWorkspace final : ProblemWorkspace {
  SparseRowView rows;
  Eigen::SparseMatrix<double> P_dot;
  Eigen::VectorXd scratch;
  std::unique_ptr<ProblemWorkspace> own;  // the derived problem's
};

}  // namespace

SparseLinearProblem::SparseLinearProblem(int m, int n) : m_(m), n_(n) {
  if (m <= 0 || n <= 0)
    throw std::invalid_argument("a sparse linear problem needs m, n > 0, got m = " +
                                std::to_string(m) + ", n = " + std::to_string(n));
}

std::unique_ptr<ProblemWorkspace> SparseLinearProblem::make_workspace() const {
  auto ws = std::make_unique<SparseLinearWorkspace>();
  ws->P_dot = jacobian_pattern();
  ws->P_dot.makeCompressed();
  ws->rows = SparseRowView(ws->P_dot);
  ws->scratch.setZero(n_);
  ws->own = make_scratch();
  return ws;
}

void SparseLinearProblem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                                   const EvalRequest& request, Evaluation& out) const {
  auto* ws = dynamic_cast<SparseLinearWorkspace*>(out.workspace.get());
  if (ws == nullptr) throw std::logic_error(name() + ": evaluation was not prepared for it");
  // J_f_x = P is needed for f anyway, so it is always filled.
  Eigen::SparseMatrix<double>& P = out.J_f_x_sparse;
  P_values(t, ws->own.get(), P);
  const SparseLinearTerms terms{P, nullptr, ws->rows, ws->scratch, ws->own.get()};
  q(t, terms, out.f);
  ws->rows.multiply_minus(P, x, out.f);  // f = P x − q
  if (request.time_derivative) {
    P_dot_values(t, ws->own.get(), ws->P_dot);
    const SparseLinearTerms with_dot{P, &ws->P_dot, ws->rows, ws->scratch, ws->own.get()};
    q_dot(t, with_dot, out.f_t);
    ws->rows.multiply_minus(ws->P_dot, x, out.f_t);  // f_t = Ṗ x − q̇
  }
}

}  // namespace tvsolve
