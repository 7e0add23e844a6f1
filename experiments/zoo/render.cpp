// The zoo's report. Every number in it is read from its own CSV (table.hpp), written first:
// the tables, the orders, the constant-noise verdicts, the fold, and the sentences of "What
// surprised" are all formatted from the parsed rows. The figures draw the runs' traces.
#include "tvsolve/experiments/zoo.hpp"

#include "table.hpp"

#include "tvsolve/c_locale.hpp"
#include "tvsolve/experiments/reporting.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/machine.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace tvsolve::experiments {
namespace {

using report::sci;
using namespace zoo;

std::string fixed2(double v) {
  if (std::isnan(v)) return "n/a";
  TextStream s;
  s << std::fixed << std::setprecision(2) << v;
  return s.str();
}

std::string dt_text(double dt) { return number_text(dt); }

std::string settings_text(const Config& c) {
  std::string out;
  for (const auto& [k, v] : c.entries()) out += " --set " + k + "=" + v;
  return out;
}

// A table's header row and separator: `lead` (its first columns, "| problem |") and a
// column per item's label.
template <class Items>
void header(TextStream& md, const char* lead, std::size_t lead_columns, const Items& items) {
  md << lead;
  for (const auto& item : items) md << ' ' << item.label << " |";
  md << "\n|";
  for (std::size_t c = 0; c < lead_columns + items.size(); ++c) md << "---|";
}

// MSSRE (ACTPU) per cell of one problem.
std::string cell_table(const ZooOptions& o, const Table& t, const ZooProblem& p) {
  TextStream md;
  header(md, "| Δ (s) | rule |", 2, o.noises);
  md << "\n";
  for (double dt : o.dts)
    for (const Method& m : o.methods) {
      md << "| " << dt_text(dt) << " | " << m.label << " |";
      for (const ZooNoise& n : o.noises) {
        const Row& r = t.cell(p.key, dt, m.label, n.key);
        md << ' ' << sci(r.mssre) << " (" << sci(r.actpu, 2) << ")";
        if (r.status != "completed") md << " " << r.status;
        md << " |";
      }
      md << "\n";
    }
  return md.str();
}

std::string order_table(const ZooOptions& o, const Table& t) {
  TextStream md;
  header(md, "| problem |", 1, o.methods);
  md << "\n| theory (linear f) |";
  for (const Method& m : o.methods) {
    const double q = theory_order(m.label);
    md << ' ' << (std::isnan(q) ? std::string("—") : number_text(q)) << " |";
  }
  md << "\n";
  for (const ZooProblem& p : o.problems) {
    md << "| `" << p.key << "` |";
    for (const Method& m : o.methods)
      md << ' ' << fixed2(fitted_order(t, p.key, m.label)) << " ("
         << fixed2(two_step_order(t, p.key, m.label, o.dts[0], o.dts[1])) << ") |";
    md << "\n";
  }
  return md.str();
}

std::string constant_table(const ZooOptions& o, const Table& t) {
  TextStream md;
  header(md, "| problem |", 1, o.methods);
  md << "\n| theory (linear f) |";
  for (const Method& m : o.methods)
    md << ' '
       << (m.label == kBaselineLabel ? "—"
           : theory_rejects(m.label) ? "rejects"
                                     : "does not")
       << " |";
  md << "\n";
  for (const ZooProblem& p : o.problems) {
    md << "| `" << p.key << "` |";
    for (const Method& m : o.methods) {
      if (p.key == kZooFoldProblem && m.label == kBaselineLabel) {
        md << " — (past the fold) |";  // its MSSRE is the residual where no solution exists
        continue;
      }
      std::string cell;
      for (double dt : o.dts) {
        const double ratio = t.cell(p.key, dt, m.label, "constant").mssre /
                             t.cell(p.key, dt, m.label, "zero").mssre;
        cell += (cell.empty() ? "" : " / ") +
                std::string(rejects_constant(t, p.key, m.label, dt) ? "**rejects**" : "no") +
                " ×" + significant(ratio, 3);
      }
      md << ' ' << cell << " |";
    }
    md << "\n";
  }
  return md.str();
}

std::string fold_table(const ZooOptions& o, const Table& t) {
  TextStream md;
  md << std::setprecision(4);
  header(md, "| Δ (s) | rule |", 2, o.noises);
  md << "\n";
  for (double dt : o.dts)
    for (const Method& m : o.methods) {
      md << "| " << dt_text(dt) << " | " << m.label << " |";
      for (const ZooNoise& n : o.noises) {
        const Row& r = t.cell(kZooFoldProblem, dt, m.label, n.key);
        md << ' ' << r.status << " t = " << r.end_t << ", λ = " << r.end_lambda << " |";
      }
      md << "\n";
    }
  return md.str();
}

// The sentences of "What surprised", each number read from the table.
std::string surprises(const ZooOptions& o, const Table& t) {
  TextStream x;
  x << std::setprecision(3);
  const double coarse = o.dts[0], fine = o.dts[1];
  int item = 0;
  const auto has = [&](const std::string& key) {
    for (const ZooProblem& p : o.problems)
      if (p.key == key) return true;
    return false;
  };
  if (has("matrix-inverse-zhang")) {
    const Row& a = t.cell("matrix-inverse-zhang", coarse, "MNI", "zero");
    const Row& b = t.cell("matrix-inverse-zhang", fine, "MNI", "zero");
    const Row& na = t.cell("matrix-inverse-zhang", coarse, "NSN", "zero");
    x << ++item << ". **MNI (and NSN) have no order on zhang's inverse.** MNI's zero-noise MSSRE is "
      << sci(a.mssre) << " at Δ = " << dt_text(coarse) << " and " << sci(b.mssre) << " at Δ = "
      << dt_text(fine) << ", fitted slope " << fixed2(fitted_order(t, "matrix-inverse-zhang", "MNI"))
      << " (NSN's " << sci(na.mssre) << " at Δ = " << dt_text(coarse)
      << "): round-off, not a Δ² term. A(t) = [sin t, cos t; −cos t, sin t] turns at constant "
      << "speed from one side and X* = Aᵀ, so Ȧ Ẋ* + A Ẍ* = 0 — the matrix form of Ṗẋ* + Pẍ*, "
      << "the integral rules' leading error term — and they track the classic example exactly. It is a "
      << "property of the family, not of the rule: ZNN's term Pẍ* stays (slope "
      << fixed2(fitted_order(t, "matrix-inverse-zhang", "ZNN")) << " there)";
    if (has("matrix-inverse-random"))
      x << ", and on the random family, A = Q_L(t) M0 Q_R(t)ᵀ turned from both sides, MNI's "
        << "slope is " << fixed2(fitted_order(t, "matrix-inverse-random", "MNI"));
    x << ". A comparison of rules on the classic 2×2 example alone would credit MNI with an "
      << "accuracy it has on no other problem.\n";
  }
  // The largest departure of a rule from its theory order, over the problems.
  {
    double worst = -1, slope = 0;
    std::string where, who;
    for (const ZooProblem& p : o.problems)
      for (const Method& m : o.methods) {
        const double q = theory_order(m.label);
        if (std::isnan(q) || p.key == "matrix-inverse-zhang") continue;
        const double s = fitted_order(t, p.key, m.label);
        if (!std::isnan(s) && std::abs(s - q) > worst)
          worst = std::abs(s - q), slope = s, where = p.key, who = m.label;
      }
    if (worst >= 0)
      x << ++item << ". **Away from zhang, the orders are the theory's"
        << (worst <= kOrder               ? std::string()
            : where == kZooFoldProblem    ? std::string(", but near the fold")
                                          : ", but on `" + where + "`")
        << ".** "
        << "Leaving zhang out, the largest departure of a fitted slope from the theory's order "
        << "is " << fixed2(worst) << ": " << who << " on `" << where << "`, " << fixed2(slope)
        << " against " << number_text(theory_order(who)) << "."
        << (where == kZooFoldProblem
                ? " bratu-classic's MSSRE is the worst residual before the stop, where u(t) "
                  "speeds up as λ nears the fold (u̇ ~ (λ* − λ)^(−1/2)): the expansion behind "
                  "the orders needs Δ small against the time left to the fold."
                : "")
        << "\n";
  }
  // Runs that noise threw off a nonlinear problem's solution (the fold's stops aside).
  for (const ZooProblem& p : o.problems) {
    if (p.linear || p.key == kZooFoldProblem) continue;
    std::vector<std::string> failed;
    bool integral_complete = true;
    for (const Row& r : t.rows)
      if (r.problem == p.key && r.part == "cell" && r.status != "completed") {
        if (theory_rejects(r.label)) integral_complete = false;
        TextStream f;
        f << std::setprecision(3) << r.label << " at Δ = " << dt_text(r.dt) << " under " << r.noise
          << " noise (`" << r.status << "` at t = " << r.end_t << ")";
        failed.push_back(f.str());
      }
    if (failed.empty()) continue;
    const Row& fine_znn = t.cell(p.key, fine, "ZNN", "constant");
    x << ++item << ". **Noise throws the rules that carry an offset off `" << p.key << "`.** "
      << list_text(failed) << ". A rule without the integral sum carries the disturbance as an "
      << "offset (ZNN's MSSRE under the constant noise is " << sci(fine_znn.mssre) << " at Δ = "
      << dt_text(fine) << ", growing with Δ); on a nonlinear f an offset of the solution's own "
      << "size leaves the region where Newton's step points to the root tracked."
      << (integral_complete ? " MNI and NSN, which carry none for the constant part, complete "
                              "every cell here."
                            : "")
      << "\n";
  }
  // Constant noise on the nonlinear problems, beyond the theorem's hypotheses.
  for (const ZooProblem& p : o.problems) {
    if (p.linear) continue;
    // The baseline runs bratu-classic past the fold, where its MSSRE is no tracking error.
    std::vector<std::string> rejecting;
    for (const Method& m : o.methods)
      if (!(p.key == kZooFoldProblem && m.label == kBaselineLabel) &&
          rejects_constant(t, p.key, m.label, coarse) && rejects_constant(t, p.key, m.label, fine))
        rejecting.push_back(m.label);
    x << ++item << ". **Constant noise on `" << p.key << "`, a nonlinear f, where §5 does not "
      << "apply:** " << (rejecting.empty() ? "no rule" : list_text(rejecting))
      << (rejecting.size() == 1 ? " rejects" : " reject") << " it at both Δ";
    if (theory_rejects("MNI")) {
      const double ra = t.cell(p.key, coarse, "MNI", "constant").mssre /
                        t.cell(p.key, coarse, "MNI", "zero").mssre;
      x << " (MNI's MSSRE ×" << significant(ra, 3) << " at Δ = " << dt_text(coarse) << ")";
    }
    x << ". The mechanism of §5 — the sum settling where it cancels a constant disturbance "
      << "inside the bracket — asks that the disturbance be constant, not that f be linear; "
      << "the proof is for linear f, the measurement goes further.\n";
  }
  if (has(kZooFoldProblem)) {
    for (const Method& m : o.methods) {
      if (m.label != kBaselineLabel) continue;
      const Row& z = t.cell(kZooFoldProblem, fine, m.label, "zero");
      x << ++item << ". **The baseline cannot see the fold coming.** `ceres` estimates no "
        << "σ_min(J), so it runs bratu-classic without the watch (fold_tol = 0): at Δ = "
        << dt_text(fine) << ", zero noise, it ends `" << z.status << "` at t = " << z.end_t
        << ", λ = " << z.end_lambda << ", past every watching rule's fold, with an MSSRE of "
        << sci(z.mssre) << " — the least-squares residual of an equation that has no solution "
        << "there. Solving each sample to convergence hides, rather than reports, that the "
        << "branch has ended. Its MSSRE on bratu-classic is that residual, no tracking error "
        << "(the constant-noise table leaves it out there).\n";
    }
    const Row& a = t.cell(kZooFoldProblem, coarse, "NRI", "zero");
    const Row& b = t.cell(kZooFoldProblem, fine, "NRI", "zero");
    // Noise moves the stop of the rules that carry an offset; the integral rules' stays.
    double most = -1, most_lambda = 0, clean_lambda = 0, integral = 0, stop_dt = 0;
    std::string who, noise;
    for (const Method& m : o.methods) {
      if (m.label == kBaselineLabel) continue;
      for (double dt : o.dts) {
        const Row& z = t.cell(kZooFoldProblem, dt, m.label, "zero");
        for (const ZooNoise& n : o.noises) {
          const Row& c = t.cell(kZooFoldProblem, dt, m.label, n.key);
          const double shift = std::abs(c.end_lambda - z.end_lambda);
          if (theory_rejects(m.label)) integral = std::max(integral, shift);
          if (shift > most)
            most = shift, most_lambda = c.end_lambda, clean_lambda = z.end_lambda, who = m.label,
            noise = n.label, stop_dt = dt;
        }
      }
    }
    x << ++item << ". **Noise moves the watch's stop, for the rules that carry an offset.** "
      << who << " at Δ = " << dt_text(stop_dt) << " under " << noise << " stops at λ = "
      << most_lambda << " against " << clean_lambda << " without noise: its iterate sits off "
      << "the branch by the noise's offset, and J there is not yet singular where J on the "
      << "branch is, so the run goes on past the branch's fold — the watch judges the J it has. MNI's and NSN's stops move by at most "
      << integral << " in λ over all noises: they carry no offset for the constant part, "
      << "and the linear noise's offset is O(Δ²).\n";
    x << ++item << ". **The fold is a property of J, not of the rule or Δ.** NRI stops at λ = "
      << a.end_lambda << " (Δ = " << dt_text(coarse) << ") and " << b.end_lambda << " (Δ = "
      << dt_text(fine) << "); the other watching rules within the spread of the fold claim "
      << "above, since each estimates σ_min of the same J at nearly the same u.\n";
  }
  return x.str();
}

report::DataTable trace_table(const ZooCell& c) {
  report::DataTable d{{"k", "t", "residual"}, {}};
  for (const Sample& s : c.trace) d.add_row({static_cast<double>(s.k), s.t, s.residual});
  return d;
}

std::vector<report::Figure> figures(const ZooResults& r, const Table& t) {
  const ZooOptions& o = r.options;
  std::vector<report::Figure> out;
  for (std::size_t p = 0; p < o.problems.size(); ++p) {
    const ZooProblem& zp = o.problems[p];
    report::Figure f = report::make_figure("zoo-" + zp.key + ".png", zp.key + " (" + zp.size + ")",
                                           zp.key, 3, 480, 360);
    for (const char* noise : {"zero", "constant"}) {
      std::size_t w = 0;
      while (o.noises[w].key != noise) ++w;
      report::Plot panel;
      panel.title = o.noises[w].label + ", Δ = " + dt_text(o.dts[0]) + " s";
      panel.ylabel = "||f(x_k, t_k)||_2";
      panel.log_y = true;
      panel.key = "top right";
      for (std::size_t s = 0; s < o.methods.size(); ++s) {
        const std::string name = std::string(noise) + "-" + o.methods[s].label;
        f.data[name] = trace_table(r.cells[p][0][s][w]);
        // The baseline dashed: without noise it is NRI's curve (both solve the last sample).
        panel.series.push_back({name, o.methods[s].label, "2", "3", "",
                                o.methods[s].label == kBaselineLabel ? "lines lw 2 dt 2"
                                                                     : "lines lw 2"});
      }
      f.plots.push_back(panel);
    }
    report::Plot ladder;
    ladder.title = "MSSRE against Δ, zero noise";
    ladder.xlabel = "Δ (s)";
    ladder.ylabel = "MSSRE";
    ladder.log_x = ladder.log_y = true;
    ladder.key = "bottom right";
    for (const Method& m : o.methods) {
      report::DataTable d{{"dt", "mssre"}, {}};
      for (const Row& row : t.zero_noise(zp.key, m.label)) d.add_row({row.dt, row.mssre});
      f.data["order-" + m.label] = d;
      ladder.series.push_back({"order-" + m.label, m.label, "1", "2", "",
                               m.label == kBaselineLabel ? "linespoints lw 2 dt 2"
                                                         : "linespoints lw 2"});
    }
    f.plots.push_back(ladder);
    out.push_back(f);
  }
  return out;
}

}  // namespace

report::Report render_zoo(const ZooResults& r, const std::vector<Claim>& claims) {
  const ZooOptions& o = r.options;
  const std::string csv = csv_of(r);
  const Table t = read_csv(csv);  // every number below is read from here
  const std::vector<report::Figure> figs = figures(r, t);
  const Window w = o.window();

  TextStream md, console;
  md << report_head("zoo", "The problem zoo: every rule on every problem", claims)
     << "NRI, ZNN, ZDT, MNI and NSN";
  for (const Method& m : o.methods)
    if (m.label == kBaselineLabel) md << ", and the `ceres` solve-to-convergence baseline,";
  md << " on each problem of the zoo (docs/zoo.md, docs/zoo-nonlinear.md) at Δ = "
     << dt_text(o.dts[0]) << " and " << dt_text(o.dts[1]) << " s under four noises, from the "
     << "problem's own initial state, t ∈ [0, " << o.tf << "); MSSRE is the largest ‖f(x_k, t_k)‖ "
     << "over t ∈ [" << w.t_begin << ", " << w.t_end << "), the second half; ACTPU the seconds per "
     << "update. ϑ = η = " << o.gain << " (MNI, ZNN, ZDT), NSN a1 = " << o.a1 << ", a2 = " << o.a2
     << "; backend `" << o.backend << "`; noise injected as Δ·ω (docs/noise.md), random noise "
     << "seed " << o.seed << ". The orders are fitted over the zero-noise runs at Δ = ";
  {
    std::vector<double> all = o.dts;
    all.insert(all.end(), o.ladder.begin(), o.ladder.end());
    std::sort(all.rbegin(), all.rend());
    std::vector<std::string> names;
    for (double d : all) names.push_back(dt_text(d));
    md << list_text(names);
  }
  md << ". Every number below is read back from [zoo.csv](zoo.csv), which the same command "
     << "writes. Regenerate with `tvsolve reproduce zoo --out docs/results` (scripts/reproduce.sh "
     << "runs it). Machine: " << report::machine_text() << ".\n\n"
     << "## The problems, at the sizes run\n\n"
     << "| name | as a run | size | unknowns |\n|---|---|---|---|\n";
  for (std::size_t p = 0; p < o.problems.size(); ++p) {
    const ZooProblem& zp = o.problems[p];
    md << "| `" << zp.key << "` | `--problem " << zp.problem << settings_text(zp.settings)
       << (zp.problem == kZooFoldProblem ? " --set ramp=" + number_text(o.tf) : std::string())
       << "` | " << zp.size << (zp.linear ? "" : ", nonlinear") << " | " << r.unknowns[p]
       << " |\n";
  }
  md << "\n## The theory's claims\n\n" << claims_table(claims_of(claims, ""), "the theory says")
     << "\n## Measured orders\n\n"
     << "The slope of log MSSRE over log Δ, zero noise, fitted over the Δ above (in brackets: "
     << "between Δ = " << dt_text(o.dts[0]) << " and " << dt_text(o.dts[1]) << " alone).\n\n"
     << order_table(o, t) << "\n"
     << "## Constant noise: theorem against measurement\n\n"
     << "\"rejects\": MSSRE under ω = c at most " << number_text(kRejectRatio)
     << " times the zero-noise MSSRE plus " << number_text(kRejectFloor)
     << "; ×: their ratio, at Δ = " << dt_text(o.dts[0]) << " / " << dt_text(o.dts[1])
     << ". The theorem (docs/theory.md §5) is for linear f.\n\n"
     << constant_table(o, t) << "\n";
  bool fold = false;
  for (const ZooProblem& p : o.problems) fold = fold || p.key == kZooFoldProblem;
  if (fold)
    md << "## The fold: where each rule stopped on bratu-classic\n\n"
       << "Status, t and λ of the last sample; `fold` (exit 9) is the watch stopping the run "
       << "(docs/zoo-nonlinear.md). `ceres` estimates no σ_min(J) and runs without the watch. "
       << "Past the fold there is no solution, so bratu-classic's MSSRE below is over the "
       << "samples before the stop.\n\n"
       << fold_table(o, t) << "\n";
  md << "## MSSRE and ACTPU per cell\n\n"
     << "Each cell: MSSRE (ACTPU in s), and the status where the run did not complete.\n\n";
  for (const ZooProblem& p : o.problems)
    md << "### " << p.key << "\n\n" << cell_table(o, t, p) << "\n";
  md << "## What surprised\n\n" << surprises(o, t) << "\n## Figures\n\n"
     << "Per problem: the residual at Δ = " << dt_text(o.dts[0])
     << " without noise and under the constant noise, and the zero-noise MSSRE against Δ.\n\n"
     << figure_links(figs);

  console << "zoo: " << o.problems.size() << " problems, " << o.methods.size() << " rules, "
          << o.dts.size() << " dt, " << o.noises.size() << " noises; orders (fitted):\n";
  for (const ZooProblem& p : o.problems) {
    console << "  " << std::setw(22) << std::left << p.key << std::right;
    for (const Method& m : o.methods)
      console << " " << m.label << " " << fixed2(fitted_order(t, p.key, m.label));
    console << "\n";
  }
  return make_report("zoo", md.str(), csv, console.str(), claims, figs);
}

}  // namespace tvsolve::experiments
