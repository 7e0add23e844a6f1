// Where each problem layer registers what it has (problems/register.cpp,
// problems/robots/register.cpp).
#pragma once

#include "tvsolve/plugins.hpp"

namespace tvsolve {

// paper-linear, random-smooth, rotation2x2.
void register_linear_problems(ProblemRegistry& registry);
// puma560-tricuspid, panda-clover, serial-butterfly, stewart-cylinder.
void register_robot_problems(ProblemRegistry& registry);

}  // namespace tvsolve
