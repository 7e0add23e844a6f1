#include "study_report.hpp"

#include "commands.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"

#include "tvsolve/builtin.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

std::pair<std::string, std::string> key_value(const std::string& setting) {
  const auto eq = setting.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--set '" + setting + "': expected KEY=VALUE");
  return {setting.substr(0, eq), setting.substr(eq + 1)};
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Slopes between neighbouring completed points: constant when the power law
// holds over the whole ladder, drifting where round-off or a transient sets in.
std::pair<double, double> local_slope_range(const StudySeries& s) {
  double lo = NAN, hi = NAN;
  for (std::size_t i = 0; i + 1 < s.parameter.size(); ++i) {
    const double y0 = s.mssre[i], y1 = s.mssre[i + 1];
    if (!(y0 > 0 && y1 > 0)) continue;
    const double slope = std::log(y1 / y0) / std::log(s.parameter[i + 1] / s.parameter[i]);
    lo = std::isnan(lo) ? slope : std::min(lo, slope);
    hi = std::isnan(hi) ? slope : std::max(hi, slope);
  }
  return {lo, hi};
}

std::string fixed(double v, int digits = 3) {
  if (std::isnan(v)) return "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// Enhanced-text titles would eat the braces of a noise template.
std::string without_braces(std::string text) {
  for (auto at = text.find("{}"); at != std::string::npos; at = text.find("{}", at)) text.replace(at, 2, "X");
  return text;
}

void plot(const std::string& png, const std::string& csv, const StudyReport& r, const StudyArgs& a) {
  // Colour-blind-safe and distinct on white (Dark2).
  const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d"};
  Plot p;
  p.xlabel = without_braces(r.parameter);
  p.ylabel = "MSSRE";
  p.log_x = p.log_y = true;
  p.key = r.key_position;
  for (std::size_t i = 0; i < r.series.size(); ++i) {
    const StudySeries& s = r.series[i];
    const std::string colour = std::string(" lc rgb '") + colours[i % 7] + "'";
    Series data;
    data.csv = csv;
    data.x = "1";
    data.y = std::to_string(2 + 2 * i);  // the parameter, then (worst, mean) per stepper
    data.style = "linespoints lw 2 pt 7" + colour;
    data.title = stepper_label(a, s.stepper) + ": slope " + fixed(s.fit.slope, 2);
    p.series.push_back(data);
    if (std::isnan(s.fit.slope)) continue;
    std::ostringstream line;  // the fitted power law, dashed
    line << "10**(" << s.fit.intercept << " + " << s.fit.slope << "*log10(x))";
    Series fit;
    fit.y = line.str();
    fit.style = "lines dt 2" + colour;
    p.series.push_back(fit);
  }
  plot_grid(png, without_braces(r.title), {p}, 1, 760, 540);
}

}  // namespace

void add_study_options(CLI::App& cmd, StudyArgs& a) {
  cmd.add_option("--problem", a.problem, "problem name (see `tvsolve list`)")->capture_default_str();
  cmd.add_option("--set", a.settings, "KEY=VALUE for the problem or the backend, repeatable (e.g. m=3)");
  cmd.add_option("--stepper", a.steppers, "steppers to compare, repeatable")->capture_default_str();
  cmd.add_option("--theta", a.theta, "MNI gain")->capture_default_str();
  cmd.add_option("--eta", a.eta, "ZNN / ZDT gain")->capture_default_str();
  cmd.add_option("--a1", a.a1, "NSN proportional gain")->capture_default_str();
  cmd.add_option("--a2", a.a2, "NSN integral gain")->capture_default_str();
  cmd.add_option("--backend", a.backend, "pseudo-inverse backend")->capture_default_str();
  cmd.add_option("--t0", a.t0, "first sample time")->capture_default_str();
  cmd.add_option("--tf", a.tf, "samples while t_k < tf")->capture_default_str();
  cmd.add_option("--window", a.window, "MSSRE window T0,T1 (default: second half of the run)");
  cmd.add_option("--injection", a.injection, "scaled (Delta*omega) | raw (omega)")->capture_default_str();
  cmd.add_option("--noise", a.noise, "a fixed disturbance spec, repeatable and summed");
  cmd.add_option("--seed", a.seed, "seed of the random noise (the first, with --seeds)")
      ->capture_default_str();
  cmd.add_option("--out", a.out, "output folder")->capture_default_str();
  cmd.add_option("--name", a.name, "file stem (default study-KIND-PROBLEM)");
  cmd.add_flag("!--no-plots", a.plots, "skip the gnuplot figure");
}

std::unique_ptr<Problem> make_study_problem(const StudyArgs& a) {
  Config config;
  for (const auto& s : a.settings) {
    const auto [key, value] = key_value(s);
    config.set(key, value);
  }
  return builtin_plugins().problem(a.problem, config);
}

StudyCase study_case(const StudyArgs& a, const std::string& stepper) {
  StudyCase c;
  c.stepper = stepper;
  c.backend = a.backend;
  const Schema& schema = builtin_plugins().steppers.schema(stepper);
  const std::pair<const char*, double> gains[] = {
      {"theta", a.theta}, {"eta", a.eta}, {"a1", a.a1}, {"a2", a.a2}};
  for (const auto& [key, value] : gains)
    if (schema.find(key)) c.gains.set(key, value);
  c.noise = a.noise;
  c.seed = a.seed;
  c.options.t0 = a.t0;
  c.options.tf = a.tf;
  c.options.injection = parse_noise_injection(a.injection);
  if (!a.window.empty()) {
    const auto w = parse_doubles(a.window, "--window");
    if (w.size() != 2) throw std::invalid_argument("--window: expected T0,T1");
    c.options.window_set = true;
    c.options.window = Window{w[0], w[1]};
  }
  std::string why;
  if (!c.options.IsValid(&why)) throw std::invalid_argument(why);
  return c;
}

std::string stepper_label(const StudyArgs& a, const std::string& stepper) {
  if (stepper == "mni") return "mni (theta = " + number(a.theta) + ")";
  if (stepper == "znn" || stepper == "zdt") return stepper + " (eta = " + number(a.eta) + ")";
  if (stepper == "nsn") return "nsn (a1 = " + number(a.a1) + ", a2 = " + number(a.a2) + ")";
  return stepper;
}

std::string noise_text(const std::vector<std::string>& specs) {
  std::string out;
  for (const auto& spec : specs) out += (out.empty() ? "" : " + ") + spec;
  return out.empty() ? "zero" : out;
}

std::string study_flags(const StudyArgs& a) {
  std::ostringstream s;
  s << "--problem " << a.problem;
  for (const auto& x : a.settings) s << " --set " << x;
  for (const auto& x : a.steppers) s << " --stepper " << x;
  s << " --theta " << a.theta << " --eta " << a.eta << " --a1 " << a.a1 << " --a2 " << a.a2
    << " --backend " << a.backend << " --t0 " << a.t0 << " --tf " << a.tf;
  if (!a.window.empty()) s << " --window " << a.window;
  s << " --injection " << a.injection;
  for (const auto& x : a.noise) s << " --noise " << x;
  s << " --seed " << a.seed;
  return s.str();
}

int write_study_report(const StudyArgs& a, const StudyReport& r) {
  if (a.plots && !gnuplot_available())
    throw std::runtime_error("gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plots");
  make_directories(a.out);
  const std::string stem = a.name.empty() ? "study-" + r.kind + "-" + a.problem : a.name;
  const std::string base = a.out + "/" + stem;
  int exit_code = 0;

  // Wide CSV: the parameter, then the worst and the mean MSSRE of each stepper.
  std::ostringstream csv;
  csv.precision(10);
  csv << r.parameter_key;
  for (const auto& s : r.series) csv << ',' << s.stepper << ',' << s.stepper << "_mean";
  csv << '\n';
  const std::size_t rows = r.series.empty() ? 0 : r.series.front().parameter.size();
  for (std::size_t i = 0; i < rows; ++i) {
    csv << r.series.front().parameter[i];
    for (const auto& s : r.series) csv << ',' << s.mssre[i] << ',' << s.mean[i];
    csv << '\n';
  }

  std::ostringstream md, console;
  md << "<!-- generated by `tvsolve study " << r.kind << "`; regenerate, do not edit -->\n"
     << "# " << r.title << "\n\n";
  for (const auto& line : r.settings) md << "- " << line << "\n";
  md << "- Regenerate: `" << r.command << "`\n"
     << "- The closed forms these numbers are compared with, and the discussion: docs/theory.md\n\n"
     << "## MSSRE" << (r.seeds > 1 ? ", the worst of " + std::to_string(r.seeds) + " seeds (mean)" : "")
     << "\n\n| " << r.parameter << " |";
  for (const auto& s : r.series) md << ' ' << stepper_label(a, s.stepper) << " |";
  md << "\n|---|";
  for (std::size_t j = 0; j < r.series.size(); ++j) md << "---|";
  md << "\n";
  for (std::size_t i = 0; i < rows; ++i) {
    md << "| " << sci(r.series.front().parameter[i]) << " |";
    for (const auto& s : r.series) {
      md << ' ' << sci(s.mssre[i]);
      if (r.seeds > 1 && !std::isnan(s.mssre[i])) md << " (" << sci(s.mean[i]) << ")";
      if (s.status[i] != RunStatus::Completed) md << " " << to_string(s.status[i]);
      md << " |";
    }
    md << "\n";
  }
  md << "\n## Fitted slope of log10 MSSRE against log10 " << r.parameter_key << "\n\n"
     << r.slope_meaning << "\n\n"
     << "| stepper | slope | RMS residual (decades) | slopes between neighbours | points |\n"
     << "|---|---|---|---|---|\n";
  console << r.title << "\n";
  for (const auto& s : r.series) {
    const auto [lo, hi] = local_slope_range(s);
    md << "| " << stepper_label(a, s.stepper) << " | **" << fixed(s.fit.slope) << "** | "
       << fixed(s.fit.residual, 4) << " | " << fixed(lo, 2) << " … " << fixed(hi, 2) << " | "
       << s.fit.points << " of " << s.parameter.size() << " |\n";
    console << "  " << std::left << std::setw(28) << stepper_label(a, s.stepper) << " slope "
            << fixed(s.fit.slope) << "  residual " << fixed(s.fit.residual, 4) << "  MSSRE";
    for (std::size_t i = 0; i < s.mssre.size(); ++i) console << ' ' << sci(s.mssre[i]);
    console << "\n";
    for (std::size_t i = 0; i < s.status.size(); ++i)
      if (s.status[i] != RunStatus::Completed && exit_code == 0) exit_code = exit_code_for(s.status[i]);
  }
  if (exit_code != 0)
    md << "\nRuns marked with a status other than completed are left out of the fit.\n";
  if (a.plots) md << "\n![log-log plot](" << stem << ".png)\n";

  write_file_atomically(base + ".csv", csv.str());
  write_file_atomically(base + ".md", md.str());
  if (a.plots) plot(base + ".png", base + ".csv", r, a);
  std::cout << console.str() << "wrote " << base << ".md, " << stem << ".csv"
            << (a.plots ? ", " + stem + ".png" : "") << "\n";
  return exit_code;
}

}  // namespace tvsolve::cli
