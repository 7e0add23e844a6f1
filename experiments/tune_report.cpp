#include "tvsolve/experiments/tune_report.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/config.hpp"
#include "tvsolve/report/figure.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tvsolve {

// Six significant digits for reading; --json and --history keep every digit.
std::string tune_gains_text(const TuneResult& r, const std::vector<double>& values) {
  TextStream text;
  text.precision(6);
  for (std::size_t i = 0; i < r.names.size(); ++i)
    text << (i ? ", " : "") << r.names[i] << " = " << values[i];
  return text.str();
}

// evaluation, objective, best so far, the gains, failed — one row per point.
std::string tune_history_csv(const TuneResult& r) {
  TextStream csv;
  csv << "evaluation,objective,best";
  for (const auto& name : r.names) csv << ',' << name;
  csv << ",failed\n";
  double best = 0.0;
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    const TuneEvaluation& e = r.history[i];
    best = i == 0 ? e.objective : std::min(best, e.objective);
    csv << i << ',' << format_number(e.objective) << ',' << format_number(best);
    for (double g : e.gains) csv << ',' << format_number(g);
    csv << ',' << (e.failed ? 1 : 0) << '\n';
  }
  return csv.str();
}

// The objective along the way, with the figure's own data (no file but the PNG).
void draw_tune_history(const TuneResult& r, const std::string& png) {
  report::Figure figure = report::make_figure(png, "tvsolve tune: " + tune_gains_text(r, r.gains), "", 1, 800, 500);
  report::DataTable& table = figure.data["history"];
  table.columns = {"evaluation", "objective", "best"};
  double best = 0.0;
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    best = i == 0 ? r.history[i].objective : std::min(best, r.history[i].objective);
    table.add_row({static_cast<double>(i), r.history[i].objective, best});
  }
  report::Plot plot;
  plot.title = r.stepper + " on " + r.problem + ": " + r.objective_text;
  plot.xlabel = "evaluation";
  plot.ylabel = "objective";
  plot.log_y = true;
  plot.series = {{"history", "objective at the point", "1", "2", "", "points pt 7 ps 0.8"},
                 {"history", "best so far", "1", "3", "", "steps lw 2"}};
  figure.plots = {plot};
  report::write_file_atomically(png, report::draw_figure(figure));
}

std::string tune_report_text(const TuneResult& r) {
  TextStream out;
  const TuneEvaluation& best = r.best();
  const TuneEvaluation& start = r.history.front();
  out << "tvsolve tune: " << r.stepper << " on " << r.problem << ", " << r.objective_text << "\n"
      << "  search  " << r.algorithm << ", " << r.evaluations << " points evaluated (" << r.runs
      << " runs); stopped: " << r.stop_reason << "\n"
      << "  start   " << tune_gains_text(r, r.start) << (r.start_moved ? " (moved into the region)" : "")
      << ": objective " << report::sci(r.objective_start, 4)
      << (start.failed ? " (" + start.failure + ")" : "") << "\n"
      << "  tuned   " << tune_gains_text(r, r.gains) << ": objective " << report::sci(r.objective, 4)
      << (best.failed ? " (" + best.failure + ")" : "") << "\n";
  if (r.every_point_failed) return out.str();
  if (start.failed) {
    out << "  the start fails; the tuned gains complete\n";
  } else if (r.objective < r.objective_start) {
    out << "  better than the start by " << report::sci(r.objective_start - r.objective, 3) << ": "
        << format_number(std::round(1000.0 * (1.0 - r.objective / r.objective_start)) / 10.0)
        << "% lower, " << format_number(std::round(100.0 * r.objective_start / r.objective) / 100.0)
        << " times smaller\n";
  } else {
    out << "  no point improved on the start\n";
  }
  return out.str();
}

}  // namespace tvsolve
