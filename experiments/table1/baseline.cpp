// Table I's Ceres row: solving each sample of the 10×11 system to convergence,
// against the paper's rules that take one step per sample. Every number below
// is read from the runs; every verdict is decided here with the tolerances of
// tolerances.hpp.
#include "baseline.hpp"
#include "tvsolve/c_locale.hpp"

#include "tolerances.hpp"
#include "tvsolve/report/files.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments::table1 {
namespace {

using report::sci;

const char* const kRules[] = {"MNI", "ZNN", "NRI"};
const char* const kSaid = "docs/ceres.md says";

struct Reader {
  const Table1Results& r;
  const Window& A = r.options.steady_state;
  const Window& B = r.options.well_conditioned;
  std::size_t steps() const { return r.options.dts.size(); }
  double dt(std::size_t d) const { return r.options.dts[d]; }
  const Table1Cell& cell(std::size_t d, const std::string& label, const char* noise) const {
    return r.cell(d, label, noise);
  }
  double mssre(std::size_t d, const std::string& label, const char* noise, const Window& w) const {
    return cell(d, label, noise).mssre(w);
  }
  double solved(std::size_t d, const std::string& label) const {
    return cell(d, label, "zero").solved_residual(B);
  }
  // "a and b at Δ = 0.01 and 0.001" for a number per Δ.
  template <class F>
  std::string per_step(F value) const {
    std::string out;
    for (std::size_t d = 0; d < steps(); ++d)
      out += (d == 0 ? "" : d + 1 == steps() ? " and " : ", ") + sci(value(d));
    return out;
  }
  std::string steps_text() const {
    TextStream s;
    s << "Δ = ";
    for (std::size_t d = 0; d < steps(); ++d)
      s << (d == 0 ? "" : d + 1 == steps() ? " and " : ", ") << dt(d);
    return s.str();
  }
  double constant_level() const {
    for (const Table1Noise& n : r.options.noises)
      if (n.key == "constant") return n.level;
    return 0.0;
  }
};

}  // namespace

std::vector<Claim> assess_baseline(const Table1Results& r) {
  if (!r.has_baseline()) return {};
  const Reader in{r};
  const std::string ceres = kBaselineLabel;
  std::vector<Claim> out;

  {  // Wins: the sample's own equation.
    Claim c = baseline_claim("ceres-own-equation",
                             "Without noise it solves each sample's own equation f(x, t_k) = 0 to "
                             "its tolerances, where a rule's one step leaves a remainder");
    TextStream ours;
    ours << "max ‖f(x_{k+1}, t_k)‖ over " << window_text(in.B) << " at " << in.steps_text()
         << ": Ceres " << in.per_step([&](std::size_t d) { return in.solved(d, ceres); });
    std::vector<std::string> tied;
    std::size_t remainder = 0;
    for (const char* rule : kRules) {
      ours << "; " << rule << " " << in.per_step([&](std::size_t d) { return in.solved(d, rule); });
      bool leaves = true;
      for (std::size_t d = 0; d < in.steps(); ++d)
        leaves = leaves && in.solved(d, rule) > kMuchSmaller * in.solved(d, ceres);
      if (leaves)
        ++remainder;
      else
        tied.push_back(rule);
    }
    c.ours = ours.str();
    for (std::size_t d = 0; d < in.steps(); ++d)
      c.numbers["ceres_" + std::to_string(d)] = in.solved(d, ceres);
    for (const char* rule : kRules) {
      std::string key = rule;
      std::transform(key.begin(), key.end(), key.begin(), ::tolower);
      c.numbers[key + "_0"] = in.solved(0, rule);
    }
    c.verdict = verdict_of_count(remainder, std::size(kRules));
    if (!tied.empty())
      c.why = list_text(tied) + " solve" + (tied.size() == 1 ? "s" : "") +
              " it too: on a linear equation one NRI step x_k − P⁺(P x_k − q) is the exact "
              "minimum-norm solve; MNI and ZNN aim at t_{k+1}, not at t_k";
    out.push_back(c);
  }
  {  // Loses, off the singular episodes: the one-sample lag.
    Claim c = baseline_claim("ceres-lag",
                             "Without noise its accuracy is bounded by the one-sample lag: it "
                             "solves the equation of t_k and is measured at t_{k+1}, as NRI");
    std::size_t behind = 0;
    double worst_vs_nri = 0.0;
    for (std::size_t d = 0; d < in.steps(); ++d) {
      const double mine = in.mssre(d, ceres, "zero", in.B);
      worst_vs_nri = std::max(worst_vs_nri, std::abs(mine / in.mssre(d, "NRI", "zero", in.B) - 1));
      behind += mine > in.mssre(d, "MNI", "zero", in.B) && mine > in.mssre(d, "ZNN", "zero", in.B);
    }
    const double order = measured_order(in.dt(0), in.mssre(0, ceres, "zero", in.B), in.dt(1),
                                        in.mssre(1, ceres, "zero", in.B));
    c.ours = "MSSRE over " + window_text(in.B) + ", zero noise: Ceres " +
             in.per_step([&](std::size_t d) { return in.mssre(d, ceres, "zero", in.B); }) +
             " (order " + number_text(order, 3) + "), NRI " +
             in.per_step([&](std::size_t d) { return in.mssre(d, "NRI", "zero", in.B); }) +
             ", MNI " +
             in.per_step([&](std::size_t d) { return in.mssre(d, "MNI", "zero", in.B); }) +
             ", ZNN " +
             in.per_step([&](std::size_t d) { return in.mssre(d, "ZNN", "zero", in.B); });
    c.numbers = {{"order", order}, {"from_nri", worst_vs_nri}};
    const bool lag = std::abs(order - 1.0) <= kOrder && worst_vs_nri <= kAgree;
    c.verdict = lag && behind == in.steps() ? Verdict::Confirmed : Verdict::NotConfirmed;
    c.why = c.verdict == Verdict::Confirmed
                ? "MNI and ZNN, O(Δ²), are more accurate; Ceres is within " +
                      number_text(100 * worst_vs_nri, 2) + " % of NRI"
                : "its error is not NRI's O(Δ) lag";
    out.push_back(c);
  }
  {  // Wins: near the singular episodes.
    Claim c = baseline_claim("ceres-near-singular",
                             "Near the singular episodes of P(t) it is more accurate than the "
                             "rules that carry the motion on (MNI's accumulator, ZNN's f_t)");
    std::size_t wins = 0;
    std::string lost;
    for (std::size_t d = 0; d < in.steps(); ++d) {
      const double mine = in.mssre(d, ceres, "zero", in.A);
      const double mni = in.mssre(d, "MNI", "zero", in.A), znn = in.mssre(d, "ZNN", "zero", in.A);
      if (mine < std::min(mni, znn)) {
        ++wins;
      } else {
        TextStream s;
        s << "at Δ = " << in.dt(d) << " MNI's " << sci(mni) << " and ZNN's " << sci(znn)
          << " are below its " << sci(mine) << ": their O(Δ²) error shrinks faster than the "
          << "spike they carry on";
        lost += (lost.empty() ? "" : "; ") + s.str();
      }
      c.numbers["ceres_" + std::to_string(d)] = mine;
      c.numbers["mni_" + std::to_string(d)] = mni;
      c.numbers["znn_" + std::to_string(d)] = znn;
    }
    c.ours = "MSSRE over " + window_text(in.A) + ", zero noise: Ceres " +
             in.per_step([&](std::size_t d) { return in.mssre(d, ceres, "zero", in.A); }) +
             ", MNI " +
             in.per_step([&](std::size_t d) { return in.mssre(d, "MNI", "zero", in.A); }) +
             ", ZNN " +
             in.per_step([&](std::size_t d) { return in.mssre(d, "ZNN", "zero", in.A); }) +
             " at " + in.steps_text();
    c.verdict = verdict_of_count(wins, in.steps());
    c.why = lost;
    out.push_back(c);
  }
  {  // Loses: it follows the noisy equation.
    Claim c = baseline_claim("ceres-noise",
                             "Under noise it follows the noisy equation exactly: nothing in it "
                             "rejects d_k, so a constant ω leaves the offset Δ·ω·√m, where MNI's "
                             "integral removes it");
    const double level = in.constant_level(), root = std::sqrt(static_cast<double>(r.rows));
    std::size_t follows = 0;
    TextStream ours;
    ours << "constant ω = " << level << ", MSSRE over " << window_text(in.B) << ":";
    for (std::size_t d = 0; d < in.steps(); ++d) {
      const double mine = in.mssre(d, ceres, "constant", in.B);
      const double offset = in.dt(d) * level * root;
      const double mni = in.mssre(d, "MNI", "constant", in.B);
      follows += agrees(mine, offset, kOffset) && mine > kMuchSmaller * mni;
      ours << (d ? ";" : "") << " Δ = " << in.dt(d) << ": Ceres " << sci(mine)
           << " against Δ·ω·√m = " << sci(offset) << " (NRI " << sci(in.mssre(d, "NRI", "constant", in.B)) << "), MNI "
           << sci(mni) << ", " << significant(mine / mni, 2) << " times smaller";
      c.numbers["ceres_" + std::to_string(d)] = mine;
      c.numbers["over_mni_" + std::to_string(d)] = mine / mni;
    }
    c.ours = ours.str();
    c.verdict = verdict_of_count(follows, in.steps());
    out.push_back(c);
  }
  {  // Loses: time per sample.
    std::vector<std::pair<std::string, double>> rules;
    for (const char* rule : kRules) rules.emplace_back(rule, r.median_actpu(rule));
    out.push_back(baseline_time_claim("median ACTPU over its cells", r.median_actpu(ceres), rules,
                                      kDistinctlyFaster));
  }
  {  // Loses: iterations per sample.
    Claim c = baseline_claim("ceres-iterations",
                             "Iterations per sample: Ceres iterates, each iteration a Jacobian "
                             "and a factorization, where a rule's update is one of each");
    double lo = 1e300, hi = 0.0;
    for (std::size_t d = 0; d < in.steps(); ++d)
      for (const Table1Noise& n : r.options.noises) {
        const double it = iterations_per_update(in.cell(d, ceres, n.key.c_str()).summary);
        lo = std::min(lo, it);
        hi = std::max(hi, it);
      }
    const double zero = iterations_per_update(in.cell(0, ceres, "zero").summary);
    TextStream ours;
    ours << std::setprecision(3) << lo << " to " << hi << " Ceres iterations per update over its "
         << r.options.dts.size() * r.options.noises.size() << " cells (" << zero
         << " at Δ = " << in.dt(0) << ", zero noise)";
    c.ours = ours.str();
    c.numbers = {{"lowest", lo}, {"highest", hi}, {"zero_coarse", zero}};
    c.verdict = lo > 1.0 ? Verdict::Confirmed : Verdict::NotConfirmed;
    out.push_back(c);
  }
  return out;
}

std::string baseline_section(const Table1Results& r, const std::vector<Claim>& claims) {
  if (!r.has_baseline()) return "";
  const Reader in{r};
  const Table1Options& o = r.options;
  TextStream md;
  md << "## The `ceres` baseline: each sample solved to convergence\n\n"
     << "The row labelled Ceres is the `ceres` stepper (docs/ceres.md): at every sample it solves "
        "min ‖f(x, t_k) + d_k‖² with Ceres, warm-started from x_k, and takes the answer as "
        "x_{k+1} — what a user who does not know these rules would do. It is not in the paper. "
        "Its claims are docs/ceres.md's, each decided on the runs above:\n\n"
     << claims_table(claims_of(claims, kBaselineSource), kSaid) << "\n"
     << "Own equation: max ‖f(x_{k+1}, t_k)‖ over " << window_text(in.B)
     << ", zero noise, the residual of the equation each update was made for at the point it "
        "returned; MSSRE over "
     << window_text(in.B) << " and " << window_text(in.A) << "; ACTPU the median over the "
     << o.noises.size() << " noises; iterations: the solver's per update (a rule's update is one "
        "step, 0 iterations of an iterative solver), the range over the noises.\n\n"
     << "| Δ (s) | algorithm | own equation | MSSRE ω = 0, " << window_text(in.B)
     << " | MSSRE ω = 0, "
     << window_text(in.A) << " | MSSRE constant ω, " << window_text(in.B)
     << " | ACTPU (s) | iterations per update |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t d = 0; d < in.steps(); ++d)
    for (const Method& m : o.methods) {
      std::vector<double> actpu, iterations;
      for (const Table1Noise& n : o.noises) {
        const Summary& s = in.cell(d, m.label, n.key.c_str()).summary;
        actpu.push_back(s.actpu);
        iterations.push_back(iterations_per_update(s));
      }
      std::sort(actpu.begin(), actpu.end());
      const auto [lo, hi] = std::minmax_element(iterations.begin(), iterations.end());
      const std::size_t n = actpu.size();
      const double median = n % 2 ? actpu[n / 2] : 0.5 * (actpu[n / 2 - 1] + actpu[n / 2]);
      const std::string bold = m.label == kBaselineLabel ? "**" : "";
      TextStream it;
      it << std::setprecision(3) << *lo;
      if (*hi > *lo) it << "–" << *hi;
      md << "| " << in.dt(d) << " | " << bold << m.label << bold << " | "
         << sci(in.solved(d, m.label)) << " | " << sci(in.mssre(d, m.label, "zero", in.B)) << " | "
         << sci(in.mssre(d, m.label, "zero", in.A)) << " | "
         << sci(in.mssre(d, m.label, "constant", in.B)) << " | " << sci(median, 2) << " | "
         << it.str() << " |\n";
    }
  md << "\n";
  return md.str();
}

}  // namespace tvsolve::experiments::table1
