// Large sparse problem families (problems/sparse/), each with its exact
// solution built in, sized by unknowns, assembled in parallel (OpenMP) with
// the same bits on any number of threads.
//
// grid-linear  P(t) x = q(t) on a 2-D or 3-D grid, q = P x*(t) for a smooth
//              x*(t), m ≤ n equations. kind=well: P is the first m rows of
//              D(t) + E(t), D diagonal in [2, 3] and E neighbor couplings with
//              ‖E‖₂ ≤ 1, so σ_min(P) ≥ 1 for every t and size. kind=laplacian:
//              P is the weighted node-to-edge incidence of the grid with its
//              boundary tied to ground (unknowns on edges, equations on
//              nodes), so P Pᵀ is a weighted Dirichlet 5-point (7-point in 3-D)
//              Laplacian whose condition number grows like the number of nodes.
// bratu        −Δu + λ(t) e^u = g(t) on the unit square, 5-point differences,
//              g manufactured so that a known u*(t) is the exact discrete
//              solution; square, nonlinear, J = L + λ(t) diag(e^u). Not the classical
//              Bratu problem −Δu = λe^u (no fold here): that is bratu-classic
//              (problems/bratu_classic.hpp).
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/problems/five_point_grid.hpp"
#include "tvsolve/sparse_linear_problem.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tvsolve {

enum class GridKind { Well, Laplacian };

struct GridLinearOptions {
  long n = 10000;      // unknowns wanted; the grid rounds it
  int dim = 2;         // 2 or 3
  GridKind kind = GridKind::Well;
  long m = 0;          // equations; 0: round(ratio · n), at most what the kind allows
  double ratio = 0.5;  // m / n when m is 0
  std::uint64_t seed = 1;  // of the coefficients and of x*
};

class GridLinearSystem final : public SparseLinearProblem {
 public:
  // Throws std::invalid_argument on a bad size, m beyond what the kind
  // allows, or a size whose buffers would exceed the memory limit (the
  // message gives the estimate).
  explicit GridLinearSystem(const GridLinearOptions& options);

  std::string name() const override;
  Eigen::SparseMatrix<double> jacobian_pattern() const override;
  void P_values(double t, ProblemWorkspace*, Eigen::SparseMatrix<double>& out) const override;
  void P_dot_values(double t, ProblemWorkspace*, Eigen::SparseMatrix<double>& out) const override;
  void q(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  void q_dot(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  bool has_exact_solution() const override { return true; }
  Eigen::VectorXd exact_solution(double t) const override;

  int side() const { return side_; }  // grid points along each axis
  long nonzeros() const { return nonzeros_; }
  long nodes() const { return nodes_; }

  // For a process that owns a block of the grid (backends/petsc/distributed_grid_linear):
  // the node-major numbering puts each node's unknowns (kind=laplacian: the edges
  // it is the first node of, then its edges to ground) together, so that a
  // block of nodes owns a block of the equations (its nodes) and one of the
  // unknowns (their edges). kind=well: this class's numbering itself.
  long node_major_first(long node) const;  // node's first unknown; nodes() gives cols()
  long to_node_major(long column) const;
  long from_node_major(long unknown) const;
  // The columns of row i, in this class's numbering (out is cleared first).
  void row_columns(long i, std::vector<long>& out) const;
  // P_ij(t), or Ṗ_ij(t) when `derivative`, with s = sin t and c = cos t.
  double coefficient(long i, long j, double s, double c, bool derivative) const;
  // x*_j(t), or ẋ*_j(t) when `derivative`, with s = sin t and c = cos t.
  double exact(long j, double s, double c, bool derivative) const;

 private:
  struct Shape {
    int side = 0;
    long nodes = 0;
    int rows = 0, cols = 0;
  };
  static Shape shape_of(const GridLinearOptions& options);  // checks the options
  GridLinearSystem(const GridLinearOptions& options, const Shape& shape);
  struct Entry;
  template <class Value>
  void fill(Eigen::SparseMatrix<double>& out, Value value) const;
  void fill_exact(double t, bool derivative, Eigen::Ref<Eigen::VectorXd> out) const;

  GridLinearOptions options_;
  int side_ = 0;
  long nodes_ = 0, nonzeros_ = 0;
};

struct BratuOptions {
  long n = 10000;       // unknowns wanted: the interior points of an s x s grid, s = round(√n)
  double lambda = 1.0;  // λ(t) = lambda · (1 + sin(t) / 2), ≥ 0 (a monotone problem)
};

class BratuProblem final : public FivePointGridProblem {
 public:
  explicit BratuProblem(const BratuOptions& options);

  std::string name() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;
  bool has_exact_solution() const override { return true; }
  Eigen::VectorXd exact_solution(double t) const override;

  // The time functions of one t: u* = A φ1 + B φ2 with their derivatives, and λ.
  struct Manufactured {
    double A, A_dot, B, B_dot, lambda, lambda_dot;
  };
  Manufactured manufactured(double t) const;
  // Row i of f (and of f_t when f_t is not null) at the time of `m`, reading u at
  // node j as u(j): what evaluate() computes for each row, and what a process that
  // owns a block of rows computes for its own (backends/petsc).
  template <class U>
  void row(long i, const Manufactured& m, U u, double& f, double* f_t) const;
  // J's entries: the diagonal 4/h² + λ e^{u_i}, the neighbours' −1/h².
  double diagonal(const Manufactured& m, double u_i) const {
    return 4 * (1.0 / (h_ * h_)) + m.lambda * std::exp(u_i);
  }
  double coupling() const { return -1.0 / (h_ * h_); }
  // u*_i at the time of `m`.
  double exact_at(long i, const Manufactured& m) const {
    return (m.A * sin1_[i % side_] + m.B * sin2_[i % side_]) * sin1_[i / side_];
  }

 private:
  BratuOptions options_;
  Eigen::VectorXd sin1_, sin2_;  // sin(πx), sin(2πx) at the grid coordinates
};

template <class U>
void BratuProblem::row(long i, const Manufactured& m, U u, double& f, double* f_t) const {
  const long s = side_, a = i % s, b = i / s;
  const double inv_h2 = 1.0 / (h_ * h_);
  // u*, or u̇* with (A_dot, B_dot), at node (a, b).
  const auto star = [&](long na, long nb, double A, double B) {
    return (A * sin1_[na] + B * sin2_[na]) * sin1_[nb];
  };
  const double ui = u(i), us = star(a, b, m.A, m.B);
  const double eu = std::exp(ui), eus = std::exp(us);
  // L (u − u*) over the neighbors inside the grid (the boundary values are 0 for both).
  double lap = 4 * (ui - us), lap_dot = 4 * star(a, b, m.A_dot, m.B_dot);
  const auto neighbor = [&](long j, long ja, long jb) {
    lap -= u(j) - star(ja, jb, m.A, m.B);
    lap_dot -= star(ja, jb, m.A_dot, m.B_dot);
  };
  if (a > 0) neighbor(i - 1, a - 1, b);
  if (a < s - 1) neighbor(i + 1, a + 1, b);
  if (b > 0) neighbor(i - s, a, b - 1);
  if (b < s - 1) neighbor(i + s, a, b + 1);
  f = inv_h2 * lap + m.lambda * (eu - eus);
  // f_t = λ̇ e^u − ġ, ġ = L u̇* + λ̇ e^{u*} + λ e^{u*} u̇*.
  if (f_t)
    *f_t = m.lambda_dot * (eu - eus) - inv_h2 * lap_dot -
           m.lambda * eus * star(a, b, m.A_dot, m.B_dot);
}

// Make grid-linear and bratu spread over the processes of an MPI run, or return
// nullptr when the run has one process and the problems above serve (backends/petsc.hpp).
struct DistributedMakers {
  std::function<std::unique_ptr<Problem>(const GridLinearOptions&)> grid_linear;
  std::function<std::unique_ptr<Problem>(const BratuOptions&)> bratu;
};

// grid-linear and bratu; each comes from `distributed` when it makes one.
void register_sparse_problems(ProblemRegistry& registry, DistributedMakers distributed = {});

}  // namespace tvsolve
