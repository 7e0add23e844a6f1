#include "tvsolve/report/gnuplot.hpp"

#include "tvsolve/report/files.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace tvsolve::report {
namespace {

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Runs `terminal` (a `set terminal` line), then `body` drawing into png.tmp,
// then moves the PNG into place.
void draw(const std::string& png, const std::string& terminal, const std::string& body) {
  const std::string script = png + ".gp";
  if (script.find('"') != std::string::npos)
    throw std::runtime_error("plot path '" + png + "' must not contain a double quote");
  write_file_atomically(
      script, terminal + "set output " + quoted(png + ".tmp") + "\n" + body + "set output\n");
  const std::string command = "gnuplot \"" + script + "\" 2>&1";
  const int rc = std::system(command.c_str());
  std::remove(script.c_str());
  if (rc != 0 || std::rename((png + ".tmp").c_str(), png.c_str()) != 0) {
    std::remove((png + ".tmp").c_str());
    throw std::runtime_error("gnuplot failed to draw '" + png + "'");
  }
}

// The terminal for `path`: SVG when it ends in ".svg", else PNG (`png` = gnuplot's terminal).
std::string terminal_for(const std::string& path, const std::string& png, int width, int height,
                         int font_size) {
  const bool svg = path.size() >= 4 && path.compare(path.size() - 4, 4, ".svg") == 0;
  return "set terminal " + (svg ? std::string("svg dynamic") : png) + " size " +
         std::to_string(width) + ',' + std::to_string(height) + " enhanced font 'DejaVu Sans," +
         std::to_string(font_size) + "'\n";
}

// A `using` field: a column number becomes $N; on a log axis, values ≤ 0 become NaN.
std::string field(const std::string& expression, bool log_axis) {
  const bool column =
      !expression.empty() && expression.find_first_not_of("0123456789") == std::string::npos;
  const std::string value = column ? "$" + expression : expression;
  return log_axis ? "(" + value + " > 0 ? " + value + " : NaN)" : "(" + value + ")";
}

void write_plot(std::ostringstream& gp, const Plot& plot) {
  bool three_d = false;
  for (const Series& s : plot.series) three_d = three_d || !s.z.empty();
  gp << "unset logscale\nset format x '% h'\nset format y '% h'\nset size noratio\n"
     << "set title " << quoted(plot.title) << "\nset xlabel " << quoted(plot.xlabel)
     << "\nset ylabel " << quoted(plot.ylabel) << "\nset zlabel " << quoted(plot.zlabel) << "\n";
  if (plot.log_x) gp << "set logscale x\nset format x '10^{%L}'\n";
  if (plot.log_y) gp << "set logscale y\nset format y '10^{%L}'\n";
  gp << "set xtics norotate\n"
     << (plot.yrange.empty() ? std::string("set autoscale y") : "set yrange " + plot.yrange)
     << "\n";
  if (plot.equal_axes)
    gp << (three_d ? "set view equal xy\n" : "set size ratio -1\nset xtics rotate by 45 right\n");
  // A key below the plot needs room under the x label, which gnuplot does not leave by itself.
  gp << (plot.key == "off" ? std::string("unset key") : "set key default\nset key " + plot.key)
     << (plot.key.rfind("below", 0) == 0 ? "\nset bmargin 8" : "\nunset bmargin") << "\n";
  if (plot.series.empty()) {  // an empty frame keeps the grid's layout
    gp << "unset logscale\nset format x '% h'\nset format y '% h'\n"
       << "set xrange [0:1]\nset yrange [0:1]\nunset key\n"
       << "set label 1 'no data' at graph 0.5, graph 0.5 center\nplot NaN\n"
       << "unset label 1\nset autoscale x\n";
    return;
  }
  gp << (three_d ? "set ticslevel 0\nsplot " : "plot ");
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    gp << (i ? ", " : "");
    if (s.csv.empty()) {
      gp << s.y;
    } else {
      gp << quoted(s.csv) << " using " << field(s.x, plot.log_x) << ':' << field(s.y, plot.log_y);
      if (three_d) gp << ':' << field(s.z, false);
    }
    gp << " with " << s.style << " title " << quoted(s.title);
  }
  gp << "\n";
}

}  // namespace

void plot_grid(const std::string& png, const std::string& title, const std::vector<Plot>& plots,
               int columns, int cell_width, int cell_height) {
  if (plots.empty() || columns < 1) throw std::runtime_error("plot_grid: nothing to draw");
  const int cols = std::min<int>(columns, static_cast<int>(plots.size()));
  const int rows = (static_cast<int>(plots.size()) + cols - 1) / cols;
  std::ostringstream gp;
  // The gd terminal writes palette PNGs, several times smaller than pngcairo's for dense traces.
  const std::string terminal =
      terminal_for(png, "png", cols * cell_width, rows * cell_height + 30, 10);
  gp << "set datafile separator ','\nset grid\n"
     << "set multiplot layout " << rows << ',' << cols << " title " << quoted(title) << "\n";
  for (const Plot& plot : plots) write_plot(gp, plot);
  gp << "unset multiplot\n";
  draw(png, terminal, gp.str());
}

bool gnuplot_available() { return std::system("gnuplot --version >/dev/null 2>&1") == 0; }

void plot_residual_panels(const std::string& png, const std::string& title,
                          const std::vector<Panel>& panels, const std::string& ylabel) {
  std::ostringstream gp;
  const std::string terminal =
      terminal_for(png, "pngcairo", 640 * static_cast<int>(panels.size()), 480, 11);
  gp << "set datafile separator ','\n"
     << "set logscale y\nset format y '10^{%L}'\nset grid\n"
     << "set xlabel 't (s)'\nset ylabel " << quoted(ylabel) << "\nset key top right\n"
     << "set multiplot layout 1," << panels.size() << " title " << quoted(title) << "\n";
  for (const Panel& panel : panels) {
    gp << "set title " << quoted(panel.title) << "\nplot ";
    for (std::size_t i = 0; i < panel.curves.size(); ++i) {
      gp << (i ? ", " : "") << quoted(panel.curves[i].csv)
         << " using 2:($" << panel.curves[i].column << " > 0 ? $" << panel.curves[i].column
         << " : NaN) with lines lw 2 title "
         << quoted(panel.curves[i].title);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  draw(png, terminal, gp.str());
}

}  // namespace tvsolve::report
