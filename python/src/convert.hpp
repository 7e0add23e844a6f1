// Python values to the library's: settings dicts to Config, noise specs, states.
#pragma once

#include "tvsolve/config.hpp"
#include "tvsolve/simulate.hpp"

#include <pybind11/pybind11.h>

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace tvsolve::python {

namespace py = pybind11;

// {"m": 10, "theta": 0.25, "q0": [0, 1], "timing": "smooth"} → Config, numbers in their
// shortest exact text (as the CLI's flags and a TOML file give them). None → empty. `what`
// names the argument in a TypeError.
Config to_config(const py::handle& settings, const std::string& what);
// The name of `value`'s Python type, for messages ("NoneType", "int").
std::string type_name(const py::handle& value);

// The object of bound class T that `value` is: a TypeError naming `what`, what it expects
// ("a tvsolve.Problem") and the type given otherwise — None included, so that no function of
// the binding ever sees a null object.
template <class T>
std::shared_ptr<T> object_of(const py::handle& value, const std::string& what,
                             const std::string& expected) {
  if (value.is_none() || !py::isinstance<T>(value))
    throw py::type_error(what + ": expected " + expected + ", got " + type_name(value));
  return value.cast<std::shared_ptr<T>>();
}
template <class T>
T& reference_of(const py::handle& value, const std::string& what, const std::string& expected) {
  if (value.is_none() || !py::isinstance<T>(value))
    throw py::type_error(what + ": expected " + expected + ", got " + type_name(value));
  return value.cast<T&>();
}

// A callable or None (given back as None); a TypeError naming `what` otherwise.
py::object callable_or_none(const py::object& value, const std::string& what,
                            const std::string& signature);

// "constant:200" or ["constant:200", "uniform:0,1"] or None; a TypeError otherwise.
std::vector<std::string> to_specs(const py::handle& noise);
// A sequence of numbers (list, tuple, 1-D numpy array) or None → values.
std::vector<double> to_doubles(const py::handle& values, const std::string& what);
// window=(T0, T1) into the options (None: leave them at the default window).
void set_window(const py::handle& window, SimulateOptions& options);
// A 1-D array of `size` numbers returned by a callback (a 2-D when `cols` ≥ 0): copied into
// `out`; throws std::invalid_argument naming `what` and the shapes when they differ.
void copy_vector(const py::handle& value, Eigen::Index size, Eigen::VectorXd& out,
                 const std::string& what);
void copy_matrix(const py::handle& value, Eigen::Index rows, Eigen::Index cols,
                 Eigen::MatrixXd& out, const std::string& what);

}  // namespace tvsolve::python
