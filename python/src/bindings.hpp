// The parts of the module, each adding its classes and functions to it.
#pragma once

#include <pybind11/pybind11.h>

namespace tvsolve::python {

namespace py = pybind11;

void bind_plugins(py::module_& m);      // registries, problems, steppers, disturbances
void bind_run(py::module_& m);          // run, simulate, results, experiment files
void bind_experiments(py::module_& m);  // sweeps and fits (the experiments layer)
void bind_reproductions(py::module_& m);  // the reproductions and studies, with their claims
void bind_urdf(py::module_& m);         // UrdfChain (with the URDF layer)

}  // namespace tvsolve::python
