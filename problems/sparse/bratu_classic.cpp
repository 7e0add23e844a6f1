// bratu-classic: f(u, t) = L u − λ(t) e^u (include/tvsolve/problems/bratu_classic.hpp).
#include "tvsolve/problems/bratu_classic.hpp"

#include "sizing.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/config.hpp"
#include "tvsolve/parallel_for.hpp"
#include "tvsolve/sparse_products.hpp"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <stdexcept>

namespace tvsolve {
const OptionsSchema<BratuClassicOptions>& BratuClassicOptions::settings() {
  using O = BratuClassicOptions;
  static const auto schema =
      OptionsSchema<O>("bratu-classic")
          .integer("n", &O::n, "unknowns: interior points of an s x s grid, s = round(sqrt(n))",
                   Range::at_least(4))
          .real("lambda0", &O::lambda0, "lambda at t = 0", Range::closed(-1e6, 1e6))
          .real("lambda1", &O::lambda1, "lambda at t = ramp (linear in t)", Range::closed(-1e6, 1e6))
          .real("ramp", &O::ramp, "time over which lambda goes from lambda0 to lambda1 (the run's tf)",
                Range::open(0.0, 1e9))
          .real("fold_tol", &O::fold_tol,
                "stop with status fold where sigma_min(J) <= fold_tol * sigma_min(L); 0: no watch",
                Range{0.0, 1.0, false, true})
          .integer("fold_steps", &O::fold_steps,
                   "inverse-iteration solves per sample estimating sigma_min(J)", Range::closed(1, 100));
  return schema;
}

namespace {

const BratuClassicOptions& checked(const BratuClassicOptions& options) {
  std::string why;
  if (!BratuClassicOptions::settings().valid(options, &why)) throw std::invalid_argument(why);
  return options;
}

}  // namespace

BratuClassicProblem::BratuClassicProblem(const BratuClassicOptions& options)
    : FivePointGridProblem("bratu-classic", checked(options).n), options_(options) {}

std::string BratuClassicProblem::name() const {
  return "bratu-classic (" + std::to_string(side_) + "^2 interior points, lambda " +
         format_number(options_.lambda0) + " -> " + format_number(options_.lambda1) + ")";
}

double BratuClassicProblem::lambda(double t) const { return options_.lambda0 + lambda_dot() * t; }

double BratuClassicProblem::laplacian_sigma_min() const {
  const double pi = 3.14159265358979323846, s = std::sin(0.5 * pi * h_);
  return 8.0 / (h_ * h_) * s * s;
}

FoldWatch BratuClassicProblem::fold_watch() const {
  FoldWatch watch;
  watch.tolerance = options_.fold_tol * laplacian_sigma_min();
  watch.iterations = options_.fold_steps;
  return watch;
}

std::string BratuClassicProblem::parameters_at(double t) const {
  TextStream text;  // six digits: 1 % is what the fold's value is asked to
  text << std::setprecision(6) << "lambda = " << lambda(t);
  return text.str();
}

void BratuClassicProblem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                                   const EvalRequest& request, Evaluation& out) const {
  fill(x, lambda(t), lambda_dot(), request, out);
}

void BratuClassicProblem::fill(const Eigen::Ref<const Eigen::VectorXd>& x, double l,
                               double l_dot, const EvalRequest& request, Evaluation& out) const {
  const long n = nodes_, s = side_;
  const double inv_h2 = 1.0 / (h_ * h_);
  const double* u = x.data();
  double* f = out.f.data();
  double* f_t = request.time_derivative ? out.f_t.data() : nullptr;
  parallel_for(n, [&](long i) {
    const long a = i % s, b = i / s;
    double lap = 4 * u[i];
    if (a > 0) lap -= u[i - 1];
    if (a < s - 1) lap -= u[i + 1];
    if (b > 0) lap -= u[i - s];
    if (b < s - 1) lap -= u[i + s];
    const double eu = std::exp(u[i]);
    f[i] = inv_h2 * lap - l * eu;
    if (f_t) f_t[i] = -l_dot * eu;
  });
  if (!request.jacobian) return;
  Eigen::SparseMatrix<double>& J = out.J_f_x_sparse;
  const int* outer = J.outerIndexPtr();
  const int* inner = J.innerIndexPtr();
  double* values = J.valuePtr();
  parallel_for(n, [&](long j) {
    for (int k = outer[j]; k < outer[j + 1]; ++k)
      values[k] = inner[k] == j ? 4 * inv_h2 - l * std::exp(u[j]) : -inv_h2;
  });
}

Eigen::VectorXd BratuClassicProblem::branch_solution(double t) const {
  const double target = lambda(t);
  Evaluation eval;
  prepare_evaluation(*this, eval);
  EvalRequest jacobian;
  jacobian.jacobian = true;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nodes_);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  ldlt.analyzePattern(eval.J_f_x_sparse);
  // Continued in λ from 0 (u = 0 solves λ = 0) in steps small enough for Newton to stay on the
  // lower branch.
  constexpr int kSteps = 16;
  for (int step = 1; step <= kSteps; ++step) {
    const double l = target * step / kSteps;
    bool converged = false;
    for (int iteration = 0; iteration < 50 && !converged; ++iteration) {
      fill(u, l, 0.0, jacobian, eval);
      ldlt.factorize(eval.J_f_x_sparse);
      if (ldlt.info() != Eigen::Success) break;
      const Eigen::VectorXd du = ldlt.solve(eval.f);
      u -= du;
      converged = du.lpNorm<Eigen::Infinity>() <= 1e-13 * std::max(1.0, u.lpNorm<Eigen::Infinity>());
    }
    if (!converged || !u.allFinite())
      throw std::invalid_argument(
          "bratu-classic: Newton's method found no solution on the lower branch at lambda = " +
          format_number(target) + " (continued from lambda = 0, it failed at " + format_number(l) +
          "; beyond the fold, near 6.8, there is none)");
  }
  return u;
}

void register_bratu_classic(ProblemRegistry& registry) {
  registry.add("bratu-classic",
               "sparse -Laplace(u) = lambda(t) e^u on the unit square (5-point), lambda rising "
               "linearly; the run stops with status fold before the fold of the branch",
               BratuClassicOptions::settings().schema(),
               [](const Settings& s, const BackendMaker&) -> std::unique_ptr<Problem> {
                 return std::make_unique<BratuClassicProblem>(BratuClassicOptions::settings().read(s));
               });
}

}  // namespace tvsolve
