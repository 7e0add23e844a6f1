// The reproductions (table1, puma560, panda-clover, serial-butterfly, stewart)
// and the two studies from Python: each computes with the built-in plugins,
// assesses, and returns its data — runs with their summaries and traces as
// numpy arrays, the claims with their verdicts decided in C++, and the report
// `tvsolve reproduce` / `tvsolve study` would write (Markdown, CSV), without
// writing it. Each takes `progress`, a callable(done, total) told after each run.
#include "bindings.hpp"
#include "convert.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/panda_clover.hpp"
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/experiments/reproductions.hpp"
#include "tvsolve/experiments/serial_butterfly.hpp"
#include "tvsolve/experiments/stewart.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/experiments/table1.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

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

// [("MNI", "mni"), …] or None (the reproduction's defaults).
void set_methods(const py::handle& methods, std::vector<Method>& out) {
  if (methods.is_none()) return;
  out.clear();
  for (const py::handle& m : methods) {
    const auto pair = m.cast<std::pair<std::string, std::string>>();
    out.push_back(Method{pair.first, pair.second});
  }
}

void set_common(ReproductionOptions& o, const std::string& backend, std::uint64_t seed) {
  o.backend = backend;
  o.seed = seed;
}

py::dict tracking_run(const TrackingRun& run, double t_begin, double t_end) {
  return py::dict(py::arg("summary") = run.summary,
                  py::arg("max_error") = max_error(run, t_begin, t_end),
                  py::arg("peak_rate") = run.peak_rate,
                  py::arg("iterations_per_update") = iterations_per_update(run.summary),
                  py::arg("trace") = trace_of(run.trace));
}

// Computes without the GIL. `progress` (a Python callable(done, total), or None) is called
// after each run, with the GIL held; an exception it raises is raised once the computation is
// over (a compute step does not stop midway), and it is not called again.
template <class Results, class Compute>
Results computed(const py::object& progress, Compute compute) {
  std::unique_ptr<py::error_already_set> error;
  Progress report;
  if (!progress.is_none())
    report = [&](long done, long total) {
      py::gil_scoped_acquire gil;
      if (error) return;
      try {
        progress(done, total);
      } catch (py::error_already_set& e) {
        error = std::make_unique<py::error_already_set>(std::move(e));
      }
    };
  Results results = [&] {
    py::gil_scoped_release release;
    return compute(report);
  }();
  if (error) throw std::move(*error);
  return results;
}

py::dict table1(double gain, const std::string& backend, std::uint64_t seed,
                const py::object& methods, const py::object& progress) {
  Table1Options o;
  o.gain = gain;
  set_common(o, backend, seed);
  set_methods(methods, o.methods);
  const auto r = computed<Table1Results>(progress, [&](const Progress& p) {
    return compute_table1(builtin_plugins(), o, p);
  });
  const std::vector<Claim> claims = assess_table1(r);
  py::list cells;
  for (std::size_t d = 0; d < o.dts.size(); ++d)
    for (std::size_t s = 0; s < o.methods.size(); ++s)
      for (std::size_t w = 0; w < o.noises.size(); ++w) {
        const Table1Cell& c = r.cells[d][s][w];
        cells.append(py::dict(
            py::arg("dt") = o.dts[d], py::arg("label") = o.methods[s].label,
            py::arg("stepper") = o.methods[s].stepper, py::arg("noise") = o.noises[w].key,
            py::arg("summary") = c.summary, py::arg("mssre_steady") = c.mssre(o.steady_state),
            py::arg("mssre_well_conditioned") = c.mssre(o.well_conditioned),
            py::arg("own_equation") = c.solved_residual(o.well_conditioned),
            py::arg("paper_mssre") =
                table1_paper_mssre(o.methods[s].label, o.dts[d], o.noises[w].key),
            py::arg("iterations_per_update") = iterations_per_update(c.summary),
            py::arg("trace") = trace_of(c.trace)));
      }
  return py::dict(py::arg("cells") = cells, py::arg("claims") = claims_of_list(claims),
                  py::arg("report") = report_of(render_table1(r, claims)));
}

py::dict puma560(const std::string& backend, std::uint64_t seed, const py::object& methods,
                  const py::object& progress) {
  Puma560Options o;
  set_common(o, backend, seed);
  set_methods(methods, o.methods);
  const auto r = computed<Puma560Results>(progress, [&](const Progress& p) {
    return compute_puma560(builtin_plugins(), o, p);
  });
  const std::vector<Claim> claims = assess_puma560(r);
  py::list runs;
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      for (std::size_t n = 0; n < o.noises.size(); ++n) {
        py::dict run = tracking_run(r.runs[f][m][n], 0.0, o.duration);
        run["level"] = key_of(kPumaLevels[f]);
        run["label"] = o.methods[m].label;
        run["stepper"] = o.methods[m].stepper;
        run["noise"] = o.noises[n].key;
        runs.append(run);
      }
  py::dict sweep, omega_star;
  sweep["scales"] = array_of(o.scales);
  for (int f = 0; f < 2; ++f) {
    py::dict errors, crossing;
    std::size_t i = 0;
    for (const PumaNoise& n : o.noises) {
      if (n.key == "zero") continue;
      errors[py::str(n.key)] = array_of(r.sweep[f][i]);
      crossing[py::str(n.key)] = r.omega_star[f][i];
      ++i;
    }
    sweep[py::str(key_of(kPumaLevels[f]))] = errors;
    omega_star[py::str(key_of(kPumaLevels[f]))] = crossing;
  }
  return py::dict(py::arg("runs") = runs, py::arg("sweep") = sweep,
                  py::arg("omega_star") = omega_star, py::arg("claims") = claims_of_list(claims),
                  py::arg("report") = report_of(render_puma560(r, claims)));
}

py::dict panda_clover(const std::string& backend, std::uint64_t seed, const py::object& methods,
                  const py::object& progress) {
  PandaCloverOptions o;
  set_common(o, backend, seed);
  set_methods(methods, o.methods);
  const auto r = computed<PandaCloverResults>(progress, [&](const Progress& p) {
    return compute_panda_clover(builtin_plugins(), o, p);
  });
  const std::vector<Claim> claims = assess_panda_clover(r);
  const Level levels[] = {Level::Position, Level::Velocity};
  py::list runs;
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      for (int n = 0; n < 2; ++n) {
        py::dict run = tracking_run(r.runs[f][m][n], 0.0, o.duration);
        run["level"] = key_of(levels[f]);
        run["label"] = o.methods[m].label;
        run["stepper"] = o.methods[m].stepper;
        run["noise"] = kPandaNoiseKeys[n];
        runs.append(run);
      }
  return py::dict(py::arg("runs") = runs, py::arg("ramp") = r.ramp,
                  py::arg("claims") = claims_of_list(claims),
                  py::arg("report") = report_of(render_panda_clover(r, claims)));
}

py::dict serial_butterfly(const std::string& backend, std::uint64_t seed,
                          const py::object& methods, const py::object& progress) {
  SerialButterflyOptions o;
  set_common(o, backend, seed);
  set_methods(methods, o.methods);
  const auto r = computed<SerialButterflyResults>(progress, [&](const Progress& p) {
    return compute_serial_butterfly(builtin_plugins(), o, p);
  });
  const std::vector<Claim> claims = assess_serial_butterfly(r);
  py::list runs;
  for (std::size_t c = 0; c < r.runs.size(); ++c)
    for (std::size_t m = 0; m < o.methods.size(); ++m) {
      const TrackingRun& run = r.runs[c][m];
      py::dict d = tracking_run(run, 0.0, o.duration);
      d["condition"] = kButterflyConditions[c].key;
      d["label"] = o.methods[m].label;
      d["stepper"] = o.methods[m].stepper;
      d["steady_state_error"] = max_error(run, o.settled, o.duration);
      runs.append(d);
    }
  return py::dict(py::arg("runs") = runs, py::arg("claims") = claims_of_list(claims),
                  py::arg("report") = report_of(render_serial_butterfly(r, claims)));
}

py::dict stewart(const std::string& backend, std::uint64_t seed, const py::object& methods,
                  const py::object& progress) {
  StewartOptions o;
  set_common(o, backend, seed);
  set_methods(methods, o.methods);
  const auto r = computed<StewartResults>(progress, [&](const Progress& p) {
    return compute_stewart(builtin_plugins(), o, p);
  });
  const std::vector<Claim> claims = assess_stewart(r);
  py::list runs;
  for (std::size_t e = 0; e < o.experiments.size(); ++e)
    for (std::size_t g = 0; g < o.experiments[e].gaps.size(); ++g)
      for (std::size_t i = 0; i < std::size(kStewartInjections); ++i)
        for (std::size_t m = 0; m < o.methods.size(); ++m) {
          const TrackingRun& run = r.runs[e][g][i][m];
          py::dict d = tracking_run(run, 0.0, o.duration);
          d["experiment"] = o.experiments[e].key;
          d["l"] = o.experiments[e].gaps[g];
          d["injection"] = kStewartInjectionKeys[i];
          d["label"] = o.methods[m].label;
          d["stepper"] = o.methods[m].stepper;
          d["steady_state_error"] = max_error(run, o.settled, o.duration);
          runs.append(d);
        }
  return py::dict(py::arg("runs") = runs, py::arg("claims") = claims_of_list(claims),
                  py::arg("report") = report_of(render_stewart(r, claims)));
}

// What both studies take from Python.
void set_study(StudyOptions& o, const std::string& problem, const py::object& settings,
               const std::vector<std::string>& steppers, const py::object& gains,
               const std::string& backend, double t0, double tf, const py::object& window,
               const py::object& noise, std::uint64_t seed, const std::string& injection) {
  o.problem = problem;
  o.problem_settings = to_config(settings, "settings");
  if (!steppers.empty()) o.steppers = steppers;
  if (!gains.is_none()) o.gains = to_config(gains, "gains");
  o.backend = backend;
  o.t0 = t0;
  o.tf = tf;
  if (!window.is_none()) {
    const auto w = window.cast<std::pair<double, double>>();
    o.window_set = true;
    o.window = Window{w.first, w.second};
  }
  o.noise = to_specs(noise);
  o.seed = seed;
  o.injection = parse_noise_injection(injection);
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
  m.def(
      "reproduce",
      [](const std::string& name, const py::object& progress, const Plugins* plugins,
         const py::kwargs& settings) {
        const Config config = to_config(settings, "settings");
        const Plugins& set = plugins ? *plugins : builtin_plugins();
        const auto outcome = computed<ReproductionOutcome>(progress, [&](const Progress& p) {
          return experiments::reproduce(set, name, config, p);
        });
        return py::dict(py::arg("name") = name, py::arg("status") = to_string(outcome.status),
                        py::arg("claims") = claims_of_list(outcome.claims),
                        py::arg("report") = report_of(outcome.report));
      },
      py::arg("name"), py::arg("progress") = py::none(), py::arg("plugins") = nullptr,
      ("a reproduction of the registry (`tvsolve reproduce NAME`: " + names +
       ") with its settings as keywords (backend, seed; table1: gain): {'name', 'status', "
       "'claims', 'report'}; the reproduce_NAME functions give each one's runs as well")
          .c_str());
  const char* methods_doc =
      "; methods: [(label, stepper), ...] (None: the reproduction's, the paper's rules and, "
      "where it is built in, the ceres baseline); progress: called (done, total) after each run";
  m.def("reproduce_table1", &table1, py::arg("gain") = 0.25, py::arg("backend") = "cod",
        py::arg("seed") = 1, py::arg("methods") = py::none(), py::arg("progress") = py::none(),
        (std::string("seed 000 Table I (`tvsolve reproduce table1`): {'cells', 'claims', "
                     "'report'}") +
         methods_doc)
            .c_str());
  m.def("reproduce_puma560", &puma560, py::arg("backend") = "cod", py::arg("seed") = 1,
        py::arg("methods") = py::none(), py::arg("progress") = py::none(),
        (std::string("seed 000 Section V-A, PUMA 560 (`tvsolve reproduce puma560`): {'runs', "
                     "'sweep', 'omega_star', 'claims', 'report'}") +
         methods_doc)
            .c_str());
  m.def("reproduce_panda_clover", &panda_clover, py::arg("backend") = "cod", py::arg("seed") = 1,
        py::arg("methods") = py::none(), py::arg("progress") = py::none(),
        "seed 000 Fig. 11 (`tvsolve reproduce panda-clover`): {'runs', 'ramp', 'claims', "
        "'report'}");
  m.def("reproduce_serial_butterfly", &serial_butterfly, py::arg("backend") = "cod",
        py::arg("seed") = 1, py::arg("methods") = py::none(), py::arg("progress") = py::none(),
        "seed 001 Figs. 1-2 (`tvsolve reproduce serial-butterfly`): {'runs', 'claims', 'report'}");
  m.def("reproduce_stewart", &stewart, py::arg("backend") = "cod", py::arg("seed") = 1,
        py::arg("methods") = py::none(), py::arg("progress") = py::none(),
        "seed 001 Figs. 3-5 (`tvsolve reproduce stewart`): {'runs', 'claims', 'report'}");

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
        }));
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
        }));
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
