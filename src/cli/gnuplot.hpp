// Log-scale residual plots through gnuplot (Debian's gnuplot-nox).
#pragma once

#include <string>
#include <vector>

namespace tvsolve::cli {

struct Curve {
  std::string csv;    // a file with columns k,t,residual,…
  std::string title;  // legend text
  int column = 3;     // the column plotted against t (column 2)
};

struct Panel {
  std::string title;
  std::vector<Curve> curves;
};

// True when `gnuplot` can be run.
bool gnuplot_available();
// Draws the panels side by side, a log axis against t, into a PNG.
// Throws std::runtime_error when gnuplot fails.
void plot_residual_panels(const std::string& png, const std::string& title,
                          const std::vector<Panel>& panels,
                          const std::string& ylabel = "||e_k||_2");

}  // namespace tvsolve::cli
