// What every timing is written beside: the machine and the build.
#pragma once

#include <string>

namespace tvsolve::report {

// CPU, thread count, compiler and flags, e.g. "AMD EPYC …, 2 threads, g++ 12.2.0, flags `-O3`".
std::string machine_text();

}  // namespace tvsolve::report
