// `tvsolve reproduce serial-butterfly`: seed 001 Figs. 1–2 — the 5-joint
// redundant arm tracks the butterfly (27) for 10 s at l = 0.001 under the
// constant bias Ξ = 2, with DTNSNS against NRIS, ZDES and ZDTS (its Table I),
// at position level; the raw injection of Ξ as a diagnostic.
#include "commands.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "reproduce_tracking.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/tracking.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace tvsolve::cli {
namespace {

constexpr double kDt = 0.001;  // l
constexpr double kT = 10.0;
constexpr double kBias = 2.0;            // Ξ
constexpr double kSettled = 1.0;         // s: the steady state starts here
constexpr double kA1 = 1.0, kA2 = 0.25;  // DTNSN's a1, a2; ZDE/ZDT's gain is a2 (seed 001 Table I)

const NamedStepper kMethods[] = {
    {"DTNSNS", "nsn"}, {"NRIS", "nri"}, {"ZDES", "znn"}, {"ZDTS", "zdt"}};
enum { DTNSN, NRI, ZDE, ZDT };
constexpr int kMethodCount = 4;

// The bias injected as Δ·Ξ (the project's convention) and raw, and no noise for reference.
struct Condition {
  const char* key;
  const char* label;
  const char* noise;
  NoiseInjection injection;
};
const Condition kConditions[] = {
    {"zero", "zero noise", "zero", NoiseInjection::ScaledBySamplingPeriod},
    {"bias", "Ξ = 2, injected l·Ξ", "constant:2", NoiseInjection::ScaledBySamplingPeriod},
    {"bias-raw", "Ξ = 2, injected raw", "constant:2", NoiseInjection::Raw},
};
enum { ZERO, BIAS, RAW };

struct Results {
  TrackingRun runs[3][kMethodCount];  // [condition][method]
  double peak_speed = 0.0;            // max |ṙ_d|, m/s
  double peak_acceleration = 0.0;     // max |r̈_d|, m/s², by central differences of ṙ_d
};

double settled(const TrackingRun& r) { return max_error(r, kSettled, kT); }
std::string settled_text(const TrackingRun& r) { return error_text(r, kSettled, kT); }

std::vector<Claim> claims(const Results& results) {
  const auto& r = results.runs;
  std::vector<Claim> out;
  const TrackingRun& dtnsn = r[BIAS][DTNSN];
  out.push_back({"Under Ξ = 2, DTNSNS's steady-state residual error is as low as 10⁻⁶ (Fig. 1d)",
                 "max over t ∈ [1, 10): " + settled_text(dtnsn) + " (raw injection " +
                     settled_text(r[RAW][DTNSN]) + "; zero noise " + settled_text(r[ZERO][DTNSN]) +
                     ")",
                 settled(dtnsn) <= 1e-5                            ? Verdict::Confirmed
                 : settled(dtnsn) <= 1.1 * settled(r[ZERO][DTNSN]) ? Verdict::Partly
                                                                   : Verdict::NotConfirmed,
                 "the bias is rejected (the steady state is the noise-free error), but that "
                 "error is l²·|r̈_d|/a2 — " +
                     sci(kDt * kDt * results.peak_acceleration / kA2) +
                     " m at this path's peak acceleration of " + sci(results.peak_acceleration, 2) +
                     " m/s²; seed 001 gives neither its path's size nor its gains"});
  out.push_back({"…so the end effector's path coincides with the butterfly (Fig. 1b)",
                 "max error over t ∈ [1, 10): " + settled_text(dtnsn) +
                     " on a 0.22 m figure, after a start-up transient of " +
                     error_text(dtnsn, 0, kSettled) + "",
                 settled(dtnsn) < 1e-3 ? Verdict::Confirmed : Verdict::NotConfirmed, ""});
  out.push_back(
      {"The joints rotate within the normal working range (Fig. 1c)",
       dtnsn.limit_margin >= 0
           ? "inside ±170° all along, at least " + sci(dtnsn.limit_margin, 2) + " rad away"
           : "leaves a limit by " + sci(-dtnsn.limit_margin, 2) + " rad",
       dtnsn.limit_margin >= 0 ? Verdict::Confirmed : Verdict::NotConfirmed, ""});
  std::ostringstream ours;
  ours << "steady state, injected l·Ξ: NRIS " << settled_text(r[BIAS][NRI]) << ", ZDES "
       << settled_text(r[BIAS][ZDE]) << ", ZDTS " << settled_text(r[BIAS][ZDT])
       << "; injected raw: " << settled_text(r[RAW][NRI]) << ", " << settled_text(r[RAW][ZDE])
       << ", " << settled_text(r[RAW][ZDT]);
  double smallest = 1e300;
  for (int m = NRI; m <= ZDT; ++m)
    smallest = std::min(smallest, std::isnan(settled(r[BIAS][m])) ? 1e300 : settled(r[BIAS][m]));
  out.push_back(
      {"NRIS's path completely diverges from the butterfly, its steady-state error "
       "almost 10 m, and so do ZDES's and ZDTS's (Fig. 2)",
       ours.str(), smallest > 1.0 ? Verdict::Confirmed : Verdict::NotConfirmed,
       "with l·Ξ injected the bias is 2 mm per step, and their offsets are l·Ξ·√3 "
       "(NRIS) and l·Ξ·√3/a2 (ZDES, ZDTS): millimetres. Raw, they are metres, the "
       "seed's size, but an arm of 0.85 m reach cannot be 10 m off a path inside its "
       "workspace"});
  return out;
}

std::string report(const Results& results, const ReproduceArgs& a) {
  const auto& r = results.runs;
  const double root3 = std::sqrt(3.0);
  std::ostringstream md;
  md << generated_banner("serial-butterfly")
     << "# Seed 001 Figs. 1–2, reproduced: the redundant arm tracks the butterfly under Ξ = 2\n\n";
  const std::vector<Claim> c = claims(results);
  md << status_line(c) << "\n\n"
     << "Problem `serial-butterfly` (docs/robots.md): the 5-joint arm of our choice from "
        "θ0 = [0, −π/6, π/2, −π/4, 0], the end effector tracks the whole butterfly (27), "
        "φ ∈ [0, 12π], at scale 0.03 (0.22 × 0.19 m) in 10 s, starting and ending at rest; "
        "l = Δ = "
     << kDt << " s, t ∈ [0, 10) (" << r[BIAS][DTNSN].summary.samples
     << " samples). Seed 001 gives no gains; we use DTNSN's a1 = " << kA1 << ", a2 = " << kA2
     << " and, as its Table I writes ZDES and ZDTS with a2 for their gain, η = a2 = " << kA2
     << ". Position level: seed 001 Table I is written that way (f(θ, t) = g(θ) − γ_d(t)), and "
        "every rule of it is the common form of docs/update-rules.md. The bias is injected as "
        "l·Ξ = "
     << kDt * kBias << " m per step and row (docs/noise.md); the raw injection (Ξ itself, " << kBias
     << " m per step and row) runs as a diagnostic, because seed 001's magnitudes "
        "match it. Backend `"
     << a.backend
     << "`. Regenerate with `tvsolve reproduce serial-butterfly --out docs/results`.\n\n"
     << "## The paper's claims\n\n"
     << claims_table(c) << "\n";
  std::vector<std::pair<std::string, const TrackingRun*>> labelled;
  for (int n = 0; n < 3; ++n)
    for (int m = 0; m < kMethodCount; ++m)
      labelled.emplace_back(std::string(kMethods[m].label) + " " + kConditions[n].key, &r[n][m]);
  md << limits_text(labelled) << "\n\n"
     << "## Position error (m): max over t ∈ [0, 10) in bold / over the steady state t ∈ [1, "
        "10)\n\n"
     << "| solution |";
  for (const Condition& cond : kConditions) md << ' ' << cond.label << " |";
  md << "\n|---|---|---|---|\n";
  for (int m = 0; m < kMethodCount; ++m) {
    md << "| " << kMethods[m].label << " |";
    for (int n = 0; n < 3; ++n)
      md << " **" << error_text(r[n][m], 0, kT) << "** / " << settled_text(r[n][m]) << " |";
    md << "\n";
  }
  md << std::setprecision(3) << "\n## Why\n\n"
     << "- **The injected bias** l·Ξ = " << kDt * kBias << " m per row is "
     << sci(kDt * kBias * root3) << " m in norm. NRIS passes it through (offset "
     << sci(kDt * kBias * root3) << " predicted, " << settled_text(r[BIAS][NRI])
     << "easured, which adds NRIS's one-sample lag); ZDES and ZDTS keep l·Ξ·√3/a2 = "
     << sci(kDt * kBias * root3 / kA2) << " (measured " << settled_text(r[BIAS][ZDE]) << ", "
     << settled_text(r[BIAS][ZDT])
     << "). DTNSNS's accumulator cancels a constant exactly after "
        "a transient that starts at the kick itself (max "
     << error_text(r[BIAS][DTNSN], 0, kT) << "), leaving its noise-free error ("
     << settled_text(r[ZERO][DTNSN]) << " with no noise).\n"
     << "- **Raw injection** makes the kick Ξ·√3 = " << sci(kBias * root3)
     << " m per step: NRIS's offset would be that, ZDES's and ZDTS's Ξ·√3/a2 = "
     << sci(kBias * root3 / kA2)
     << " m — the seed's \"almost 10 meters\". On an arm of 0.85 m "
        "reach the error cannot grow so far: every step throws the arm by metres, out of the "
        "region where J(θ) predicts the step, and the errors we measure ("
     << settled_text(r[RAW][NRI]) << ", " << settled_text(r[RAW][ZDE]) << ", "
     << settled_text(r[RAW][ZDT])
     << ") are the size of the arm. DTNSNS, raw: " << settled_text(r[RAW][DTNSN])
     << ": its first step alone is the 3.5 m kick, which throws the arm as far, and the "
        "accumulator's cancellation, exact for the linearized error, never gets the chance.\n"
     << "- **Zero noise**: the residual the seed calls \"as low as 10⁻⁶\" is, for the rules as "
        "we run them, NRIS "
     << settled_text(r[ZERO][NRI]) << " (the lag l·max|ṙ_d|), ZDES " << settled_text(r[ZERO][ZDE])
     << ", ZDTS " << settled_text(r[ZERO][ZDT]) << ", DTNSNS " << settled_text(r[ZERO][DTNSN])
     << "; l·max|ṙ_d| = " << sci(kDt * results.peak_speed)
     << " m, l²·max|r̈_d|/a2 = " << sci(kDt * kDt * results.peak_acceleration / kA2) << " m.\n\n"
     << "## Figures\n\n"
     << "![Fig. 1](serial-butterfly-fig1.png)\n\n![Fig. 2](serial-butterfly-fig2.png)\n\n"
     << "![raw injection](serial-butterfly-raw.png)\n";
  return md.str();
}

Plot path_plot(const TrackingRun& run, const std::string& title) {
  const TrajectoryColumns col{5};
  Plot p;
  p.title = title;
  p.xlabel = "x (m)";
  p.ylabel = "y (m)";
  p.equal_axes = true;
  p.series = {{run.csv, "actual", std::to_string(col.actual(0)), std::to_string(col.actual(1)), "",
               "lines lw 2 lc rgb '#d62728'"},
              {run.csv, "desired", std::to_string(col.desired(0)), std::to_string(col.desired(1)),
               "", "lines lc rgb '#1f77b4'"}};
  return p;
}

Plot angles_plot(const TrackingRun& run, const std::string& title) {
  const TrajectoryColumns col{5};
  Plot p;
  p.title = title;
  for (int j = 0; j < 5; ++j)
    p.series.push_back({run.csv, "θ_" + std::to_string(j + 1), "2", std::to_string(col.angle(j)),
                        "", "lines lw 2"});
  return p;
}

Plot errors_plot(const TrackingRun (&runs)[kMethodCount], const std::string& title,
                 std::initializer_list<int> methods) {
  Plot p;
  p.title = title;
  p.log_y = true;
  for (int m : methods)
    p.series.push_back({runs[m].csv, kMethods[m].label, "2", "3", "", "lines lw 2"});
  return p;
}

void plot(const Results& results, const ReproduceArgs& a) {
  const auto& r = results.runs;
  plot_grid(a.out + "/serial-butterfly-fig1.png",
            "Fig. 1: DTNSNS, Ξ = 2 injected as l·Ξ, l = 0.001",
            {path_plot(r[BIAS][DTNSN], "end-effector path (m)"),
             angles_plot(r[BIAS][DTNSN], "joint angles (rad)"),
             errors_plot(r[BIAS], "residual error ||ε(t_k)||_2 (m)", {DTNSN})},
            3, 420, 400);
  plot_grid(a.out + "/serial-butterfly-fig2.png", "Fig. 2: NRIS, ZDES, ZDTS, Ξ = 2 injected as l·Ξ",
            {path_plot(r[BIAS][NRI], "NRIS: end-effector path (m)"),
             angles_plot(r[BIAS][NRI], "NRIS: joint angles (rad)"),
             errors_plot(r[BIAS], "residual error (m)", {NRI, ZDE, ZDT, DTNSN})},
            3, 420, 400);
  plot_grid(a.out + "/serial-butterfly-raw.png", "diagnostic: Ξ = 2 injected raw, l = 0.001",
            {path_plot(r[RAW][DTNSN], "DTNSNS: end-effector path (m)"),
             errors_plot(r[RAW], "residual error (m)", {DTNSN, NRI, ZDE, ZDT})},
            2, 440, 400);
}

void run_serial_butterfly(const ReproduceArgs& a) {
  prepare_output(a, "serial-butterfly-data");
  const auto problem = builtin_plugins().problem("serial-butterfly");
  const Path& path = dynamic_cast<const PositionTrackingProblem&>(*problem).path();
  Results results;
  auto& r = results.runs;
  for (long k = 0; k < static_cast<long>(kT / kDt); ++k) {
    const double t = k * kDt, h = 1e-5;
    results.peak_speed = std::max(results.peak_speed, path.velocity(t).norm());
    results.peak_acceleration =
        std::max(results.peak_acceleration,
                 ((path.velocity(t + h) - path.velocity(t - h)) / (2 * h)).norm());
  }
  std::ostringstream csv;
  csv << "condition,solution,max_error,steady_state_error,limit_margin,status\n";
  csv.precision(10);
  for (int n = 0; n < 3; ++n)
    for (int m = 0; m < kMethodCount; ++m) {
      TrackingCase c;
      c.stepper = kMethods[m].stepper;
      c.gains.set("a1", kA1).set("a2", kA2).set("eta", kA2);
      c.noise = kConditions[n].noise;
      c.injection = kConditions[n].injection;
      c.dt = kDt;
      c.tf = kT;
      r[n][m] = run_tracking_case(*problem, path, c, a.backend, a.seed,
                                  a.out + "/serial-butterfly-data/" + kConditions[n].key + "_" +
                                      kMethods[m].stepper + ".csv");
      const TrackingRun& run = r[n][m];
      csv << kConditions[n].key << ',' << kMethods[m].label << ',' << max_error(run, 0, kT) << ','
          << settled(run) << ',' << run.limit_margin << ',' << to_string(run.summary.status)
          << '\n';
      std::cout << std::setw(8) << kConditions[n].key << ' ' << std::setw(6) << kMethods[m].label
                << "  max error " << error_text(run, 0, kT) << "  steady state "
                << settled_text(run) << "\n";
    }
  std::function<void()> figures;
  if (a.plots) figures = [&] { plot(results, a); };
  write_report(a.out, "serial-butterfly", csv.str(), report(results, a), figures);
}

}  // namespace

void add_serial_butterfly_command(CLI::App& reproduce) {
  add_reproduction(reproduce, "serial-butterfly",
                   "seed 001 Figs. 1-2: redundant arm, butterfly path, constant bias 2",
                   run_serial_butterfly);
}

}  // namespace tvsolve::cli
