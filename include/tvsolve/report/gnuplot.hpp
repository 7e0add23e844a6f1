// Plots through gnuplot (Debian's gnuplot-nox): log-scale residual panels, and
// general grids of line plots (paths, joint angles, errors, sweeps).
#pragma once

#include <string>
#include <vector>

namespace tvsolve::report {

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
// Draws the panels side by side, a log axis against t, into a PNG (an SVG when
// the path ends in ".svg"; so does plot_grid).
// Throws std::runtime_error when gnuplot fails.
void plot_residual_panels(const std::string& png, const std::string& title,
                          const std::vector<Panel>& panels,
                          const std::string& ylabel = "||e_k||_2");

// One line of a general plot: gnuplot `using` expressions over a CSV's columns —
// a column number ("3") or an expression ("($3*1000)") — or, with no csv, the
// function `y` of x (a constant draws a reference line).
struct Series {
  std::string csv;
  std::string title;
  std::string x = "2";
  std::string y = "3";
  std::string z;  // non-empty: the plot is 3-D (splot)
  std::string style = "lines lw 2";
};

struct Plot {
  std::string title;
  std::string xlabel = "t (s)", ylabel, zlabel;
  bool log_x = false, log_y = false;  // a log axis drops values that are not positive
  bool equal_axes = false;            // one scale on x and y, for paths in the plane
  std::string yrange;                 // e.g. "[-0.05:1.05]"; empty: autoscale
  std::string key = "below";          // gnuplot's key position, or "off"
  std::vector<Series> series;
};

// Draws the plots row by row, `columns` to a row, each cell_width × cell_height
// pixels, into a PNG; a plot without series is an empty frame marked "no data".
// Throws std::runtime_error when gnuplot fails.
void plot_grid(const std::string& png, const std::string& title, const std::vector<Plot>& plots,
               int columns, int cell_width = 480, int cell_height = 360);

}  // namespace tvsolve::report
