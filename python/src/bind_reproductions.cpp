// The reproductions and the two studies from Python. The reproductions are the registry's
// (experiments/reproductions.hpp): `reproduce(name, **settings)` runs an entry, and each
// `reproduce_NAME` is made here from the registry as that call with the name bound, so a new
// entry needs no binding. Each computes (without the GIL), assesses, and returns its data —
// runs with their summaries and traces as numpy arrays (ReproductionData), the claims with
// their verdicts decided in C++, and the report `tvsolve reproduce` / `tvsolve study` would
// write (Markdown, CSV), without writing it. Each takes `progress`, a callable(done, total)
// told after each run.
#include "bindings.hpp"
#include "convert.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/reproductions.hpp"
#include "tvsolve/experiments/study.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

namespace tvsolve::python {
namespace {

using namespace ::tvsolve::experiments;

py::array_t<double> array_of(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

// {"k", "t", "residual"}: one entry per sample, as the CLI's trace.
py::dict trace_of(const std::vector<Sample>& trace) {
  py::array_t<long> k(static_cast<py::ssize_t>(trace.size()));
  py::array_t<double> t(static_cast<py::ssize_t>(trace.size()));
  py::array_t<double> residual(static_cast<py::ssize_t>(trace.size()));
  for (std::size_t i = 0; i < trace.size(); ++i) {
    k.mutable_at(i) = trace[i].k;
    t.mutable_at(i) = trace[i].t;
    residual.mutable_at(i) = trace[i].residual;
  }
  return py::dict(py::arg("k") = k, py::arg("t") = t, py::arg("residual") = residual);
}

py::list claims_of_list(const std::vector<Claim>& claims) {
  py::list out;
  for (const Claim& c : claims)
    out.append(py::dict(py::arg("key") = c.key, py::arg("said") = c.paper,
                        py::arg("ours") = c.ours, py::arg("verdict") = to_string(c.verdict),
                        py::arg("why") = c.why, py::arg("numbers") = c.numbers,
                        py::arg("source") = c.source.empty() ? "paper" : c.source));
  return out;
}

py::dict report_of(const report::Report& r) {
  return py::dict(py::arg("name") = r.name, py::arg("markdown") = r.markdown,
                  py::arg("csv") = r.csv, py::arg("console") = r.console);
}

// Thrown through a compute step to stop it after the run in progress (not a std::exception,
// so that no handler of the computation's takes it for a failed run).
struct StopComputing {};

// Computes without the GIL. After each run (and, where `runs` is given, every 50 ms inside a
// run: SimulateOptions::poll) the computation asks Python, with the GIL held, whether a signal
// is pending (Ctrl-C); after each run it calls `progress` (a Python callable(done, total), or
// None). A KeyboardInterrupt, or an exception `progress` raises, stops the computation there and
// is raised.
template <class Results, class Compute>
Results computed(const py::object& progress, Compute compute, SimulateOptions* runs = nullptr) {
  std::unique_ptr<py::error_already_set> error;
  callable_or_none(progress, "progress", "progress(done, total)");
  const auto pending = [&] {  // with the GIL held
    if (!error && PyErr_CheckSignals() != 0) error = std::make_unique<py::error_already_set>();
    return error != nullptr;
  };
  if (runs)
    runs->poll = [&] {
      py::gil_scoped_acquire gil;
      return pending();
    };
  const Progress report = [&](long done, long total) {
    py::gil_scoped_acquire gil;
    if (pending()) throw StopComputing{};
    if (progress.is_none()) return;
    try {
      progress(done, total);
    } catch (py::error_already_set& e) {
      error = std::make_unique<py::error_already_set>(std::move(e));
      throw StopComputing{};
    }
  };
  std::optional<Results> results;
  try {
    py::gil_scoped_release release;
    results = compute(report);
  } catch (const StopComputing&) {
  }
  if (error) throw std::move(*error);
  return std::move(*results);
}

// out[a][b][c] = value for the dotted key "a.b.c".
void put(py::dict out, const std::string& dotted, py::object value) {
  std::size_t start = 0;
  for (std::size_t dot; (dot = dotted.find('.', start)) != std::string::npos; start = dot + 1) {
    const py::str part(dotted.substr(start, dot - start));
    if (!out.contains(part)) out[part] = py::dict();
    out = out[part].cast<py::dict>();
  }
  out[py::str(dotted.substr(start))] = std::move(value);
}

py::dict record_of(const RunRecord& r) {
  py::dict d;
  for (const auto& [key, text] : r.texts) d[py::str(key)] = text;
  for (const auto& [key, number] : r.numbers) d[py::str(key)] = number;
  d["summary"] = r.summary;
  d["trace"] = trace_of(r.trace);
  return d;
}

// {name, status, claims, report} and the reproduction's data: its runs under their key, the
// further results nested by their dotted keys.
py::dict outcome_of(const std::string& name, const ReproductionOutcome& outcome) {
  py::dict out(py::arg("name") = name, py::arg("status") = to_string(outcome.status),
               py::arg("claims") = claims_of_list(outcome.claims),
               py::arg("report") = report_of(outcome.report));
  const ReproductionData& data = outcome.data;
  py::list runs;
  for (const RunRecord& r : data.runs) runs.append(record_of(r));
  out[py::str(data.runs_key)] = runs;
  for (const auto& [key, number] : data.numbers) put(out, key, py::float_(number));
  for (const auto& [key, values] : data.series) put(out, key, array_of(values));
  for (const auto& [key, text] : data.texts) put(out, key, py::str(text));
  return out;
}

// The settings as keywords; `methods` may also be [(label, stepper), ...] (None: the
// reproduction's own), which the registry's setting spells LABEL=STEPPER,...
Config reproduction_settings(const py::kwargs& settings) {
  py::dict rest;
  for (const auto& [key, value] : settings) {
    if (py::str(key).cast<std::string>() != "methods" || py::isinstance<py::str>(value)) {
      rest[key] = value;
      continue;
    }
    if (value.is_none()) continue;
    const auto wrong = [](const py::handle& given) {
      return py::type_error("methods: expected [(label, stepper), ...], got " + type_name(given));
    };
    if (!py::isinstance<py::sequence>(value)) throw wrong(value);
    std::string text;
    for (const py::handle& m : value) {
      if (!py::isinstance<py::sequence>(m) || py::isinstance<py::str>(m) || py::len(m) != 2 ||
          !py::isinstance<py::str>(m[py::int_(0)]) || !py::isinstance<py::str>(m[py::int_(1)]))
        throw wrong(m);
      text += (text.empty() ? "" : ",") + m[py::int_(0)].cast<std::string>() + "=" +
              m[py::int_(1)].cast<std::string>();
    }
    rest[key] = text;
  }
  return to_config(rest, "settings");
}

py::dict reproduce_entry(const std::string& name, const py::object& progress,
                         const Plugins* plugins, const py::kwargs& settings) {
  const Config config = reproduction_settings(settings);
  const Plugins& set = plugins ? *plugins : builtin_plugins();
  const auto outcome = computed<ReproductionOutcome>(progress, [&](const Progress& p) {
    return experiments::reproduce(set, name, config, p);
  });
  return outcome_of(name, outcome);
}

// "gain=0.25, backend='cod', seed=1, methods=''": an entry's keywords and their defaults.
std::string keywords_of(const Reproduction& r) {
  std::string out;
  for (const Setting& s : r.settings.settings())
    out += (out.empty() ? "" : ", ") + s.key + "=" + s.default_text;
  return out;
}

// What both studies take from Python.
void set_study(StudyOptions& o, const std::string& problem, const py::object& settings,
               const std::vector<std::string>& steppers, const py::object& gains,
               const std::string& backend, double t0, double tf, const py::object& window,
               const py::object& noise, std::uint64_t seed, const std::string& injection) {
  o.run.problem = problem;
  o.run.problem_settings = to_config(settings, "settings");
  if (!steppers.empty()) o.steppers = steppers;
  if (!gains.is_none()) o.run.gains = to_config(gains, "gains");
  o.run.backend = backend;
  o.run.options.t0 = t0;
  o.run.options.tf = tf;
  set_window(window, o.run.options);
  o.run.noise = to_specs(noise);
  o.run.seed = seed;
  o.run.options.injection = parse_noise_injection(injection);
}

py::dict study_dict(const StudyResults& r) {
  const std::vector<SlopeFinding> slopes = assess_study(r);
  py::list series, fits;
  for (const StudySeries& s : r.series) {
    std::vector<std::string> status;
    for (RunStatus st : s.status) status.push_back(to_string(st));
    series.append(py::dict(py::arg("stepper") = s.stepper, py::arg("label") = s.label,
                           py::arg("parameter") = array_of(s.parameter),
                           py::arg("mssre") = array_of(s.mssre), py::arg("mean") = array_of(s.mean),
                           py::arg("status") = status));
  }
  for (const SlopeFinding& f : slopes)
    fits.append(py::dict(py::arg("stepper") = f.stepper, py::arg("label") = f.label,
                         py::arg("slope") = f.fit.slope, py::arg("intercept") = f.fit.intercept,
                         py::arg("residual") = f.fit.residual, py::arg("points") = f.fit.points,
                         py::arg("local_min") = f.local_min, py::arg("local_max") = f.local_max));
  return py::dict(py::arg("kind") = r.kind, py::arg("problem") = r.problem,
                  py::arg("window") = py::make_tuple(r.window.t_begin, r.window.t_end),
                  py::arg("series") = series, py::arg("slopes") = fits,
                  py::arg("report") = report_of(render_study(r, slopes, false)));
}

}  // namespace

void bind_reproductions(py::module_& m) {
  std::string names;
  for (const Reproduction& r : reproductions()) names += (names.empty() ? "" : ", ") + r.name;
  m.def("reproduce", &reproduce_entry, py::arg("name"), py::arg("progress") = py::none(),
        py::arg("plugins") = nullptr,
        ("a reproduction of the registry (`tvsolve reproduce NAME`: " + names +
         ") with its settings as keywords (backend, seed, methods; table1: gain; puma560, panda-clover: urdf): {'name', "
         "'status', 'claims', 'report'} and its runs ('runs', Table I's 'cells') with its "
         "further results; methods: [(label, stepper), ...] replaces its rows; progress: "
         "called (done, total) after each run")
            .c_str());
  m.def(
      "reproductions",
      [] {
        py::list out;
        for (const Reproduction& r : reproductions()) {
          py::dict settings;
          for (const Setting& s : r.settings.settings()) settings[py::str(s.key)] = s.default_text;
          out.append(py::dict(py::arg("name") = r.name, py::arg("description") = r.description,
                              py::arg("settings") = settings));
        }
        return out;
      },
      "the registry of reproductions, in its order: [{'name', 'description', 'settings' "
      "(each keyword's default, as text)}]");
  // reproduce_NAME for each entry: reproduce with the name bound (made here, not written).
  for (const Reproduction& r : reproductions()) {
    std::string alias = "reproduce_" + r.name;
    for (char& c : alias)
      if (c == '-') c = '_';
    const std::string name = r.name;
    m.def(
        alias.c_str(),
        [name](const py::object& progress, const Plugins* plugins, const py::kwargs& settings) {
          return reproduce_entry(name, progress, plugins, settings);
        },
        py::arg("progress") = py::none(), py::arg("plugins") = nullptr,
        (r.description + " (`tvsolve reproduce " + r.name + "`): tvsolve.reproduce('" + r.name +
         "', ...) with its keywords " + keywords_of(r))
            .c_str());
  }

  m.def(
      "order_study",
      [](const std::string& problem, const py::object& settings,
         const std::vector<std::string>& steppers, const py::object& gains,
         const std::string& backend, double t0, double tf, const py::object& window,
         const py::object& noise, std::uint64_t seed, const std::string& injection, double dt_max,
         double ratio, int count, const py::object& progress) {
        OrderStudyOptions o;
        set_study(o, problem, settings, steppers, gains, backend, t0, tf, window, noise, seed,
                  injection);
        o.dt_max = dt_max;
        o.ratio = ratio;
        o.count = count;
        return study_dict(computed<StudyResults>(progress, [&](const Progress& p) {
          return compute_order_study(builtin_plugins(), o, p);
        }, &o.run.options));
      },
      py::arg("problem") = "rotation2x2", py::arg("settings") = py::none(),
      py::arg("steppers") = std::vector<std::string>{}, py::arg("gains") = py::none(),
      py::arg("backend") = "cod", py::arg("t0") = 0.0, py::arg("tf") = 10.0,
      py::arg("window") = py::none(), py::arg("noise") = py::none(), py::arg("seed") = 1,
      py::arg("injection") = "scaled", py::arg("dt_max") = 0.04, py::arg("ratio") = 0.5,
      py::arg("count") = 6, py::arg("progress") = py::none(),
      "`tvsolve study order`: MSSRE against a ladder of dt and each stepper's fitted order: "
      "{'series', 'slopes', 'window', 'report'}");
  m.def(
      "noise_study",
      [](const std::string& problem, const py::object& settings,
         const std::vector<std::string>& steppers, const py::object& gains,
         const std::string& backend, double t0, double tf, const py::object& window,
         const py::object& noise, std::uint64_t seed, const std::string& injection, double dt,
         const std::string& noise_template, double magnitude_min, double ratio, int count,
         int seeds, const py::object& progress) {
        NoiseStudyOptions o;
        set_study(o, problem, settings, steppers, gains, backend, t0, tf, window, noise, seed,
                  injection);
        o.dt = dt;
        o.noise_template = noise_template;
        o.magnitude_min = magnitude_min;
        o.ratio = ratio;
        o.count = count;
        o.seeds = seeds;
        return study_dict(computed<StudyResults>(progress, [&](const Progress& p) {
          return compute_noise_study(builtin_plugins(), o, p);
        }, &o.run.options));
      },
      py::arg("problem") = "rotation2x2", py::arg("settings") = py::none(),
      py::arg("steppers") = std::vector<std::string>{}, py::arg("gains") = py::none(),
      py::arg("backend") = "cod", py::arg("t0") = 0.0, py::arg("tf") = 10.0,
      py::arg("window") = py::none(), py::arg("noise") = py::none(), py::arg("seed") = 1,
      py::arg("injection") = "scaled", py::arg("dt") = 0.01,
      py::arg("noise_template") = "constant:{}", py::arg("magnitude_min") = 2.0,
      py::arg("ratio") = 10.0, py::arg("count") = 5, py::arg("seeds") = 1,
      py::arg("progress") = py::none(),
      "`tvsolve study noise`: MSSRE against a ladder of noise magnitudes and each stepper's "
      "fitted slope: {'series', 'slopes', 'window', 'report'}");
}

}  // namespace tvsolve::python
