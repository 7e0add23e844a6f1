// The solve-to-convergence baseline: at each sample the stepper solves
//
//     x_{k+1} = argmin_x ‖f(x, t_k) + d_k‖²
//
// with Ceres Solver (a trust-region method, warm-started from x_k), d_k the
// sample's disturbance term as the other rules see it. It is what a user who
// does not know the Newton-type rules would do, and the accuracy reference for
// problems without an exact solution: without noise it leaves only the lag of
// one sample (it solves the equation of t_k and is measured at t_{k+1}); with
// noise it follows the noisy equation exactly, since nothing in it rejects d_k.
//
// It implements Stepper directly, not the common form: Ceres factorizes the
// Gauss–Newton systems itself (dense QR, or sparse normal Cholesky for sparse
// problems), so the run's --backend does not reach it. Needs the tvsolve::ceres
// layer (TVSOLVE_HAVE_CERES).
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/stepper.hpp"

#include <memory>
#include <string>

namespace tvsolve {

enum class CeresLinearSolver {
  Auto,                  // dense QR for dense problems, sparse normal Cholesky for sparse ones
  DenseQr,
  DenseNormalCholesky,
  SparseNormalCholesky,
};
enum class CeresTrustRegion { LevenbergMarquardt, Dogleg };
// How the trust region measures a step.
enum class CeresScaling {
  // Unscaled, identity damping: every step lies in the row space of J, so an
  // underdetermined sample moves x the least (the rules' minimum-norm correction).
  None,
  // Ceres' defaults (Jacobi scaling, diag(JᵀJ) damping): x drifts along the
  // null space of J from sample to sample.
  Jacobi,
};

// "auto", "dense-qr", "dense-normal-cholesky", "sparse-normal-cholesky";
// "levenberg-marquardt", "dogleg"; "none", "jacobi". The parsers throw
// std::invalid_argument.
const char* to_string(CeresLinearSolver solver);
const char* to_string(CeresTrustRegion strategy);
const char* to_string(CeresScaling scaling);
CeresLinearSolver parse_ceres_linear_solver(const std::string& text);
CeresTrustRegion parse_ceres_trust_region(const std::string& text);
CeresScaling parse_ceres_scaling(const std::string& text);

// Ceres' own stopping rules (Solver::Options), tighter by default than
// Ceres' defaults, since the point of the baseline is accuracy.
struct CeresStepperOptions {
  int max_num_iterations = 100;       // per sample; reaching it stops the run (NotConverged)
  double function_tolerance = 1e-12;  // |Δcost| / cost
  double gradient_tolerance = 1e-12;  // max-norm of the projected gradient
  double parameter_tolerance = 1e-12; // ‖Δx‖ / (‖x‖ + tolerance)
  CeresLinearSolver linear_solver = CeresLinearSolver::Auto;
  CeresTrustRegion trust_region = CeresTrustRegion::LevenbergMarquardt;
  CeresScaling scaling = CeresScaling::None;
  bool IsValid(std::string* why) const;
};

class CeresStepper final : public Stepper {
 public:
  // Throws std::invalid_argument with the options' message when they are invalid.
  explicit CeresStepper(const CeresStepperOptions& options = {});
  ~CeresStepper() override;

  std::string name() const override { return "ceres"; }
  // "ceres-dense-qr", "ceres-sparse-normal-cholesky", "ceres-dogleg-jacobi-dense-qr" …:
  // the linear solver chosen for the problem of the last reset().
  std::string backend_name() const override;

  // reset() builds the Ceres model of the problem (see bind below).
  // StepReport::solve.iterations are Ceres' iterations for the sample; a
  // solve that stops at max_num_iterations is NotConverged, one whose first
  // evaluation fails is EvaluationFailed or NonFinite; x then stays x_k.
  StepReport step(double t_k, double dt,
                  const Eigen::Ref<const Eigen::VectorXd>& disturbance_term) override;
  double residual_norm(double t) override;

  const Eigen::VectorXd& x() const override;
  long steps() const override;
  StepperState save() const override;
  void restore(const StepperState& state) override;

  const CeresStepperOptions& options() const;

 protected:
  // Builds the Ceres model of the problem (one residual block for a dense
  // problem; one per row, on scalar parameter blocks, for a sparse one, so
  // that Ceres sees the pattern). Throws std::invalid_argument on a size
  // mismatch, or a dense linear solver asked for a sparse problem beyond
  // 2.5e7 entries of J.
  void bind(const Problem& problem, const Eigen::VectorXd& x0,
            std::shared_ptr<ProblemWorkspace> workspace) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Registers "ceres" with its options as declared settings.
void register_ceres_steppers(StepperRegistry& registry);

}  // namespace tvsolve
