// tvsolve.run(...) — keywords mirroring `tvsolve run`'s flags — and
// tvsolve.simulate(problem, stepper, ...), returning the summary and the trace
// as numpy arrays (and the states on request); experiment files.
#include "bindings.hpp"
#include "convert.hpp"
#include "function_problem.hpp"
#include "signal_poll.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/run_figure.hpp"
#include "tvsolve/report/summary_json.hpp"
#include "tvsolve/run_description.hpp"
#include "tvsolve/run_spec.hpp"
#ifdef TVSOLVE_HAVE_TOML
#include "tvsolve/experiment_file.hpp"
#endif

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <optional>

namespace tvsolve::python {
namespace {

// A run's trace as numpy arrays: one entry per sample whose residual was measured.
struct Trace {
  py::array_t<long> k;
  py::array_t<double> t, residual;
  py::array_t<int> iterations;
  py::object x = py::none();  // (samples, n) when the states were asked for
};

struct RunResult {
  Summary summary;
  Trace trace;
  Eigen::VectorXd x_final;
};

// Records x_k of every sample, for Trace::x.
class StateRecorder final : public Observer {
 public:
  void on_sample(const Sample&, const Eigen::VectorXd& x_k) override {
    n_ = x_k.size();
    values_.insert(values_.end(), x_k.data(), x_k.data() + x_k.size());
  }
  py::array_t<double> array() const {
    const py::ssize_t rows = n_ ? static_cast<py::ssize_t>(values_.size()) / n_ : 0;
    py::array_t<double> out({rows, static_cast<py::ssize_t>(n_)});
    std::copy(values_.begin(), values_.end(), out.mutable_data());
    return out;
  }

 private:
  Eigen::Index n_ = 0;
  std::vector<double> values_;
};

void check_time_derivative(const Problem& problem, const Stepper& stepper) {
  const FunctionProblem* fp = function_problem(problem);
  if (fp && !fp->has_time_derivative() && stepper.needs_time_derivative())
    throw std::invalid_argument("stepper '" + stepper.name() + "' reads f_t, and problem '" +
                                problem.name() + "' defines none (give f_t=...)");
}

SimulateOptions options_of(double dt, double t0, double tf, const py::object& window,
                           const std::string& injection, double divergence_threshold,
                           double divergence_growth) {
  SimulateOptions o;
  o.dt = dt;
  o.t0 = t0;
  o.tf = tf;
  o.injection = parse_noise_injection(injection);
  o.divergence_threshold = divergence_threshold;
  o.divergence_growth = divergence_growth;
  set_window(window, o);
  return o;
}

// Runs with the GIL released (a Python problem takes it back for its callbacks).
RunResult simulate_here(const Problem& problem, Stepper& stepper, const Disturbance& disturbance,
                        const Eigen::VectorXd& x0, SimulateOptions options, bool states,
                        const std::string& trace, bool trace_state, Observer* extra = nullptr,
                        Result* whole = nullptr) {
  check_time_derivative(problem, stepper);
  options.keep_trace = true;
  StateRecorder recorder;
  SignalPoll signals;
  signals.install(options);
  std::unique_ptr<CsvTraceWriter> writer;
  std::vector<Observer*> observers;
  if (states) observers.push_back(&recorder);
  if (extra) observers.push_back(extra);
  if (!trace.empty()) {
    writer = std::make_unique<CsvTraceWriter>(trace, trace_state);
    observers.push_back(writer.get());
  }
  Result result;
  {
    py::gil_scoped_release release;
    result = simulate(problem, stepper, disturbance, x0, options, observers);
  }
  if (const FunctionProblem* fp = function_problem(problem)) fp->rethrow_error();
  RunResult out{result.summary, {}, result.x_final};
  const auto n = static_cast<py::ssize_t>(result.trace.size());
  out.trace.k = py::array_t<long>(n);
  out.trace.t = py::array_t<double>(n);
  out.trace.residual = py::array_t<double>(n);
  out.trace.iterations = py::array_t<int>(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const Sample& s = result.trace[static_cast<std::size_t>(i)];
    out.trace.k.mutable_at(i) = s.k;
    out.trace.t.mutable_at(i) = s.t;
    out.trace.residual.mutable_at(i) = s.residual;
    out.trace.iterations.mutable_at(i) = s.iterations;
  }
  if (states) out.trace.x = recorder.array();
  if (signals.raised()) signals.rethrow(py::cast(std::move(out)));
  if (whole) *whole = std::move(result);
  return out;
}

// The keyword of a field: its key with '_' for '-' (backend_settings, trace_state).
std::string keyword(const RunField& f) {
  std::string k = f.key;
  for (char& c : k)
    if (c == '-') c = '_';
  return k;
}

// A field's value from a Python object, in the Python type of its kind.
FieldValue field_value(const RunField& f, const py::handle& value) {
  const std::string what = keyword(f);
  FieldValue v;
  switch (f.kind) {
    case FieldKind::Text:
      if (!py::isinstance<py::str>(value) && !py::hasattr(value, "__fspath__"))
        throw py::type_error(what + ": expected text or a path, got " + type_name(value));
      v.text = py::module_::import("os").attr("fspath")(value).cast<std::string>();
      break;
    case FieldKind::Real:
      if (py::isinstance<py::bool_>(value) ||
          (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value)))
        throw py::type_error(what + ": expected a number, got " + type_name(value));
      v.real = value.cast<double>();
      break;
    case FieldKind::Count:
      if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
        throw py::type_error(what + ": expected an integer >= 0, got " + type_name(value));
      if (value.cast<py::int_>() < py::int_(0))
        throw std::invalid_argument(what + ": expected an integer >= 0, got " +
                                    py::repr(value).cast<std::string>());
      v.count = value.cast<std::uint64_t>();
      break;
    case FieldKind::Flag:
      if (!py::isinstance<py::bool_>(value))
        throw py::type_error(what + ": expected True or False, got " + type_name(value));
      v.flag = value.cast<bool>();
      break;
    case FieldKind::Reals: v.reals = to_doubles(value, what); break;
    case FieldKind::Texts: v.texts = to_specs(value); break;
    case FieldKind::Settings: v.settings = to_config(value, what); break;
  }
  return v;
}

// The experiment the keywords describe, every keyword through the run's field list; a problem
// given as an object is registered, under a name of its own, in `lent` (a copy of the plugin
// set) so that make_run treats it like any other.
Experiment experiment_of(const py::object& problem, const py::kwargs& keywords, Plugins& lent) {
  Experiment e;
  std::vector<std::string> known;
  for (const RunField& f : run_fields()) known.push_back(keyword(f));
  for (const auto& [name, value] : keywords) {
    const std::string k = name.cast<std::string>();
    const auto it = std::find(known.begin(), known.end(), k);
    if (it == known.end() || k == "problem")
      throw py::type_error("run() got an unexpected keyword '" + k + "'" + did_you_mean(k, known));
  }
  if (py::isinstance<py::str>(problem)) {
    e.spec.problem = problem.cast<std::string>();
  } else {
    auto object = object_of<Problem>(problem, "problem", "a problem name or a tvsolve.Problem");
    if (keywords.contains("settings") && !to_config(keywords["settings"], "settings").entries().empty())
      throw std::invalid_argument("settings are for a problem given by name; problem '" +
                                  object->name() + "' is an object already made");
    e.spec.problem = "(python) " + object->name();
    lent.problems.add(e.spec.problem, "a problem given to tvsolve.run", Schema(),
                      [object](const Settings&, const BackendMaker&) {
                        return std::make_unique<ProblemRef>(object);
                      });
  }
  for (const RunField& f : run_fields()) {
    const std::string k = keyword(f);
    if (!keywords.contains(k) || keywords[k.c_str()].is_none()) continue;
    const FieldValue value = field_value(f, keywords[k.c_str()]);  // its messages name k
    try {
      f.set(e, value);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(k + ": " + error.what());
    }
  }
  return e;
}

// The keywords of an experiment: what tvsolve.run(**keywords) reads back to the same run.
py::dict keywords_of(const Experiment& e) {
  py::dict d;
  for (const RunField& f : run_fields()) {
    const FieldValue v = f.get(e);
    py::object value = py::none();
    if (f.given(e) || f.kind == FieldKind::Flag) switch (f.kind) {
        case FieldKind::Text: value = py::str(v.text); break;
        case FieldKind::Real: value = py::float_(v.real); break;
        case FieldKind::Count: value = py::int_(v.count); break;
        case FieldKind::Flag: value = py::bool_(v.flag); break;
        case FieldKind::Reals:
          value = f.key == "window" ? py::object(py::make_tuple(v.reals[0], v.reals[1]))
                                    : py::object(py::cast(v.reals));
          break;
        case FieldKind::Texts: value = py::cast(v.texts); break;
        case FieldKind::Settings: {
          py::dict settings;
          for (const auto& [key, text] : v.settings.entries()) settings[py::str(key)] = text;
          value = settings;
          break;
        }
      }
    d[py::str(keyword(f))] = value;
  }
  return d;
}

// The run, then the files its outputs ask for.
RunResult run_spec(const Experiment& e, const Plugins& plugins, bool states) {
  RunParts parts = make_run(plugins, e.spec);
  std::unique_ptr<report::PathRecorder> path;
  if (!e.outputs.plot.empty()) path = report::PathRecorder::for_problem(*parts.problem);
  Result whole;
  RunResult r = simulate_here(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0,
                              e.spec.options, states, e.outputs.trace, e.outputs.trace_state,
                              path.get(), &whole);
  if (!e.outputs.json.empty())
    report::write_file_atomically(e.outputs.json, report::summary_json(e, r.summary, plugins),
                                  "json file");
  if (!e.outputs.plot.empty()) report::plot_run(e.outputs.plot, whole, path.get());
  return r;
}


}  // namespace

void bind_run(py::module_& m) {
  py::class_<Summary>(m, "Summary", "what a run did, as `tvsolve run` prints it")
      .def_property_readonly("status", [](const Summary& s) { return to_string(s.status); })
      .def_readonly("message", &Summary::message)
      .def_readonly("problem", &Summary::problem)
      .def_readonly("stepper", &Summary::stepper)
      .def_readonly("backend", &Summary::backend)
      .def_readonly("disturbance", &Summary::disturbance)
      .def_readonly("dt", &Summary::dt)
      .def_readonly("samples", &Summary::samples)
      .def_readonly("steps", &Summary::steps)
      .def_property_readonly(
          "window",
          [](const Summary& s) { return py::make_tuple(s.window.t_begin, s.window.t_end); })
      .def_readonly("window_samples", &Summary::window_samples)
      .def_readonly("mssre", &Summary::mssre)
      .def_readonly("actpu", &Summary::actpu)
      .def_readonly("wall_seconds", &Summary::wall_seconds)
      .def_readonly("solver_iterations", &Summary::solver_iterations)
      .def("brief_report", &Summary::brief_report)
      .def("__repr__", &Summary::brief_report);

  py::class_<Trace>(m, "Trace", "one entry per sample: k, t, residual, iterations (and x)")
      .def_readonly("k", &Trace::k)
      .def_readonly("t", &Trace::t)
      .def_readonly("residual", &Trace::residual)
      .def_readonly("iterations", &Trace::iterations)
      .def_readonly("x", &Trace::x)
      .def("__len__", [](const Trace& t) { return t.k.size(); });

  py::class_<RunResult>(m, "Result", "a run: .summary, .trace, .x_final")
      .def_readonly("summary", &RunResult::summary)
      .def_readonly("trace", &RunResult::trace)
      .def_readonly("x_final", &RunResult::x_final)
      .def("__repr__", [](const RunResult& r) { return r.summary.brief_report(); });

  std::string keywords;
  for (const RunField& f : run_fields()) keywords += (keywords.empty() ? "" : ", ") + keyword(f);
  m.def(
      "run",
      [](const py::object& problem, bool states, const Plugins* plugins, const py::kwargs& kw) {
        Plugins lent = plugins ? *plugins : builtin_plugins();
        Experiment e = experiment_of(problem, kw, lent);
        e.spec.plugins = lent.files;  // the set's plugin files, as the tool records them
        if (!e.outputs.plot.empty()) report::check_figure_path(e.outputs.plot, "plot");
        report::OutputPlan()
            .output("trace", e.outputs.trace)
            .output("json", e.outputs.json)
            .output("plot", e.outputs.plot)
            .check();
        return run_spec(e, lent, states);
      },
      py::arg("problem") = "paper-linear", py::kw_only(), py::arg("states") = false,
      py::arg("plugins") = nullptr,
      ("one run, as `tvsolve run` with the same flags; `problem` is a name or a Problem; the "
       "other keywords are the run description's fields: " + keywords + " (docs/python.md)")
          .c_str());

  // The run description's codecs, for the keywords of run(): what the CLI, a TOML file and
  // the JSON summary make of them.
  m.def(
      "command_line",
      [](const py::object& problem, const py::kwargs& kw) {
        Plugins lent = builtin_plugins();
        return command_line_of(experiment_of(problem, kw, lent));
      },
      py::arg("problem") = "paper-linear", "the flags of `tvsolve run` for these keywords");
  m.def(
      "experiment_json",
      [](const py::object& problem, const py::kwargs& kw) {
        Plugins lent = builtin_plugins();
        return report::experiment_json(experiment_of(problem, kw, lent), lent, "");
      },
      py::arg("problem") = "paper-linear",
      "the `parameters` object of `tvsolve run --json` for these keywords");
#ifdef TVSOLVE_HAVE_TOML
  m.def(
      "experiment_toml",
      [](const py::object& problem, const py::kwargs& kw) {
        Plugins lent = builtin_plugins();
        return experiment_to_toml(experiment_of(problem, kw, lent), lent);
      },
      py::arg("problem") = "paper-linear", "the TOML experiment file of these keywords");
#endif

  m.def(
      "simulate",
      [](const py::object& problem_object, const py::object& stepper_object,
         const py::object& noise, std::uint64_t seed, const py::object& x0, double dt, double t0,
         double tf, const py::object& window, const std::string& injection, bool states,
         double divergence_threshold, double divergence_growth) {
        const auto problem = object_of<Problem>(problem_object, "problem", "a tvsolve.Problem");
        const auto stepper = object_of<Stepper>(stepper_object, "stepper", "a tvsolve.Stepper");
        std::shared_ptr<Disturbance> disturbance;
        if (py::isinstance<Disturbance>(noise))
          disturbance = noise.cast<std::shared_ptr<Disturbance>>();
        else
          disturbance = builtin_plugins().disturbance_sum(to_specs(noise), seed);
        const std::vector<double> start = to_doubles(x0, "x0");
        Eigen::VectorXd x = problem->default_initial_state();
        if (!x0.is_none())
          x = Eigen::Map<const Eigen::VectorXd>(start.data(),
                                                static_cast<Eigen::Index>(start.size()));
        return simulate_here(*problem, *stepper, *disturbance, x,
                             options_of(dt, t0, tf, window, injection, divergence_threshold,
                                        divergence_growth),
                             states, "", false);
      },
      py::arg("problem"), py::arg("stepper"), py::arg("noise") = py::none(), py::arg("seed") = 1,
      py::arg("x0") = py::none(), py::arg("dt") = 0.01, py::arg("t0") = 0.0, py::arg("tf") = 10.0,
      py::arg("window") = py::none(), py::arg("injection") = "scaled", py::arg("states") = false,
      py::arg("divergence_threshold") = 1e10,
      py::arg("divergence_growth") = SimulateOptions{}.divergence_growth,
      "drive `stepper` over `problem` (objects), resetting it first; noise: a Disturbance or "
      "specs");

#ifdef TVSOLVE_HAVE_TOML
  m.def(
      "load_experiment",
      [](const py::object& path, const Plugins* plugins) {
        const std::string file = py::module_::import("os").attr("fspath")(path).cast<std::string>();
        // The codec, as experiment_toml's inverse: the rules across values (tf > t0, x0's
        // length) are run()'s, so that any description reads back.
        return keywords_of(read_experiment_file(file, plugins ? *plugins : builtin_plugins()));
      },
      py::arg("path"), py::arg("plugins") = nullptr,
      "the keywords of tvsolve.run(...) that a TOML experiment file gives (docs/toml.md)");
#endif
}

}  // namespace tvsolve::python
