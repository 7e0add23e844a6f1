// bratu-classic: the classical Bratu (Liouville–Gelfand) problem
//
//     −Δu = λ(t) e^u on the unit square, u = 0 on its boundary,
//
// with 5-point differences on the s x s interior points (h = 1/(s + 1), the numbering of
// `bratu`, problems/sparse.hpp): f(u, t) = L u − λ(t) e^u, J = L − λ(t) diag(e^u), symmetric,
// f_t = −λ̇ e^u. λ rises linearly, λ(t) = lambda0 + (lambda1 − lambda0) t / ramp. The lower
// branch of solutions ends at a fold λ* (≈ 6.808 for the continuous problem; the discrete
// fold moves with the grid): there J is singular, and past it there is no solution. The
// problem asks the run to watch for it (FoldWatch): the run stops with RunStatus::Fold where
// the estimate of σ_min(J) falls to fold_tol · σ_min(L), σ_min(L) = 8/h² sin²(πh/2) being J's
// at λ = 0 (docs/zoo-nonlinear.md). Unlike `bratu` (+λe^u with a manufactured right-hand
// side and a known solution), this problem has no closed-form solution.
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/problems/five_point_grid.hpp"
#include "tvsolve/schema.hpp"

#include <string>

namespace tvsolve {

struct BratuClassicOptions {
  long n = 961;           // unknowns wanted: the interior points of an s x s grid, s = round(√n)
  double lambda0 = 1.0;   // λ(0)
  double lambda1 = 8.0;   // λ(ramp)
  double ramp = 10.0;     // the time over which λ goes from lambda0 to lambda1
  double fold_tol = 0.1;  // stop where σ_min(J) ≤ fold_tol · σ_min(L); 0: no watch
  int fold_steps = 3;     // inverse-iteration solves per sample for the estimate
  // Each field's setting, declared once (key, range, help).
  static const OptionsSchema<BratuClassicOptions>& settings();
};

class BratuClassicProblem final : public FivePointGridProblem {
 public:
  // Throws std::invalid_argument on a bad option or a size beyond the memory limit.
  explicit BratuClassicProblem(const BratuClassicOptions& options);

  std::string name() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;
  FoldWatch fold_watch() const override;
  std::string parameters_at(double t) const override;
  // The lower-branch solution at t = 0 (λ = lambda0), so that a run starts on its branch.
  Eigen::VectorXd default_initial_state() const override { return branch_solution(0.0); }

  double lambda(double t) const;
  double lambda_dot() const { return (options_.lambda1 - options_.lambda0) / options_.ramp; }
  // σ_min(L), the smallest eigenvalue of the 5-point −Δ: J's smallest singular value at λ = 0.
  double laplacian_sigma_min() const;
  // The solution on the lower branch at λ(t), by Newton's method continued from u = 0 in λ
  // (sparse LDLᵀ of J), converged to rounding: what a tracker follows. Throws
  // std::invalid_argument where Newton does not converge (beyond the fold there is none).
  Eigen::VectorXd branch_solution(double t) const;

 private:
  // evaluate() at λ and λ̇ themselves.
  void fill(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda, double lambda_dot,
            const EvalRequest& request, Evaluation& out) const;

  BratuClassicOptions options_;
};

// bratu-classic in the registry with its settings (problems/sparse/register.cpp).
void register_bratu_classic(ProblemRegistry& registry);

}  // namespace tvsolve
