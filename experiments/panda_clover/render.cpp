// The Panda's report: the claims, the joint limits, the errors and the pen's
// height, the explanation (every number and verdict word computed), figures.
#include "tvsolve/experiments/panda_clover.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/experiments/reporting.hpp"

#include "tvsolve/report/files.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments {
namespace {

using report::sci;

const Level kLevels[] = {Level::Position, Level::Velocity};
const Eigen::IOFormat kList(4, Eigen::DontAlignCols, ", ", ", ");

std::string explanation(const PandaCloverResults& r) {
  const PandaCloverOptions& o = r.options;
  const double dt = o.dt, T = o.duration, root = std::sqrt(static_cast<double>(r.rows));
  const double lambda = 1.0 / T;
  // The last sample, t = T − Δ, follows the update at T − 2Δ; the velocity level sums them all.
  const double last_omega = (T - 2 * dt) / T;
  double omega_sum = 0.0;
  for (long k = 0; k < r.run(Level::Velocity, "NRI", true).summary.steps; ++k)
    omega_sum += k * dt / T;
  const double z_nri_pos = r.run(Level::Position, "NRI", true).final_offset.z();
  const double z_nri_vel = r.run(Level::Velocity, "NRI", true).final_offset.z();
  const double z_mni_pos = r.run(Level::Position, "MNI", true).final_offset.z();
  const double mni_pos = lambda * dt * dt * root / o.gain;  // in norm
  const double mni_vel = dt * dt * last_omega * root / o.gain;
  const bool below = mni_pos < max_error(r.run(Level::Position, "MNI", false), 0, T) &&
                     mni_vel < max_error(r.run(Level::Velocity, "MNI", false), 0, T);
  const double puma_omega = Puma560Options{}.noises[1].a;
  TextStream md;
  md << std::setprecision(3) << "\n## Why\n\n"
     << "- **NRI** passes the injected term straight through: e_{k+1} ≈ −Δ·ω_k in every row, "
        "so at the end the pen is Δ·ω = "
     << 1e3 * dt * last_omega << " mm low (position level; measured " << -1e3 * z_nri_pos
     << " mm) and the error is that times √" << r.rows
     << " plus NRI's one-sample lag. At velocity "
        "level the velocity error −Δ·ω_k is integrated into a drift of Δ²·Σω_k per row: "
     << 1e3 * dt * dt * omega_sum << " mm predicted, " << -1e3 * z_nri_vel
     << " mm measured (the rest is the zero-noise drift).\n"
     << "- **MNI** turns a ramp λt into a constant per-step difference λΔ² per row, and its "
        "accumulator leaves λΔ²/ϑ = "
     << sci(lambda * dt * dt / o.gain) << " m per row (" << sci(mni_pos)
     << " m in norm) at position level (measured: p_z − r_z = " << 1e3 * z_mni_pos
     << " mm at the end); at velocity level the joints integrate the offset of the velocity, "
        "Δ²·ω(t)·√"
     << r.rows << "/ϑ = " << sci(mni_vel) << " m at the end. "
     << (below ? "Both are below its zero-noise tracking error, which therefore dominates (table "
                 "above).\n"
               : "They are not below its zero-noise tracking error in both forms (table above).\n")
     << "- The noise here is small: the ramp reaches " << lambda * T
     << " where seed 000's PUMA noises are " << puma_omega
     << ", so MNI's start-up transient is negligible and the seed's contrast between MNI and NRI "
        "shows plainly.\n\n";
  return md.str();
}

std::vector<report::Figure> figures(const PandaCloverResults& r) {
  const PandaCloverOptions& o = r.options;
  auto s = [](int v) { return std::to_string(v); };
  const TrajectoryColumns col{static_cast<int>(r.lower.size())};
  auto name = [&](int f, std::size_t m) { return o.methods[m].label + "-" + key_of(kLevels[f]); };
  report::Figure paths = report::make_figure("panda-clover-paths.png",
                                             "Fig. 11: the four-leaf clover", "paths", 2, 420, 440);
  report::Figure errors =
      report::make_figure("panda-clover-error.png", "ω = kΔ/T", "errors", 2, 480, 380);
  report::Figure joints = report::make_figure(
      "panda-clover-joints.png", "ω = kΔ/T: joint angles within their limits (0 and 1)", "joints",
      2, 480, 380);
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      paths.data[name(f, m)] = errors.data[name(f, m)] = joints.data[name(f, m)] =
          r.runs[f][m][1].trajectory;

  const std::size_t mni = method_index(o.methods, "MNI", "panda-clover");
  for (int f = 0; f < 2; ++f) {
    report::Plot p;
    p.title = std::string("ω = kΔ/T, ") + to_string(kLevels[f]) + ": path on the desk (m)";
    p.xlabel = "x (m)";
    p.ylabel = "y (m)";
    p.equal_axes = true;
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      p.series.push_back({name(f, m), o.methods[m].label, s(col.actual(0)), s(col.actual(1)), "",
                          m == mni ? "lines lc rgb '#d62728'" : "lines lc rgb '#2ca02c'"});
    p.series.push_back({name(f, mni), "desired", s(col.desired(0)), s(col.desired(1)), "",
                        "lines lw 2 lc rgb '#1f77b4'"});
    paths.plots.push_back(p);
  }

  report::Plot error, height;
  error.title = "position error (m)";
  error.log_y = true;
  height.title = "pen height above the desired plane, p_z − r_z (mm)";
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m) {
      const std::string label = o.methods[m].label + ", " + to_string(kLevels[f]);
      error.series.push_back({name(f, m), label, "2", "3", "", "lines lw 2"});
      height.series.push_back({name(f, m), label, "2",
                               "(1000*($" + s(col.actual(2)) + " - $" + s(col.desired(2)) + "))",
                               "", "lines lw 2"});
    }
  errors.plots = {error, height};

  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m) {
      report::Plot p;
      p.title =
          o.methods[m].label + ", " + to_string(kLevels[f]) + ": (q − q_{min})/(q_{max} − q_{min})";
      p.yrange = "[-0.05:1.05]";
      for (Eigen::Index j = 0; j < r.lower.size(); ++j) {
        TextStream y;
        y.precision(10);
        y << "(($" << col.angle(static_cast<int>(j)) << " - (" << r.lower[j] << "))/("
          << r.upper[j] - r.lower[j] << "))";
        p.series.push_back(
            {name(f, m), "q_" + s(static_cast<int>(j) + 1), "2", y.str(), "", "lines lw 2"});
      }
      p.series.push_back({"", "limits", "", "0", "", "lines lc rgb 'gray50'"});
      p.series.push_back({"", "", "", "1", "", "lines lc rgb 'gray50'"});
      joints.plots.push_back(p);
    }
  return {paths, errors, joints};
}

}  // namespace

report::Report render_panda_clover(const PandaCloverResults& r, const std::vector<Claim>& claims) {
  const PandaCloverOptions& o = r.options;
  const double T = o.duration;
  const std::vector<report::Figure> figs = figures(r);
  std::vector<std::pair<std::string, const TrackingRun*>> labelled;
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      for (int n = 0; n < 2; ++n)
        labelled.emplace_back(
            o.methods[m].label + " " + key_of(kLevels[f]) + " " + kPandaNoiseKeys[n],
            &r.runs[f][m][n]);
  TextStream md;
  md << std::setprecision(3);
  md << report_head(
            "panda-clover",
            "Seed 000 Section V-B (Fig. 11) in simulation: the Panda draws a four-leaf clover",
            claims)
     << "Problem `panda-clover` (docs/robots.md): Franka Emika Panda from its ready pose, the "
        "flange tracks a four-leaf clover of a = "
     << r.path_scale << " m (" << number_text(r.path.extent.x(), 2) << " × "
     << number_text(r.path.extent.y(), 2) << " m) in the horizontal plane, the desk, in T = " << T
     << " s, starting and ending at rest; Δ = " << o.dt << " s, t ∈ [0, " << T
     << "), ϑ = " << o.gain << ", backend `" << o.backend
     << "`. The seed ran this on the physical robot and gives no numbers; its noise "
        "ω = kΔ/T we read as the sample index k times Δ/T, i.e. ω(t_k) = t_k/T, a ramp from 0 "
        "to 1 in every row (`"
     << r.ramp << "`). Injected as Δ·ω (docs/noise.md) that is at most " << o.dt
     << " m per step and row. Both formulations run (docs/robots.md, \"The reproductions: which "
        "formulation, and why\"); the seed's experiment used its velocity-level (30). Regenerate "
        "with `tvsolve reproduce panda-clover --out docs/results`."
     << urdf_note(o.urdf) << "\n\n"
     << "## The paper's claims\n\n"
     << claims_table(claims) << "\n"
     << limits_text(labelled) << " Franka's limits: q_min = [" << r.lower.transpose().format(kList)
     << "], q_max = [" << r.upper.transpose().format(kList) << "] rad.\n\n"
     << "## Position error (m), max over t ∈ [0, " << T << ")\n\n"
     << "| method | form | zero noise | ω = kΔ/T | pen height at the end, ω = kΔ/T |\n"
        "|---|---|---|---|---|\n";
  for (std::size_t m = 0; m < o.methods.size(); ++m)
    for (int f = 0; f < 2; ++f)
      md << "| " << o.methods[m].label << " | " << to_string(kLevels[f]) << " | "
         << error_text(r.runs[f][m][0], 0, T) << " | **" << error_text(r.runs[f][m][1], 0, T)
         << "** | " << 1e3 * r.runs[f][m][1].final_offset.z() << " mm |\n";
  md << explanation(r) << "## Figures\n\n" << figure_links(figs);

  TextStream csv, console;
  csv << "form,method,noise,max_error,final_z_error,limit_margin,status\n";
  csv.precision(10);
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      for (int n = 0; n < 2; ++n) {
        const TrackingRun& run = r.runs[f][m][n];
        csv << key_of(kLevels[f]) << ',' << o.methods[m].stepper << ',' << kPandaNoiseKeys[n] << ','
            << max_error(run, 0, T) << ',' << (n == 1 ? run.final_offset.z() : 0.0) << ','
            << run.limit_margin << ',' << to_string(run.summary.status) << '\n';
        console << std::setw(8) << key_of(kLevels[f]) << ' ' << o.methods[m].label << ' '
                << std::setw(4) << kPandaNoiseKeys[n] << "  max error " << error_text(run, 0, T)
                << "  joint-limit margin " << run.limit_margin << " rad\n";
      }
  return make_report("panda-clover", md.str(), csv.str(), console.str(), claims, figs);
}

}  // namespace tvsolve::experiments
