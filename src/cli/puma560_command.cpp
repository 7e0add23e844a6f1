// `tvsolve reproduce puma560`: seed 000 Section V-A, Figs. 7–10 and Table II —
// PUMA 560 tracks the tricuspid path (T = 5 s, Δ = 0.01, ϑ = η = 0.25) with MNI,
// ZNN and NRI under four noises, at position level and at the seed's velocity
// level (30); and the noise at which each form's MNI keeps the error below 3 mm.
#include "commands.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/machine.hpp"
#include "reproduce_tracking.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/tracking.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace tvsolve::cli {
namespace {

constexpr double kDt = 0.01;
constexpr double kT = 5.0;
constexpr double kGain = 0.25;     // ϑ = η
constexpr double kBound = 3.0e-3;  // m: the seed's bound on MNI's error under noise
constexpr double kSettled = 1.0;   // s: errors after this leave out the start-up

// A noise of the seed, scalable for the sweep: KIND:a·s[,b·s].
struct Noise {
  const char* key;
  const char* label;  // as the seed writes it
  const char* kind;
  double a, b;  // b < 0: a one-parameter spec
  const char* figure;
  std::string spec(double s = 1.0) const {
    std::ostringstream text;
    text.precision(12);
    text << kind;
    if (a != 0.0 || b >= 0.0) text << ':' << a * s;
    if (b >= 0.0) text << ',' << b * s;
    return text.str();
  }
};
const Noise kNoises[] = {
    {"zero", "zero ω = 0", "zero", 0.0, -1.0, "Fig. 7"},
    {"constant", "constant ω = 200", "constant", 200.0, -1.0, "Fig. 8"},
    {"linear", "linear ω = 200(t + 1)", "linear", 200.0, 200.0, "Fig. 9"},
    {"random", "random ω ∈ 2·[−1, 1] + 200", "uniform", 200.0, 2.0, "Fig. 10"},
};
enum { ZERO, CONSTANT, LINEAR, RANDOM };

const NamedStepper kMethods[] = {{"MNI", "mni"}, {"ZNN", "znn"}, {"NRI", "nri"}};
enum { MNI, ZNN, NRI };
const Formulation kForms[] = {Formulation::Position, Formulation::Velocity};
const char* const kFormKeys[] = {"position", "velocity"};
enum { POS, VEL };

// Seed 000 Table II: total computing time (s) [method][noise].
const double kPaperSeconds[3][4] = {
    {3.168, 3.203, 3.272, 3.451}, {3.119, 8.733, 11.028, 9.286}, {2.623, 3.108, 3.065, 2.989}};

// The sweep: the seed's noises scaled by s, MNI only.
const double kScales[] = {1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1, 0.2, 0.5, 1.0};
constexpr int kScaleCount = sizeof(kScales) / sizeof(kScales[0]);
constexpr int kDeltaSquaredRow = 6;  // s = 0.01: Δ·ω_s = Δ²·200, the seed's ω scaled by Δ²

TrackingCase make_case(int method, int noise, int form, double scale = 1.0) {
  TrackingCase c;
  c.stepper = kMethods[method].stepper;
  c.gains.set("theta", kGain).set("eta", kGain);
  c.noise = kNoises[noise].spec(scale);
  c.dt = kDt;
  c.tf = kT;
  c.formulation = kForms[form];
  return c;
}

// ω at which the error crosses the bound, interpolated on log-log axes between
// the last scale that meets it and the next; NaN when even the smallest fails,
// +inf when the largest meets it.
double crossing(const double (&errors)[kScaleCount]) {
  auto meets = [](double e) { return std::isfinite(e) && e < kBound; };
  if (!meets(errors[0])) return std::numeric_limits<double>::quiet_NaN();
  for (int i = 1; i < kScaleCount; ++i) {
    if (meets(errors[i])) continue;
    const double x0 = std::log(kScales[i - 1]), x1 = std::log(kScales[i]);
    const double y0 = std::log(errors[i - 1]);
    const double y1 = std::isfinite(errors[i]) ? std::log(errors[i]) : y0 + 10.0;
    return 200.0 * std::exp(x0 + (std::log(kBound) - y0) * (x1 - x0) / (y1 - y0));
  }
  return std::numeric_limits<double>::infinity();
}

std::string omega_text(double omega) {
  if (std::isnan(omega)) return "< " + sci(200.0 * kScales[0], 2);
  if (std::isinf(omega)) return "> 200";
  return sci(omega, 2);
}

struct Results {
  TrackingRun runs[2][3][4];        // [form][method][noise]
  double sweep[2][3][kScaleCount];  // [form][noise − 1][scale]: MNI's max error over [0, T)
  double omega_star[2][3];          // [form][noise − 1]
  double peak_speed = 0.0;          // max |ṙ_d| over the samples, m/s
};

double whole(const TrackingRun& r) { return max_error(r, 0.0, kT); }
double settled(const TrackingRun& r) { return max_error(r, kSettled, kT); }

std::string error_table(const Results& r) {
  std::ostringstream md;
  md << "| method | form |";
  for (const Noise& n : kNoises) md << ' ' << n.label << " |";
  md << "\n|---|---|---|---|---|---|\n";
  for (int m = 0; m < 3; ++m)
    for (int f = 0; f < 2; ++f) {
      md << "| " << kMethods[m].label << " | " << to_string(kForms[f]) << " |";
      for (int n = 0; n < 4; ++n) {
        const TrackingRun& run = r.runs[f][m][n];
        md << " **" << error_text(run, 0.0, kT) << "**";
        if (run.summary.status == RunStatus::Completed) md << " / " << sci(settled(run));
        md << " |";
      }
      md << "\n";
    }
  return md.str();
}

std::string timing_table(const Results& r) {
  std::ostringstream md;
  md << "| method |";
  for (const Noise& n : kNoises) md << ' ' << n.label << " |";
  md << "\n|---|---|---|---|---|\n" << std::fixed << std::setprecision(2);
  for (int m = 0; m < 3; ++m) {
    md << "| " << kMethods[m].label << " |";
    for (int n = 0; n < 4; ++n) {
      const Summary& p = r.runs[POS][m][n].summary;
      const Summary& v = r.runs[VEL][m][n].summary;
      auto stopped = [](const Summary& run) {
        return run.status == RunStatus::Completed ? "" : ", stopped early";
      };
      md << " position " << 1e3 * total_update_seconds(p) << " ms (wall " << 1e3 * p.wall_seconds
         << " ms" << stopped(p) << ") · velocity " << 1e3 * total_update_seconds(v) << " ms (wall "
         << 1e3 * v.wall_seconds << " ms" << stopped(v) << ") <br> paper " << std::setprecision(3)
         << kPaperSeconds[m][n] << " s |" << std::setprecision(2);
    }
    md << "\n";
  }
  return md.str();
}

std::string sweep_table(const Results& r) {
  std::ostringstream md;
  md << "| s | seed's ω (constant) | injected Δ·ω | position: constant | linear | random | "
        "velocity: constant | linear | random |\n|---|---|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < kScaleCount; ++i) {
    md << "| " << kScales[i] << " | " << 200 * kScales[i] << " | " << kDt * 200 * kScales[i]
       << " |";
    for (int f = 0; f < 2; ++f)
      for (int n = 0; n < 3; ++n) {
        const double e = r.sweep[f][n][i];
        md << ' ' << (e < kBound ? "**" + sci(e) + "**" : sci(e)) << " |";
      }
    md << "\n";
  }
  md << "| ω* where the error reaches 3.0e-3 m | | |";
  for (int f = 0; f < 2; ++f)
    for (int n = 0; n < 3; ++n) md << " ω* = " << omega_text(r.omega_star[f][n]) << " |";
  md << "\n";
  return md.str();
}

// The largest of a set of errors, NaN (a stopped run) counting as infinite.
double worst(std::initializer_list<double> values) {
  double w = 0.0;
  for (double v : values)
    w = std::isnan(v) ? std::numeric_limits<double>::infinity() : std::max(w, v);
  return w;
}

std::vector<Claim> claims(const Results& r) {
  std::vector<Claim> out;
  std::ostringstream ours;

  // Zero noise: "all order of 1e-4 m".
  double hi = 0;
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 3; ++m) hi = worst({hi, whole(r.runs[f][m][ZERO])});
  ours << "MNI " << sci(whole(r.runs[POS][MNI][ZERO])) << " / "
       << sci(whole(r.runs[VEL][MNI][ZERO])) << ", ZNN " << sci(whole(r.runs[POS][ZNN][ZERO]))
       << " / " << sci(whole(r.runs[VEL][ZNN][ZERO])) << ", NRI "
       << sci(whole(r.runs[POS][NRI][ZERO])) << " / " << sci(whole(r.runs[VEL][NRI][ZERO]))
       << " m (position / velocity level)";
  out.push_back(
      {"Zero noise (Fig. 7): all three track the path, position errors of the order "
       "of 10⁻⁴ m",
       ours.str(), hi < 1e-3 ? Verdict::Confirmed : Verdict::Partly,
       hi < 1e-3 ? ""
                 : "all three track, but only MNI and ZNN at position level are of "
                   "order 10⁻⁴ m: NRI lags one sample behind, Δ·max|ṙ_d| = " +
                       sci(kDt * r.peak_speed) +
                       " m; at velocity level nothing feeds the position back, and "
                       "the O(Δ) error of integrating the joints accumulates"});

  // MNI under noise: below 3e-3 m.
  ours.str("");
  bool any_meets = false;
  for (int f = 0; f < 2; ++f) {
    ours << (f ? "; velocity level " : "position level ");
    for (int n = CONSTANT; n <= RANDOM; ++n) {
      const double e = whole(r.runs[f][MNI][n]);
      any_meets = any_meets || e < kBound;
      ours << (n == CONSTANT ? "" : ", ") << kNoises[n].key << ' '
           << error_text(r.runs[f][MNI][n], 0, kT);
    }
  }
  out.push_back(
      {"MNI's position error stays below 3.0·10⁻³ m under the constant, linear and "
       "random noise (Figs. 8–10)",
       ours.str() + " (max over t ∈ [0, 5))", any_meets ? Verdict::Partly : Verdict::NotConfirmed,
       "with Δ·ω injected, ω = 200 puts 2 m per step into each row of the bracket; "
       "an integral rule rejects it only after a start-up transient of that size "
       "(position level) or integrates the transient into a lasting offset (velocity "
       "level); see the sweep for the noise each form tolerates"});

  // NRI and ZNN fail under every noise.
  double best = 1e300;
  for (int f = 0; f < 2; ++f)
    for (int m = ZNN; m <= NRI; ++m)
      for (int n = CONSTANT; n <= RANDOM; ++n) {
        const double e = whole(r.runs[f][m][n]);
        best = std::min(best, std::isnan(e) ? 1e300 : e);
      }
  ours.str("");
  ours << "smallest maximum error of the 12 noisy NRI and ZNN runs: " << sci(best) << " m";
  out.push_back({"NRI and ZNN cannot track under any of the three noises (Figs. 8–10)", ours.str(),
                 best > kBound ? Verdict::Confirmed : Verdict::NotConfirmed,
                 best > kBound ? "" : "some noisy NRI or ZNN run stays within 3 mm"});

  // MNI's joint velocities under noise look as under zero noise.
  ours.str("");
  double spread = 0.0;
  for (int f = 0; f < 2; ++f) {
    const double ref = r.runs[f][MNI][ZERO].peak_rate;
    ours << (f ? "; velocity level " : "position level ") << std::setprecision(3) << ref;
    for (int n = CONSTANT; n <= RANDOM; ++n) {
      const double p = r.runs[f][MNI][n].peak_rate;
      spread = std::max(spread, std::abs(p / ref - 1.0));
      ours << ", " << kNoises[n].key << ' ' << p;
    }
  }
  out.push_back({"MNI's joint velocities under noise are basically those under zero noise",
                 "peak |θ̇_j| (rad/s), zero noise first: " + ours.str(),
                 spread < 0.2 ? Verdict::Confirmed : Verdict::NotConfirmed,
                 spread < 0.2 ? ""
                              : "the start-up transient of the noise needs joint speeds far above "
                                "the path's"});

  // Table II.
  double slowest = 0.0;
  for (const auto& by_method : r.runs)
    for (const auto& by_noise : by_method)
      for (const TrackingRun& run : by_noise)
        slowest = std::max(slowest, total_update_seconds(run.summary));
  ours.str("");
  ours << "slowest run " << std::fixed << std::setprecision(2) << 1e3 * slowest << " ms";
  out.push_back(
      {"Table II: every MNI and NRI run computes in less than the task's T = 5 s "
       "(2.6–3.5 s)",
       ours.str(), slowest < kT ? Verdict::Confirmed : Verdict::NotConfirmed, ""});
  const double znn_ratio = total_update_seconds(r.runs[POS][ZNN][CONSTANT].summary) /
                           total_update_seconds(r.runs[POS][ZNN][ZERO].summary);
  ours.str("");
  ours << "ZNN, position level: constant noise / zero noise = " << std::setprecision(2)
       << znn_ratio;
  out.push_back({"Table II: ZNN needs 8.7–11.0 s under noise, 2.8–3.5× its zero-noise time",
                 ours.str(), znn_ratio > 2.0 ? Verdict::Confirmed : Verdict::NotConfirmed,
                 "our update does the same work whatever the noise; the seed does not say what "
                 "grew in its ZNN runs"});
  return out;
}

// Why the numbers are what they are; every number is computed in this run.
std::string explanation(const Results& r) {
  const double root3 = std::sqrt(3.0);
  const double kick = kDt * 200.0 * root3;  // ‖Δ·ω‖ for ω = 200 in each of 3 rows
  const TrackingRun& pos_constant = r.runs[POS][MNI][CONSTANT];
  const TrackingRun& vel_constant = r.runs[VEL][MNI][CONSTANT];
  const TrackingRun& vel_linear = r.runs[VEL][MNI][LINEAR];
  const double final_linear = 200.0 * (1.0 + kT - kDt);  // ω at the last sample
  std::ostringstream x;
  x << std::setprecision(3);
  x << "## Why: what the noise does in each form\n\n"
    << "1. **Its size.** Δ·ω = " << kDt * 200 << " m per step in each row, " << sci(kick)
    << " m in norm, against an arm of 0.86 m reach and a path of 0.2 m. Every rule's first "
       "update from rest is the kick itself: at position level e_1 ≈ −Δω·√3 ("
    << sci(kick) << " m predicted; the arm cannot go that far, and MNI's e_1 is "
    << sci(pos_constant.trace.size() > 1 ? pos_constant.trace[1].residual : std::nan(""))
    << " m).\n"
    << "2. **Position level.** An integral rule cancels a constant disturbance once its "
       "accumulator has grown to −Δω/ϑ, which takes ~1/ϑ = "
    << 1 / kGain << " steps of linearized error dynamics, e_{k+1} = −(1 − ϑ)^k Δω. A kick of "
    << sci(kick)
    << " m throws the arm to configurations where J(θ) no longer predicts the "
       "step, the 2 m per step keeps coming, and the error stays at the size of the arm "
       "(MNI: "
    << error_text(pos_constant, kSettled, kT)
    << " after 1 s). It is met only "
       "where the first kick is within the bound: ω < 3·10⁻³/(Δ√3) = "
    << sci(3e-3 / (kDt * root3), 3) << ", the sweep's ω* = " << omega_text(r.omega_star[POS][0])
    << ".\n"
    << "3. **Velocity level.** MNI rejects the constant velocity disturbance as well, but the "
       "joints integrate the velocity error of its transient, Σ_k Δ·(velocity error) = "
       "Δ·Δω/ϑ per row, into a position offset that nothing removes: Δ²·ω·√3/ϑ = "
    << sci(kDt * kDt * 200 * root3 / kGain) << " m predicted, "
    << sci(vel_constant.trace.back().residual)
    << " m measured at the end. A slowly varying ω "
       "leaves Δ²·ω(t)·√3/ϑ: for the linear noise at t = "
    << kT - kDt << " s, " << sci(kDt * kDt * final_linear * root3 / kGain) << " m predicted, "
    << sci(vel_linear.trace.back().residual)
    << " m measured. The bound then allows "
       "ω < 3·10⁻³·ϑ/(Δ²√3) = "
    << sci(3e-3 * kGain / (kDt * kDt * root3), 3)
    << " (sweep: ω* = " << omega_text(r.omega_star[VEL][0]) << ", less because the "
    << sci(whole(r.runs[VEL][MNI][ZERO])) << " m of the zero-noise drift combines with it).\n"
    << "4. **So neither form meets 3·10⁻³ m at ω = 200** under the project's Δ·ω convention, "
       "and the raw convention (ω unscaled) is 1/Δ = "
    << 1 / kDt
    << " times worse. Injecting Δ²·ω instead (the sweep's s = 0.01 row) the "
       "velocity level gives "
    << sci(r.sweep[VEL][0][kDeltaSquaredRow]) << " (constant), "
    << sci(r.sweep[VEL][1][kDeltaSquaredRow]) << " (linear), "
    << sci(r.sweep[VEL][2][kDeltaSquaredRow]) << " m (random), the position level "
    << sci(r.sweep[POS][0][kDeltaSquaredRow]) << ", " << sci(r.sweep[POS][1][kDeltaSquaredRow])
    << ", " << sci(r.sweep[POS][2][kDeltaSquaredRow])
    << " m. We did not tune a convention to meet the bound.\n"
    << "5. **NRI and ZNN fail in both forms**, as the seed says.";
  bool znn_stopped = false;
  for (int n = CONSTANT; n <= RANDOM; ++n)
    znn_stopped = znn_stopped || r.runs[VEL][ZNN][n].summary.status != RunStatus::Completed;
  if (znn_stopped)
    x << " ZNN at velocity level even stops (non-finite): its term Δ·J̇θ̇ with "
         "J̇ = Σ_j ∂J/∂θ_j θ̇_j is quadratic in θ̇, and the noise's offset in θ̇ feeds it until "
         "it overflows.";
  x << "\n"
    << "6. **Zero noise.** Position level: MNI " << sci(whole(r.runs[POS][MNI][ZERO]))
    << " m and ZNN " << sci(whole(r.runs[POS][ZNN][ZERO]))
    << " m; NRI solves for the previous sample's target and lags by Δ·max|ṙ_d| = "
    << sci(kDt * r.peak_speed) << " m (" << sci(whole(r.runs[POS][NRI][ZERO]))
    << " measured). Velocity level: about " << sci(whole(r.runs[VEL][MNI][ZERO]))
    << " m for all three: θ_{k+1} = θ_k + Δθ̇_{k+1} drops the O(Δ²) curvature of p(θ) at "
       "every step, and without position feedback the drops add up.\n"
    << "7. **Timing.** Our runs take " << std::fixed << std::setprecision(2)
    << 1e3 * total_update_seconds(r.runs[POS][NRI][ZERO].summary) << " ms (NRI) to "
    << 1e3 * total_update_seconds(r.runs[POS][MNI][ZERO].summary)
    << " ms (MNI) at position level, zero noise, some " << std::setprecision(0)
    << kPaperSeconds[MNI][ZERO] / total_update_seconds(r.runs[POS][MNI][ZERO].summary)
    << "× less than the seed's MindSpore figures. The work per update does not depend on the "
       "noise; ZNN at velocity level costs more (two extra Jacobians for J̇).\n";
  return x.str();
}

std::string report(const Results& r, const ReproduceArgs& a) {
  std::ostringstream md;
  md << generated_banner("puma560") << "# Seed 000 Section V-A (Figs. 7–10, Table II), reproduced: PUMA 560 on the tricuspid\n\n";
  const std::vector<Claim> c = claims(r);
  md << status_line(c) << "\n\n"
     << "Problem `puma560-tricuspid` (docs/robots.md): PUMA 560 without tool, the wrist centre "
        "tracks a tricuspid of c = 0.04 m (0.18 × 0.21 m) in T = 5 s, starting and ending at "
        "rest; Δ = "
     << kDt << " s, t ∈ [0, 5) (" << r.runs[POS][MNI][ZERO].summary.samples << " samples, "
     << r.runs[POS][MNI][ZERO].summary.steps << " updates), ϑ = η = " << kGain << ", backend `"
     << a.backend << "`, random-noise seed " << a.seed
     << ". Noise is injected as Δ·ω into each of the 3 rows of the update's bracket "
        "(docs/noise.md): the seed's ω = 200 is 2 m per step, 2·√3 = 3.46 m in norm. "
        "Regenerate with `tvsolve reproduce puma560 --out docs/results`.\n\n"
     << "Two formulations run every case (docs/robots.md, \"The reproductions: which formulation, "
        "and why\"):\n\n"
     << "- **position level**: f(θ, t) = p(θ) − r_d(t), J = ∂p/∂θ, f_t = −ṙ_d; the rules of "
        "seed 000 (3), (8), (9) applied to it;\n"
     << "- **velocity level**, the seed's own (29)–(30): at each sample the rule solves "
        "J(θ_k) θ̇ = ṙ_d(t_k) for θ̇ (MNI: θ̇_{k+1} = θ̇_k − J_k⁺(J_kθ̇_k − ṙ_k + ϑ Σ_i (J_iθ̇_i − "
        "ṙ_i))), and θ_{k+1} = θ_k + Δ θ̇_{k+1}; the arm starts at rest.\n\n"
     << "## The paper's claims\n\n"
     << claims_table(c) << "\n"
     << "## Position error (m): max over t ∈ [0, 5) in bold / max over t ∈ [" << kSettled
     << ", 5)\n\n"
     << error_table(r) << "\n";
  std::vector<std::pair<std::string, const TrackingRun*>> labelled;
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 3; ++m)
      for (int n = 0; n < 4; ++n)
        labelled.emplace_back(
            std::string(kMethods[m].label) + " " + kFormKeys[f] + " " + kNoises[n].key,
            &r.runs[f][m][n]);
  md << limits_text(labelled) << "\n\n"
     << "## Table II: total computing time per run\n\n"
     << "Σ of the update times (ACTPU × updates) and the wall time of the whole run (with its "
        "observers), on "
     << machine_text() << ".\n\n"
     << timing_table(r) << "\n"
     << "## At which noise does MNI keep the error below 3.0·10⁻³ m?\n\n"
     << "The seed's noises scaled by s (ω = 200s, 200s(t + 1), 200s + 2s·U[−1, 1]); MNI's "
        "maximum position error over t ∈ [0, 5) (m), bold where below the bound. Under the raw "
        "convention (ω added unscaled) every ω* below would be Δ = "
     << kDt << " times as large in the injected term, i.e. 100 times smaller in ω.\n\n"
     << sweep_table(r) << "\n";
  md << explanation(r) << "\n";
  md << "## Figures\n\nEach noise: rows MNI, ZNN, NRI; columns: the x–y path (desired; actual at "
        "position level; actual at velocity level), the joint velocities at velocity level, the "
        "position error of both forms.\n\n";
  for (const Noise& n : kNoises) md << "![" << n.figure << "](puma560-" << n.key << ".png)\n\n";
  md << "![MNI's error against the noise](puma560-sweep.png)\n";
  return md.str();
}

void plot(const Results& r, const ReproduceArgs& a) {
  const TrajectoryColumns col{6};
  auto s = [](int v) { return std::to_string(v); };
  for (int n = 0; n < 4; ++n) {
    std::vector<Plot> plots;
    for (int m = 0; m < 3; ++m) {
      const std::string& pos = r.runs[POS][m][n].csv;
      const std::string& vel = r.runs[VEL][m][n].csv;
      Plot path;
      path.title = std::string(kMethods[m].label) + ": path (m)";
      path.xlabel = "x (m)";
      path.ylabel = "y (m)";
      path.equal_axes = true;
      path.series = {
          {pos, "position level", s(col.actual(0)), s(col.actual(1)), "", "lines lc rgb '#d62728'"},
          {vel, "velocity level", s(col.actual(0)), s(col.actual(1)), "", "lines lc rgb '#2ca02c'"},
          {pos, "desired", s(col.desired(0)), s(col.desired(1)), "",
           "lines lw 2 lc rgb '#1f77b4'"}};
      Plot rates;
      rates.title = std::string(kMethods[m].label) + ", velocity level: joint velocities (rad/s)";
      for (int j = 0; j < 6; ++j)
        rates.series.push_back({vel, "θ̇_" + s(j + 1), "2", s(col.velocity(j)), "", "lines lw 1.5"});
      Plot error;
      error.title = std::string(kMethods[m].label) + ": position error (m)";
      error.log_y = true;
      error.series = {{pos, "position level", "2", "3", "", "lines lw 2"},
                      {vel, "velocity level", "2", "3", "", "lines lw 2"},
                      {"", "3·10^{-3} m", "", "3e-3", "", "lines lc rgb 'gray50'"}};
      plots.push_back(path);
      plots.push_back(rates);
      plots.push_back(error);
    }
    plot_grid(a.out + "/puma560-" + kNoises[n].key + ".png",
              std::string(kNoises[n].figure) + ": " + kNoises[n].label, plots, 3, 400, 350);
  }
  Plot sweep;
  sweep.title = "MNI: max position error over t ∈ [0, 5) against the noise";
  sweep.xlabel = "ω (the seed's constant part; Δ·ω is injected)";
  sweep.ylabel = "m";
  sweep.log_x = sweep.log_y = true;
  sweep.key = "top left";
  const std::string csv = a.out + "/puma560-data/sweep.csv";
  for (int f = 0; f < 2; ++f)
    for (int n = 0; n < 3; ++n)
      sweep.series.push_back({csv, std::string(to_string(kForms[f])) + ", " + kNoises[n + 1].key,
                              "1", s(3 + 3 * f + n), "",
                              std::string("linespoints lw 2 pt ") + (f ? "6" : "7")});
  sweep.series.push_back({"", "3·10^{-3} m", "", "3e-3", "", "lines lc rgb 'gray50'"});
  plot_grid(a.out + "/puma560-sweep.png", "seed 000's noises scaled by s", {sweep}, 1, 720, 460);
}

void run_puma560(const ReproduceArgs& a) {
  prepare_output(a, "puma560-data");
  const auto problem = builtin_plugins().problem("puma560-tricuspid");
  const Path& path = dynamic_cast<const PositionTrackingProblem&>(*problem).path();
  Results r;
  for (int k = 0; k < static_cast<int>(kT / kDt); ++k)
    r.peak_speed = std::max(r.peak_speed, path.velocity(k * kDt).norm());
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 3; ++m)
      for (int n = 0; n < 4; ++n)
        r.runs[f][m][n] =
            run_tracking_case(*problem, path, make_case(m, n, f), a.backend, a.seed,
                              a.out + "/puma560-data/" + kFormKeys[f] + "_" + kNoises[n].key + "_" +
                                  kMethods[m].stepper + ".csv");
  std::ostringstream sweep_csv;
  sweep_csv << "omega,injected,position_constant,position_linear,position_random,"
               "velocity_constant,velocity_linear,velocity_random\n";
  sweep_csv.precision(10);
  for (int i = 0; i < kScaleCount; ++i) {
    sweep_csv << 200 * kScales[i] << ',' << kDt * 200 * kScales[i];
    for (int f = 0; f < 2; ++f)
      for (int n = 0; n < 3; ++n) {
        const TrackingRun run = run_tracking_case(
            *problem, path, make_case(MNI, n + 1, f, kScales[i]), a.backend, a.seed, "");
        r.sweep[f][n][i] = whole(run);
        sweep_csv << ',' << r.sweep[f][n][i];
      }
    sweep_csv << '\n';
  }
  for (int f = 0; f < 2; ++f)
    for (int n = 0; n < 3; ++n) r.omega_star[f][n] = crossing(r.sweep[f][n]);
  write_file_atomically(a.out + "/puma560-data/sweep.csv", sweep_csv.str());

  std::ostringstream csv;
  csv << "form,method,noise,max_error,max_error_settled,peak_joint_rate,limit_margin,"
         "update_seconds,wall_seconds,paper_seconds,status\n";
  csv.precision(10);
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 3; ++m)
      for (int n = 0; n < 4; ++n) {
        const TrackingRun& run = r.runs[f][m][n];
        csv << kFormKeys[f] << ',' << kMethods[m].stepper << ',' << kNoises[n].key << ','
            << whole(run) << ',' << settled(run) << ',' << run.peak_rate << ',' << run.limit_margin
            << ',' << total_update_seconds(run.summary) << ',' << run.summary.wall_seconds << ','
            << kPaperSeconds[m][n] << ',' << to_string(run.summary.status) << '\n';
        std::cout << std::setw(8) << kFormKeys[f] << ' ' << kMethods[m].label << ' ' << std::setw(8)
                  << kNoises[n].key << "  max error " << error_text(run, 0, kT) << "  after 1 s "
                  << sci(settled(run)) << "  total " << std::fixed << std::setprecision(2)
                  << 1e3 * total_update_seconds(run.summary) << std::defaultfloat << " ms\n";
      }
  for (int f = 0; f < 2; ++f)
    for (int n = 0; n < 3; ++n)
      std::cout << kFormKeys[f] << " MNI, " << kNoises[n + 1].key
                << ": error < 3e-3 m up to omega = " << omega_text(r.omega_star[f][n]) << "\n";
  std::function<void()> figures;
  if (a.plots) figures = [&] { plot(r, a); };
  write_report(a.out, "puma560", csv.str(), report(r, a), figures);
}

}  // namespace

void add_puma560_command(CLI::App& reproduce) {
  add_reproduction(reproduce, "puma560",
                   "seed 000 Figs. 7-10 and Table II: PUMA 560 on the tricuspid path", run_puma560);
}

}  // namespace tvsolve::cli
