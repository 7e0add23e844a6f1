// A report as a value: what an experiment's render step makes (Markdown,
// CSV, figure specs holding their data, and the lines a command prints), and
// the one writer that puts it on disk.
#pragma once

#include "tvsolve/report/figure.hpp"

#include <string>
#include <vector>

namespace tvsolve::report {

struct Report {
  std::string name;  // the file stem: NAME.md, NAME.csv
  std::string markdown;
  std::string csv;
  std::vector<Figure> figures;
  std::string console;  // what a command prints about the results (not written to a file)
};

// Writes OUT/NAME.csv, OUT/NAME.md and, with `figures`, every figure's PNG,
// each atomically (write_file_atomically), creating OUT. All figures are drawn
// in memory first, so a failure before the first write (gnuplot missing or
// failing, a bad figure) leaves no file and no folder behind. Returns the
// paths written. Throws std::runtime_error.
std::vector<std::string> write_report(const Report& report, const std::string& out,
                                      bool figures = true);

// "wrote OUT/NAME.md, NAME.csv and 3 figures".
std::string written_text(const Report& report, const std::string& out, bool figures);

}  // namespace tvsolve::report
