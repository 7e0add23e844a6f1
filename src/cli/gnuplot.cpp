#include "gnuplot.hpp"

#include "files.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool gnuplot_available() { return std::system("gnuplot --version >/dev/null 2>&1") == 0; }

void plot_residual_panels(const std::string& png, const std::string& title,
                          const std::vector<Panel>& panels, const std::string& ylabel) {
  std::ostringstream gp;
  const int width = 640 * static_cast<int>(panels.size());
  gp << "set terminal pngcairo size " << width << ",480 enhanced font 'DejaVu Sans,11'\n"
     << "set output " << quoted(png + ".tmp") << "\n"
     << "set datafile separator ','\n"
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
  gp << "unset multiplot\nset output\n";
  const std::string script = png + ".gp";
  write_file_atomically(script, gp.str());
  if (script.find('"') != std::string::npos)
    throw std::runtime_error("plot path '" + png + "' must not contain a double quote");
  const std::string command = "gnuplot \"" + script + "\" 2>&1";
  const int rc = std::system(command.c_str());
  std::remove(script.c_str());
  if (rc != 0 || std::rename((png + ".tmp").c_str(), png.c_str()) != 0) {
    std::remove((png + ".tmp").c_str());
    throw std::runtime_error("gnuplot failed to draw '" + png + "'");
  }
}

}  // namespace tvsolve::cli
