// PUMA 560's claims, from seed 000 Section V-A's text and Table II, each
// decided on the maximum position error over t ∈ [0, T) with the tolerances below.
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/c_locale.hpp"

#include "baseline.hpp"
#include "tvsolve/report/files.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments {
namespace {

using report::sci;

constexpr int kPaperDecade = -4;      // the seed's "order of 10⁻⁴ m" for zero noise
constexpr double kSameRates = 0.2;    // joint speeds "basically the same": within 20 %
constexpr double kNoiseCostly = 2.0;  // Table II: ZNN's noisy runs take more than twice as long

const char* const kRules[] = {"MNI", "ZNN", "NRI"};
const char* const kNoisy[] = {"constant", "linear", "random"};

}  // namespace

std::vector<Claim> assess_puma560(const Puma560Results& r) {
  const Puma560Options& o = r.options;
  const double T = o.duration;
  auto whole = [&](Level level, const char* rule, const char* noise) {
    return max_error(r.run(level, rule, noise), 0.0, T);
  };
  TextStream span;
  span << "t ∈ [0, " << T << ")";
  const double kick_per_row = o.dt * o.noises[1].a;  // Δ·ω of the constant noise, m per row
  std::vector<Claim> out;

  {  // Zero noise: "all order of 1e-4 m".
    Claim c;
    c.key = "zero-noise";
    c.paper = "Zero noise (Fig. 7): all three track the path, position errors of the order of " +
              power_text(std::pow(10.0, kPaperDecade)) + " m";
    double hi = 0.0;
    std::vector<std::string> of_order[2];  // by level: the rules of the paper's order
    TextStream ours;
    for (const char* rule : kRules) {
      ours << (rule == kRules[0] ? "" : ", ") << rule << " "
           << sci(whole(Level::Position, rule, "zero")) << " / "
           << sci(whole(Level::Velocity, rule, "zero"));
      for (Level level : kPumaLevels) {
        const double e = whole(level, rule, "zero");
        hi = worst({hi, e});
        if (decade(e) == kPaperDecade) of_order[level == Level::Position ? 0 : 1].push_back(rule);
      }
    }
    ours << " m (position / velocity level)";
    c.ours = ours.str();
    c.numbers = {{"largest", hi}};
    const bool all = decade(hi) <= kPaperDecade;
    const bool track = hi < 10 * o.bound;  // tracking: within ten times the noisy bound
    c.verdict = all ? Verdict::Confirmed : track ? Verdict::Partly : Verdict::NotConfirmed;
    std::vector<std::string> groups;
    std::size_t count = 0;
    for (int l = 0; l < 2; ++l)
      if (!of_order[l].empty()) {
        groups.push_back(list_text(of_order[l]) + " at " + to_string(kPumaLevels[l]));
        count += of_order[l].size();
      }
    if (!all)
      c.why = "all three track, but only " + (groups.empty() ? "none" : list_text(groups)) + " " +
              (count == 1 ? "is" : "are") + " of order " +
              power_text(std::pow(10.0, kPaperDecade)) +
              " m: NRI lags one sample behind, Δ·max|ṙ_d| = " + sci(o.dt * r.path.peak_speed) +
              " m; at velocity level nothing feeds the position back, and the O(Δ) error of "
              "integrating the joints accumulates";
    out.push_back(c);
  }
  {  // MNI under noise: below the bound.
    Claim c;
    c.key = "mni-bound";
    c.paper = "MNI's position error stays below " + power_text(o.bound) +
              " m under the constant, linear and random noise (Figs. 8–10)";
    TextStream ours;
    int meets = 0, runs = 0;
    for (Level level : kPumaLevels) {
      ours << (level == Level::Position ? "position level " : "; velocity level ");
      for (const char* noise : kNoisy) {
        const double e = whole(level, "MNI", noise);
        meets += e < o.bound;
        ++runs;
        ours << (noise == kNoisy[0] ? "" : ", ") << noise << ' '
             << error_text(r.run(level, "MNI", noise), 0, T);
      }
    }
    c.ours = ours.str() + " (max over " + span.str() + ")";
    c.numbers = {{"meeting", static_cast<double>(meets)}};
    c.verdict = meets == runs ? Verdict::Confirmed
                : meets > 0   ? Verdict::Partly
                              : Verdict::NotConfirmed;
    TextStream why;
    why << std::setprecision(3) << "with Δ·ω injected, ω = " << o.noises[1].a << " puts "
        << kick_per_row << " m per step into each row of the bracket; an integral rule rejects it "
        << "only after a start-up transient of that size (position level) or integrates the "
           "transient into a lasting offset (velocity level); see the sweep for the noise each "
           "form tolerates";
    c.why = meets == runs ? "" : why.str();
    out.push_back(c);
  }
  {  // NRI and ZNN fail under every noise.
    Claim c;
    c.key = "nri-znn-fail";
    c.paper = "NRI and ZNN cannot track under any of the three noises (Figs. 8–10)";
    double best = 1e300;
    int runs = 0;
    for (Level level : kPumaLevels)
      for (const char* rule : {"ZNN", "NRI"})
        for (const char* noise : kNoisy) {
          const double e = whole(level, rule, noise);
          best = std::min(best, std::isnan(e) ? 1e300 : e);
          ++runs;
        }
    c.ours = "smallest maximum error of the " + std::to_string(runs) +
             " noisy NRI and ZNN runs: " + sci(best) + " m";
    c.numbers = {{"smallest", best}};
    c.verdict = best > o.bound ? Verdict::Confirmed : Verdict::NotConfirmed;
    c.why = best > o.bound ? "" : "some noisy NRI or ZNN run stays within the bound";
    out.push_back(c);
  }
  {  // MNI's joint velocities under noise look as under zero noise.
    Claim c;
    c.key = "mni-joint-rates";
    c.paper = "MNI's joint velocities under noise are basically those under zero noise";
    TextStream ours;
    double spread = 0.0;
    for (Level level : kPumaLevels) {
      const double ref = r.run(level, "MNI", "zero").peak_rate;
      ours << (level == Level::Position ? "position level " : "; velocity level ")
           << std::setprecision(3) << ref;
      for (const char* noise : kNoisy) {
        const double p = r.run(level, "MNI", noise).peak_rate;
        spread = std::max(spread, std::abs(p / ref - 1.0));
        ours << ", " << noise << ' ' << p;
      }
    }
    c.ours = "peak |θ̇_j| (rad/s), zero noise first: " + ours.str();
    c.numbers = {{"spread", spread}};
    c.verdict = spread < kSameRates ? Verdict::Confirmed : Verdict::NotConfirmed;
    c.why = spread < kSameRates ? ""
                                : "the start-up transient of the noise needs joint speeds far "
                                  "above the path's";
    out.push_back(c);
  }
  {  // Table II: MNI and NRI within T.
    Claim c;
    c.key = "table2-within-task";
    double slowest = 0.0, paper_lo = 1e300, paper_hi = 0.0;
    for (const auto& by_method : r.runs)
      for (const auto& by_noise : by_method)
        for (const TrackingRun& run : by_noise)
          slowest = std::max(slowest, total_update_seconds(run.summary));
    for (const char* rule : {"MNI", "NRI"})
      for (const PumaNoise& n : o.noises) {
        paper_lo = std::min(paper_lo, r.paper_seconds(rule, n.key));
        paper_hi = std::max(paper_hi, r.paper_seconds(rule, n.key));
      }
    TextStream paper, ours;
    paper << std::setprecision(2) << "Table II: every MNI and NRI run computes in less than the "
          << "task's T = " << T << " s (" << paper_lo << "–" << paper_hi << " s)";
    ours << "slowest run " << std::fixed << std::setprecision(2) << 1e3 * slowest << " ms";
    c.paper = paper.str();
    c.ours = ours.str();
    c.numbers = {{"slowest", slowest}};
    c.verdict = slowest < T ? Verdict::Confirmed : Verdict::NotConfirmed;
    out.push_back(c);
  }
  {  // Table II: ZNN slower under noise.
    Claim c;
    c.key = "table2-znn-noise";
    double lo = 1e300, hi = 0.0;
    const double zero = r.paper_seconds("ZNN", "zero");
    for (const char* noise : kNoisy) {
      lo = std::min(lo, r.paper_seconds("ZNN", noise));
      hi = std::max(hi, r.paper_seconds("ZNN", noise));
    }
    TextStream paper, ours;
    paper << std::fixed << std::setprecision(1) << "Table II: ZNN needs " << lo << "–" << hi
          << " s under noise, " << lo / zero << "–" << hi / zero << "× its zero-noise time";
    // The median of the three noisy runs, so that one run slowed by a busy machine moves nothing.
    std::vector<double> noisy;
    for (const char* noise : kNoisy)
      noisy.push_back(total_update_seconds(r.run(Level::Position, "ZNN", noise).summary));
    std::sort(noisy.begin(), noisy.end());
    const double ratio =
        noisy[1] / total_update_seconds(r.run(Level::Position, "ZNN", "zero").summary);
    ours << "ZNN, position level: the median of its noisy runs over its zero-noise run = "
         << std::fixed << std::setprecision(2) << ratio;
    c.paper = paper.str();
    c.ours = ours.str();
    c.numbers = {{"ratio", ratio}};
    c.verdict = ratio > kNoiseCostly ? Verdict::Confirmed : Verdict::NotConfirmed;
    c.why =
        "our update does the same work whatever the noise; the seed does not say what grew in "
        "its ZNN runs";
    out.push_back(c);
  }
  for (Claim& c : puma560::assess_baseline(r)) out.push_back(std::move(c));
  return out;
}

}  // namespace tvsolve::experiments
