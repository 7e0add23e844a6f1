// `tvsolve reproduce panda-clover`: seed 000 Section V-B (Fig. 11) in simulation —
// the Franka Panda draws a four-leaf clover on a desk under the linear noise
// ω = kΔ/T, driven by MNI and by NRI, at position and at velocity level, with
// the joint limits watched.
#include "commands.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "reproduce_tracking.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/tracking.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace tvsolve::cli {
namespace {

constexpr double kDt = 0.01;
constexpr double kT = 5.0;
constexpr double kGain = 0.25;      // ϑ
constexpr double kTolerated = 1.5;  // MNI "tolerates" the noise: error at most this × noise-free

const NamedStepper kMethods[] = {{"MNI", "mni"}, {"NRI", "nri"}};
enum { MNI, NRI };
const Formulation kForms[] = {Formulation::Position, Formulation::Velocity};
const char* const kFormKeys[] = {"position", "velocity"};
enum { POS, VEL };
// ω = kΔ/T = t_k/T: a ramp from 0 to 1 over the task, linear:λ = 1/T, v = 0.
const char* const kNoiseKeys[] = {"zero", "ramp"};
const std::string kRamp = "linear:0.2,0";
static_assert(kT == 5.0, "kRamp is linear:1/T,0");
enum { ZERO, RAMP };

struct Results {
  TrackingRun runs[2][2][2];  // [form][method][noise]
  double z_error[2][2] = {};  // [form][method]: p_z − r_z at the last sample, ramp noise
};

double whole(const TrackingRun& r) { return max_error(r, 0.0, kT); }

std::vector<Claim> claims(const Results& r) {
  std::vector<Claim> out;
  std::ostringstream ours;
  ours << "max error over t ∈ [0, 5): position level " << error_text(r.runs[POS][MNI][RAMP], 0, kT)
       << ", velocity level " << error_text(r.runs[VEL][MNI][RAMP], 0, kT);
  ours << " (zero noise: " << error_text(r.runs[POS][MNI][ZERO], 0, kT) << " and "
       << error_text(r.runs[VEL][MNI][ZERO], 0, kT) << ")";
  bool tolerated = true;
  double nri_over_mni = 1e300;  // how much larger NRI's error is, in the form where it is least
  for (int f = 0; f < 2; ++f) {
    tolerated =
        tolerated && whole(r.runs[f][MNI][RAMP]) <= kTolerated * whole(r.runs[f][MNI][ZERO]);
    nri_over_mni =
        std::min(nri_over_mni, whole(r.runs[f][NRI][RAMP]) / whole(r.runs[f][MNI][RAMP]));
  }
  out.push_back({"Under ω = kΔ/T, MNI draws the clover with a tiny position error (Fig. 11a)",
                 ours.str(), tolerated ? Verdict::Confirmed : Verdict::NotConfirmed,
                 tolerated
                     ? "the noise adds next to nothing to MNI's noise-free error; at velocity "
                       "level that error is the O(Δ) drift of integrating the joints"
                     : "the noise raises MNI's error by more than half"});

  ours.str("");
  ours << std::setprecision(3) << "max error: position level "
       << error_text(r.runs[POS][NRI][RAMP], 0, kT) << ", velocity level "
       << error_text(r.runs[VEL][NRI][RAMP], 0, kT) << "; the pen ends "
       << -1e3 * r.z_error[POS][NRI] << " mm (position level) and " << -1e3 * r.z_error[VEL][NRI]
       << " mm (velocity level) below the desk's surface";
  const bool pressed = r.z_error[POS][NRI] < 0 && r.z_error[VEL][NRI] < 0;
  out.push_back(
      {"NRI's position error is too large: the pen presses on the desk, the robot's "
       "reflex aborts the motion (Fig. 11b)",
       ours.str(), nri_over_mni > 5 && pressed ? Verdict::Partly : Verdict::NotConfirmed,
       "the error is at least " + sci(nri_over_mni, 2) + " times MNI's in the same form" +
           (pressed ? " and drives the pen into the desk" : "") +
           "; a simulation has no contact force and no reflex to abort"});
  return out;
}

const Eigen::IOFormat kList(4, Eigen::DontAlignCols, ", ", ", ");

std::string report(const Results& r, const ReproduceArgs& a, const SerialChain& chain) {
  std::ostringstream md;
  md << std::setprecision(3);
  md << generated_banner("panda-clover") << "# Seed 000 Section V-B (Fig. 11) in simulation: the Panda draws a four-leaf clover\n\n";
  const std::vector<Claim> c = claims(r);
  std::vector<std::pair<std::string, const TrackingRun*>> labelled;
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 2; ++m)
      for (int n = 0; n < 2; ++n)
        labelled.emplace_back(
            std::string(kMethods[m].label) + " " + kFormKeys[f] + " " + kNoiseKeys[n],
            &r.runs[f][m][n]);
  md << status_line(c) << "\n\n"
     << "Problem `panda-clover` (docs/robots.md): Franka Emika Panda from its ready pose, the "
        "flange tracks a four-leaf clover of a = 0.1 m (0.2 × 0.2 m) in the horizontal plane, "
        "the desk, in T = 5 s, starting and ending at rest; Δ = "
     << kDt << " s, t ∈ [0, 5), ϑ = " << kGain << ", backend `" << a.backend
     << "`. The seed ran this on the physical robot and gives no numbers; its noise "
        "ω = kΔ/T we read as the sample index k times Δ/T, i.e. ω(t_k) = t_k/T, a ramp from 0 "
        "to 1 in every row (`"
     << kRamp << "`). Injected as Δ·ω (docs/noise.md) that is at most " << kDt
     << " m per step and row. Both formulations run (docs/robots.md, \"The reproductions: which "
        "formulation, and why\"); "
        "the seed's experiment used its velocity-level (30). Regenerate with "
        "`tvsolve reproduce panda-clover --out docs/results`.\n\n"
     << "## The paper's claims\n\n"
     << claims_table(c) << "\n"
     << limits_text(labelled) << " Franka's limits: q_min = [" << chain.lower_limits().transpose().format(kList)
     << "], q_max = [" << chain.upper_limits().transpose().format(kList) << "] rad.\n\n"
     << "## Position error (m), max over t ∈ [0, 5)\n\n"
     << "| method | form | zero noise | ω = kΔ/T | pen height at the end, ω = kΔ/T |\n"
        "|---|---|---|---|---|\n";
  for (int m = 0; m < 2; ++m)
    for (int f = 0; f < 2; ++f)
      md << "| " << kMethods[m].label << " | " << to_string(kForms[f]) << " | "
         << error_text(r.runs[f][m][ZERO], 0, kT) << " | **"
         << error_text(r.runs[f][m][RAMP], 0, kT) << "** | " << 1e3 * r.z_error[f][m] << " mm |\n";
  const double root3 = std::sqrt(3.0);
  const double lambda = 1.0 / kT;
  // The last sample, t = T − Δ, follows the update at T − 2Δ; the velocity level sums them all.
  const double last_omega = (kT - 2 * kDt) / kT;
  double omega_sum = 0.0;
  for (long k = 0; k < r.runs[VEL][NRI][RAMP].summary.steps; ++k) omega_sum += k * kDt / kT;
  md << "\n## Why\n\n"
     << "- **NRI** passes the injected term straight through: e_{k+1} ≈ −Δ·ω_k in every row, "
        "so at the end the pen is Δ·ω = "
     << 1e3 * kDt * last_omega << " mm low (position level; measured " << -1e3 * r.z_error[POS][NRI]
     << " mm) and the error is that times √3 plus NRI's one-sample lag. At velocity level the "
        "velocity error −Δ·ω_k is integrated into a drift of Δ²·Σω_k per row: "
<< 1e3 * kDt * kDt * omega_sum << " mm predicted, " << -1e3 * r.z_error[VEL][NRI]
     << " mm measured (the rest is the zero-noise drift).\n"
     << "- **MNI** turns a ramp λt into a constant per-step difference λΔ² per row, and its "
        "accumulator leaves λΔ²/ϑ = "
     << sci(lambda * kDt * kDt / kGain) << " m per row (" << sci(lambda * kDt * kDt * root3 / kGain)
     << " m in norm) at position level (measured: p_z − r_z = " << 1e3 * r.z_error[POS][MNI]
     << " mm at the end); at velocity level the joints integrate the offset of the velocity, "
        "Δ²·ω(t)·√3/ϑ = "
     << sci(kDt * kDt * last_omega * root3 / kGain) << " m at the end. Both are below its zero-noise "
        "tracking error, which therefore dominates (table above).\n"
     << "- The noise here is small: the ramp reaches 1 where seed 000's PUMA noises are 200, so "
        "MNI's start-up transient is negligible and the seed's contrast between MNI and NRI "
        "shows plainly.\n\n"
     << "## Figures\n\n![paths](panda-clover-paths.png)\n\n![errors](panda-clover-error.png)\n\n"
     << "![joints](panda-clover-joints.png)\n";
  return md.str();
}

void plot(const Results& r, const ReproduceArgs& a, const SerialChain& chain) {
  auto s = [](int v) { return std::to_string(v); };
  const TrajectoryColumns col{chain.dof()};
  std::vector<Plot> paths;
  for (int f = 0; f < 2; ++f) {
    Plot p;
    p.title = std::string("ω = kΔ/T, ") + to_string(kForms[f]) + ": path on the desk (m)";
    p.xlabel = "x (m)";
    p.ylabel = "y (m)";
    p.equal_axes = true;
    for (int m = 0; m < 2; ++m)
      p.series.push_back({r.runs[f][m][RAMP].csv, kMethods[m].label, s(col.actual(0)),
                          s(col.actual(1)), "",
                          m == MNI ? "lines lc rgb '#d62728'" : "lines lc rgb '#2ca02c'"});
    p.series.push_back({r.runs[f][MNI][RAMP].csv, "desired", s(col.desired(0)), s(col.desired(1)),
                        "", "lines lw 2 lc rgb '#1f77b4'"});
    paths.push_back(p);
  }
  plot_grid(a.out + "/panda-clover-paths.png", "Fig. 11: the four-leaf clover", paths, 2, 420, 440);

  Plot error, height;
  error.title = "position error (m)";
  error.log_y = true;
  height.title = "pen height above the desired plane, p_z − r_z (mm)";
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 2; ++m) {
      const std::string label = std::string(kMethods[m].label) + ", " + to_string(kForms[f]);
      const std::string& csv = r.runs[f][m][RAMP].csv;
      error.series.push_back({csv, label, "2", "3", "", "lines lw 2"});
      height.series.push_back({csv, label, "2",
                               "(1000*($" + s(col.actual(2)) + " - $" + s(col.desired(2)) + "))",
                               "", "lines lw 2"});
    }
  plot_grid(a.out + "/panda-clover-error.png", "ω = kΔ/T", {error, height}, 2, 480, 380);

  std::vector<Plot> joints;
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 2; ++m) {
      Plot p;
      p.title = std::string(kMethods[m].label) + ", " + to_string(kForms[f]) +
                ": (q − q_{min})/(q_{max} − q_{min})";
      p.yrange = "[-0.05:1.05]";
      for (int j = 0; j < chain.dof(); ++j) {
        std::ostringstream y;
        y.precision(10);
        y << "(($" << col.angle(j) << " - (" << chain.lower_limits()[j] << "))/("
          << chain.upper_limits()[j] - chain.lower_limits()[j] << "))";
        p.series.push_back(
            {r.runs[f][m][RAMP].csv, "q_" + s(j + 1), "2", y.str(), "", "lines lw 2"});
      }
      p.series.push_back({"", "limits", "", "0", "", "lines lc rgb 'gray50'"});
      p.series.push_back({"", "", "", "1", "", "lines lc rgb 'gray50'"});
      joints.push_back(p);
    }
  plot_grid(a.out + "/panda-clover-joints.png",
            "ω = kΔ/T: joint angles within their limits (0 and 1)", joints, 2, 480, 380);
}

void run_panda_clover(const ReproduceArgs& a) {
  prepare_output(a, "panda-clover-data");
  const auto problem = builtin_plugins().problem("panda-clover");
  const auto& arm = dynamic_cast<const PositionTrackingProblem&>(*problem);
  Results r;
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 2; ++m)
      for (int n = 0; n < 2; ++n) {
        TrackingCase c;
        c.stepper = kMethods[m].stepper;
        c.gains.set("theta", kGain);
        c.noise = n == ZERO ? "zero" : kRamp;
        c.dt = kDt;
        c.tf = kT;
        c.formulation = kForms[f];
        r.runs[f][m][n] = run_tracking_case(*problem, arm.path(), c, a.backend, a.seed,
                                            a.out + "/panda-clover-data/" + kFormKeys[f] + "_" +
                                                kNoiseKeys[n] + "_" + kMethods[m].stepper + ".csv");
        if (n == RAMP) r.z_error[f][m] = r.runs[f][m][n].final_offset.z();
      }
  std::ostringstream csv;
  csv << "form,method,noise,max_error,final_z_error,limit_margin,status\n";
  csv.precision(10);
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 2; ++m)
      for (int n = 0; n < 2; ++n) {
        const TrackingRun& run = r.runs[f][m][n];
        csv << kFormKeys[f] << ',' << kMethods[m].stepper << ',' << kNoiseKeys[n] << ','
            << whole(run) << ',' << (n == RAMP ? r.z_error[f][m] : 0.0) << ',' << run.limit_margin
            << ',' << to_string(run.summary.status) << '\n';
        std::cout << std::setw(8) << kFormKeys[f] << ' ' << kMethods[m].label << ' ' << std::setw(4)
                  << kNoiseKeys[n] << "  max error " << error_text(run, 0, kT)
                  << "  joint-limit margin " << run.limit_margin << " rad\n";
      }
  std::function<void()> figures;
  if (a.plots) figures = [&] { plot(r, a, arm.chain()); };
  write_report(a.out, "panda-clover", csv.str(), report(r, a, arm.chain()), figures);
}

}  // namespace

void add_panda_clover_command(CLI::App& reproduce) {
  add_reproduction(reproduce, "panda-clover",
                   "seed 000 Fig. 11 in simulation: Franka Panda, four-leaf clover, w = k*dt/T",
                   run_panda_clover);
}

}  // namespace tvsolve::cli
