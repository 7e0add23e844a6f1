// The platform's claims (seed 001, Figs. 3–5), decided on the steady-state
// error (t ∈ [settled, T)) with the thresholds below.
#include "tvsolve/experiments/stewart.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/report/files.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments {
namespace {

using report::sci;

constexpr double kOnPath = 0.01;        // "is the desired path": within 1 % of the path's width
constexpr double kFailed = 0.1;         // "fails the task": off by a tenth of the path's width
constexpr double kOrderBand = 10.0;     // an error "is" 10^p within a factor of ten
constexpr double kHundredfold = 100.0;  // the seed's "at least 10² times less"
constexpr double kBelow = 0.1;          // the seed's "below 0.1"

std::string gap_text(double l) {
  TextStream s;
  s << "l = " << l;
  return s.str();
}

}  // namespace

std::vector<Claim> assess_stewart(const StewartResults& r) {
  const StewartOptions& o = r.options;
  const double T = o.duration;
  auto settled = [&](const TrackingRun& run) { return max_error(run, o.settled, T); };
  auto settled_text = [&](const TrackingRun& run) { return error_text(run, o.settled, T); };
  const double root = std::sqrt(static_cast<double>(r.rows));
  const std::string sqrt_m = "√" + std::to_string(r.rows);
  const StewartExperiment& bias = r.experiment("bias");
  const StewartExperiment& linear = r.experiment("linear");
  const StewartExperiment& random = r.experiment("random");
  std::vector<Claim> out;

  const TrackingRun& dtnsn = r.run("bias", 0, 0, "DTNSNP");
  const TrackingRun& nri = r.run("bias", 0, 0, "NRIP");
  const TrackingRun& nri_raw = r.run("bias", 0, 1, "NRIP");
  Claim on_path;
  on_path.key = "dtnsnp-bias";
  on_path.paper = bias.figure + ": under Ξ = " + number_text(bias.offset, 3) + " (" +
                  gap_text(bias.gaps[0]) + ") DTNSNP's trajectory is the desired path";
  on_path.ours = "steady state " + settled_text(dtnsn) + " (raw injection " +
                 settled_text(r.run("bias", 0, 1, "DTNSNP")) + ") on a path " +
                 sci(r.path_width, 2) + " m wide";
  on_path.numbers = {{"steady", settled(dtnsn)}};
  on_path.verdict =
      settled(dtnsn) < kOnPath * r.path_width ? Verdict::Confirmed : Verdict::NotConfirmed;
  out.push_back(on_path);

  Claim fails;
  fails.key = "nrip-bias";
  fails.paper =
      bias.figure + ": NRIP fails to complete the task under Ξ = " + number_text(bias.offset, 3);
  fails.ours =
      "steady state " + settled_text(nri) + " (raw injection " + settled_text(nri_raw) + ")";
  fails.numbers = {{"steady", settled(nri)}};
  const double fail = kFailed * r.path_width;
  fails.verdict = !(settled(nri) < fail) ? Verdict::Confirmed : Verdict::NotConfirmed;
  const bool raw_fails = !(settled(nri_raw) < fail);
  fails.why = "injected as l·Ξ the bias is " + number_text(1e3 * bias.gaps[0] * bias.offset, 3) +
              " mm per step and NRIP's offset l·Ξ·" + sqrt_m + " = " +
              sci(bias.gaps[0] * bias.offset * root, 2) +
              " m: it tracks, a little off. Raw, its "
              "offset is Ξ·" +
              sqrt_m + (raw_fails ? " and it fails, as the seed shows" : ", and even so it tracks");
  out.push_back(fails);

  TextStream ours, ratios;
  bool order_l = true, hundredfold = true;
  int survived = 0;  // the gaps at which DTNSNP completes
  std::string expected_text;
  for (std::size_t g = 0; g < linear.gaps.size(); ++g) {
    const TrackingRun& mine = r.run("linear", g, 0, "DTNSNP");
    ours << (g ? "; " : "") << gap_text(linear.gaps[g]) << ": " << settled_text(mine);
    const double expected = 10.0 * linear.gaps[g];  // the seed's 10⁻¹, 10⁻², 10⁻³
    expected_text += (g ? ", " : "") + power_text(expected);
    order_l =
        order_l && settled(mine) > expected / kOrderBand && settled(mine) < kOrderBand * expected;
    if (mine.summary.status != RunStatus::Completed) continue;
    ++survived;
    ratios << (survived > 1 ? "; " : "") << gap_text(linear.gaps[g]) << ":";
    for (const char* m : {"NRIP", "ZDEP", "ZDTP"}) {
      const double other = settled(r.run("linear", g, 0, m));  // NaN: stopped, a failure
      hundredfold = hundredfold && !(other < kHundredfold * settled(mine));
      ratios << ' ' << m << ' '
             << (std::isnan(other) ? std::string("stopped") : sci(other / settled(mine), 2) + "×");
    }
  }
  std::string gaps_text;
  for (std::size_t g = 0; g < linear.gaps.size(); ++g)
    gaps_text += (g ? ", " : "") + number_text(linear.gaps[g], 3);
  Claim orders;
  orders.key = "dtnsnp-linear-order";
  orders.paper = linear.figure + ": under Ξ = t + " + number_text(linear.offset, 3) +
                 ", DTNSNP's steady-state errors are " + expected_text + " at l = " + gaps_text;
  orders.ours = ours.str() + " (injected l·Ξ)";
  orders.numbers = {{"survived", static_cast<double>(survived)}};
  orders.verdict = order_l ? Verdict::Confirmed : Verdict::NotConfirmed;
  orders.why =
      "the seed's values are its Theorem 2 offset p·l/a2, which is the raw injection's (Ξ "
      "unscaled, see the diagnostic table); injected as l·Ξ the ramp leaves p·l²·" +
      sqrt_m + "/a2 and the constant " + number_text(linear.offset, 3) + " a start-up kick of l·" +
      number_text(linear.offset, 3) + "·" + sqrt_m;
  out.push_back(orders);

  const bool everywhere = survived == static_cast<int>(linear.gaps.size());
  Claim less;
  less.key = "dtnsnp-linear-hundredfold";
  less.paper = linear.figure + ": …at least " + power_text(kHundredfold) +
               " times less than NRIP's, ZDEP's and ZDTP's";
  less.ours = survived ? "their errors over DTNSNP's where it completes: " + ratios.str()
                       : "DTNSNP stops at every l";
  less.numbers = {{"survived", static_cast<double>(survived)}};
  less.verdict = !hundredfold || !survived ? Verdict::NotConfirmed
                 : everywhere              ? Verdict::Confirmed
                                           : Verdict::Partly;
  less.why = everywhere ? "" : "DTNSNP itself stops where the first kick is too large";
  out.push_back(less);

  ours.str("");
  bool below = true;
  survived = 0;
  std::string kicks;
  for (std::size_t g = 0; g < random.gaps.size(); ++g) {
    const TrackingRun& mine = r.run("random", g, 0, "DTNSNP");
    if (mine.summary.status == RunStatus::Completed) {
      ++survived;
      below = below && settled(mine) < kBelow;
    }
    ours << (g ? "; " : "") << gap_text(random.gaps[g]) << ": DTNSNP " << settled_text(mine)
         << ", NRIP " << settled_text(r.run("random", g, 0, "NRIP"));
    kicks += (g == 0                        ? ""
              : g + 1 == random.gaps.size() ? " and "
                                            : ", ") +
             number_text(random.gaps[g] * random.offset, 3);
  }
  Claim bounded;
  bounded.key = "dtnsnp-random";
  bounded.paper = random.figure +
                  ": under Ξ ∈ [499.7, 500.3] DTNSNP keeps the steady-state error "
                  "below " +
                  number_text(kBelow, 3) + " while NRIP collapses to 10³";
  bounded.ours = ours.str() + " (injected l·Ξ)";
  bounded.numbers = {{"survived", static_cast<double>(survived)}};
  bounded.verdict = below && survived ? Verdict::Partly : Verdict::NotConfirmed;
  bounded.why = "NRIP's 10³ is Ξ·" + sqrt_m + " = " + number_text(random.offset * root, 3) +
                ", the raw injection; under l·Ξ a bias of " + number_text(random.offset, 3) +
                " is " + kicks + " m per step and row on legs of " + sci(r.leg, 2) +
                " m, which decides whether the iteration survives its first steps; where DTNSNP "
                "survives it stays below " +
                number_text(kBelow, 3);
  out.push_back(bounded);
  return out;
}

}  // namespace tvsolve::experiments
