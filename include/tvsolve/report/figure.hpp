// Figures as values: what to draw and the numbers to draw it from, so that an
// experiment's render step can describe a figure without any file or program,
// and the report writer (report.hpp) draws it with gnuplot (gnuplot.hpp).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace tvsolve::report {

// A table of numbers with named columns; gnuplot refers to the columns by
// number, 1-based, in the order of `columns`.
struct DataTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // each row has columns.size() values
  // Appends a row; throws std::invalid_argument when its size is not columns.size().
  void add_row(std::vector<double> row);
};

// One line of a plot: gnuplot `using` expressions over the columns of one of
// the figure's tables — a column number ("3") or an expression ("($3*1000)") —
// or, with no table, the function `y` of x (a constant draws a reference line).
struct Series {
  std::string data;  // the name of a table in Figure::data; empty: `y` is a function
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

// A PNG of plots laid out row by row, `columns` to a row, each cell_width ×
// cell_height pixels; a plot without series is an empty frame marked "no data".
struct Figure {
  std::string file;  // the PNG's name inside the report's folder, e.g. "table1-zero.png"
  std::string title;
  std::string caption;  // what the Markdown calls it: ![caption](file)
  std::vector<Plot> plots;
  int columns = 1;
  int cell_width = 480, cell_height = 360;
  std::map<std::string, DataTable> data;  // the figure's own numbers, by name
};

// A figure with its name, title, caption and layout; the plots and data come after.
Figure make_figure(std::string file, std::string title, std::string caption, int columns,
                   int cell_width, int cell_height);

}  // namespace tvsolve::report
