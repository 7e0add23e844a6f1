// Figures drawn by gnuplot (Debian's gnuplot-nox), run as a child process with
// an argument vector — never through a shell — the script on its standard
// input (the figure's data inline, as datablocks) and the PNG read back from
// its standard output. No path or text of a figure reaches a command line, and
// no file is written here: the report writer (report.hpp) writes the PNG.
#pragma once

#include "tvsolve/report/figure.hpp"

#include <string>

namespace tvsolve::report {

// `text` as one single-quoted gnuplot string literal: printable(text) (printable.hpp: no
// newline or other control byte, which would end the command) with each quote doubled.
// Every text a figure shows — titles, labels, legends, which may hold a user's file
// names — reaches the script through it; it cannot end early, and nothing gnuplot
// expands (backslashes, `backquotes`, @macros) is expanded inside it.
std::string gnuplot_string(const std::string& text);

// How long gnuplot may take for one figure before it is killed and the figure refused:
// the environment's TVSOLVE_GNUPLOT_TIMEOUT (seconds, > 0), else 300. Throws
// std::invalid_argument when the variable is set to anything else.
double gnuplot_timeout_seconds();

// True when `gnuplot --version` runs and exits 0 (within the timeout).
bool gnuplot_available();
// True when the figure is to be an SVG (its file ends in ".svg"); otherwise a PNG.
bool is_svg(const Figure& figure);
// The gnuplot script that draws `figure` as a PNG (or SVG) on standard output.
// Throws std::invalid_argument when a series names a table the figure lacks,
// or the figure has no plots.
std::string gnuplot_script(const Figure& figure);
// The PNG (or SVG) bytes of `figure`. Throws std::runtime_error, naming the
// figure's file and gnuplot's first line of complaint, when gnuplot cannot be
// run, exits non-zero, writes no image, or runs past gnuplot_timeout_seconds()
// (then it is killed, with whatever it started).
std::string draw_figure(const Figure& figure);

}  // namespace tvsolve::report
