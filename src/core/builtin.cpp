#include "tvsolve/builtin.hpp"

#include <stdexcept>

namespace tvsolve {

PseudoInverseOptions pseudo_inverse_options_from(const Config& config) {
  PseudoInverseOptions o;
  o.rank_tolerance = config.get_double("rank_tolerance", o.rank_tolerance);
  o.damping = config.get_double("damping", o.damping);
  o.max_condition = config.get_double("max_condition", o.max_condition);
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("backend options: " + why);
  return o;
}

const Registry<PseudoInverse>& builtin_backends() {
  static const Registry<PseudoInverse> registry = [] {
    Registry<PseudoInverse> r("backend");
    register_dense_backends(r);
    return r;
  }();
  return registry;
}

const Registry<Stepper>& builtin_steppers() {
  static const Registry<Stepper> registry = [] {
    Registry<Stepper> r("stepper");
    register_builtin_steppers(r);
    return r;
  }();
  return registry;
}

const Registry<Problem>& builtin_problems() {
  static const Registry<Problem> registry = [] {
    Registry<Problem> r("problem");
    register_paper_linear(r);
    register_property_problems(r);
    register_robot_problems(r);
    return r;
  }();
  return registry;
}

}  // namespace tvsolve
