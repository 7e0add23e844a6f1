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

}  // namespace tvsolve::python
