// Registries by name, problems (built-in and defined in Python), steppers with
// save/restore, disturbances with the CLI's specs.
#include "bindings.hpp"
#include "convert.hpp"
#include "function_problem.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/plugin_loader.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace tvsolve::python {
namespace {

py::dict setting_dict(const Setting& s) {
  py::dict d;
  d["key"] = s.key;
  d["type"] = to_string(s.type);
  d["default"] =
      s.default_text.empty() ? py::object(py::none()) : py::object(py::str(s.default_text));
  d["range"] = s.range.text();
  d["choices"] = s.choices;
  d["help"] = s.help;
  return d;
}

template <class R>
void bind_registry(py::module_& m, const char* name) {
  py::class_<R>(m, name, "Plugins of one kind, by name")
      .def_property_readonly("kind", &R::kind)
      .def("names", &R::names)
      .def("__contains__", &R::contains)
      .def("__iter__", [](const R& r) { return py::iter(py::cast(r.names())); })
      .def("description", &R::description, py::arg("name"))
      .def(
          "schema",
          [](const R& r, const std::string& n) {
            py::list out;
            for (const Setting& s : r.schema(n).settings()) out.append(setting_dict(s));
            return out;
          },
          py::arg("name"),
          "the settings of plugin `name`: key, type, default, range, choices, help");
}

// The schema of settings given from Python as {key: default}: the default's type is the
// setting's (bool, float: real, int: integer, str: text).
Schema schema_of(const py::object& defaults) {
  Schema schema;
  if (defaults.is_none()) return schema;
  if (!py::isinstance<py::dict>(defaults))
    throw py::type_error("settings: expected a dict {key: default}, got " + type_name(defaults));
  for (const auto& [key, value] : defaults.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key))
      throw py::type_error("settings: keys must be text, got " + type_name(key));
    const std::string k = key.cast<std::string>();
    if (py::isinstance<py::bool_>(value))
      schema.boolean(k, value.cast<bool>(), k);
    else if (py::isinstance<py::int_>(value))
      schema.integer(k, value.cast<long>(), k);
    else if (py::isinstance<py::float_>(value))
      schema.real(k, value.cast<double>(), k);
    else if (py::isinstance<py::str>(value))
      schema.text(k, value.cast<std::string>(), k);
    else
      throw py::type_error("setting '" + k + "': its default must be a bool, int, float or str");
  }
  return schema;
}

// Typed settings as the keywords of a Python factory.
py::dict keywords_of(const Schema& schema, const Settings& settings) {
  py::dict d;
  for (const Setting& s : schema.settings()) {
    const py::str key(s.key);
    switch (s.type) {
      case SettingType::Real: d[key] = settings.real(s.key); break;
      case SettingType::Integer: d[key] = settings.integer(s.key); break;
      case SettingType::RealList: d[key] = settings.reals(s.key); break;
      case SettingType::Bool: d[key] = settings.boolean(s.key); break;
      case SettingType::Choice: d[key] = settings.text(s.key); break;
      case SettingType::Text: d[key] = settings.text(s.key); break;
    }
  }
  return d;
}

// A sequence of numbers as a vector; a TypeError naming `what` otherwise.
Eigen::VectorXd vector_of(const py::handle& values, const std::string& what) {
  const std::vector<double> v = to_doubles(values, what);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

const Plugins& plugins_or_builtin(const Plugins* plugins) {
  return plugins ? *plugins : builtin_plugins();
}

}  // namespace

void bind_plugins(py::module_& m) {
  bind_registry<ProblemRegistry>(m, "ProblemRegistry");
  bind_registry<StepperRegistry>(m, "StepperRegistry");
  bind_registry<BackendRegistry>(m, "BackendRegistry");
  bind_registry<DisturbanceRegistry>(m, "DisturbanceRegistry");

  py::class_<Plugins> plugins_class(m, "Plugins",
                                    "a plugin set: problems, steppers, backends, disturbances");
  plugins_class
      .def_property_readonly(
          "problems", [](const Plugins& p) -> const ProblemRegistry& { return p.problems; },
          py::return_value_policy::reference_internal)
      .def_property_readonly(
          "steppers", [](const Plugins& p) -> const StepperRegistry& { return p.steppers; },
          py::return_value_policy::reference_internal)
      .def_property_readonly(
          "backends", [](const Plugins& p) -> const BackendRegistry& { return p.backends; },
          py::return_value_policy::reference_internal)
      .def_property_readonly(
          "disturbances",
          [](const Plugins& p) -> const DisturbanceRegistry& { return p.disturbances; },
          py::return_value_policy::reference_internal);
  plugins_class
      .def(
          "add_problem",
          [](Plugins& p, const std::string& name, const py::function& make,
             const py::object& settings, const std::string& description) {
            const Schema schema = schema_of(settings);
            p.problems.add(name, description, schema,
                           [make, schema](const Settings& s, const BackendMaker&) {
                             py::gil_scoped_acquire gil;
                             py::object made = make(**keywords_of(schema, s));
                             if (!py::isinstance<Problem>(made))
                               throw std::invalid_argument("the factory of a problem returned " +
                                                           py::repr(made).cast<std::string>() +
                                                           ", not a tvsolve.Problem");
                             return std::make_unique<ProblemRef>(made.cast<std::shared_ptr<Problem>>());
                           });
          },
          py::arg("name"), py::arg("make"), py::arg("settings") = py::none(),
          py::arg("description") = "a problem defined in Python",
          "registers problem `name`: make(**settings) returns a Problem (a FunctionProblem, "
          "tvsolve.problem(...)); `settings` = {key: default}, the type of each default its "
          "setting's; then every plugins= keyword and run(problem=name, settings=...) reach it")
      .def(
          "add_stepper",
          [](Plugins& p, const std::string& name, const std::string& rule, const py::object& gains,
             const std::string& description) {
            const Config preset = to_config(gains, "gains");
            const StepperRegistry base = p.steppers;  // the rule as it is now
            base.schema(rule).check(preset, "stepper '" + rule + "'");
            std::string given;
            for (const auto& [k, v] : preset.entries()) given += (given.empty() ? "" : ", ") + k + " = " + v;
            p.steppers.add(name,
                           description.empty() ? rule + " with " + (given.empty() ? "its gains" : given)
                                               : description,
                           base.schema(rule), [base, rule, preset](const Settings& s, const BackendMaker& b) {
                             Config merged = preset;
                             for (const auto& [k, v] : s.config().entries()) merged.set(k, v);
                             return base.create(rule, merged, b);
                           });
          },
          py::arg("name"), py::arg("rule"), py::arg("gains") = py::none(),
          py::arg("description") = "",
          "registers stepper `name`: the rule `rule` with `gains` in place of its defaults (the "
          "gains a run gives still win)");
  plugins_class
      .def(
          "load", [](Plugins& p, const std::string& path) { load_plugin(p, path); },
          py::arg("path"),
          "loads the plugin file at `path` (a shared library made with tvsolve/plugin.hpp) into "
          "this set; ValueError, one line naming the file, when it is refused")
      .def_readonly("files", &Plugins::files, "the plugin files loaded into this set");
  m.def(
      "load_plugin",
      [](const std::string& path, const Plugins* plugins) {
        Plugins set = plugins_or_builtin(plugins);
        load_plugin(set, path);
        return set;
      },
      py::arg("path"), py::arg("plugins") = nullptr,
      "a copy of `plugins` (None: the built-in set) with the plugin file at `path` loaded into "
      "it (docs/extending.md); pass it as plugins= to run, batch, the studies");
  m.def("builtin_plugins", [] { return builtin_plugins(); },
        "a copy of the built-in plugin set (the CLI's): add your own problems and steppers to "
        "it and pass it as plugins=");

  py::class_<Problem, std::shared_ptr<Problem>>(m, "Problem", "an equation f(x, t) = 0")
      .def_property_readonly("name", &Problem::name)
      .def_property_readonly("rows", &Problem::rows)
      .def_property_readonly("cols", &Problem::cols)
      .def("default_initial_state", &Problem::default_initial_state)
      .def("has_exact_solution", &Problem::has_exact_solution)
      .def("exact_solution", &Problem::exact_solution, py::arg("t"))
      .def(
          "evaluate",
          [](const Problem& p, const Eigen::VectorXd& x, double t) {
            if (x.size() != p.cols())
              throw std::invalid_argument("x has " + std::to_string(x.size()) +
                                          " values, problem '" + p.name() + "' has " +
                                          std::to_string(p.cols()) + " unknowns");
            Evaluation eval;
            prepare_evaluation(p, eval);
            {
              py::gil_scoped_release release;  // a Python-defined problem takes it back
              p.evaluate(x, t, EvalRequest{true, true}, eval);
            }
            if (const auto* fp = dynamic_cast<const FunctionProblem*>(&p)) fp->rethrow_error();
            if (eval.failed) throw std::runtime_error(eval.failure);
            const Eigen::MatrixXd J = p.storage() == JacobianStorage::Sparse
                                          ? Eigen::MatrixXd(eval.J_f_x_sparse)
                                          : eval.J_f_x;
            return py::make_tuple(eval.f, J, eval.f_t);
          },
          py::arg("x"), py::arg("t"), "(f, J, f_t) at (x, t)")
      .def("__repr__", [](const Problem& p) {
        return "<tvsolve.Problem '" + p.name() + "' " + std::to_string(p.rows()) + "x" +
               std::to_string(p.cols()) + ">";
      });

  py::class_<FunctionProblem, Problem, std::shared_ptr<FunctionProblem>>(
      m, "FunctionProblem",
      "a problem defined in Python: f(x, t) -> (m,), J(x, t) -> (m, n), f_t(x, t) -> (m,)")
      .def(py::init<std::string, int, int, py::object, py::object, py::object, py::object,
                    py::object>(),
           py::arg("name"), py::arg("rows"), py::arg("cols"), py::arg("f"), py::arg("J"),
           py::arg("f_t") = py::none(), py::arg("x0") = py::none(), py::arg("exact") = py::none())
      .def_property_readonly("has_time_derivative", &FunctionProblem::has_time_derivative);

  m.def(
      "problem",
      [](const std::string& name, const py::object& settings, const std::string& backend,
         const py::object& backend_settings, const Plugins* plugins) {
        const Plugins& p = plugins_or_builtin(plugins);
        return std::shared_ptr<Problem>(
            p.problem(name, to_config(settings, "settings"),
                      p.backend(backend, to_config(backend_settings, "backend_settings"))));
      },
      py::arg("name"), py::arg("settings") = py::none(), py::arg("backend") = "cod",
      py::arg("backend_settings") = py::none(), py::arg("plugins") = nullptr,
      "a registered problem with its settings; `backend` serves its inner solve, if it has one");

  py::class_<StepperState>(m, "StepperState", "what a stepper needs to continue a run exactly")
      .def(py::init([](std::string stepper, Eigen::VectorXd x, long steps,
                       std::map<std::string, Eigen::VectorXd> parts) {
             return StepperState{std::move(stepper), std::move(x), steps, std::move(parts)};
           }),
           py::arg("stepper"), py::arg("x"), py::arg("steps"), py::arg("parts"))
      .def_readonly("stepper", &StepperState::stepper)
      .def_readonly("x", &StepperState::x)
      .def_readonly("steps", &StepperState::steps)
      .def_readonly("parts", &StepperState::parts)
      .def(py::pickle(
          [](const StepperState& s) { return py::make_tuple(s.stepper, s.x, s.steps, s.parts); },
          [](const py::tuple& t) {
            return StepperState{t[0].cast<std::string>(), t[1].cast<Eigen::VectorXd>(),
                                t[2].cast<long>(),
                                t[3].cast<std::map<std::string, Eigen::VectorXd>>()};
          }));

  py::class_<StepReport>(m, "StepReport", "what one step did")
      .def_readonly("residual_norm", &StepReport::residual_norm)
      .def_readonly("updated", &StepReport::updated)
      .def_property_readonly("status", [](const StepReport& r) { return to_string(r.status); })
      .def_readonly("evaluation_failed", &StepReport::evaluation_failed)
      .def_readonly("rank", &StepReport::rank)
      .def_property_readonly("iterations", [](const StepReport& r) { return r.solve.iterations; })
      .def_readonly("message", &StepReport::message);

  py::class_<Stepper, std::shared_ptr<Stepper>>(m, "Stepper", "an update rule with its backend")
      .def_property_readonly("name", &Stepper::name)
      .def_property_readonly("backend_name", &Stepper::backend_name)
      .def_property_readonly("needs_time_derivative", &Stepper::needs_time_derivative)
      .def(
          "reset",
          [](Stepper& s, const py::object& problem, const py::object& x0) {
            const auto p = object_of<Problem>(problem, "problem", "a tvsolve.Problem");
            s.reset(*p, x0.is_none() ? p->default_initial_state() : vector_of(x0, "x0"));
          },
          // The stepper keeps a reference to the problem: keep_alive holds it as long.
          py::arg("problem"), py::arg("x0") = py::none(), py::keep_alive<1, 2>(),
          "bind the stepper to `problem` and start a run at x0 (default: the problem's)")
      .def(
          "step",
          [](Stepper& s, double t, double dt, const py::object& d) {
            const Problem& p = s.problem();  // throws before reset
            const Eigen::VectorXd term =
                d.is_none() ? Eigen::VectorXd::Zero(p.rows()) : vector_of(d, "d");
            if (term.size() != p.rows())
              throw std::invalid_argument("d has " + std::to_string(term.size()) +
                                          " values, problem '" + p.name() + "' has " +
                                          std::to_string(p.rows()) + " equations");
            StepReport report;
            {
              py::gil_scoped_release release;
              report = s.step(t, dt, term);
            }
            if (const auto* fp = dynamic_cast<const FunctionProblem*>(&p)) fp->rethrow_error();
            return report;
          },
          py::arg("t"), py::arg("dt"), py::arg("d") = py::none(),
          "one update of the problem given to reset, from (x_k, t_k) with step dt and "
          "disturbance term d (default zero)")
      .def(
          "residual_norm",
          [](Stepper& s, double t) {
            s.problem();  // throws before reset, with the GIL held
            py::gil_scoped_release release;
            return s.residual_norm(t);
          },
          py::arg("t"))
      .def_property_readonly("x", &Stepper::x)
      .def_property_readonly("steps", &Stepper::steps)
      .def("save", &Stepper::save)
      .def(
          "restore",
          [](Stepper& s, const py::object& state) {
            s.restore(reference_of<StepperState>(state, "state", "a tvsolve.StepperState"));
          },
          py::arg("state"));

  m.def(
      "stepper",
      [](const std::string& name, const py::object& gains, const std::string& backend,
         const py::object& backend_settings, const Plugins* plugins) {
        return std::shared_ptr<Stepper>(
            plugins_or_builtin(plugins).stepper(name, to_config(gains, "gains"), backend,
                                                to_config(backend_settings, "backend_settings")));
      },
      py::arg("name"), py::arg("gains") = py::none(), py::arg("backend") = "cod",
      py::arg("backend_settings") = py::none(), py::arg("plugins") = nullptr,
      "a registered stepper with its gains, solving with `backend`");

  py::class_<Disturbance, std::shared_ptr<Disturbance>>(m, "Disturbance", "the noise omega(t_k)")
      .def("describe", &Disturbance::describe)
      .def(
          "evaluate",
          [](const Disturbance& d, long k, double t, int m_rows) {
            if (m_rows < 1)
              throw std::invalid_argument("m = " + std::to_string(m_rows) + " must be >= 1");
            Eigen::VectorXd omega(m_rows);
            d.evaluate(k, t, omega);
            return omega;
          },
          py::arg("k"), py::arg("t"), py::arg("m"), "omega(t_k) for m equations")
      .def("__repr__",
           [](const Disturbance& d) { return "<tvsolve.Disturbance " + d.describe() + ">"; });

  m.def(
      "disturbance",
      [](const py::object& specs, std::uint64_t seed, const Plugins* plugins) {
        return std::shared_ptr<Disturbance>(
            plugins_or_builtin(plugins).disturbance_sum(to_specs(specs), seed));
      },
      py::arg("noise"), py::arg("seed") = 1, py::arg("plugins") = nullptr,
      "the sum of the specs, as the CLI's --noise: 'constant:200', ['linear:1,0', 'uniform:0,1']");
}

}  // namespace tvsolve::python
