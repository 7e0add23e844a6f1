#include "convert.hpp"

#include <pybind11/numpy.h>

#include <stdexcept>

namespace tvsolve::python {

std::string type_name(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

py::object callable_or_none(const py::object& value, const std::string& what,
                            const std::string& signature) {
  if (!value.is_none() && !PyCallable_Check(value.ptr()))
    throw py::type_error(what + ": expected a callable " + signature + " or None, got " +
                         type_name(value));
  return value;
}

namespace {

// A Python number as a double, or false when it is none (bool is refused: it is no number
// here, and so is a complex: its imaginary part would be dropped).
bool as_number(const py::handle& value, double& out) {
  if (py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value)) return false;
  if (PyComplex_Check(value.ptr()) || !PyNumber_Check(value.ptr())) return false;
  if (py::hasattr(value, "dtype") && py::str(value.attr("dtype").attr("kind")).cast<std::string>() == "c")
    return false;  // a numpy complex scalar
  out = value.cast<double>();
  return true;
}

std::string setting_text(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::sequence>(value) || py::isinstance<py::array>(value)) {
    std::string out;
    for (double v : to_doubles(value, what)) out += (out.empty() ? "" : ",") + format_number(v);
    return out;
  }
  // Integers exactly (a double would round those above 2^53); numpy's too.
  if (py::isinstance<py::int_>(value) || PyIndex_Check(value.ptr()))
    return py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
  double number = 0;
  if (as_number(value, number)) return format_number(number);
  throw py::type_error(what + ": expected a number, text or a list of numbers, got " +
                       type_name(value));
}

}  // namespace

Config to_config(const py::handle& settings, const std::string& what) {
  Config config;
  if (settings.is_none()) return config;
  if (!py::isinstance<py::dict>(settings))
    throw py::type_error(what + ": expected a dict, got " + type_name(settings));
  for (const auto& [key, value] : settings.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key))
      throw py::type_error(what + ": keys must be text, got " + type_name(key));
    const std::string k = key.cast<std::string>();
    config.set(k, setting_text(value, what + "['" + k + "']"));
  }
  return config;
}

std::vector<std::string> to_specs(const py::handle& noise) {
  if (noise.is_none()) return {};
  if (py::isinstance<py::str>(noise)) return {noise.cast<std::string>()};
  if (!py::isinstance<py::sequence>(noise))
    throw py::type_error("noise: expected a spec such as 'constant:200' or a list of them, got " +
                         type_name(noise));
  std::vector<std::string> out;
  for (const py::handle& item : noise) {
    if (!py::isinstance<py::str>(item))
      throw py::type_error("noise: expected a spec such as 'constant:200' or a list of them, got " +
                           type_name(item));
    out.push_back(item.cast<std::string>());
  }
  return out;
}

std::vector<double> to_doubles(const py::handle& values, const std::string& what) {
  if (values.is_none()) return {};
  std::vector<double> out;
  if (py::isinstance<py::str>(values) || !py::hasattr(values, "__iter__"))
    throw py::type_error(what + ": expected a sequence of numbers, got " + type_name(values));
  for (const py::handle& item : values) {
    double v = 0;
    if (!as_number(item, v))
      throw py::type_error(what + ": expected numbers, got " + type_name(item));
    out.push_back(v);
  }
  return out;
}

void set_window(const py::handle& window, SimulateOptions& options) {
  if (window.is_none()) return;
  const std::vector<double> w = to_doubles(window, "window");
  if (w.size() != 2)
    throw std::invalid_argument("window: expected (T0, T1), got " + std::to_string(w.size()) +
                                " numbers");
  options.window_set = true;
  options.window = Window{w[0], w[1]};
}

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_text(const Array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out += (i ? ", " : "") + std::to_string(a.shape(i));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

// The array a callback returned, as doubles. Its own dtype is looked at first: a cast to
// double would drop an imaginary part without a word (numpy's ComplexWarning only), and read
// text or booleans as numbers.
Array as_array(const py::handle& value, const std::string& what) {
  const auto not_numbers = [&] {
    return std::invalid_argument(what + " returned " + type_name(value) +
                                 ", not an array of numbers");
  };
  const py::array own = py::array::ensure(value);
  if (!own) {
    PyErr_Clear();
    throw not_numbers();
  }
  const char kind = own.dtype().kind();
  if (kind == 'c')
    throw std::invalid_argument(what + " returned complex values (dtype " +
                                py::str(own.dtype()).cast<std::string>() +
                                "); f, J and f_t are real: return their real part if that is "
                                "what is meant");
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'O') {
    if (!py::isinstance<py::array>(value)) throw not_numbers();  // text, True, …
    throw std::invalid_argument(what + " returned an array of dtype " +
                                py::str(own.dtype()).cast<std::string>() + ", not of numbers");
  }
  Array a = Array::ensure(own);
  if (!a) {
    PyErr_Clear();
    throw not_numbers();
  }
  return a;
}

}  // namespace

void copy_vector(const py::handle& value, Eigen::Index size, Eigen::VectorXd& out,
                 const std::string& what) {
  const Array a = as_array(value, what);
  if (a.ndim() != 1 || a.shape(0) != size)
    throw std::invalid_argument(what + " returned shape " + shape_text(a) + ", expected (" +
                                std::to_string(size) + ",)");
  out = Eigen::Map<const Eigen::VectorXd>(a.data(), size);
}

void copy_matrix(const py::handle& value, Eigen::Index rows, Eigen::Index cols,
                 Eigen::MatrixXd& out, const std::string& what) {
  const Array a = as_array(value, what);
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != cols)
    throw std::invalid_argument(what + " returned shape " + shape_text(a) + ", expected (" +
                                std::to_string(rows) + ", " + std::to_string(cols) + ")");
  out = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      a.data(), rows, cols);
}

}  // namespace tvsolve::python
