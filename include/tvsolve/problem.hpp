// The equation f(x, t) = 0 that a stepper drives to zero, sample by sample.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "tvsolve/distribution.hpp"

#include <map>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

namespace tvsolve {

class Path;  // problems/path.hpp

// Rows first … first+count−1 of f, a part a trace reports by its norm (a pose
// task's position and orientation errors).
struct ResidualPart {
  std::string name;
  int first = 0;
  int count = 0;
};

// A problem whose solution may end at a fold (a turning point: as t advances J becomes
// singular, and past it no solution is near) asks the run to watch for it. The stepper
// estimates σ_min(J_k) at every sample with the factorization its update made
// (fold_watch.hpp), and the run stops with RunStatus::Fold at the first sample where the
// estimate is at most `tolerance` (docs/zoo-nonlinear.md).
struct FoldWatch {
  double tolerance = 0.0;  // 0: no watch
  int iterations = 3;      // inverse-iteration solves per sample
};

// How a problem stores its Jacobian J_f_x = ∂f/∂x.
enum class JacobianStorage { Dense, Sparse };

// What a stepper asks of one evaluation. The residual f is always filled.
struct EvalRequest {
  bool jacobian = false;         // J_f_x
  bool time_derivative = false;  // f_t = ∂f/∂t
};

// Scratch space a problem may need per run (Pinocchio's Model/Data split: the
// problem is immutable and shared by many runs, each run owns its workspace).
struct ProblemWorkspace {
  virtual ~ProblemWorkspace() = default;
};

// The outputs of one evaluation, reused from sample to sample so that the hot
// path does not allocate once the sizes are set.
struct Evaluation {
  Eigen::VectorXd f;                          // residual f(x, t), size m
  Eigen::MatrixXd J_f_x;                      // dense Jacobian, m x n
  Eigen::SparseMatrix<double> J_f_x_sparse;   // sparse Jacobian, fixed pattern
  Eigen::VectorXd f_t;                        // time derivative ∂f/∂t, size m
  // The run's workspace, made by Problem::make_workspace. Shared: the one who
  // drives the run (a Formulation) may hold it too, to set per-sample
  // parameters in it or save it for a checkpoint, while a stepper evaluates.
  std::shared_ptr<ProblemWorkspace> workspace;

  // A problem that cannot evaluate at (x, t) — an inner solve that did not
  // converge, a configuration it cannot reach — says so here instead of
  // returning made-up numbers; the stepper then makes no update and the run
  // stops with that message. Callers clear it before each evaluation.
  bool failed = false;
  std::string failure;
  void fail(std::string why) {
    failed = true;
    failure = std::move(why);
  }
};

class Problem {
 public:
  virtual ~Problem() = default;

  virtual std::string name() const = 0;
  // m and n, the equations and unknowns THIS PROCESS holds: the whole problem's in
  // one process, the rank's blocks of a distributed one (the whole system's are
  // global_rows(problem) and global_cols(problem) below).
  virtual int rows() const = 0;
  virtual int cols() const = 0;

  virtual JacobianStorage storage() const { return JacobianStorage::Dense; }
  // The sparsity pattern of J_f_x, compressed, announced once per run (sparse
  // problems only); evaluate() then writes only its values. Should the
  // pattern change between samples after all, the sparse backends notice and
  // analyze the new one (docs/sparse.md): slower, never wrong.
  virtual Eigen::SparseMatrix<double> jacobian_pattern() const;

  // Per-run scratch space; nullptr when the problem needs none.
  virtual std::unique_ptr<ProblemWorkspace> make_workspace() const { return nullptr; }

  // Fills out.f and, when asked, out.J_f_x (or out.J_f_x_sparse) and out.f_t at (x, t).
  // Must be safe to call concurrently on one Problem with distinct Evaluations
  // that share no workspace.
  virtual void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                        const EvalRequest& request, Evaluation& out) const = 0;

  // ‖f‖₂ of a vector of this problem's rows (a residual). The steppers measure
  // residuals only through this, so that a problem whose rows are spread over
  // processes can hold its own part and reduce over the processes.
  // The default is f.norm() in one process, and the reduction over the ranks of
  // a distributed problem's parts.
  virtual double norm(const Eigen::Ref<const Eigen::VectorXd>& f) const;

  // How the problem is spread over processes; nullptr (the default): it is
  // whole in this one. A distributed problem's rows() and cols() are its
  // rank's blocks (distribution.hpp, docs/distributed.md).
  virtual const Distribution* distribution() const { return nullptr; }

  // The path r_d(t) a tracking problem's f measures from (f = p(x) − r_d(t) in its first three
  // rows), so that a figure can draw it; nullptr (the default): no path.
  virtual const Path* tracked_path() const { return nullptr; }

  // Named parts of f whose norms the trace writes beside the residual (one column each);
  // default: none.
  virtual std::vector<ResidualPart> residual_parts() const { return {}; }

  // The part of a run's workspace that carries over from one sample to the
  // next (a warm start), as named vectors, so that a checkpoint continues the
  // run exactly. Default: none. restore_workspace throws std::invalid_argument
  // on parts it does not know or whose sizes are wrong.
  virtual void save_workspace(const ProblemWorkspace& workspace,
                              std::map<std::string, Eigen::VectorXd>& parts) const;
  virtual void restore_workspace(ProblemWorkspace& workspace,
                                 const std::map<std::string, Eigen::VectorXd>& parts) const;

  // The fold watch the problem asks for (default: none, tolerance 0).
  virtual FoldWatch fold_watch() const { return {}; }
  // The problem's parameters at t, for the message of a run that stopped at a fold
  // ("lambda = 6.782"); empty by default.
  virtual std::string parameters_at(double /*t*/) const { return {}; }

  // Bounds on the unknowns that every update must keep (a robot's joint limits;
  // docs/robots.md, "Joint limits"). A problem that has them answers true, and the stepper
  // hands each update x_{k+1} it made from x_k to limit_step() before it takes it:
  // `eval` is the evaluation at (x_k, t_k) the update came from (f, J_f_x, the run's
  // workspace), dt the sample's Δ. limit_step makes x_next feasible in place and returns
  // true, or returns false with `why` (one line naming the unknown and its bound) when the
  // bounds block the update: the stepper then makes none and the run ends with
  // RunStatus::JointLimit. Why a hook after the update: docs/architecture.md.
  virtual bool limits_steps() const { return false; }
  virtual bool limit_step(const Eigen::Ref<const Eigen::VectorXd>& x_k, double dt,
                          const Evaluation& eval, Eigen::Ref<Eigen::VectorXd> x_next,
                          std::string& why) const;

  // A starting point when the user gives none (default: the zero vector). Override it for a
  // nonlinear problem: at zero J may be singular or the iteration leave for another root.
  virtual Eigen::VectorXd default_initial_state() const;

  // The exact solution x*(t), for tests; only when has_exact_solution(). For an
  // underdetermined system, one point of the solution set (LinearProblem::minimum_norm_solution).
  virtual bool has_exact_solution() const { return false; }
  virtual Eigen::VectorXd exact_solution(double t) const;
};

// The whole system's M and N: rows() and cols() in one process, the
// distribution's global sizes when the problem is spread over processes.
Eigen::Index global_rows(const Problem& problem);
Eigen::Index global_cols(const Problem& problem);

// `local` on every rank of the problem's distribution (`local` itself in one
// process): how the steppers and the driver agree on each decision to stop.
bool on_all_ranks(const Problem& problem, bool local);

// Makes an Evaluation ready for `problem`: sizes its buffers and makes its workspace.
// A sparse problem gets J_f_x_sparse with its pattern and no dense J.
void prepare_evaluation(const Problem& problem, Evaluation& eval);
// The same with the run's `workspace` (one problem.make_workspace() made; null
// when the problem needs none), shared with the caller instead of a new one.
void prepare_evaluation(const Problem& problem, Evaluation& eval,
                        std::shared_ptr<ProblemWorkspace> workspace);

// `ws` as the exact type T that a problem's make_workspace made, or nullptr
// when it is another (or null). One comparison of types, not dynamic_cast's
// walk of the hierarchy: it runs at every evaluation.
template <class T>
T* workspace_as(ProblemWorkspace* ws) {
  return ws != nullptr && typeid(*ws) == typeid(T) ? static_cast<T*>(ws) : nullptr;
}

}  // namespace tvsolve
