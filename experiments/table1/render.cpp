// Table I's report: the claims, the tables beside the paper's values, the
// closed-form offsets, the explanation of every difference (each number and
// verdict word computed from the results), and the figures with their data.
#include "tvsolve/experiments/table1.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/experiments/reporting.hpp"

#include "baseline.hpp"
#include "tolerances.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/machine.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments {

std::string table1::window_text(const Window& w) {
  TextStream s;
  s << "t ∈ [" << w.t_begin << ", " << w.t_end << ")";
  return s.str();
}

namespace {

using report::sci;
using namespace table1;

std::size_t index_of(const Table1Options& o, const std::string& label) {
  return method_index(o.methods, label, "table1");
}

// The paper's values are for the paper's rules only; a row of another plugin shows "n/a".
std::string table(const Table1Results& r, const Window& window, bool with_actpu) {
  const Table1Options& o = r.options;
  TextStream md;
  md << "| Δ (s) | algorithm |";
  for (const auto& n : o.noises) md << ' ' << n.label << " |";
  md << "\n|---|---|";
  for (std::size_t w = 0; w < o.noises.size(); ++w) md << "---|";
  md << "\n";
  for (std::size_t d = 0; d < o.dts.size(); ++d)
    for (std::size_t s = 0; s < o.methods.size(); ++s) {
      const std::string& label = o.methods[s].label;
      md << "| " << o.dts[d] << " | " << label << " |";
      for (std::size_t w = 0; w < o.noises.size(); ++w) {
        const Table1Cell& c = r.cells[d][s][w];
        md << " **" << sci(c.mssre(window)) << "**";
        if (with_actpu) md << " (" << sci(c.summary.actpu, 2) << ")";
        md << " <br> paper " << sci(table1_paper_mssre(label, o.dts[d], o.noises[w].key));
        if (with_actpu)
          md << " (" << sci(table1_paper_actpu(label, o.dts[d], o.noises[w].key), 2) << ")";
        md << " |";
      }
      md << "\n";
    }
  return md.str();
}

// The strict local minima of σ_min(P(t)) below kNearSingular: where P(t) nears singularity.
std::vector<std::size_t> near_singular(const Table1Results& r) {
  std::vector<std::size_t> at;
  for (std::size_t k = 1; k + 1 < r.sigma_min.size(); ++k)
    if (r.sigma_min[k] < kNearSingular && r.sigma_min[k] < r.sigma_min[k - 1] &&
        r.sigma_min[k] <= r.sigma_min[k + 1])
      at.push_back(k);
  return at;
}

// "O(Δ²)" for a measured order within kOrder of 2, else "O(Δ^1.62)".
std::string order_text(double p) {
  static const char* const names[] = {"O(1)", "O(Δ)", "O(Δ²)", "O(Δ³)"};
  const long q = std::lround(p);
  if (q >= 0 && q <= 3 && std::abs(p - static_cast<double>(q)) <= kOrder) return names[q];
  TextStream s;
  s << std::setprecision(3) << "O(Δ^" << p << ")";
  return s.str();
}

std::string times_text(std::size_t n) {
  if (n == 1) return "once";
  if (n == 2) return "twice";
  return std::to_string(n) + " times";
}

// Where and why our numbers differ from the paper's; every number and verdict is computed here.
std::string explanation(const Table1Results& r) {
  const Table1Options& o = r.options;
  const Window& A = o.steady_state;
  const Window& B = o.well_conditioned;
  const double gain = o.gain;
  const double sqrt_m = std::sqrt(static_cast<double>(r.rows));
  const double coarse = o.dts[0], fine = o.dts[1];
  auto cell = [&](std::size_t d, const char* label, const char* noise) -> const Table1Cell& {
    return r.cell(d, label, noise);
  };
  auto v = [&](std::size_t d, const char* label, const char* noise, const Window& w) {
    return cell(d, label, noise).mssre(w);
  };
  auto paper = [&](std::size_t d, const char* label, const char* noise) {
    return table1_paper_mssre(label, o.dts[d], noise);
  };
  auto level_of = [&](const char* key) {
    for (const auto& n : o.noises)
      if (n.key == key) return n;
    return o.noises.front();
  };
  const double level = level_of("constant").level;  // ω = 200
  const Table1Noise linear = level_of("linear");    // ω = λ(t + 1)
  const double lambda = linear.slope;

  double actpu_ratio_min = 1e300, actpu_ratio_max = 0;
  for (std::size_t d = 0; d < o.dts.size(); ++d)
    for (const char* rule : {"MNI", "ZNN", "NRI"})
      for (const auto& n : o.noises) {
        const double ratio = table1_paper_actpu(rule, o.dts[d], n.key) /
                             r.cell(d, rule, n.key.c_str()).summary.actpu;
        actpu_ratio_min = std::min(actpu_ratio_min, ratio);
        actpu_ratio_max = std::max(actpu_ratio_max, ratio);
      }

  const std::vector<std::size_t> dips = near_singular(r);
  TextStream dip_text;
  dip_text << std::setprecision(3);
  for (std::size_t i = 0; i < dips.size(); ++i) {
    const std::size_t k = dips[i];
    dip_text << (i == 0                 ? "at t ≈ "
                 : i + 1 == dips.size() ? ", and again near t ≈ "
                                        : ", near t ≈ ")
             << r.sigma_t[k];
    if (i == 0)
      dip_text << ", where 1 + sin t = 0 zeroes P₁₁ (t = 3π/2), σ_min(P) falls to "
               << sci(r.sigma_min[k], 2);
    else
      dip_text << " (" << sci(r.sigma_min[k], 2) << ")";
  }

  const double mni_ratio = v(0, "MNI", "zero", B) / v(1, "MNI", "zero", B);
  const double nri_ratio = v(0, "NRI", "zero", B) / v(1, "NRI", "zero", B);
  const double step_ratio = coarse / fine;
  const bool orders = std::abs(std::log(mni_ratio) / std::log(step_ratio) - 2) <= kOrder &&
                      std::abs(std::log(nri_ratio) / std::log(step_ratio) - 1) <= kOrder;
  const bool mni_unchanged = agrees(v(1, "MNI", "constant", B), v(1, "MNI", "zero", B), kSame);

  const double znn_offset = coarse * level * sqrt_m / gain;  // ZNN's constant-noise offset
  const double unit_offset = coarse * level * sqrt_m;        // the same for η = 1
  const double znn_over_paper = v(0, "ZNN", "constant", B) / paper(0, "ZNN", "constant");
  const bool paper_unit_gain = agrees(paper(0, "ZNN", "constant"), unit_offset, kOffset) &&
                               !agrees(paper(0, "ZNN", "constant"), znn_offset, kOffset);
  const double mni_linear_order =
      measured_order(coarse, v(0, "MNI", "linear", B), fine, v(1, "MNI", "linear", B));
  const double theorem3 = lambda * coarse * sqrt_m / gain;  // λΔ/ϑ·√m, the paper's Theorem 3
  const bool table_contradicts = !agrees(paper(0, "MNI", "linear"), theorem3, 0.5);
  const bool random_agrees =
      agrees(v(0, "MNI", "random", B), paper(0, "MNI", "random"), kRandomSize);

  // The rules with the smallest and the largest median ACTPU.
  std::string fastest, slowest;
  double fast = 1e300, slow = 0.0;
  for (const char* rule : {"MNI", "ZNN", "NRI"}) {
    const double a = r.median_actpu(rule);
    if (a < fast) fast = a, fastest = rule;
    if (a > slow) slow = a, slowest = rule;
  }

  TextStream x;
  x << std::setprecision(3);
  x << "## Where our numbers differ from the paper's, and why\n\n"
    << "1. **The window.** The paper gives t ∈ [0, " << o.tf << ") and a \"steady state\" but no "
    << "window. P(t) nears singularity " << times_text(dips.size()) << ": " << dip_text.str()
    << " (figure below). The solution x*(t) moves fast there and "
    << "every method's residual spikes, so over " << window_text(A)
    << " the maximum is set by those "
    << "instants (MNI, zero noise, Δ = " << coarse << ": " << sci(v(0, "MNI", "zero", A))
    << "; over " << window_text(B) << ": " << sci(v(0, "MNI", "zero", B))
    << "). The paper's zero-noise "
    << "values are of the size of our residual on the well-conditioned part " << window_text(B)
    << " (MNI " << sci(v(0, "MNI", "zero", B)) << " vs " << sci(paper(0, "MNI", "zero")) << ", NRI "
    << sci(v(0, "NRI", "zero", B)) << " vs " << sci(paper(0, "NRI", "zero"))
    << "), so we report both windows; without the paper's traces we cannot tell which window it "
       "used.\n"
    << "2. **Orders are " << (orders ? "confirmed" : "not confirmed")
    << ".** Going from Δ = " << coarse << " to " << fine << " divides our zero-noise MSSRE on "
    << window_text(B) << " by " << mni_ratio << " for MNI (O(Δ²); paper "
    << paper(0, "MNI", "zero") / paper(1, "MNI", "zero") << ") and by " << nri_ratio
    << " for NRI (O(Δ); paper " << paper(0, "NRI", "zero") / paper(1, "NRI", "zero")
    << "). Constant noise "
    << (mni_unchanged ? "leaves MNI unchanged to rounding" : "changes MNI's MSSRE") << " ("
    << sci(v(1, "MNI", "constant", B)) << " with ω = " << level << " against "
    << sci(v(1, "MNI", "zero", B)) << " without, Δ = " << fine << ").\n"
    << "3. **ZNN is " << std::setprecision(2) << znn_over_paper << std::setprecision(3)
    << "× the paper's under noise.** With Δ·ω in the bracket, ZNN's "
    << "error obeys e_{k+1} = (1 − η) e_k − Δ ω_k + O(Δ²), whose constant-noise offset is "
    << "Δ·" << level << "·√m/η = " << sci(znn_offset) << " at Δ = " << coarse << "; we measure "
    << sci(v(0, "ZNN", "constant", B)) << ". The paper's " << sci(paper(0, "ZNN", "constant"))
    << " is Δ·" << level << "·√m = " << sci(unit_offset) << ", the offset for η = 1";
  if (!r.znn_unit_gain.empty())
    x << ", and our diagnostic run with η = 1 gives " << sci(r.znn_unit(0, "constant").mssre(B))
      << " (zero noise: " << sci(r.znn_unit(0, "zero").mssre(B)) << ", paper "
      << sci(paper(0, "ZNN", "zero")) << "; with η = " << gain << ": "
      << sci(v(0, "ZNN", "zero", B)) << ")";
  x << ". The paper's ZNN column "
    << (paper_unit_gain ? "is consistent with η = 1 (or with noise scaled by η), not with"
                        : "is not explained by η = 1 either, nor by")
    << " the η = " << gain << " its text states; we keep η = " << gain
    << " in the main table, as the text says.\n"
    << "4. **MNI under linear noise is " << order_text(mni_linear_order)
    << ", not O(Δ).** Differencing MNI's error recursion "
    << "removes the constant part v and leaves Δ(ω_k − ω_{k−1}) = λΔ², so the offset is "
    << "λΔ²√m/ϑ: " << sci(lambda * coarse * coarse * sqrt_m / gain) << " at Δ = " << coarse
    << " (ours " << sci(v(0, "MNI", "linear", B)) << ", paper " << sci(paper(0, "MNI", "linear"))
    << ": " << comparison_text(v(0, "MNI", "linear", B), paper(0, "MNI", "linear"), kAgree)
    << ") and " << sci(lambda * fine * fine * sqrt_m / gain) << " at Δ = " << fine << " (ours "
    << sci(v(1, "MNI", "linear", B)) << ", paper " << sci(paper(1, "MNI", "linear")) << ", "
    << comparison_text(v(1, "MNI", "linear", B), paper(1, "MNI", "linear"), kAgree)
    << "). The paper's Theorem 3 value λ/(βΔ) = λΔ/ϑ would be " << sci(theorem3)
    << " at Δ = " << coarse << ", which its own table "
    << (table_contradicts ? "contradicts" : "bears out")
    << "; docs/noise.md derives the offset for the implemented rule.\n"
    << "5. **NRI and ZNN under linear noise grow with t**, so their maximum is taken at the end of "
    << "the window: Δ·" << lambda << "·(t + 1)·√m at t = " << A.t_end << " is "
    << sci(coarse * lambda * (A.t_end + 1) * sqrt_m) << " (paper NRI "
    << sci(paper(0, "NRI", "linear")) << "); ours over " << window_text(A) << " is "
    << sci(v(0, "NRI", "linear", A)) << ", the near-singular episode adding to the noise.\n"
    << "6. **Random noise** is drawn independently per component and sample (counter-based, "
       "seeded), "
    << "so single maxima differ from the paper's draw; the sizes "
    << (random_agrees ? "agree" : "differ") << " (MNI, Δ = " << coarse << ": ours "
    << sci(v(0, "MNI", "random", B)) << ", paper " << sci(paper(0, "MNI", "random")) << ").\n"
    << "7. **ACTPU.** Our updates take " << sci(fast, 2) << " s (" << fastest << ") to "
    << sci(slow, 2) << " s (" << slowest << ") per update, the median over each rule's cells, "
    << "with the `" << o.backend << "` backend, " << actpu_ratio_min << "× to " << actpu_ratio_max
    << "× faster than the paper's MATLAB-era figures, "
    << "on " << report::machine_text() << ". Timing the ACTPU of single runs is noisy on a shared "
    << "machine; bench/ measures the per-update cost with Google Benchmark against a baseline.\n";
  return x.str();
}

report::DataTable trace_table(const Table1Cell& cell) {
  report::DataTable t{{"k", "t", "residual"}, {}};
  for (const Sample& s : cell.trace) t.add_row({static_cast<double>(s.k), s.t, s.residual});
  return t;
}

std::vector<report::Figure> figures(const Table1Results& r) {
  const Table1Options& o = r.options;
  std::vector<report::Figure> out;
  report::Figure sigma = report::make_figure("table1-sigma.png", "singular values of P(t)",
                                             "singular values", 1, 640, 480);
  report::DataTable values{{"t", "sigma_min", "sigma_max"}, {}};
  for (std::size_t k = 0; k < r.sigma_t.size(); ++k)
    values.add_row({r.sigma_t[k], r.sigma_min[k], r.sigma_max[k]});
  sigma.data["sigma"] = values;
  report::Plot p;
  p.title = "P(t) of seed 000 Section IV, m = " + std::to_string(r.rows) +
            ", n = " + std::to_string(r.cols);
  p.ylabel = "σ";
  p.log_y = true;
  p.key = "top right";
  p.series = {{"sigma", "σ_{min}(P(t))", "1", "2", "", "lines lw 2"},
              {"sigma", "σ_{max}(P(t))", "1", "3", "", "lines lw 2"}};
  sigma.plots.push_back(p);
  out.push_back(sigma);

  for (std::size_t w = 0; w < o.noises.size(); ++w) {
    report::Figure f = report::make_figure(
        "table1-" + o.noises[w].key + ".png", o.noises[w].figure + ": " + o.noises[w].label,
        o.noises[w].figure, static_cast<int>(o.dts.size()), 640, 480);
    for (std::size_t d = 0; d < o.dts.size(); ++d) {
      report::Plot panel;
      panel.title = "Δ = " + number_text(o.dts[d]) + " s";
      panel.ylabel = "||e_k||_2";
      panel.log_y = true;
      panel.key = "top right";
      for (std::size_t s = 0; s < o.methods.size(); ++s) {
        const std::string name = number_text(o.dts[d]) + "-" + o.methods[s].label;
        f.data[name] = trace_table(r.cells[d][s][w]);
        panel.series.push_back({name, o.methods[s].label, "2", "3", "", "lines lw 2"});
      }
      f.plots.push_back(panel);
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace

report::Report render_table1(const Table1Results& r, const std::vector<Claim>& claims) {
  const Table1Options& o = r.options;
  const std::vector<report::Figure> figs = figures(r);
  const Window& A = o.steady_state;
  const Window& B = o.well_conditioned;

  TextStream csv, console;
  csv << "dt,stepper,noise,mssre_steady,mssre_well_conditioned,paper_mssre,actpu_s,paper_actpu_s,"
         "status,iterations_per_update\n";
  csv.precision(10);
  for (std::size_t d = 0; d < o.dts.size(); ++d)
    for (std::size_t s = 0; s < o.methods.size(); ++s)
      for (std::size_t w = 0; w < o.noises.size(); ++w) {
        const Table1Cell& c = r.cells[d][s][w];
        const std::string& label = o.methods[s].label;
        const std::string& key = o.noises[w].key;
        csv << o.dts[d] << ',' << o.methods[s].stepper << ',' << key << ',' << c.mssre(A) << ','
            << c.mssre(B) << ',' << table1_paper_mssre(label, o.dts[d], key) << ','
            << c.summary.actpu << ',' << table1_paper_actpu(label, o.dts[d], key) << ','
            << to_string(c.summary.status) << ',' << iterations_per_update(c.summary) << '\n';
      }

  console << "Seed 000 Table I, theta = eta = " << o.gain << ": MSSRE over " << window_text(A)
          << " | over " << window_text(B) << " | paper\n";
  for (std::size_t d = 0; d < o.dts.size(); ++d)
    for (std::size_t s = 0; s < o.methods.size(); ++s) {
      console << "dt=" << std::setw(5) << o.dts[d] << " " << std::setw(3) << o.methods[s].label;
      for (std::size_t w = 0; w < o.noises.size(); ++w) {
        const Table1Cell& c = r.cells[d][s][w];
        console << " | " << sci(c.mssre(A)) << " " << sci(c.mssre(B)) << " "
                << sci(table1_paper_mssre(o.methods[s].label, o.dts[d], o.noises[w].key));
      }
      console << "\n";
    }

  // Closed-form steady-state offsets of the noise under Δ·ω injection (docs/noise.md).
  const double sqrt_m = std::sqrt(static_cast<double>(r.rows));
  double level = 0.0, lambda = 0.0;
  for (const auto& n : o.noises) {
    if (n.key == "constant") level = n.level;
    if (n.key == "linear") lambda = n.slope;
  }
  const std::size_t znn = index_of(o, "ZNN");
  TextStream md;
  md << report_head("table1", "Seed 000 Table I and Figs. 3–6, reproduced", claims)
     << "Problem: the " << r.rows << "×" << r.cols << " system of seed 000 Section IV (`"
     << r.problem << "`), x₀ = 0, t ∈ [0, " << o.tf << "), ϑ = η = " << o.gain << ", backend `"
     << o.backend << "`, noise injected as Δ·ω inside the update's bracket (docs/noise.md), random "
     << "noise seed " << o.seed
     << ". Regenerate with `tvsolve reproduce table1 --out docs/results`.\n\n"
     << "## The paper's claims\n\n"
     << "Decided on the MSSRE over " << window_text(B) << " (item 1 below).\n\n"
     << claims_table(claims_of(claims, "")) << "\n"
     << "## MSSRE over the whole steady state, " << window_text(A) << ", with ACTPU (s)\n\n"
     << table(r, A, true) << "\n"
     << "## MSSRE before P(t) nears singularity, " << window_text(B) << "\n\n"
     << table(r, B, false) << "\n";
  if (!r.znn_unit_gain.empty()) {
    md << "## Diagnostic: ZNN with η = 1, " << window_text(B) << "\n\n"
       << "| Δ (s) |";
    for (const auto& n : o.noises) md << ' ' << n.label << " |";
    md << "\n|---|";
    for (std::size_t w = 0; w < o.noises.size(); ++w) md << "---|";
    md << "\n";
    for (std::size_t d = 0; d < o.dts.size(); ++d) {
      md << "| " << o.dts[d] << " |";
      for (std::size_t w = 0; w < o.noises.size(); ++w)
        md << " **" << sci(r.znn_unit_gain[d][w].mssre(B)) << "** <br> paper (η = " << o.gain
           << ") " << sci(table1_paper_mssre(o.methods[znn].label, o.dts[d], o.noises[w].key))
           << " |";
      md << "\n";
    }
    md << "\n";
  }
  md << "## Closed-form noise offsets for the implemented rules (Δ·ω injection, m = " << r.rows
     << ")\n\n"
     << "| Δ (s) | NRI, ω = " << level << ": Δ·" << level << "·√m | ZNN, ω = " << level << ": Δ·"
     << level << "·√m/η | MNI, ω = " << lambda << "(t+1): " << lambda << "·Δ²·√m/ϑ |\n"
     << "|---|---|---|---|\n";
  for (double dt : o.dts)
    md << "| " << dt << " | " << sci(dt * level * sqrt_m) << " | "
       << sci(dt * level * sqrt_m / o.gain) << " | " << sci(lambda * dt * dt * sqrt_m / o.gain)
       << " |\n";
  md << "\n"
     << explanation(r) << "\n"
     << baseline_section(r, claims) << "## Figures\n\n"
     << "Smallest and largest singular value of P(t) — read the residual curves against it:\n\n"
     << figure_links(figs);
  return make_report("table1", md.str(), csv.str(), console.str(), claims, figs);
}

}  // namespace tvsolve::experiments
