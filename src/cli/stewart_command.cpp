// `tvsolve reproduce stewart`: seed 001 Figs. 3–5 — the Gough–Stewart platform
// tracks the cylindrical path (28), v = 0.6 t, for 10 s with DTNSNP, NRIP, ZDEP
// and ZDTP under the constant bias 1 (l = 0.001), the linear noise t + 200 and
// the bounded random noise in [499.7, 500.3] (l = 0.01, 0.001, 0.0001); the raw
// injection of the noise as a diagnostic.
#include "commands.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "reproduce_tracking.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/stewart.hpp"

#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace tvsolve::cli {
namespace {

constexpr double kT = 10.0;
constexpr double kSettled = 1.0;         // s: the steady state starts here
constexpr double kA1 = 1.0, kA2 = 0.25;  // DTNSN's a1, a2; ZDE/ZDT's gain is a2 (seed 001 Table I)

const NamedStepper kMethods[] = {
    {"DTNSNP", "nsn"}, {"NRIP", "nri"}, {"ZDEP", "znn"}, {"ZDTP", "zdt"}};
enum { DTNSN, NRI, ZDE, ZDT };
constexpr int kMethodCount = 4;

// The seed's three figures: a noise and its sampling gaps.
struct Experiment {
  const char* key;
  const char* figure;
  const char* label;  // as the seed writes it
  const char* noise;
  double offset;  // the noise's constant part, for the magnitudes in the text
  std::vector<double> gaps;
};
const Experiment kExperiments[] = {
    {"bias", "Fig. 3", "constant bias Ξ = 1", "constant:1", 1.0, {0.001}},
    {"linear", "Fig. 4", "linear noise Ξ = t + 200", "linear:1,200", 200.0, {0.01, 0.001, 0.0001}},
    {"random",
     "Fig. 5",
     "bounded random noise Ξ ∈ [499.7, 500.3]",
     "uniform:500,0.3",
     500.0,
     {0.01, 0.001, 0.0001}},
};
enum { BIAS, LINEAR, RANDOM };
const NoiseInjection kInjections[] = {NoiseInjection::ScaledBySamplingPeriod, NoiseInjection::Raw};
const char* const kInjectionKeys[] = {"scaled", "raw"};
enum { SCALED, RAW };

struct Results {
  // [experiment][gap][injection][method]
  std::vector<std::vector<std::array<std::array<TrackingRun, kMethodCount>, 2>>> runs;
  double path_width = 0.0;  // m, the path's extent in x
  double leg = 0.0;         // m, the legs' length at home
};

double settled(const TrackingRun& r) { return max_error(r, kSettled, kT); }
std::string settled_text(const TrackingRun& r) { return error_text(r, kSettled, kT); }
const TrackingRun& run_of(const Results& r, int e, int g, int i, int m) {
  return r.runs[e][g][i][m];
}

std::string gap_text(double l) {
  std::ostringstream s;
  s << "l = " << l;
  return s.str();
}

std::vector<Claim> claims(const Results& r) {
  std::vector<Claim> out;
  const TrackingRun& dtnsn = run_of(r, BIAS, 0, SCALED, DTNSN);
  const TrackingRun& nri = run_of(r, BIAS, 0, SCALED, NRI);
  const double fail = 0.1 * r.path_width;  // an offset of a tenth of the path is a failed task
  out.push_back({"Fig. 3: under Ξ = 1 (l = 0.001) DTNSNP's trajectory is the desired path",
                 "steady state " + settled_text(dtnsn) + " (raw injection " +
                     settled_text(run_of(r, BIAS, 0, RAW, DTNSN)) + ") on a path " +
                     sci(r.path_width, 2) + " m wide",
                 settled(dtnsn) < 0.01 * r.path_width ? Verdict::Confirmed : Verdict::NotConfirmed,
                 ""});
  out.push_back({"Fig. 3: NRIP fails to complete the task under Ξ = 1",
                 "steady state " + settled_text(nri) + " (raw injection " +
                     settled_text(run_of(r, BIAS, 0, RAW, NRI)) + ")",
                 !(settled(nri) < fail) ? Verdict::Confirmed : Verdict::NotConfirmed,
                 "injected as l·Ξ the bias is 1 mm per step and NRIP's offset l·Ξ·√3 = " +
                     sci(0.001 * std::sqrt(3.0), 2) +
                     " m: it tracks, a little off. Raw, its offset is Ξ·√3 and it fails, as the "
                     "seed shows"});

  std::ostringstream ours, ratios;
  bool order_l = true, hundredfold = true;
  int survived = 0;  // the gaps at which DTNSNP completes
  for (std::size_t g = 0; g < kExperiments[LINEAR].gaps.size(); ++g) {
    const TrackingRun& mine = run_of(r, LINEAR, g, SCALED, DTNSN);
    ours << (g ? "; " : "") << gap_text(kExperiments[LINEAR].gaps[g]) << ": " << settled_text(mine);
    const double expected = 10.0 * kExperiments[LINEAR].gaps[g];  // 1e-1, 1e-2, 1e-3
    order_l = order_l && settled(mine) > 0.1 * expected && settled(mine) < 10 * expected;
    if (mine.summary.status != RunStatus::Completed) continue;
    ++survived;
    ratios << (survived > 1 ? "; " : "") << gap_text(kExperiments[LINEAR].gaps[g]) << ":";
    for (int m = NRI; m <= ZDT; ++m) {
      const double other = settled(run_of(r, LINEAR, g, SCALED, m));  // NaN: stopped, a failure
      hundredfold = hundredfold && !(other < 100 * settled(mine));
      ratios << ' ' << kMethods[m].label << ' '
             << (std::isnan(other) ? std::string("stopped") : sci(other / settled(mine), 2) + "×");
    }
  }
  ours << " (injected l·Ξ)";
  out.push_back(
      {"Fig. 4: under Ξ = t + 200, DTNSNP's steady-state errors are 10⁻¹, 10⁻², 10⁻³ "
       "at l = 0.01, 0.001, 0.0001",
       ours.str(), order_l ? Verdict::Confirmed : Verdict::NotConfirmed,
       "the seed's values are its Theorem 2 offset p·l/a2, which is the raw injection's "
       "(Ξ unscaled, see the diagnostic table); injected as l·Ξ the ramp leaves "
       "p·l²·√3/a2 and the constant 200 a start-up kick of l·200·√3"});
  const bool everywhere = survived == static_cast<int>(kExperiments[LINEAR].gaps.size());
  out.push_back({"Fig. 4: …at least 10² times less than NRIP's, ZDEP's and ZDTP's",
                 survived ? "their errors over DTNSNP's where it completes: " + ratios.str()
                          : "DTNSNP stops at every l",
                 !hundredfold || !survived ? Verdict::NotConfirmed
                 : everywhere              ? Verdict::Confirmed
                                           : Verdict::Partly,
                 everywhere ? "" : "DTNSNP itself stops where the first kick is too large"});

  ours.str("");
  bool below = true;
  survived = 0;
  for (std::size_t g = 0; g < kExperiments[RANDOM].gaps.size(); ++g) {
    const TrackingRun& mine = run_of(r, RANDOM, g, SCALED, DTNSN);
    if (mine.summary.status == RunStatus::Completed) {
      ++survived;
      below = below && settled(mine) < 0.1;
    }
    ours << (g ? "; " : "") << gap_text(kExperiments[RANDOM].gaps[g]) << ": DTNSNP "
         << settled_text(run_of(r, RANDOM, g, SCALED, DTNSN)) << ", NRIP "
         << settled_text(run_of(r, RANDOM, g, SCALED, NRI));
  }
  out.push_back(
      {"Fig. 5: under Ξ ∈ [499.7, 500.3] DTNSNP keeps the steady-state error below "
       "0.1 while NRIP collapses to 10³",
       ours.str() + " (injected l·Ξ)", below && survived ? Verdict::Partly : Verdict::NotConfirmed,
       "NRIP's 10³ is Ξ·√3 = 866, the raw injection; under l·Ξ a bias of 500 is 5, 0.5 "
       "and 0.05 m per step and row on legs of " +
           sci(r.leg, 2) +
           " m, which decides whether the iteration survives its "
           "first steps; where DTNSNP survives it stays below 0.1"});
  return out;
}

int raw_completed(const Results& r) {
  int n = 0;
  for (int e = 0; e < 3; ++e)
    for (std::size_t g = 0; g < kExperiments[e].gaps.size(); ++g)
      for (int m = 0; m < kMethodCount; ++m)
        n += run_of(r, e, g, RAW, m).summary.status == RunStatus::Completed;
  return n;
}

// The largest first kick (injected term per row) after which DTNSNP completes,
// and the smallest after which it stops.
std::string survival_text(const Results& r) {
  double survived = 0.0, stopped = 1e300;
  for (int e = 0; e < 3; ++e)
    for (std::size_t g = 0; g < kExperiments[e].gaps.size(); ++g)
      for (int i = 0; i < 2; ++i) {
        const double kick = (i == SCALED ? kExperiments[e].gaps[g] : 1.0) * kExperiments[e].offset;
        if (run_of(r, e, g, i, DTNSN).summary.status == RunStatus::Completed)
          survived = std::max(survived, kick);
        else
          stopped = std::min(stopped, kick);
      }
  std::ostringstream text;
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

std::string table(const Results& r, int injection) {
  std::ostringstream md;
  md << "| experiment | l (s) | injected per step and row |";
  for (const NamedStepper& m : kMethods) md << ' ' << m.label << " |";
  md << "\n|---|---|---|---|---|---|---|\n";
  for (int e = 0; e < 3; ++e)
    for (std::size_t g = 0; g < kExperiments[e].gaps.size(); ++g) {
      const double l = kExperiments[e].gaps[g];
      md << "| " << kExperiments[e].figure << ", " << kExperiments[e].label << " | " << l << " | "
         << (injection == SCALED ? l : 1.0) * kExperiments[e].offset << " m |";
      for (int m = 0; m < kMethodCount; ++m) {
        const TrackingRun& run = run_of(r, e, g, injection, m);
        md << " **" << settled_text(run) << "**";
        if (run.summary.status == RunStatus::Completed) md << " / " << error_text(run, 0, kT);
        md << " |";
      }
      md << "\n";
    }
  return md.str();
}

std::string report(const Results& r, const ReproduceArgs& a) {
  std::ostringstream md;
  md << generated_banner("stewart") << "# Seed 001 Figs. 3–5, reproduced: the Gough–Stewart platform on the cylindrical path\n\n";
  const std::vector<Claim> c = claims(r);
  md << status_line(c) << "\n\n"
     << "Problem `stewart-cylinder` with `timing=linear` (docs/robots.md): the symmetric platform "
        "(anchors on 0.2 m circles, home height 0.26 m, legs "
     << sci(r.leg, 3)
     << " m at home) tracks seed 001's path (28) with v = 0.6 t for 10 s, "
        "drawn at a quarter of its printed size (scale 0.25: "
     << sci(r.path_width, 2)
     << " m wide), orientation held at home so that J⁺ = L(b, E), "
        "seed 001's matrix. Unknown: the six leg lengths b; position level, as seed 001 (10) "
        "and its Table I write it. DTNSN's a1 = "
     << kA1 << ", a2 = " << kA2 << "; ZDEP's and ZDTP's gain a2 = " << kA2
     << " (seed 001 gives no values). Backend `" << a.backend << "`, random-noise seed " << a.seed
     << ". Regenerate with `tvsolve reproduce stewart --out docs/results`.\n\n"
     << "**The platform is small, the noises are not.** The seed's noises are 1, t + 200 and "
        "500 in each of the 3 rows. Injected as l·Ξ (docs/noise.md) they are 0.001, 2, 0.2, "
        "0.02 and 5, 0.5, 0.05 m per step and row at l = 0.01, 0.001, 0.0001 — the large ones "
        "many times the legs' "
     << sci(r.leg, 2) << " m and the path's " << sci(r.path_width, 2)
     << " m. Raw (Ξ itself) they are hundreds of metres per step. A rule's first update from "
        "rest is that kick; the accumulator of DTNSNP cancels a constant only within the region "
        "where the kinematics are close to linear, and the held-orientation fit c(b) stops "
        "(non-finite, reported as such) when no translation fits the legs.\n\n"
     << "## The paper's claims\n\n"
     << claims_table(c) << "\n"
     << "## Position error (m), injected l·Ξ: steady state t ∈ [1, 10) in bold / whole run\n\n"
     << table(r, SCALED) << "\n"
     << "## Diagnostic: the noise injected raw (Ξ unscaled)\n\n"
     << table(r, RAW) << "\n"
     << "## Why\n\n"
     << "- **Linear noise, l·Ξ.** The ramp's step-to-step difference is p·l² per row, which "
        "DTNSN leaves as p·l²·√3/a2 = "
     << sci(0.01 * 0.01 * std::sqrt(3.0) / kA2) << ", " << sci(1e-6 * std::sqrt(3.0) / kA2) << ", "
     << sci(1e-8 * std::sqrt(3.0) / kA2)
     << " m at the three l, once the kick of the constant 200 has been survived (measured: "
     << settled_text(run_of(r, LINEAR, 0, SCALED, DTNSN)) << ", "
     << settled_text(run_of(r, LINEAR, 1, SCALED, DTNSN)) << ", "
     << settled_text(run_of(r, LINEAR, 2, SCALED, DTNSN)) << "). Seed 001's "
        "Theorem 2 gives p·l/a2 — the raw injection's offset, "
     << sci(0.01 * std::sqrt(3.0) / kA2) << ", " << sci(0.001 * std::sqrt(3.0) / kA2) << ", "
     << sci(0.0001 * std::sqrt(3.0) / kA2)
     << " m in norm — and its 10⁻¹, 10⁻², 10⁻³ match that: seed 001's numbers are consistent with Ξ added unscaled.\n"
     << "- **What the platform survives.** " << survival_text(r) << "\n"
     << "- **Raw injection on this platform** puts 1 to 500 m per step into each row of the "
        "bracket, 3.5 to 1700 times a leg: whatever the rule, the first step asks for legs no "
        "pose can take; "
     << raw_completed(r) << " of the raw runs complete (diagnostic table).\n"
     << "- **The size.** Every offset above is in metres and does not shrink with the platform: "
        "an offset of the same size is a larger failure on our 0.1 m path than on the seed's "
        "0.4 m one. At the seed's full size (`scale=1`) the path is four times wider; the noise "
        "is unchanged.\n\n"
     << "## Figures\n\n![Fig. 3](stewart-fig3.png)\n\n![Fig. 4](stewart-fig4.png)\n\n"
     << "![Fig. 5](stewart-fig5.png)\n";
  return md.str();
}

void plot(const Results& r, const ReproduceArgs& a) {
  const TrajectoryColumns col{6};
  auto s = [](int v) { return std::to_string(v); };
  std::vector<Plot> paths;
  for (int m : {DTNSN, NRI}) {
    const TrackingRun& run = run_of(r, BIAS, 0, SCALED, m);
    Plot p;
    p.title = std::string(kMethods[m].label) + " (m)";
    p.xlabel = "x";
    p.ylabel = "y";
    p.zlabel = "z";
    p.series = {{run.csv, "desired", s(col.desired(0)), s(col.desired(1)), s(col.desired(2)),
                 "lines lw 2 lc rgb '#1f77b4'"},
                {run.csv, "actual", s(col.actual(0)), s(col.actual(1)), s(col.actual(2)),
                 "lines lc rgb '#d62728'"}};
    paths.push_back(p);
  }
  plot_grid(a.out + "/stewart-fig3.png", "Fig. 3: constant bias Ξ = 1 injected as l·Ξ, l = 0.001",
            paths, 2, 440, 400);
  for (int e : {LINEAR, RANDOM}) {
    std::vector<Plot> panels;
    for (std::size_t g = 0; g < kExperiments[e].gaps.size(); ++g) {
      Plot p;
      std::string stopped;
      p.log_y = true;
      for (int m = 0; m < kMethodCount; ++m) {
        const TrackingRun& run = run_of(r, e, g, SCALED, m);
        if (run.summary.status == RunStatus::Completed)
          p.series.push_back({run.csv, kMethods[m].label, "2", "3", "", "lines lw 2"});
        else
          stopped += std::string(stopped.empty() ? "" : ", ") + kMethods[m].label;
      }
      p.ylabel = "position error (m)";
      p.title = gap_text(kExperiments[e].gaps[g]) +
                (p.series.empty()   ? ": all four stop at once"
                 : stopped.empty() ? ""
                                   : "; stopped: " + stopped);
      panels.push_back(p);
    }
    plot_grid(a.out + "/stewart-" + (e == LINEAR ? "fig4" : "fig5") + ".png",
              std::string(kExperiments[e].figure) + ": " + kExperiments[e].label + ", injected l·Ξ",
              panels, 3, 400, 360);
  }
}

void run_stewart(const ReproduceArgs& a) {
  prepare_output(a, "stewart-data");
  Config settings;
  settings.set("timing", "linear");  // seed 001's v = 0.6 t
  const auto problem = builtin_plugins().problem("stewart-cylinder", settings);
  const auto& platform = dynamic_cast<const StewartTrackingProblem&>(*problem);
  Results r;
  r.leg = problem->default_initial_state()[0];
  double x_min = 1e300, x_max = -1e300;
  for (int k = 0; k <= 1000; ++k) {
    const double x = platform.path().position(kT * k / 1000).x();
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
  }
  r.path_width = x_max - x_min;

  std::ostringstream csv;
  csv << "experiment,l,injection,solution,steady_state_error,max_error,status\n";
  csv.precision(10);
  r.runs.resize(3);
  for (int e = 0; e < 3; ++e) {
    r.runs[e].resize(kExperiments[e].gaps.size());
    for (std::size_t g = 0; g < kExperiments[e].gaps.size(); ++g)
      for (int i = 0; i < 2; ++i)
        for (int m = 0; m < kMethodCount; ++m) {
          TrackingCase c;
          c.stepper = kMethods[m].stepper;
          c.gains.set("a1", kA1).set("a2", kA2).set("eta", kA2);
          c.noise = kExperiments[e].noise;
          c.injection = kInjections[i];
          c.dt = kExperiments[e].gaps[g];
          c.tf = kT;
          std::ostringstream file;
          file << a.out << "/stewart-data/" << kExperiments[e].key << '_' << c.dt << '_'
               << kInjectionKeys[i] << '_' << c.stepper << ".csv";
          TrackingRun& run = r.runs[e][g][i][m];
          run = run_tracking_case(*problem, platform.path(), c, a.backend, a.seed, file.str());
          csv << kExperiments[e].key << ',' << c.dt << ',' << kInjectionKeys[i] << ','
              << kMethods[m].label << ',' << settled(run) << ',' << max_error(run, 0, kT) << ','
              << to_string(run.summary.status) << '\n';
          std::cout << std::setw(7) << kExperiments[e].key << " l=" << std::setw(6) << c.dt << ' '
                    << std::setw(6) << kInjectionKeys[i] << ' ' << std::setw(6) << kMethods[m].label
                    << "  steady state " << settled_text(run) << "\n";
        }
  }
  std::function<void()> figures;
  if (a.plots) figures = [&] { plot(r, a); };
  write_report(a.out, "stewart", csv.str(), report(r, a), figures);
}

}  // namespace

void add_stewart_command(CLI::App& reproduce) {
  add_reproduction(reproduce, "stewart",
                   "seed 001 Figs. 3-5: Gough-Stewart platform, cylindrical path, three noises",
                   run_stewart);
}

}  // namespace tvsolve::cli
