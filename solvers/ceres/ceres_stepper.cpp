#include "tvsolve/solvers/ceres.hpp"

#include "sample_model.hpp"

#include "tvsolve/config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace tvsolve {

const char* to_string(CeresLinearSolver solver) {
  switch (solver) {
    case CeresLinearSolver::Auto: return "auto";
    case CeresLinearSolver::DenseQr: return "dense-qr";
    case CeresLinearSolver::DenseNormalCholesky: return "dense-normal-cholesky";
    case CeresLinearSolver::SparseNormalCholesky: return "sparse-normal-cholesky";
  }
  return "?";
}

const char* to_string(CeresTrustRegion strategy) {
  return strategy == CeresTrustRegion::Dogleg ? "dogleg" : "levenberg-marquardt";
}

CeresLinearSolver parse_ceres_linear_solver(const std::string& text) {
  for (auto s : {CeresLinearSolver::Auto, CeresLinearSolver::DenseQr,
                 CeresLinearSolver::DenseNormalCholesky, CeresLinearSolver::SparseNormalCholesky})
    if (text == to_string(s)) return s;
  throw std::invalid_argument("ceres: linear_solver '" + text +
                              "' is not one of auto, dense-qr, dense-normal-cholesky, "
                              "sparse-normal-cholesky");
}

const char* to_string(CeresScaling scaling) {
  return scaling == CeresScaling::Jacobi ? "jacobi" : "none";
}

CeresScaling parse_ceres_scaling(const std::string& text) {
  if (text == "none") return CeresScaling::None;
  if (text == "jacobi") return CeresScaling::Jacobi;
  throw std::invalid_argument("ceres: scaling '" + text + "' is not one of none, jacobi");
}

CeresTrustRegion parse_ceres_trust_region(const std::string& text) {
  if (text == "levenberg-marquardt") return CeresTrustRegion::LevenbergMarquardt;
  if (text == "dogleg") return CeresTrustRegion::Dogleg;
  throw std::invalid_argument("ceres: trust_region '" + text +
                              "' is not one of levenberg-marquardt, dogleg");
}

bool CeresStepperOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (max_num_iterations < 1)
    return fail("max_num_iterations = " + std::to_string(max_num_iterations) + " must be >= 1");
  using Named = std::pair<const char*, double>;
  for (auto [key, value] : {Named{"function_tolerance", function_tolerance},
                            Named{"gradient_tolerance", gradient_tolerance},
                            Named{"parameter_tolerance", parameter_tolerance}})
    if (!(std::isfinite(value) && value >= 0.0 && value < 1.0))
      return fail(std::string(key) + " = " + format_number(value) + " must lie in [0, 1)");
  return true;
}

namespace {

// A dense Gauss–Newton system of a sparse problem holds m·n doubles in Ceres:
// refuse what would not be sane, as the dense problem plugins do.
constexpr double kMaxDenseEntries = 2.5e7;

ceres::LinearSolverType ceres_type(CeresLinearSolver solver) {
  switch (solver) {
    case CeresLinearSolver::DenseNormalCholesky: return ceres::DENSE_NORMAL_CHOLESKY;
    case CeresLinearSolver::SparseNormalCholesky: return ceres::SPARSE_NORMAL_CHOLESKY;
    default: return ceres::DENSE_QR;
  }
}

}  // namespace

struct CeresStepper::Impl {
  CeresStepperOptions options;
  ceres::Solver::Options solver;
  CeresLinearSolver linear_solver = CeresLinearSolver::DenseQr;  // resolved at reset
  Eigen::VectorXd x, x_k;  // x: the memory Ceres' parameter blocks point into
  long steps = 0;
  // The model refers to the sample's evaluation: declared first, destroyed last.
  std::unique_ptr<ceres_detail::SampleEvaluation> sample;
  std::unique_ptr<ceres::Problem> model;
};

CeresStepper::CeresStepper(const CeresStepperOptions& options) : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("ceres: " + why);
  impl_->options = options;
  ceres::Solver::Options& s = impl_->solver;
  s.max_num_iterations = options.max_num_iterations;
  s.function_tolerance = options.function_tolerance;
  s.gradient_tolerance = options.gradient_tolerance;
  s.parameter_tolerance = options.parameter_tolerance;
  s.trust_region_strategy_type = options.trust_region == CeresTrustRegion::Dogleg
                                     ? ceres::DOGLEG
                                     : ceres::LEVENBERG_MARQUARDT;
  if (options.scaling == CeresScaling::None) {
    // Every trust-region step then lies in the row space of J, so on an
    // underdetermined sample x moves the least (the minimum-norm correction of
    // the rules); Ceres' default diag(JᵀJ) damping lets x drift along the null
    // space of J from sample to sample (docs/ceres.md).
    s.jacobi_scaling = false;
    s.min_lm_diagonal = s.max_lm_diagonal = 1.0;
  }
  s.num_threads = 1;  // runs are parallel one level up (batches), not inside a sample
  s.logging_type = ceres::SILENT;
  s.minimizer_progress_to_stdout = false;
  if (options.linear_solver != CeresLinearSolver::Auto)
    impl_->linear_solver = options.linear_solver;
}

CeresStepper::~CeresStepper() = default;

const CeresStepperOptions& CeresStepper::options() const { return impl_->options; }

std::string CeresStepper::backend_name() const {
  std::string name = "ceres-";
  if (impl_->options.trust_region == CeresTrustRegion::Dogleg) name += "dogleg-";
  if (impl_->options.scaling == CeresScaling::Jacobi) name += "jacobi-";
  return name + to_string(impl_->linear_solver);
}

void CeresStepper::bind(const Problem& problem, const Eigen::VectorXd& x0,
                        std::shared_ptr<ProblemWorkspace> workspace) {
  Impl& s = *impl_;
  const int m = problem.rows(), n = problem.cols();
  if (x0.size() != n)
    throw std::invalid_argument("x0 has " + std::to_string(x0.size()) + " entries, problem '" +
                                problem.name() + "' has " + std::to_string(n) + " unknowns");
  const bool sparse = problem.storage() == JacobianStorage::Sparse;
  s.linear_solver = s.options.linear_solver != CeresLinearSolver::Auto
                        ? s.options.linear_solver
                        : (sparse ? CeresLinearSolver::SparseNormalCholesky
                                  : CeresLinearSolver::DenseQr);
  if (sparse && s.linear_solver != CeresLinearSolver::SparseNormalCholesky &&
      static_cast<double>(m) * static_cast<double>(n) > kMaxDenseEntries)
    throw std::invalid_argument("ceres: linear_solver " + std::string(to_string(s.linear_solver)) +
                                " would hold the " + std::to_string(m) + " x " + std::to_string(n) +
                                " Jacobian of sparse problem '" + problem.name() +
                                "' densely (limit 2.5e7 entries); use sparse-normal-cholesky");
  s.solver.linear_solver_type = ceres_type(s.linear_solver);
  std::string why;
  if (!s.solver.IsValid(&why)) throw std::invalid_argument("ceres: " + why);

  s.model.reset();
  s.x = x0;
  s.x_k = x0;
  s.sample = std::make_unique<ceres_detail::SampleEvaluation>(problem, s.x, std::move(workspace));
  ceres::Problem::Options model_options;
  model_options.evaluation_callback = s.sample.get();
  s.model = std::make_unique<ceres::Problem>(model_options);
  ceres_detail::add_residual_blocks(*s.sample, s.x, *s.model);
  s.steps = 0;
}

StepReport CeresStepper::step(double t_k, double /*dt*/,
                              const Eigen::Ref<const Eigen::VectorXd>& disturbance_term) {
  problem();  // throws before reset()
  Impl& s = *impl_;
  ceres_detail::SampleEvaluation& sample = *s.sample;
  // The measurement of the sample, noise-free: e_k = f(x_k, t_k); with J,
  // since Ceres' first request is at this point too.
  sample.aim(t_k);
  sample.evaluate_now(/*jacobian=*/true);
  StepReport report;
  report.residual_norm = sample.evaluation().f.norm();
  if (!sample.usable()) {
    report.evaluation_failed = sample.evaluation().failed;
    if (!report.evaluation_failed) report.status = FactorStatus::NonFinite;
    report.message = sample.trouble();
    return report;
  }

  sample.set_disturbance(disturbance_term);
  s.x_k = s.x;
  ceres::Solver::Summary summary;
  ceres::Solve(s.solver, s.model.get(), &summary);
  // Ceres' iteration list starts with the starting point, iteration 0.
  report.solve.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
  report.solve.converged = summary.termination_type == ceres::CONVERGENCE;
  if (report.solve.converged && s.x.allFinite()) {
    ++s.steps;
    report.updated = true;
    return report;
  }
  // No update: x stays x_k (Ceres wrote its trial points into x while it searched).
  s.x = s.x_k;
  if (summary.termination_type == ceres::NO_CONVERGENCE) {
    report.status = FactorStatus::NotConverged;
    report.message = "ceres did not converge in " + std::to_string(report.solve.iterations) +
                     " iterations (max_num_iterations = " +
                     std::to_string(s.options.max_num_iterations) + "): " + summary.message;
  } else if (report.solve.converged) {
    report.status = FactorStatus::NonFinite;
    report.message = "ceres converged to a point that is not finite";
  } else if (sample.evaluation().failed) {  // the evaluation that stopped it
    report.evaluation_failed = true;
    report.message = sample.trouble();
  } else {
    report.status = sample.usable() ? FactorStatus::Singular : FactorStatus::NonFinite;
    report.message = "ceres failed: " + (sample.usable() ? summary.message : sample.trouble());
  }
  return report;
}

double CeresStepper::residual_norm(double t) {
  problem();  // throws before reset()
  Impl& s = *impl_;
  s.sample->aim(t);
  s.sample->evaluate_now(/*jacobian=*/false);
  return s.sample->evaluation().f.norm();
}

const Eigen::VectorXd& CeresStepper::x() const { return impl_->x; }
long CeresStepper::steps() const { return impl_->steps; }

StepperState CeresStepper::save() const {
  StepperState state;
  state.stepper = name();
  state.x = impl_->x;
  state.steps = impl_->steps;
  return state;
}

void CeresStepper::restore(const StepperState& state) {
  if (state.stepper != name())
    throw std::invalid_argument("cannot restore a '" + state.stepper + "' state into a '" + name() +
                                "' stepper");
  if (state.x.size() != impl_->x.size())
    throw std::invalid_argument("saved state has " + std::to_string(state.x.size()) +
                                " unknowns, the stepper was reset with " +
                                std::to_string(impl_->x.size()));
  impl_->x = state.x;  // same size: the memory Ceres points into stays where it is
  impl_->steps = state.steps;
}

}  // namespace tvsolve
