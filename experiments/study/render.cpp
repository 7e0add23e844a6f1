// A study's report: what was run, the table of MSSRE, the fitted slopes, and
// a log-log figure holding its data.
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/report/files.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments {
namespace {

using report::sci;

std::string fixed(double v, int digits = 3) {
  if (std::isnan(v)) return "n/a";
  TextStream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// "constant:200 + uniform:0,1", or "zero" for none.
std::string noise_text(const std::vector<std::string>& specs) {
  std::string out;
  for (const auto& spec : specs) out += (out.empty() ? "" : " + ") + spec;
  return out.empty() ? "zero" : out;
}

// Enhanced-text titles would eat the braces of a noise template.
std::string without_braces(std::string text) {
  for (auto at = text.find("{}"); at != std::string::npos; at = text.find("{}", at))
    text.replace(at, 2, "X");
  return text;
}

// What a study's text says of it, by kind.
struct Words {
  std::string title, parameter, parameter_key, slope_meaning, key_position;
  std::vector<std::string> settings;  // one line each
  int seeds = 1;
};

Words order_words(const StudyResults& r) {
  const OrderStudyOptions& o = r.order;
  Words w;
  w.title = "Convergence order on " + r.problem + " (" + std::to_string(r.rows) + "x" +
            std::to_string(r.cols) + ")";
  w.parameter = "Δ (s)";
  w.key_position = "bottom right";
  w.parameter_key = "dt";
  w.slope_meaning =
      "The slope is the measured order p of MSSRE = O(Δ^p); the residual is the RMS distance of "
      "the "
      "points from the fitted line, in decades. Slopes between neighbours that drift show where "
      "the "
      "power law stops: at large Δ a transient not yet over or a Δ not yet small against the time "
      "scale of x*(t) (near a singular P(t)), at small Δ round-off.";
  TextStream ladder, window;
  ladder << "Δ from " << o.dt_max << " down by " << o.ratio << ", " << o.count << " values";
  window << "t0 = " << o.run.options.t0 << ", tf = " << o.run.options.tf << ", MSSRE over t in [" << r.window.t_begin
         << ", " << r.window.t_end << "); x0 = the problem's default (zero)";
  w.settings = {ladder.str(), window.str(),
                "noise: " + noise_text(o.run.noise) + ", injection " + to_string(o.run.options.injection) +
                    ", seed " + std::to_string(o.run.seed),
                "backend " + o.run.backend};
  return w;
}

Words noise_words(const StudyResults& r) {
  const NoiseStudyOptions& o = r.noise;
  Words w;
  w.seeds = o.seeds;
  w.title = "Noise sensitivity on " + r.problem + " (" + std::to_string(r.rows) + "x" +
            std::to_string(r.cols) + "), " + o.noise_template + ", dt = " + sci(o.dt, 2);
  w.parameter = "magnitude in " + o.noise_template;
  w.key_position = "top left";
  w.parameter_key = "magnitude";
  w.slope_meaning =
      "A slope near 0: the steady-state residual does not depend on the magnitude (the disturbance "
      "is rejected). A slope near 1: it grows in proportion to the magnitude. The residual is the "
      "RMS distance of the points from the fitted line, in decades.";
  TextStream ladder, window;
  ladder << "magnitude from " << o.magnitude_min << " up by " << o.ratio << ", " << o.count
         << " values, in " << o.noise_template << " (added to " << noise_text(o.run.noise) << ")";
  window << "Δ = " << o.dt << ", t0 = " << o.run.options.t0 << ", tf = " << o.run.options.tf << ", MSSRE over t in ["
         << r.window.t_begin << ", " << r.window.t_end << "); x0 = the problem's default (zero)";
  w.settings = {ladder.str(), window.str(),
                std::string("injection ") + to_string(o.run.options.injection) + ", " +
                    (o.seeds == 1 ? "seed " + std::to_string(o.run.seed)
                                  : "seeds " + std::to_string(o.run.seed) + " … " +
                                        std::to_string(o.run.seed + o.seeds - 1)),
                "backend " + o.run.backend};
  return w;
}

report::Figure figure(const StudyResults& r, const std::vector<SlopeFinding>& slopes,
                      const Words& w, const report::DataTable& data) {
  // Colour-blind-safe and distinct on white (Dark2).
  const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a",
                           "#66a61e", "#e6ab02", "#a6761d"};
  report::Figure f =
      report::make_figure(r.stem() + ".png", without_braces(w.title), "log-log plot", 1, 760, 540);
  f.data["mssre"] = data;
  report::Plot p;
  p.xlabel = without_braces(w.parameter);
  p.ylabel = "MSSRE";
  p.log_x = p.log_y = true;
  p.key = w.key_position;
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    const SlopeFinding& s = slopes[i];
    const std::string colour = std::string(" lc rgb '") + colours[i % 7] + "'";
    report::Series points;
    points.data = "mssre";
    points.x = "1";
    points.y = std::to_string(2 + 2 * i);  // the parameter, then (worst, mean) per stepper
    points.style = "linespoints lw 2 pt 7" + colour;
    points.title = s.label + ": slope " + fixed(s.fit.slope, 2);
    p.series.push_back(points);
    if (std::isnan(s.fit.slope)) continue;
    TextStream line;  // the fitted power law, dashed
    line << "10**(" << s.fit.intercept << " + " << s.fit.slope << "*log10(x))";
    report::Series fit;
    fit.y = line.str();
    fit.style = "lines dt 2" + colour;
    p.series.push_back(fit);
  }
  f.plots.push_back(p);
  return f;
}

}  // namespace

report::Report render_study(const StudyResults& r, const std::vector<SlopeFinding>& slopes,
                            bool with_figure) {
  const Words w = r.kind == "order" ? order_words(r) : noise_words(r);
  const std::string stem = r.stem();
  report::Report rep;
  rep.name = stem;

  // Wide CSV: the parameter, then the worst and the mean MSSRE of each stepper.
  report::DataTable data;
  data.columns = {w.parameter_key};
  for (const auto& s : r.series) {
    data.columns.push_back(s.stepper);
    data.columns.push_back(s.stepper + "_mean");
  }
  const std::size_t rows = r.series.empty() ? 0 : r.series.front().parameter.size();
  TextStream csv;
  csv.precision(10);
  for (std::size_t j = 0; j < data.columns.size(); ++j) csv << (j ? "," : "") << data.columns[j];
  csv << '\n';
  for (std::size_t i = 0; i < rows; ++i) {
    std::vector<double> row{r.series.front().parameter[i]};
    csv << row.front();
    for (const auto& s : r.series) {
      csv << ',' << s.mssre[i] << ',' << s.mean[i];
      row.push_back(s.mssre[i]);
      row.push_back(s.mean[i]);
    }
    csv << '\n';
    data.add_row(row);
  }
  rep.csv = csv.str();

  TextStream md, console;
  md << "<!-- generated by `tvsolve study " << r.kind << "`; regenerate, do not edit -->\n"
     << "# " << w.title << "\n\n";
  for (const auto& line : w.settings) md << "- " << line << "\n";
  if (!r.common().command.empty()) md << "- Regenerate: `" << r.common().command << "`\n";
  md << "- The closed forms these numbers are compared with, and the discussion: docs/theory.md\n\n"
     << "## MSSRE"
     << (w.seeds > 1 ? ", the worst of " + std::to_string(w.seeds) + " seeds (mean)" : "")
     << "\n\n| " << w.parameter << " |";
  for (const auto& s : r.series) md << ' ' << s.label << " |";
  md << "\n|---|";
  for (std::size_t j = 0; j < r.series.size(); ++j) md << "---|";
  md << "\n";
  for (std::size_t i = 0; i < rows; ++i) {
    md << "| " << sci(r.series.front().parameter[i]) << " |";
    for (const auto& s : r.series) {
      md << ' ' << sci(s.mssre[i]);
      if (w.seeds > 1 && !std::isnan(s.mssre[i])) md << " (" << sci(s.mean[i]) << ")";
      if (s.status[i] != RunStatus::Completed) md << " " << to_string(s.status[i]);
      md << " |";
    }
    md << "\n";
  }
  md << "\n## Fitted slope of log10 MSSRE against log10 " << w.parameter_key << "\n\n"
     << w.slope_meaning << "\n\n"
     << "| stepper | slope | RMS residual (decades) | slopes between neighbours | points |\n"
     << "|---|---|---|---|---|\n";
  console << w.title << "\n";
  for (std::size_t j = 0; j < slopes.size(); ++j) {
    const SlopeFinding& f = slopes[j];
    const StudySeries& s = r.series[j];
    md << "| " << f.label << " | **" << fixed(f.fit.slope) << "** | " << fixed(f.fit.residual, 4)
       << " | " << fixed(f.local_min, 2) << " … " << fixed(f.local_max, 2) << " | " << f.fit.points
       << " of " << s.parameter.size() << " |\n";
    console << "  " << std::left << std::setw(28) << f.label << " slope " << fixed(f.fit.slope)
            << "  residual " << fixed(f.fit.residual, 4) << "  MSSRE";
    for (double v : s.mssre) console << ' ' << sci(v);
    console << "\n";
  }
  if (r.first_failure() != RunStatus::Completed)
    md << "\nRuns marked with a status other than completed are left out of the fit.\n";
  if (with_figure) md << "\n![log-log plot](" << stem << ".png)\n";
  rep.markdown = md.str();
  rep.console = console.str();
  rep.figures.push_back(figure(r, slopes, w, data));
  return rep;
}

}  // namespace tvsolve::experiments
