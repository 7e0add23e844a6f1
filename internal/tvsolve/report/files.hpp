// Output files that are either absent or complete.
#pragma once

#include <string>

namespace tvsolve::report {

// Writes `content` through an OutputFile (output_file.hpp): a unique temporary,
// synced and renamed onto `path`. Throws OutputError (a std::runtime_error).
// `what` names the file in messages.
void write_file_atomically(const std::string& path, const std::string& content,
                           const std::string& what = "output file");
// Creates the directory and its parents. Throws std::runtime_error.
void make_directories(const std::string& path);
// The first line of a generated report: the command that writes it and the
// experiment's source folder to edit (experiments/NAME/, '-' read as '_').
std::string generated_banner(const std::string& reproduction);
// Formats v with `digits` significant digits in scientific notation, e.g. 1.054e-03.
std::string sci(double v, int digits = 3);

}  // namespace tvsolve::report
