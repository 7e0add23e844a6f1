#include "function_problem.hpp"

#include "convert.hpp"

#include <pybind11/numpy.h>

#include <stdexcept>

namespace tvsolve::python {

FunctionProblem::FunctionProblem(std::string name, int rows, int cols, py::object f, py::object J,
                                 py::object f_t, py::object x0, py::object exact)
    : name_(std::move(name)),
      rows_(rows),
      cols_(cols),
      f_(std::move(f)),
      J_(std::move(J)),
      f_t_(std::move(f_t)),
      exact_(std::move(exact)),
      has_f_t_(!f_t_.is_none()),
      has_exact_(!exact_.is_none()) {
  if (rows < 1 || cols < 1)
    throw std::invalid_argument("problem '" + name_ + "': rows = " + std::to_string(rows) +
                                " and cols = " + std::to_string(cols) + " must be >= 1");
  for (const auto& [fn, what] : {std::pair{&f_, "f"}, {&J_, "J"}})
    if (!PyCallable_Check(fn->ptr()))
      throw py::type_error("problem '" + name_ + "': " + what + " must be callable as " +
                                  what + "(x, t)");
  if (has_f_t_ && !PyCallable_Check(f_t_.ptr()))
    throw py::type_error("problem '" + name_ + "': f_t must be callable as f_t(x, t) or None");
  if (has_exact_ && !PyCallable_Check(exact_.ptr()))
    throw py::type_error("problem '" + name_ + "': exact must be callable as exact(t) or None");
  x0_ = Eigen::VectorXd::Zero(cols);
  if (!x0.is_none()) {
    const std::vector<double> values = to_doubles(x0, "problem '" + name_ + "': x0");
    if (static_cast<int>(values.size()) != cols)
      throw std::invalid_argument("problem '" + name_ + "': x0 has " +
                                  std::to_string(values.size()) + " values, the problem has " +
                                  std::to_string(cols) + " unknowns");
    x0_ = Eigen::Map<const Eigen::VectorXd>(values.data(), cols);
  }
}

FunctionProblem::~FunctionProblem() {
  // The callables and a kept exception are Python objects: release them with the GIL.
  py::gil_scoped_acquire gil;
  error_ = nullptr;
  f_ = J_ = f_t_ = exact_ = py::object();
}

void FunctionProblem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                               const EvalRequest& request, Evaluation& out) const {
  py::gil_scoped_acquire gil;
  const std::string who = "problem '" + name_ + "': ";
  try {
    const py::array_t<double> xa(x.size(), x.data());  // a copy: the callback may keep it
    copy_vector(f_(xa, t), rows_, out.f, who + "f(x, t)");
    if (request.jacobian) copy_matrix(J_(xa, t), rows_, cols_, out.J_f_x, who + "J(x, t)");
    if (request.time_derivative) {
      if (!has_f_t_)
        throw std::invalid_argument(who +
                                    "the stepper reads f_t, and the problem defines none "
                                    "(give f_t=...)");
      copy_vector(f_t_(xa, t), rows_, out.f_t, who + "f_t(x, t)");
    }
  } catch (py::error_already_set& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = std::current_exception();
    out.fail(who + "a callback raised " + std::string(e.what()));
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = std::current_exception();
    out.fail(e.what());
  }
}

Eigen::VectorXd FunctionProblem::exact_solution(double t) const {
  if (!has_exact_) return Problem::exact_solution(t);
  py::gil_scoped_acquire gil;
  Eigen::VectorXd out;
  copy_vector(exact_(t), cols_, out, "problem '" + name_ + "': exact(t)");
  return out;
}

void FunctionProblem::rethrow_error() const {
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(error, error_);
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace tvsolve::python
