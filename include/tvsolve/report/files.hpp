// Output files that are either absent or complete.
#pragma once

#include <string>

namespace tvsolve::report {

// Writes `content` to path.tmp, then renames it to `path`. Throws std::runtime_error.
void write_file_atomically(const std::string& path, const std::string& content);
// Creates the directory and its parents. Throws std::runtime_error.
void make_directories(const std::string& path);
// The first line of a generated report: the command that writes it and the
// experiment's source folder to edit (experiments/NAME/, '-' read as '_').
std::string generated_banner(const std::string& reproduction);
// Formats v with `digits` significant digits in scientific notation, e.g. 1.054e-03.
std::string sci(double v, int digits = 3);

}  // namespace tvsolve::report
