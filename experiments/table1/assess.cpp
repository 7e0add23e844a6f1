// Table I's claims, from seed 000 Section IV's text, each decided on the
// MSSRE over the well-conditioned window (the paper's values are of that
// size; render.cpp's explanation, item 1) with the tolerances named below.
#include "tvsolve/experiments/table1.hpp"
#include "tvsolve/c_locale.hpp"

#include "baseline.hpp"
#include "tolerances.hpp"
#include "tvsolve/report/files.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tvsolve::experiments {
namespace {

using report::sci;
using namespace table1;

const char* const kRules[] = {"MNI", "ZNN", "NRI"};

// The numbers a claim reads: MSSRE over the well-conditioned window.
struct Reader {
  const Table1Results& r;
  double coarse() const { return r.options.dts[0]; }
  double fine() const { return r.options.dts[1]; }
  double ours(std::size_t d, const char* label, const char* noise) const {
    return r.cell(d, label, noise).mssre(r.options.well_conditioned);
  }
  double paper(std::size_t d, const char* label, const char* noise) const {
    return table1_paper_mssre(label, r.options.dts[d], noise);
  }
  double order(const char* label, const char* noise) const {
    return measured_order(coarse(), ours(0, label, noise), fine(), ours(1, label, noise));
  }
  double paper_order(const char* label, const char* noise) const {
    return measured_order(coarse(), paper(0, label, noise), fine(), paper(1, label, noise));
  }
  std::string pair(const char* label, const char* noise) const {
    return sci(ours(0, label, noise)) + " and " + sci(ours(1, label, noise));
  }
  std::string paper_pair(const char* label, const char* noise) const {
    return sci(paper(0, label, noise)) + " and " + sci(paper(1, label, noise));
  }
  std::string steps() const {
    TextStream s;
    s << "Δ = " << coarse() << " and " << fine();
    return s.str();
  }
};

Claim order_claim(const Reader& in, const std::string& key, const char* noise,
                  const std::string& paper_text, double expected_order) {
  const double p = in.order("MNI", noise);
  Claim c;
  c.key = key;
  c.paper = paper_text;
  c.ours = "MNI " + in.pair("MNI", noise) + " at " + in.steps() + ": order " + number_text(p, 3) +
           " (the paper's values: " + number_text(in.paper_order("MNI", noise), 3) + ")";
  c.numbers = {
      {"order", p}, {"coarse", in.ours(0, "MNI", noise)}, {"fine", in.ours(1, "MNI", noise)}};
  c.verdict = std::abs(p - expected_order) <= kOrder ? Verdict::Confirmed : Verdict::NotConfirmed;
  return c;
}

}  // namespace

std::vector<Claim> assess_table1(const Table1Results& r) {
  const Reader in{r};
  const Window& w = r.options.well_conditioned;
  std::vector<Claim> out;
  TextStream window;
  window << " (t ∈ [" << w.t_begin << ", " << w.t_end << "))";

  {  // Zero noise: NRI the least accurate.
    Claim c;
    c.key = "nri-least-accurate";
    c.paper = "Zero noise (Fig. 3): NRI is the least accurate of the three, MSSRE " +
              in.paper_pair("NRI", "zero") + " at " + in.steps();
    bool worst = true;
    for (std::size_t d = 0; d < 2; ++d)
      worst = worst && in.ours(d, "NRI", "zero") >
                           std::max(in.ours(d, "MNI", "zero"), in.ours(d, "ZNN", "zero"));
    c.ours = "NRI " + in.pair("NRI", "zero") + ", MNI " + in.pair("MNI", "zero") + ", ZNN " +
             in.pair("ZNN", "zero") + window.str();
    c.numbers = {{"nri_coarse", in.ours(0, "NRI", "zero")},
                 {"nri_fine", in.ours(1, "NRI", "zero")},
                 {"nri_order", in.order("NRI", "zero")}};
    c.verdict = worst ? Verdict::Confirmed : Verdict::NotConfirmed;
    c.why = "NRI solves for the previous sample's target: its error is O(Δ) (order " +
            number_text(in.order("NRI", "zero"), 3) + "), the others' O(Δ²)";
    out.push_back(c);
  }
  {  // Zero noise: ZNN the most accurate.
    Claim c;
    c.key = "znn-most-accurate";
    c.paper = "Zero noise: ZNN's MSSRE is the smallest of the three";
    bool best = true;
    for (std::size_t d = 0; d < 2; ++d)
      best = best && in.ours(d, "ZNN", "zero") <
                         std::min(in.ours(d, "MNI", "zero"), in.ours(d, "NRI", "zero"));
    c.ours = "ZNN " + in.pair("ZNN", "zero") + " against MNI " + in.pair("MNI", "zero") +
             window.str() + "; the paper's ZNN: " + in.paper_pair("ZNN", "zero");
    c.numbers = {{"znn_coarse", in.ours(0, "ZNN", "zero")},
                 {"znn_fine", in.ours(1, "ZNN", "zero")}};
    c.verdict = best ? Verdict::Confirmed : Verdict::NotConfirmed;
    c.why =
        best ? "ZNN's f_t term feeds the motion of x*(t) forward; at Δ = " +
                   number_text(in.coarse(), 3) + " " +
                   comparison_text(in.ours(0, "ZNN", "zero"), in.paper(0, "ZNN", "zero"), kAgree) +
                   " (item 3 below)"
             : "another rule is more accurate";
    out.push_back(c);
  }
  out.push_back(order_claim(in, "mni-order-zero-noise", "zero",
                            "Zero noise: MNI's MSSRE falls from " + in.paper_pair("MNI", "zero") +
                                " as Δ goes from " + number_text(in.coarse(), 3) + " to " +
                                number_text(in.fine(), 3) + ", O(Δ²) (Theorem 2)",
                            2.0));
  {  // ACTPU.
    Claim c;
    c.key = "actpu";
    c.paper = "ACTPU: all three of the order 10⁻⁵ s, NRI the fastest";
    double lo = 1e300, hi = 0.0, others = 1e300;
    for (const char* rule : kRules) {
      const double a = r.median_actpu(rule);
      lo = std::min(lo, a);
      hi = std::max(hi, a);
      if (std::string(rule) != "NRI") others = std::min(others, a);
    }
    const double nri = r.median_actpu("NRI");
    TextStream ours;
    ours << "median over each rule's cells: " << sci(lo, 2) << " to " << sci(hi, 2)
         << " s per update; the fastest other rule over NRI: " << number_text(others / nri, 2);
    c.ours = ours.str();
    c.numbers = {{"spread", hi / lo}, {"others_over_nri", others / nri}};
    if (hi / lo >= 10.0)
      c.verdict = Verdict::NotConfirmed;
    else
      c.verdict = others / nri >= kDistinctlyFaster ? Verdict::Confirmed : Verdict::Partly;
    c.why = c.verdict == Verdict::Partly
                ? "all three are of one order, but NRI is not distinctly the fastest: each update "
                  "is one evaluation, one factorization and one solve of the same size (a "
                  "machine-dependent claim)"
                : "";
    out.push_back(c);
  }
  {  // Constant noise: MNI to 10⁻³, ZNN and NRI to 10⁰.
    Claim c;
    c.key = "constant-noise";
    c.paper =
        "Constant noise (Fig. 4): MNI converges to 10⁻³ at Δ = " + number_text(in.coarse(), 3) +
        " while ZNN and NRI drop to 10⁰";
    const double mni = in.ours(0, "MNI", "constant"), znn = in.ours(0, "ZNN", "constant"),
                 nri = in.ours(0, "NRI", "constant");
    c.ours = "MNI " + sci(mni) + ", ZNN " + sci(znn) + ", NRI " + sci(nri) + window.str();
    c.numbers = {{"mni", mni}, {"znn", znn}, {"nri", nri}};
    c.verdict = decade(mni) == -3 && decade(znn) >= 0 && decade(nri) >= 0 ? Verdict::Confirmed
                                                                          : Verdict::NotConfirmed;
    c.why = "";
    out.push_back(c);
  }
  out.push_back(order_claim(in, "mni-order-constant-noise", "constant",
                            "Constant noise: MNI's MSSRE keeps its O(Δ²) (Theorem 3)", 2.0));
  {  // Linear noise: MNI O(Δ).
    Claim c = order_claim(in, "mni-order-linear-noise", "linear",
                          "Linear noise (Fig. 5): MNI's MSSRE " + in.paper_pair("MNI", "linear") +
                              ", O(Δ) (Theorem 4)",
                          1.0);
    c.why = c.verdict == Verdict::Confirmed
                ? ""
                : "the implemented rule leaves λΔ²√m/ϑ (docs/noise.md), O(Δ²); at Δ = " +
                      number_text(in.coarse(), 3) + " ours and the paper's " +
                      comparison_text(in.ours(0, "MNI", "linear"), in.paper(0, "MNI", "linear"),
                                      kAgree) +
                      ", at Δ = " + number_text(in.fine(), 3) + " " +
                      comparison_text(in.ours(1, "MNI", "linear"), in.paper(1, "MNI", "linear"),
                                      kAgree);
    out.push_back(c);
  }
  {  // Linear noise: NRI and ZNN infinite.
    Claim c;
    c.key = "linear-noise-nri-znn";
    c.paper = "Linear noise: NRI and ZNN fail, their MSSREs infinite";
    const Window& a = r.options.steady_state;
    // An offset that grows with the noise, Δ·λ(t + 1)·√m, is (a_end + 1)/(w_end + 1)
    // times larger over the whole steady state than over the well-conditioned part.
    const double expected = (a.t_end + 1) / (w.t_end + 1);
    bool grows = true, stopped = true;
    TextStream ours;
    ours << "finite over the window, and growing with t: the maximum over t ∈ [" << a.t_begin
         << ", " << a.t_end << ") over that over t ∈ [" << w.t_begin << ", " << w.t_end << ") is";
    for (const char* rule : {"NRI", "ZNN"}) {
      const Table1Cell& cell = r.cell(0, rule, "linear");
      const double growth = cell.mssre(a) / cell.mssre(w);
      stopped = stopped && cell.summary.status != RunStatus::Completed;
      grows = grows && growth > 0.5 * (1 + expected);
      c.numbers[std::string(rule == std::string("NRI") ? "nri" : "znn") + "_growth"] = growth;
      ours << (rule == std::string("NRI") ? " " : ", ") << number_text(growth, 3) << " (" << rule
           << ")";
    }
    ours << " at Δ = " << in.coarse() << "; the offset Δ·λ(t + 1)·√m predicts "
         << number_text(expected, 3);
    c.ours = ours.str();
    c.verdict = stopped ? Verdict::Confirmed : grows ? Verdict::Partly : Verdict::NotConfirmed;
    c.why = c.verdict == Verdict::Partly
                ? "their error grows without bound as t → ∞, but is finite on a finite run, as "
                  "the paper's own table shows"
                : "";
    out.push_back(c);
  }
  {  // Random noise.
    Claim c;
    c.key = "random-noise";
    c.paper = "Random noise (Fig. 6): MNI's MSSRE " + in.paper_pair("MNI", "random") +
              ", much smaller than NRI's and ZNN's, which are of the order 10⁰ and 10⁻¹";
    bool agree = true, smaller = true, nri_decades = true, znn_decades = true;
    for (std::size_t d = 0; d < 2; ++d) {
      const double mni = in.ours(d, "MNI", "random");
      agree = agree && agrees(mni, in.paper(d, "MNI", "random"), kRandomSize);
      smaller = smaller && kMuchSmaller * mni <
                               std::min(in.ours(d, "NRI", "random"), in.ours(d, "ZNN", "random"));
      const int expected = -static_cast<int>(d);  // 10⁰ at the coarse Δ, 10⁻¹ at the fine
      nri_decades = nri_decades && decade(in.ours(d, "NRI", "random")) == expected;
      znn_decades = znn_decades && decade(in.ours(d, "ZNN", "random")) == expected;
    }
    c.ours = "MNI " + in.pair("MNI", "random") + ", NRI " + in.pair("NRI", "random") + ", ZNN " +
             in.pair("ZNN", "random") + window.str();
    c.numbers = {{"mni_coarse", in.ours(0, "MNI", "random")},
                 {"mni_fine", in.ours(1, "MNI", "random")}};
    const bool all = agree && smaller && nri_decades && znn_decades;
    c.verdict = all                ? Verdict::Confirmed
                : agree && smaller ? Verdict::Partly
                                   : Verdict::NotConfirmed;
    std::string why;
    if (!agree)
      why = "MNI's values differ from the paper's by more than " +
            number_text(100 * kRandomSize, 3) + " %";
    if (!nri_decades) why += std::string(why.empty() ? "" : "; ") + "NRI is of another order";
    if (!znn_decades)
      why += std::string(why.empty() ? "" : "; ") + "ZNN is " +
             number_text(in.ours(0, "ZNN", "random") / in.paper(0, "ZNN", "random"), 2) +
             " times the paper's, as under every noise (item 3 below)";
    c.why = why;
    out.push_back(c);
  }
  for (Claim& c : assess_baseline(r)) out.push_back(std::move(c));
  return out;
}

}  // namespace tvsolve::experiments
