// The butterfly's report: the claims, the joint limits, the error table, the
// explanation (every number and verdict word computed), the figures.
#include "tvsolve/experiments/serial_butterfly.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/experiments/reporting.hpp"

#include "tvsolve/report/files.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments {
namespace {

using report::sci;

// An angle as a multiple of π/12 where it is one ("−π/6", "12π", "0"), else its value.
std::string pi_text(double v) {
  const double k = v / (kPi / 12);
  if (std::abs(k - std::round(k)) > 1e-9) return number_text(v, 4);
  long n = std::lround(k), d = 12;
  if (n == 0) return "0";
  for (long g = 12; g > 1; --g)
    if (n % g == 0 && d % g == 0) {
      n /= g;
      d /= g;
    }
  const std::string sign = n < 0 ? "−" : "";
  const long a = std::labs(n);
  return sign + (a == 1 ? "" : std::to_string(a)) + "π" + (d == 1 ? "" : "/" + std::to_string(d));
}

std::string condition_label(const SerialButterflyOptions& o, const ButterflyCondition& c) {
  return c.biased ? "Ξ = " + number_text(o.bias) + ", " + c.label : c.label;
}

report::Plot path_plot(const std::string& data, int joints, const std::string& title) {
  const TrajectoryColumns col{joints};
  report::Plot p;
  p.title = title;
  p.xlabel = "x (m)";
  p.ylabel = "y (m)";
  p.equal_axes = true;
  p.series = {{data, "actual", std::to_string(col.actual(0)), std::to_string(col.actual(1)), "",
               "lines lw 2 lc rgb '#d62728'"},
              {data, "desired", std::to_string(col.desired(0)), std::to_string(col.desired(1)), "",
               "lines lc rgb '#1f77b4'"}};
  return p;
}

report::Plot angles_plot(const std::string& data, int joints, const std::string& title) {
  const TrajectoryColumns col{joints};
  report::Plot p;
  p.title = title;
  for (int j = 0; j < joints; ++j)
    p.series.push_back(
        {data, "θ_" + std::to_string(j + 1), "2", std::to_string(col.angle(j)), "", "lines lw 2"});
  return p;
}

// A figure holding the trajectories of one condition, named by the methods' labels.
report::Figure figure_of(const SerialButterflyResults& r, int condition, const std::string& file,
                         const std::string& title, int columns, int width) {
  report::Figure f = report::make_figure(file, title, "", columns, width, 400);
  for (std::size_t m = 0; m < r.options.methods.size(); ++m)
    f.data[r.options.methods[m].label] = r.runs[condition][m].trajectory;
  return f;
}

report::Plot errors_plot(const std::vector<std::string>& labels, const std::string& title) {
  report::Plot p;
  p.title = title;
  p.log_y = true;
  for (const std::string& label : labels)
    p.series.push_back({label, label, "2", "3", "", "lines lw 2"});
  return p;
}

std::vector<report::Figure> figures(const SerialButterflyResults& r) {
  const int n = static_cast<int>(r.home.size());
  TextStream dt;
  dt << r.options.dt;
  const std::string bias = "Ξ = " + number_text(r.options.bias);
  report::Figure fig1 =
      figure_of(r, 1, "serial-butterfly-fig1.png",
                "Fig. 1: DTNSNS, " + bias + " injected as l·Ξ, l = " + dt.str(), 3, 420);
  fig1.caption = "Fig. 1";
  fig1.plots = {path_plot("DTNSNS", n, "end-effector path (m)"),
                angles_plot("DTNSNS", n, "joint angles (rad)"),
                errors_plot({"DTNSNS"}, "residual error ||ε(t_k)||_2 (m)")};
  report::Figure fig2 = figure_of(r, 1, "serial-butterfly-fig2.png",
                                  "Fig. 2: NRIS, ZDES, ZDTS, " + bias + " injected as l·Ξ", 3, 420);
  fig2.caption = "Fig. 2";
  fig2.plots = {path_plot("NRIS", n, "NRIS: end-effector path (m)"),
                angles_plot("NRIS", n, "NRIS: joint angles (rad)"),
                errors_plot({"NRIS", "ZDES", "ZDTS", "DTNSNS"}, "residual error (m)")};
  report::Figure raw = figure_of(r, 2, "serial-butterfly-raw.png",
                                 "diagnostic: " + bias + " injected raw, l = " + dt.str(), 2, 440);
  raw.caption = "raw injection";
  raw.plots = {path_plot("DTNSNS", n, "DTNSNS: end-effector path (m)"),
               errors_plot({"DTNSNS", "NRIS", "ZDES", "ZDTS"}, "residual error (m)")};
  return {fig1, fig2, raw};
}

}  // namespace

report::Report render_serial_butterfly(const SerialButterflyResults& r,
                                       const std::vector<Claim>& claims) {
  const SerialButterflyOptions& o = r.options;
  const double T = o.duration, root = std::sqrt(static_cast<double>(r.rows));
  auto settled = [&](const TrackingRun& run) { return max_error(run, o.settled, T); };
  auto settled_text = [&](int c, const char* m) { return error_text(r.run(c, m), o.settled, T); };
  const std::vector<report::Figure> figs = figures(r);
  std::string home;
  for (Eigen::Index j = 0; j < r.home.size(); ++j) home += (j ? ", " : "") + pi_text(r.home[j]);

  TextStream md;
  md << report_head("serial-butterfly",
                    "Seed 001 Figs. 1–2, reproduced: the redundant arm tracks the butterfly "
                    "under Ξ = " +
                        number_text(o.bias),
                    claims)
     << "Problem `serial-butterfly` (docs/robots.md): the " << r.home.size()
     << "-joint arm of our choice from θ0 = [" << home
     << "], the end effector tracks the whole "
        "butterfly (27), φ ∈ [0, "
     << pi_text(r.phi_max) << "], at scale " << r.path_scale << " ("
     << number_text(r.path.extent.x(), 2) << " × " << number_text(r.path.extent.y(), 2) << " m) in "
     << T << " s, starting and ending at rest; l = Δ = " << o.dt << " s, t ∈ [0, " << T << ") ("
     << r.run(1, "DTNSNS").summary.samples << " samples). Seed 001 gives no gains; we use DTNSN's "
     << "a1 = " << o.a1 << ", a2 = " << o.a2
     << " and, as its Table I writes ZDES and ZDTS with a2 for their gain, η = a2 = " << o.a2
     << ". Position level: seed 001 Table I is written that way (f(θ, t) = g(θ) − γ_d(t)), and "
        "every rule of it is the common form of docs/update-rules.md. The bias is injected as "
        "l·Ξ = "
     << o.dt * o.bias << " m per step and row (docs/noise.md); the raw injection (Ξ itself, "
     << o.bias
     << " m per step and row) runs as a diagnostic, because seed 001's magnitudes "
        "match it. Backend `"
     << o.backend
     << "`. Regenerate with `tvsolve reproduce serial-butterfly --out docs/results`.\n\n"
     << "## The paper's claims\n\n"
     << claims_table(claims) << "\n";
  std::vector<std::pair<std::string, const TrackingRun*>> labelled;
  for (std::size_t c = 0; c < r.runs.size(); ++c)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      labelled.emplace_back(o.methods[m].label + " " + kButterflyConditions[c].key, &r.runs[c][m]);
  md << limits_text(labelled) << "\n\n"
     << "## Position error (m): max over t ∈ [0, " << T << ") in bold / over the steady state t ∈ ["
     << o.settled << ", " << T << ")\n\n"
     << "| solution |";
  for (const ButterflyCondition& c : kButterflyConditions)
    md << ' ' << condition_label(o, c) << " |";
  md << "\n|---|---|---|---|\n";
  for (std::size_t m = 0; m < o.methods.size(); ++m) {
    md << "| " << o.methods[m].label << " |";
    for (std::size_t c = 0; c < r.runs.size(); ++c)
      md << " **" << error_text(r.runs[c][m], 0, T) << "** / "
         << error_text(r.runs[c][m], o.settled, T) << " |";
    md << "\n";
  }
  const double kick = o.dt * o.bias * root, raw_kick = o.bias * root;
  double largest_raw = 0.0;  // the largest steady-state error of NRIS, ZDES, ZDTS raw
  for (const char* m : {"NRIS", "ZDES", "ZDTS"})
    largest_raw = worst({largest_raw, settled(r.run(2, m))});
  md << std::setprecision(3) << "\n## Why\n\n"
     << "- **The injected bias** l·Ξ = " << o.dt * o.bias << " m per row is " << sci(kick)
     << " m in norm. NRIS passes it through (offset " << sci(kick) << " predicted, "
     << settled_text(1, "NRIS")
     << "easured, which adds NRIS's one-sample lag); ZDES and ZDTS keep l·Ξ·√" << r.rows
     << "/a2 = " << sci(kick / o.a2) << " (measured " << settled_text(1, "ZDES") << ", "
     << settled_text(1, "ZDTS")
     << "). DTNSNS's accumulator cancels a constant exactly after a transient that starts at the "
        "kick itself (max "
     << error_text(r.run(1, "DTNSNS"), 0, T) << "), leaving its noise-free error ("
     << settled_text(0, "DTNSNS") << " with no noise).\n"
     << "- **Raw injection** makes the kick Ξ·√" << r.rows << " = " << sci(raw_kick)
     << " m per step: NRIS's offset would be that, ZDES's and ZDTS's Ξ·√" << r.rows
     << "/a2 = " << sci(raw_kick / o.a2)
     << " m — the seed's \"almost 10 meters\". On an arm whose links add "
        "up to "
     << r.reach << " m the error "
     << (largest_raw < raw_kick / o.a2 ? "cannot grow so far" : "grows as far")
     << ": every step throws the arm by metres, out of the region where J(θ) predicts the step, "
        "and the errors we measure ("
     << settled_text(2, "NRIS") << ", " << settled_text(2, "ZDES") << ", "
     << settled_text(2, "ZDTS")
     << ") are the size of the arm. DTNSNS, raw: " << settled_text(2, "DTNSNS")
     << ": its first step alone is the " << number_text(raw_kick, 2)
     << " m kick, which throws the arm as far, and the accumulator's cancellation, exact for the "
        "linearized error, never gets the chance.\n"
     << "- **Zero noise**: the residual the seed calls \"as low as 10⁻⁶\" is, for the rules as "
        "we run them, NRIS "
     << settled_text(0, "NRIS") << " (the lag l·max|ṙ_d|), ZDES " << settled_text(0, "ZDES")
     << ", ZDTS " << settled_text(0, "ZDTS") << ", DTNSNS " << settled_text(0, "DTNSNS")
     << "; l·max|ṙ_d| = " << sci(o.dt * r.path.peak_speed)
     << " m, l²·max|r̈_d|/a2 = " << sci(o.dt * o.dt * r.path.peak_acceleration / o.a2) << " m.\n\n"
     << "## Figures\n\n"
     << figure_links(figs);

  TextStream csv, console;
  csv << "condition,solution,max_error,steady_state_error,limit_margin,status\n";
  csv.precision(10);
  for (std::size_t c = 0; c < r.runs.size(); ++c)
    for (std::size_t m = 0; m < o.methods.size(); ++m) {
      const TrackingRun& run = r.runs[c][m];
      csv << kButterflyConditions[c].key << ',' << o.methods[m].label << ',' << max_error(run, 0, T)
          << ',' << settled(run) << ',' << run.limit_margin << ',' << to_string(run.summary.status)
          << '\n';
      console << std::setw(8) << kButterflyConditions[c].key << ' ' << std::setw(6)
              << o.methods[m].label << "  max error " << error_text(run, 0, T) << "  steady state "
              << error_text(run, o.settled, T) << "\n";
    }
  return make_report("serial-butterfly", md.str(), csv.str(), console.str(), claims, figs);
}

}  // namespace tvsolve::experiments
