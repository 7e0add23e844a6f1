// bratu: f(u, t) = L u + λ(t) e^u − g(t) = 0 on the s x s interior points of
// the unit square (problems/sparse.hpp), L the 5-point −Δ with zero boundary
// values, h = 1/(s + 1). g(t) = L u* + λ e^{u*} for
//   u*(x, y, t) = (1 + sin(t)/2) sin(πx) sin(πy) + cos(t)/4 · sin(2πx) sin(πy),
// so u*(t) solves the discrete problem exactly. f is formed as
// L (u − u*) + λ (e^u − e^{u*}), which is exactly zero at u = u*.
#include "tvsolve/parallel_for.hpp"
#include "tvsolve/problems/sparse.hpp"

#include "sizing.hpp"
#include "tvsolve/config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tvsolve {

BratuProblem::Manufactured BratuProblem::manufactured(double t) const {
  const double s = std::sin(t), c = std::cos(t), l = options_.lambda;
  return {1.0 + 0.5 * s, 0.5 * c, 0.25 * c, -0.25 * s, l * (1.0 + 0.5 * s), 0.5 * l * c};
}

namespace {

const BratuOptions& checked(const BratuOptions& options) {
  if (options.n < 4)
    throw std::invalid_argument("bratu: n = " + std::to_string(options.n) + " must be at least 4");
  if (!(options.lambda >= 0.0 && std::isfinite(options.lambda)))
    throw std::invalid_argument("bratu: lambda must be finite and >= 0");
  return options;
}

}  // namespace

BratuProblem::BratuProblem(const BratuOptions& options)
    : FivePointGridProblem("bratu", checked(options).n), options_(options) {
  const double pi = 3.14159265358979323846;
  sin1_.resize(side_);
  sin2_.resize(side_);
  for (int a = 0; a < side_; ++a) {
    sin1_[a] = std::sin(pi * (a + 1) * h_);
    sin2_[a] = std::sin(2 * pi * (a + 1) * h_);
  }
}

std::string BratuProblem::name() const {
  return "bratu (" + std::to_string(side_) + "^2 interior points, lambda " +
         format_number(options_.lambda) + ")";
}

void BratuProblem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                            const EvalRequest& request, Evaluation& out) const {
  const Manufactured m = manufactured(t);
  const long n = nodes_;
  const double* u = x.data();
  const auto at = [u](long j) { return u[j]; };
  double* f = out.f.data();
  double* f_t = request.time_derivative ? out.f_t.data() : nullptr;
  parallel_for(n, [&](long i) { row(i, m, at, f[i], f_t ? f_t + i : nullptr); });
  if (!request.jacobian) return;
  Eigen::SparseMatrix<double>& J = out.J_f_x_sparse;
  const int* outer = J.outerIndexPtr();
  const int* inner = J.innerIndexPtr();
  double* values = J.valuePtr();
  parallel_for(n, [&](long j) {
    for (int k = outer[j]; k < outer[j + 1]; ++k)
      values[k] = inner[k] == j ? diagonal(m, u[j]) : coupling();
  });
}

Eigen::VectorXd BratuProblem::exact_solution(double t) const {
  const Manufactured m = manufactured(t);
  Eigen::VectorXd x(nodes_);
  for (long i = 0; i < nodes_; ++i) x[i] = exact_at(i, m);
  return x;
}

}  // namespace tvsolve
