// The experiment functions: sweeps of Δ or of a noise magnitude, and the log–log fit
// (tvsolve/experiments/study.hpp). The reproductions and the studies as a whole are in
// bind_reproductions.cpp.
#include "bindings.hpp"
#include "convert.hpp"
#include "function_problem.hpp"
#include "signal_poll.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/study.hpp"

#include <pybind11/stl.h>

namespace tvsolve::python {
namespace {

StudyCase study_of(const std::string& stepper, const py::object& gains, const std::string& backend,
                   const py::object& backend_settings, const py::object& noise, std::uint64_t seed,
                   double t0, double tf, const py::object& window, const std::string& injection) {
  StudyCase study;
  study.stepper = stepper;
  study.gains = to_config(gains, "gains");
  study.backend = backend;
  study.backend_settings = to_config(backend_settings, "backend_settings");
  study.noise = to_specs(noise);
  study.seed = seed;
  study.options.t0 = t0;
  study.options.tf = tf;
  study.options.injection = parse_noise_injection(injection);
  set_window(window, study.options);
  return study;
}

// [(parameter, summary), …] and the fit over the completed runs; a Python callback's
// exception, if one stopped a run, is raised instead.
py::dict points_and_fit(const Problem& problem, const std::vector<StudyPoint>& points) {
  if (const auto* fp = dynamic_cast<const FunctionProblem*>(&problem)) fp->rethrow_error();
  py::list out;
  for (const StudyPoint& p : points) out.append(py::make_tuple(p.parameter, p.summary));
  const LogLogFit fit = fit_points(points);
  py::dict d;
  d["points"] = out;
  d["slope"] = fit.slope;
  d["intercept"] = fit.intercept;
  d["residual"] = fit.residual;
  d["fitted_points"] = fit.points;
  return d;
}

}  // namespace

void bind_experiments(py::module_& m) {
  m.def("geometric_ladder", &geometric_ladder, py::arg("first"), py::arg("ratio"), py::arg("count"),
        "[first, first*ratio, first*ratio^2, ...], `count` values");
  m.def(
      "fit_log_log",
      [](const std::vector<double>& x, const std::vector<double>& y) {
        const LogLogFit f = fit_log_log(x, y);
        return py::dict(py::arg("slope") = f.slope, py::arg("intercept") = f.intercept,
                        py::arg("residual") = f.residual, py::arg("points") = f.points);
      },
      py::arg("x"), py::arg("y"), "least-squares log10 y = intercept + slope * log10 x");

  m.def(
      "sweep_sampling_period",
      [](const py::object& problem_object, const std::vector<double>& dts,
         const std::string& stepper, const py::object& gains, const std::string& backend,
         const py::object& backend_settings, const py::object& noise, std::uint64_t seed, double t0,
         double tf, const py::object& window, const std::string& injection) {
        const auto problem = object_of<Problem>(problem_object, "problem", "a tvsolve.Problem");
        StudyCase study = study_of(stepper, gains, backend, backend_settings, noise, seed, t0, tf,
                                   window, injection);
        SignalPoll signals;
        signals.install(study.options);
        std::vector<StudyPoint> points;
        {
          py::gil_scoped_release release;
          points = sweep_sampling_period(builtin_plugins(), *problem, study, dts);
        }
        if (signals.raised()) signals.rethrow(points_and_fit(*problem, points));
        return points_and_fit(*problem, points);
      },
      py::arg("problem"), py::arg("dts"), py::arg("stepper") = "mni", py::arg("gains") = py::none(),
      py::arg("backend") = "cod", py::arg("backend_settings") = py::none(),
      py::arg("noise") = py::none(), py::arg("seed") = 1, py::arg("t0") = 0.0, py::arg("tf") = 10.0,
      py::arg("window") = py::none(), py::arg("injection") = "scaled",
      "one run per dt (`tvsolve study order`); the slope of log MSSRE against log dt is the order");

  m.def(
      "sweep_noise_magnitude",
      [](const py::object& problem_object, const std::string& noise_template,
         const std::vector<double>& magnitudes, const std::string& stepper, const py::object& gains,
         const std::string& backend, const py::object& backend_settings, const py::object& noise,
         std::uint64_t seed, double dt, double t0, double tf, const py::object& window,
         const std::string& injection) {
        const auto problem = object_of<Problem>(problem_object, "problem", "a tvsolve.Problem");
        StudyCase study = study_of(stepper, gains, backend, backend_settings, noise, seed, t0, tf,
                                   window, injection);
        study.options.dt = dt;
        SignalPoll signals;
        signals.install(study.options);
        std::vector<StudyPoint> points;
        {
          py::gil_scoped_release release;
          points =
              sweep_noise_magnitude(builtin_plugins(), *problem, study, noise_template, magnitudes);
        }
        if (signals.raised()) signals.rethrow(points_and_fit(*problem, points));
        return points_and_fit(*problem, points);
      },
      py::arg("problem"), py::arg("noise_template"), py::arg("magnitudes"),
      py::arg("stepper") = "mni", py::arg("gains") = py::none(), py::arg("backend") = "cod",
      py::arg("backend_settings") = py::none(), py::arg("noise") = py::none(), py::arg("seed") = 1,
      py::arg("dt") = 0.01, py::arg("t0") = 0.0, py::arg("tf") = 10.0,
      py::arg("window") = py::none(), py::arg("injection") = "scaled",
      "one run per magnitude of `noise_template` ('constant:{}', …) (`tvsolve study noise`)");
}

}  // namespace tvsolve::python
