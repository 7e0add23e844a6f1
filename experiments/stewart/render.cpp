// The platform's report: the claims, the tables (l·Ξ and raw), the
// explanation (every number and verdict word computed), the figures.
#include "tvsolve/experiments/stewart.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/experiments/reporting.hpp"

#include "tvsolve/report/files.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

namespace tvsolve::experiments {
namespace {

using report::sci;

constexpr double kMatch = 2.0;  // the seed's values "match" an offset within a factor of two

std::string gap_text(double l) { return "l = " + number_text(l); }

// The injected term per row of experiment `e` at gap `l`.
double kick(const StewartExperiment& e, double l, int injection) {
  return (injection == 0 ? l : 1.0) * e.offset;
}

int raw_completed(const StewartResults& r) {
  int n = 0;
  for (const auto& by_gap : r.runs)
    for (const auto& by_injection : by_gap)
      for (const TrackingRun& run : by_injection[1])
        n += run.summary.status == RunStatus::Completed;
  return n;
}

// The largest first kick (injected term per row) after which DTNSNP completes,
// and the smallest after which it stops.
std::string survival_text(const StewartResults& r) {
  double survived = 0.0, stopped = 1e300;
  for (std::size_t e = 0; e < r.runs.size(); ++e)
    for (std::size_t g = 0; g < r.runs[e].size(); ++g)
      for (int i = 0; i < 2; ++i) {
        const StewartExperiment& ex = r.options.experiments[e];
        const double k = kick(ex, ex.gaps[g], i);
        if (r.run(ex.key, g, i, "DTNSNP").summary.status == RunStatus::Completed)
          survived = std::max(survived, k);
        else
          stopped = std::min(stopped, k);
      }
  TextStream text;
  if (stopped <= survived) {
    text << "The first kick alone does not decide which DTNSNP runs complete (tables).";
    return text.str();
  }
  text << std::setprecision(3) << "DTNSNP completes every run whose first kick is at most "
       << survived << " m per row (" << 100 * survived / r.leg << " % of a leg) and stops in every "
       << "run whose kick is " << stopped << " m or more (" << 100 * stopped / r.leg
       << " %): the first update asks for leg lengths no translation of the platform can take, "
          "and the held-orientation fit c(b) finds no pose.";
  return text.str();
}

std::string table(const StewartResults& r, int injection) {
  const StewartOptions& o = r.options;
  TextStream md;
  md << "| experiment | l (s) | injected per step and row |";
  for (const Method& m : o.methods) md << ' ' << m.label << " |";
  md << "\n|---|---|---|";
  for (std::size_t m = 0; m < o.methods.size(); ++m) md << "---|";
  md << "\n";
  for (std::size_t e = 0; e < o.experiments.size(); ++e)
    for (std::size_t g = 0; g < o.experiments[e].gaps.size(); ++g) {
      const StewartExperiment& ex = o.experiments[e];
      const double l = ex.gaps[g];
      md << "| " << ex.figure << ", " << ex.label << " | " << l << " | " << kick(ex, l, injection)
         << " m |";
      for (const TrackingRun& run : r.runs[e][g][injection]) {
        md << " **" << error_text(run, o.settled, o.duration) << "**";
        if (run.summary.status == RunStatus::Completed)
          md << " / " << error_text(run, 0, o.duration);
        md << " |";
      }
      md << "\n";
    }
  return md.str();
}

// The statuses the stopped runs ended with ("evaluation-failed").
std::string stop_statuses(const StewartResults& r) {
  std::set<std::string> words;
  for (const auto& by_gap : r.runs)
    for (const auto& by_injection : by_gap)
      for (const auto& by_method : by_injection)
        for (const TrackingRun& run : by_method)
          if (run.summary.status != RunStatus::Completed)
            words.insert(to_string(run.summary.status));
  return list_text(std::vector<std::string>(words.begin(), words.end()));
}

std::vector<report::Figure> figures(const StewartResults& r) {
  const StewartOptions& o = r.options;
  const TrajectoryColumns col{r.legs};
  auto s = [](int v) { return std::to_string(v); };
  const StewartExperiment& bias = r.experiment("bias");
  report::Figure fig3 = report::make_figure(
      "stewart-fig3.png",
      bias.figure + ": " + bias.label + " injected as l·Ξ, " + gap_text(bias.gaps[0]), bias.figure,
      2, 440, 400);
  for (const char* m : {"DTNSNP", "NRIP"}) {
    fig3.data[m] = r.run("bias", 0, 0, m).trajectory;
    report::Plot p;
    p.title = std::string(m) + " (m)";
    p.xlabel = "x";
    p.ylabel = "y";
    p.zlabel = "z";
    p.series = {{m, "desired", s(col.desired(0)), s(col.desired(1)), s(col.desired(2)),
                 "lines lw 2 lc rgb '#1f77b4'"},
                {m, "actual", s(col.actual(0)), s(col.actual(1)), s(col.actual(2)),
                 "lines lc rgb '#d62728'"}};
    fig3.plots.push_back(p);
  }
  std::vector<report::Figure> out{fig3};
  for (const char* key : {"linear", "random"}) {
    const StewartExperiment& ex = r.experiment(key);
    report::Figure f = report::make_figure(
        std::string("stewart-") + (std::string(key) == "linear" ? "fig4" : "fig5") + ".png",
        ex.figure + ": " + ex.label + ", injected l·Ξ", ex.figure, 3, 400, 360);
    for (std::size_t g = 0; g < ex.gaps.size(); ++g) {
      report::Plot p;
      std::string stopped;
      p.log_y = true;
      for (const Method& m : o.methods) {
        const TrackingRun& run = r.run(key, g, 0, m.label);
        if (run.summary.status == RunStatus::Completed) {
          const std::string name = gap_text(ex.gaps[g]) + " " + m.label;
          f.data[name] = run.trajectory;
          p.series.push_back({name, m.label, "2", "3", "", "lines lw 2"});
        } else {
          stopped += (stopped.empty() ? "" : ", ") + m.label;
        }
      }
      p.ylabel = "position error (m)";
      p.title = gap_text(ex.gaps[g]) + (p.series.empty()  ? ": all four stop at once"
                                        : stopped.empty() ? ""
                                                          : "; stopped: " + stopped);
      f.plots.push_back(p);
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace

report::Report render_stewart(const StewartResults& r, const std::vector<Claim>& claims) {
  const StewartOptions& o = r.options;
  const double root = std::sqrt(static_cast<double>(r.rows));
  const StewartExperiment& linear = r.experiment("linear");
  const std::vector<report::Figure> figs = figures(r);

  // The injected term per step and row of every experiment and gap, l·Ξ and raw.
  TextStream scaled_kicks;
  std::string noises;
  double raw_lo = 1e300, raw_hi = 0.0;
  for (std::size_t e = 0; e < o.experiments.size(); ++e) {
    const StewartExperiment& ex = o.experiments[e];
    noises += (e == 0                          ? ""
               : e + 1 == o.experiments.size() ? " and "
                                               : ", ") +
              (ex.slope != 0 ? (ex.slope == 1 ? "t + " : number_text(ex.slope) + "t + ") : "") +
              number_text(ex.offset);
    scaled_kicks << (e == 0 ? "" : e + 1 == o.experiments.size() ? " and " : ", ");
    for (std::size_t g = 0; g < ex.gaps.size(); ++g)
      scaled_kicks << (g ? ", " : "") << kick(ex, ex.gaps[g], 0);
    raw_lo = std::min(raw_lo, ex.offset);
    raw_hi = std::max(raw_hi, ex.offset);
  }
  std::string all_gaps;
  for (std::size_t g = 0; g < linear.gaps.size(); ++g)
    all_gaps += (g ? ", " : "") + number_text(linear.gaps[g]);

  TextStream md;
  md << report_head("stewart",
                    "Seed 001 Figs. 3–5, reproduced: the Gough–Stewart platform on the "
                    "cylindrical path",
                    claims)
     << "Problem `stewart-cylinder` with `timing=linear` (docs/robots.md): the symmetric platform "
        "(anchors on "
     << (r.base_radius == r.platform_radius
             ? number_text(r.base_radius) + " m circles"
             : number_text(r.base_radius) + " and " + number_text(r.platform_radius) + " m circles")
     << ", home height " << number_text(r.home_height) << " m, legs " << sci(r.leg, 3)
     << " m at home) tracks seed 001's path (28) with v = " << number_text(r.rate) << " t for "
     << o.duration << " s, drawn at scale " << r.path_scale << " of its printed size ("
     << sci(r.path_width, 2)
     << " m wide), orientation held at home so that J⁺ = L(b, E), "
        "seed 001's matrix. Unknown: the "
     << r.legs << " leg lengths b; position level, as seed 001 (10) and its Table I write it. "
     << "DTNSN's a1 = " << o.a1 << ", a2 = " << o.a2 << "; ZDEP's and ZDTP's gain a2 = " << o.a2
     << " (seed 001 gives no values). Backend `" << o.backend << "`, random-noise seed " << o.seed
     << ". Regenerate with `tvsolve reproduce stewart --out docs/results`.\n\n"
     << "**The platform is small, the noises are not.** The seed's noises are " << noises
     << " in each of the " << r.rows << " rows. Injected as l·Ξ (docs/noise.md) they are "
     << scaled_kicks.str() << " m per step and row at l = " << all_gaps << " — the large ones "
     << "many times the legs' " << sci(r.leg, 2) << " m and the path's " << sci(r.path_width, 2)
     << " m. Raw (Ξ itself) they are " << raw_lo << " to " << raw_hi << " m per step. A rule's "
     << "first update from rest is that kick; the accumulator of DTNSNP cancels a constant only "
        "within the region where the kinematics are close to linear, and the held-orientation fit "
        "c(b) stops (reported as "
     << stop_statuses(r) << ") when no translation fits the legs.\n\n"
     << "## The paper's claims\n\n"
     << claims_table(claims) << "\n"
     << "## Position error (m), injected l·Ξ: steady state t ∈ [" << o.settled << ", " << o.duration
     << ") in bold / whole run\n\n"
     << table(r, 0) << "\n"
     << "## Diagnostic: the noise injected raw (Ξ unscaled)\n\n"
     << table(r, 1) << "\n";

  // Linear noise: the offsets the two conventions leave, against the seed's values.
  TextStream scaled_offsets, raw_offsets, measured, paper;
  bool match = true;
  for (std::size_t g = 0; g < linear.gaps.size(); ++g) {
    const double l = linear.gaps[g];
    const double raw = linear.slope * l * root / o.a2;
    scaled_offsets << (g ? ", " : "") << sci(linear.slope * l * l * root / o.a2);
    raw_offsets << (g ? ", " : "") << sci(raw);
    measured << (g ? ", " : "")
             << error_text(r.run("linear", g, 0, "DTNSNP"), o.settled, o.duration);
    paper << (g ? ", " : "") << power_text(10.0 * l);
    const double ratio = raw / (10.0 * l);
    match = match && ratio < kMatch && ratio > 1 / kMatch;
  }
  const int completed = raw_completed(r);
  const double seed_width = r.path_width / r.path_scale;
  md << "## Why\n\n"
     << "- **Linear noise, l·Ξ.** The ramp's step-to-step difference is p·l² per row, which "
        "DTNSN leaves as p·l²·√"
     << r.rows << "/a2 = " << scaled_offsets.str() << " m at the three l, once the kick of the "
     << "constant " << number_text(linear.offset)
     << " has been survived (measured: " << measured.str()
     << "). Seed 001's Theorem 2 gives p·l/a2 — the raw injection's offset, " << raw_offsets.str()
     << " m in norm — and its " << paper.str() << " "
     << (match ? "match that: seed 001's numbers are consistent with Ξ added unscaled."
               : "do not match it either.")
     << "\n"
     << "- **What the platform survives.** " << survival_text(r) << "\n"
     << "- **Raw injection on this platform** puts " << raw_lo << " to " << raw_hi
     << " m per step into each row of the bracket, " << significant(raw_lo / r.leg) << " to "
     << significant(raw_hi / r.leg) << " times a leg: "
     << (completed == 0 ? "whatever the rule, the first step asks for legs no pose can take; " : "")
     << completed << " of the raw runs complete (diagnostic table).\n"
     << "- **The size.** Every offset above is in metres and does not shrink with the platform: "
        "an offset of the same size is a larger failure on our "
     << significant(r.path_width, 1) << " m path than on the seed's " << significant(seed_width, 1)
     << " m one. At the seed's full size (`scale=1`) the path is " << number_text(1 / r.path_scale)
     << " times wider; the noise is unchanged.\n\n"
     << "## Figures\n\n"
     << figure_links(figs);

  TextStream csv, console;
  csv << "experiment,l,injection,solution,steady_state_error,max_error,status\n";
  csv.precision(10);
  for (std::size_t e = 0; e < o.experiments.size(); ++e)
    for (std::size_t g = 0; g < o.experiments[e].gaps.size(); ++g)
      for (int i = 0; i < 2; ++i)
        for (std::size_t m = 0; m < o.methods.size(); ++m) {
          const StewartExperiment& ex = o.experiments[e];
          const TrackingRun& run = r.runs[e][g][i][m];
          csv << ex.key << ',' << ex.gaps[g] << ',' << kStewartInjectionKeys[i] << ','
              << o.methods[m].label << ',' << max_error(run, o.settled, o.duration) << ','
              << max_error(run, 0, o.duration) << ',' << to_string(run.summary.status) << '\n';
          console << std::setw(7) << ex.key << " l=" << std::setw(6) << ex.gaps[g] << ' '
                  << std::setw(6) << kStewartInjectionKeys[i] << ' ' << std::setw(6)
                  << o.methods[m].label << "  steady state "
                  << error_text(run, o.settled, o.duration) << "\n";
        }
  return make_report("stewart", md.str(), csv.str(), console.str(), claims, figs);
}

}  // namespace tvsolve::experiments
