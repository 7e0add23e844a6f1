// The zoo's claims are the theory's (docs/theory.md), decided on the numbers of its CSV
// (table.hpp): each rule's noise-free order on the linear problems, which rules reject a
// constant disturbance, and the fold every watching rule must stop at.
#include "tvsolve/experiments/zoo.hpp"

#include "table.hpp"

#include "tvsolve/c_locale.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace tvsolve::experiments {
namespace {

using namespace zoo;

const char* const kRules[] = {"NRI", "ZNN", "ZDT", "MNI", "NSN"};

std::string order_name(double q) {
  return q == 1 ? "O(Δ)" : q == 2 ? "O(Δ²)" : "O(Δ³)";
}

Claim order_claim(const ZooResults& r, const Table& t, const std::string& label) {
  const double q = theory_order(label);
  Claim c;
  c.key = "order-" + label;
  for (char& ch : c.key) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  c.paper = label + " is " + order_name(q) + " without noise on the linear problems (docs/theory.md §2–4)";
  TextStream ours, off;
  ours << std::fixed << std::setprecision(2) << "fitted slopes: ";
  off << std::fixed << std::setprecision(2);
  std::size_t holding = 0, of = 0;
  for (const ZooProblem& p : r.options.problems) {
    if (!p.linear) continue;
    const double slope = fitted_order(t, p.key, label);
    c.numbers["slope." + p.key] = slope;
    ours << (of ? ", " : "") << p.key << " " << slope;
    ++of;
    if (std::abs(slope - q) <= kOrder)
      ++holding;
    else
      off << (off.str().empty() ? "" : "; ") << p.key << " measures " << slope;
  }
  c.numbers["holding"] = static_cast<double>(holding);
  c.numbers["of"] = static_cast<double>(of);
  c.ours = ours.str();
  c.verdict = verdict_of_count(holding, of);
  if (holding < of) {
    c.why = off.str();
    // The integral rules' Δ² term is Ṗẋ* + Pẍ* (docs/theory.md §4), zero on zhang's family.
    if ((label == "MNI" || label == "NSN") && c.numbers.count("slope.matrix-inverse-zhang") &&
        std::abs(c.numbers["slope.matrix-inverse-zhang"] - q) > kOrder)
      c.why += " — on zhang's rotation A(t) turns from one side and X* = Aᵀ, so Ṗẋ* + Pẍ* = 0 "
               "and the integral rule's Δ² term vanishes: its MSSRE is round-off at every Δ "
               "(docs/zoo.md, Orders); the random family, turned from both sides, measures the "
               "rule's order";
  }
  return c;
}

Claim constant_claim(const ZooResults& r, const Table& t) {
  Claim c;
  c.key = "constant-noise";
  c.paper = "MNI and NSN reject a constant disturbance, NRI, ZNN and ZDT do not (docs/theory.md "
            "§5; seed 000 Th. 3, seed 001 Th. 2)";
  std::size_t holding = 0, of = 0;
  TextStream off;
  for (const ZooProblem& p : r.options.problems) {
    if (!p.linear) continue;
    for (const char* label : kRules)
      for (double dt : r.options.dts) {
        const bool measured = rejects_constant(t, p.key, label, dt);
        ++of;
        if (measured == theory_rejects(label))
          ++holding;
        else
          off << (off.str().empty() ? "" : "; ") << label << " on " << p.key << " at Δ = " << dt
              << (measured ? " rejects it" : " does not reject it");
      }
  }
  c.numbers["holding"] = static_cast<double>(holding);
  c.numbers["of"] = static_cast<double>(of);
  c.ours = std::to_string(holding) + " of " + std::to_string(of) +
           " (rule, problem, Δ) as the theory says, MSSRE(ω = c) ≤ " + number_text(kRejectRatio) +
           "·MSSRE(0) + " + number_text(kRejectFloor) + " read as rejected";
  c.verdict = verdict_of_count(holding, of);
  c.why = off.str();
  return c;
}

Claim fold_claim(const ZooResults& r, const Table& t) {
  Claim c;
  c.key = "fold";
  c.paper = "every rule that estimates σ_min(J) stops bratu-classic with `fold` before λ1, and "
            "their fold λ agree within 1 % (docs/zoo-nonlinear.md)";
  std::size_t stopped = 0, of = 0;
  double lo = 1e300, hi = -1e300;
  for (const Method& m : r.options.methods) {
    if (m.label == kBaselineLabel) continue;  // ceres cannot watch: it runs without the watch
    for (double dt : r.options.dts) {
      const Row& row = t.cell(kZooFoldProblem, dt, m.label, "zero");
      ++of;
      if (row.status != "fold") continue;
      ++stopped;
      lo = std::min(lo, row.end_lambda);
      hi = std::max(hi, row.end_lambda);
    }
  }
  const double first = r.options.problems[r.problem_index(kZooFoldProblem)].settings.get_double("lambda1", 8.0);
  c.numbers["stopped"] = static_cast<double>(stopped);
  c.numbers["of"] = static_cast<double>(of);
  c.numbers["lambda_min"] = lo;
  c.numbers["lambda_max"] = hi;
  TextStream ours;
  ours << std::setprecision(4) << stopped << " of " << of
       << " zero-noise runs stopped with fold, λ from " << lo << " to " << hi;
  c.ours = ours.str();
  const bool agree = stopped > 0 && hi / lo - 1 <= kFoldAgree && hi < first;
  c.verdict = stopped == of && agree ? Verdict::Confirmed
              : stopped > 0          ? Verdict::Partly
                                     : Verdict::NotConfirmed;
  if (c.verdict != Verdict::Confirmed)
    c.why = stopped < of ? "not every run stopped with fold" : "the fold λ differ by more than 1 %";
  return c;
}

}  // namespace

std::vector<Claim> assess_zoo(const ZooResults& results) {
  const Table t = read_csv(csv_of(results));
  std::vector<Claim> claims;
  bool linear = false, fold = false;
  for (const ZooProblem& p : results.options.problems)
    linear = linear || p.linear, fold = fold || p.key == kZooFoldProblem;
  if (linear) {
    for (const char* label : kRules) claims.push_back(order_claim(results, t, label));
    claims.push_back(constant_claim(results, t));
  }
  if (fold) claims.push_back(fold_claim(results, t));
  return claims;
}

}  // namespace tvsolve::experiments
