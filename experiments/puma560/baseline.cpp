// PUMA 560's Ceres row: each sample's position equation p(θ) = r_d(t_k) − d_k
// solved to convergence, against the rules' one step per sample. Every number
// is read from the runs; every verdict is decided here with the tolerances below.
#include "baseline.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/report/files.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments::puma560 {
namespace {

using report::sci;

constexpr double kLag = 0.01;         // "is the one-sample lag": within 1 % of Δ·max|ṙ_d|
constexpr double kSameAsNri = 0.01;   // the velocity level's linear equation: within 1 % of NRI
constexpr double kSlower = 1.5;       // "costs more": 1.5 times the slowest rule's time at least

const char* const kRules[] = {"MNI", "ZNN", "NRI"};
const char* const kNoisy[] = {"constant", "linear", "random"};
const char* const kSaid = "docs/ceres.md says";

struct Reader {
  const Puma560Results& r;
  double T() const { return r.options.duration; }
  const TrackingRun& run(Level level, const std::string& method, const std::string& noise) const {
    return r.run(level, method, noise);
  }
  double error(Level level, const std::string& method, const std::string& noise) const {
    return max_error(run(level, method, noise), 0.0, T());
  }
  // The average time of an update, s.
  double actpu(Level level, const std::string& method, const std::string& noise) const {
    return run(level, method, noise).summary.actpu;
  }
  double iterations(Level level, const std::string& method, const std::string& noise) const {
    return iterations_per_update(run(level, method, noise).summary);
  }
};

}  // namespace

std::vector<Claim> assess_baseline(const Puma560Results& r) {
  if (!has_method(r.options.methods, kBaselineLabel)) return {};
  const Reader in{r};
  const std::string ceres = kBaselineLabel;
  const Puma560Options& o = r.options;
  std::vector<Claim> out;

  {  // Loses without noise: the lag.
    Claim c = baseline_claim(
        "ceres-lag",
        "Without noise its accuracy is bounded by the one-sample lag Δ·max|ṙ_d|, not by the "
        "solve: MNI and ZNN, which carry the motion on, are more accurate");
    const double lag = o.dt * r.path.peak_speed;
    const double mine = in.error(Level::Position, ceres, "zero");
    const double mni = in.error(Level::Position, "MNI", "zero");
    const double znn = in.error(Level::Position, "ZNN", "zero");
    const double nri = in.error(Level::Position, "NRI", "zero");
    c.ours = "position level, max error over t ∈ [0, " + number_text(in.T()) + "): Ceres " +
             sci(mine) + " m against Δ·max|ṙ_d| = " + sci(lag) + " m; NRI " + sci(nri) +
             ", MNI " + sci(mni) + ", ZNN " + sci(znn) + " m";
    c.numbers = {{"ceres", mine}, {"lag", lag}, {"over_mni", mine / mni}};
    const bool is_lag = agrees(mine, lag, kLag);
    c.verdict = is_lag && mine > mni && mine > znn ? Verdict::Confirmed : Verdict::NotConfirmed;
    c.why = is_lag ? "it solves the equation of t_k and is measured at t_{k+1}; " +
                         significant(mine / std::min(mni, znn), 2) + " times the best rule's"
                   : "its error is not the lag";
    out.push_back(c);
  }
  {  // At velocity level the equation is linear: NRI's one step solves it.
    Claim c = baseline_claim(
        "ceres-velocity-level",
        "At velocity level the equation J(θ_k) θ̇ = ṙ_d(t_k) is linear in θ̇: it solves what "
        "NRI's one step solves, and ends where NRI ends");
    const double mine = in.error(Level::Velocity, ceres, "zero");
    const double nri = in.error(Level::Velocity, "NRI", "zero");
    c.ours = "velocity level, zero noise, max error: Ceres " + sci(mine) + " m, NRI " + sci(nri) +
             " m";
    c.numbers = {{"ceres", mine}, {"from_nri", std::abs(mine / nri - 1.0)}};
    c.verdict = agrees(mine, nri, kSameAsNri) ? Verdict::Confirmed : Verdict::NotConfirmed;
    out.push_back(c);
  }
  {  // Loses under noise: it follows the noisy target.
    Claim c = baseline_claim(
        "ceres-noise",
        "Under noise it follows the noisy equation exactly: the target r_d − d_k lies out of "
        "the arm's reach, and the least-squares point it returns is no tracking either");
    const double kick = o.dt * o.noises[1].a * std::sqrt(static_cast<double>(r.rows));
    std::size_t missed = 0;
    double smallest = 1e300;
    TextStream ours;
    ours << "position level, max error: ";
    for (const char* noise : kNoisy) {
      const double mine = in.error(Level::Position, ceres, noise);
      double best_rule = 1e300;
      for (const char* rule : kRules)
        best_rule = std::min(best_rule, in.error(Level::Position, rule, noise));
      missed += !(mine < o.bound);
      smallest = std::min(smallest, mine);
      ours << (noise == kNoisy[0] ? "" : "; ") << noise << " Ceres " << sci(mine)
           << " m, the best rule " << sci(best_rule) << " m";
      c.numbers[std::string(noise)] = mine;
    }
    ours << " (bound " << sci(o.bound, 1) << " m; the constant kick Δ·ω·√" << r.rows << " = "
         << sci(kick) << " m a sample, the arm's links " << number_text(r.reach, 3) << " m)";
    c.ours = ours.str();
    c.numbers["smallest"] = smallest;
    c.verdict = verdict_of_count(missed, std::size(kNoisy));
    out.push_back(c);
  }
  {  // Loses: time per sample.
    std::vector<std::pair<std::string, double>> rules;
    for (const char* rule : kRules)
      rules.emplace_back(rule, in.actpu(Level::Position, rule, "zero"));
    out.push_back(baseline_time_claim("position level, zero noise, ACTPU",
                                      in.actpu(Level::Position, ceres, "zero"), rules, kSlower));
  }
  {  // Loses: iterations per sample, most under noise.
    Claim c = baseline_claim("ceres-iterations",
                             "Iterations per sample: Ceres iterates, each iteration a Jacobian "
                             "and a factorization, where a rule's update is one of each; the "
                             "unreachable noisy target takes the most");
    const double zero = in.iterations(Level::Position, ceres, "zero");
    double noisy = 0.0;
    for (const char* noise : kNoisy)
      noisy = std::max(noisy, in.iterations(Level::Position, ceres, noise));
    TextStream ours;
    ours << std::setprecision(3) << "position level, Ceres iterations per update: " << zero
         << " without noise, up to " << noisy << " under noise";
    c.ours = ours.str();
    c.numbers = {{"zero", zero}, {"noisy", noisy}};
    c.verdict = zero > 1.0 && noisy > zero ? Verdict::Confirmed : Verdict::NotConfirmed;
    out.push_back(c);
  }
  return out;
}

std::string baseline_section(const Puma560Results& r, const std::vector<Claim>& claims) {
  if (!has_method(r.options.methods, kBaselineLabel)) return "";
  const Reader in{r};
  const Puma560Options& o = r.options;
  TextStream md;
  md << "## The `ceres` baseline: each sample solved to convergence\n\n"
     << "The row labelled Ceres is the `ceres` stepper (docs/ceres.md): at every sample it solves "
        "min ‖f(θ, t_k) + d_k‖² with Ceres, warm-started from θ_k, and takes the answer as "
        "θ_{k+1} — at velocity level the same for θ̇. It is not in the paper. Its claims are "
        "docs/ceres.md's, each decided on the runs above:\n\n"
     << claims_table(claims_of(claims, kBaselineSource), kSaid) << "\n"
     << "Max position error over t ∈ [0, " << o.duration << ") (m), ACTPU (s) and solver "
        "iterations per update (a rule's update is one step: 0), by noise:\n\n"
     << "| method | form |";
  for (const PumaNoise& n : o.noises) md << ' ' << n.key << " |";
  md << " ACTPU, " << o.noises.front().key << " | iterations per update |\n|---|---|";
  for (std::size_t n = 0; n < o.noises.size() + 2; ++n) md << "---|";
  md << "\n";
  for (const Method& m : o.methods)
    for (Level level : kPumaLevels) {
      const bool bold = m.label == kBaselineLabel;
      md << "| " << (bold ? "**" : "") << m.label << (bold ? "**" : "") << " | "
         << to_string(level) << " |";
      double lo = 1e300, hi = 0.0;
      for (const PumaNoise& n : o.noises) {
        md << ' ' << error_text(in.run(level, m.label, n.key), 0.0, o.duration) << " |";
        const double it = in.iterations(level, m.label, n.key);
        if (std::isfinite(it)) lo = std::min(lo, it), hi = std::max(hi, it);
      }
      TextStream it;
      it << std::setprecision(3) << lo;
      if (hi > lo) it << "–" << hi;
      md << ' ' << sci(in.actpu(level, m.label, o.noises.front().key), 2) << " | " << it.str()
         << " |\n";
    }
  md << "\n";
  return md.str();
}

}  // namespace tvsolve::experiments::puma560
