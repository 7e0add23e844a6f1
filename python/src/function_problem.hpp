// A problem defined in Python: f, J and f_t as functions of (x, t) returning numpy arrays.
#pragma once

#include "tvsolve/problem.hpp"

#include <pybind11/pybind11.h>

#include <exception>
#include <memory>
#include <mutex>

namespace tvsolve::python {

namespace py = pybind11;

class FunctionProblem final : public Problem {
 public:
  // `f_t`, `x0` and `exact` may be None. Throws std::invalid_argument on bad sizes.
  FunctionProblem(std::string name, int rows, int cols, py::object f, py::object J, py::object f_t,
                  py::object x0, py::object exact);
  ~FunctionProblem() override;

  std::string name() const override { return name_; }
  int rows() const override { return rows_; }
  int cols() const override { return cols_; }
  // Takes the GIL, calls the functions, checks the shapes of what they return. A callback
  // that raises fails the evaluation (the run stops there) and keeps the exception for
  // rethrow_error(), so that the caller of the run sees the Python exception itself.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;
  Eigen::VectorXd default_initial_state() const override { return x0_; }
  bool has_exact_solution() const override { return has_exact_; }
  Eigen::VectorXd exact_solution(double t) const override;

  bool has_time_derivative() const { return has_f_t_; }
  // Raises the exception a callback raised during the last run, if any (GIL held).
  void rethrow_error() const;

 private:
  std::string name_;
  int rows_, cols_;
  py::object f_, J_, f_t_, exact_;
  bool has_f_t_, has_exact_;
  Eigen::VectorXd x0_;
  mutable std::mutex mutex_;
  mutable std::exception_ptr error_;
};

// A problem owned by Python (a FunctionProblem or a registered one), lent to a run that
// make_run builds: a plugin set's factory returns one.
class ProblemRef final : public Problem {
 public:
  explicit ProblemRef(std::shared_ptr<Problem> p) : p_(std::move(p)) {}
  std::string name() const override { return p_->name(); }
  int rows() const override { return p_->rows(); }
  int cols() const override { return p_->cols(); }
  JacobianStorage storage() const override { return p_->storage(); }
  Eigen::SparseMatrix<double> jacobian_pattern() const override { return p_->jacobian_pattern(); }
  std::unique_ptr<ProblemWorkspace> make_workspace() const override { return p_->make_workspace(); }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override {
    p_->evaluate(x, t, request, out);
  }
  Eigen::VectorXd default_initial_state() const override { return p_->default_initial_state(); }
  bool has_exact_solution() const override { return p_->has_exact_solution(); }
  Eigen::VectorXd exact_solution(double t) const override { return p_->exact_solution(t); }
  const Path* tracked_path() const override { return p_->tracked_path(); }
  const Problem& target() const { return *p_; }

 private:
  std::shared_ptr<Problem> p_;
};

// The Python-defined problem behind `problem`, lent or not; nullptr for a C++ problem.
inline const FunctionProblem* function_problem(const Problem& problem) {
  const auto* lent = dynamic_cast<const ProblemRef*>(&problem);
  return dynamic_cast<const FunctionProblem*>(lent ? &lent->target() : &problem);
}

}  // namespace tvsolve::python
