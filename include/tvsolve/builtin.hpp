// The built-in plugins, found by name. Each registry is made once, on first
// use, and is read-only afterwards; copy one to add plugins of your own.
#pragma once

#include "tvsolve/problem.hpp"
#include "tvsolve/pseudo_inverse.hpp"
#include "tvsolve/registry.hpp"
#include "tvsolve/stepper.hpp"

namespace tvsolve {

// Backends read: rank_tolerance, damping, max_condition.
const Registry<PseudoInverse>& builtin_backends();
// Steppers read: backend (default "cod") and its settings, and their gains:
// eta (znn, zdt), theta (mni), a1 and a2 (nsn).
const Registry<Stepper>& builtin_steppers();
// Problems read their own settings (paper-linear: m, n).
const Registry<Problem>& builtin_problems();

PseudoInverseOptions pseudo_inverse_options_from(const Config& config);

// Where each plugin folder registers what it has.
void register_dense_backends(Registry<PseudoInverse>& registry);
void register_builtin_steppers(Registry<Stepper>& registry);
void register_paper_linear(Registry<Problem>& registry);
void register_property_problems(Registry<Problem>& registry);  // problems/random_smooth, rotation2x2
void register_robot_problems(Registry<Problem>& registry);  // problems/serial_chain, stewart, tracking

}  // namespace tvsolve
