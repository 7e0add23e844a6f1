// tvsolve.UrdfChain: a URDF model's chain, its forward kinematics and Jacobian,
// for checking a model from Python (docs/python.md). Absent without the URDF layer.
#include "bindings.hpp"

#ifdef TVSOLVE_HAVE_URDF
#include "tvsolve/problems/urdf.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#endif

#include <string>
#include <vector>

namespace tvsolve::python {

void bind_urdf(py::module_& m) {
#ifdef TVSOLVE_HAVE_URDF
  py::class_<JointChain>(m, "UrdfChain",
                         "The movable joints from link `base` to link `tip` of a URDF file "
                         "(defaults: the root and the single leaf); ValueError on a bad file.")
      .def(py::init([](const std::string& file, const std::string& base, const std::string& tip) {
             return read_urdf_chain(file, base, tip);
           }),
           py::arg("file"), py::arg("base") = "", py::arg("tip") = "")
      .def_property_readonly("dof", &JointChain::dof)
      .def_property_readonly("joint_names",
                             [](const JointChain& c) {
                               std::vector<std::string> names;
                               for (const ChainJoint& j : c.joints()) names.push_back(j.name);
                               return names;
                             })
      .def_property_readonly("lower", &JointChain::lower_limits)
      .def_property_readonly("upper", &JointChain::upper_limits)
      .def(
          "forward_kinematics",
          [](const JointChain& c, const Eigen::VectorXd& q) {
            return Eigen::Matrix4d(end_effector_pose(c, q).matrix());
          },
          py::arg("q"), "the tip's pose in the base frame, a 4 x 4 homogeneous matrix")
      .def(
          "jacobian",
          [](const JointChain& c, const Eigen::VectorXd& q) { return geometric_jacobian(c, q); },
          py::arg("q"), "the 6 x n geometric Jacobian, rows [v; w], base frame, point at the tip");
#else
  (void)m;
#endif
}

}  // namespace tvsolve::python
