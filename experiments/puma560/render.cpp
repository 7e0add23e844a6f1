// PUMA 560's report: the claims, the error and timing tables, the sweep, the
// explanation of what the noise does in each form (each number and verdict
// word computed from the results), and the figures with their data.
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/experiments/reporting.hpp"

#include "baseline.hpp"

#include "tvsolve/report/files.hpp"
#include "tvsolve/report/machine.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments {
namespace {

using report::sci;

constexpr double kAlike = 0.1;  // zero-noise errors "about the same for all three": within 10 %

const char* const kNoisy[] = {"constant", "linear", "random"};

std::string span_text(double a, double b) {
  TextStream s;
  s << "t ∈ [" << a << ", " << b << ")";
  return s.str();
}

struct View {
  const Puma560Results& r;
  const Puma560Options& o = r.options;
  double whole(const TrackingRun& run) const { return max_error(run, 0.0, o.duration); }
  double settled(const TrackingRun& run) const { return max_error(run, o.settled, o.duration); }
  double whole(Level level, const std::string& rule, const std::string& noise) const {
    return whole(r.run(level, rule, noise));
  }
  const PumaNoise& noise(const std::string& key) const {
    for (const PumaNoise& n : o.noises)
      if (n.key == key) return n;
    return o.noises.front();
  }
  std::vector<const PumaNoise*> noisy() const {
    std::vector<const PumaNoise*> out;
    for (const PumaNoise& n : o.noises)
      if (n.key != "zero") out.push_back(&n);
    return out;
  }
  // ω of the smallest scale: below it the sweep says nothing.
  std::string omega_text(double omega) const {
    if (std::isnan(omega)) return "< " + sci(noise("constant").a * o.scales.front(), 2);
    if (std::isinf(omega)) return "> " + number_text(noise("constant").a * o.scales.back());
    return sci(omega, 2);
  }
};

// "200s", "200s(t + 1)", "200s + 2s·U[−1, 1]": a noise scaled by s, as the sweep reads it.
std::string scaled_text(const PumaNoise& n) {
  const std::string a = number_text(n.a) + "s", b = number_text(n.b) + "s";
  if (n.kind == "linear") return n.a == n.b ? a + "(t + 1)" : a + "·t + " + b;
  if (n.kind == "uniform") return a + " + " + b + "·U[−1, 1]";
  return a;
}

std::string error_table(const View& v) {
  const Puma560Results& r = v.r;
  TextStream md;
  md << "| method | form |";
  for (const PumaNoise& n : v.o.noises) md << ' ' << n.label << " |";
  md << "\n|---|---|";
  for (std::size_t n = 0; n < v.o.noises.size(); ++n) md << "---|";
  md << "\n";
  for (std::size_t m = 0; m < v.o.methods.size(); ++m)
    for (int f = 0; f < 2; ++f) {
      md << "| " << v.o.methods[m].label << " | " << to_string(kPumaLevels[f]) << " |";
      for (const TrackingRun& run : r.runs[f][m]) {
        md << " **" << error_text(run, 0.0, v.o.duration) << "**";
        if (run.summary.status == RunStatus::Completed) md << " / " << sci(v.settled(run));
        md << " |";
      }
      md << "\n";
    }
  return md.str();
}

std::string timing_table(const View& v) {
  TextStream md;
  md << "| method |";
  for (const PumaNoise& n : v.o.noises) md << ' ' << n.label << " |";
  md << "\n|---|";
  for (std::size_t n = 0; n < v.o.noises.size(); ++n) md << "---|";
  md << "\n" << std::fixed << std::setprecision(2);
  for (std::size_t m = 0; m < v.o.methods.size(); ++m) {
    md << "| " << v.o.methods[m].label << " |";
    for (std::size_t n = 0; n < v.o.noises.size(); ++n) {
      const Summary& p = v.r.runs[0][m][n].summary;
      const Summary& q = v.r.runs[1][m][n].summary;
      auto stopped = [](const Summary& run) {
        return run.status == RunStatus::Completed ? "" : ", stopped early";
      };
      md << " position " << 1e3 * total_update_seconds(p) << " ms (wall " << 1e3 * p.wall_seconds
         << " ms" << stopped(p) << ") · velocity " << 1e3 * total_update_seconds(q) << " ms (wall "
         << 1e3 * q.wall_seconds << " ms" << stopped(q) << ")";
      const double paper = v.r.paper_seconds(v.o.methods[m].label, v.o.noises[n].key);
      if (!std::isnan(paper)) md << " <br> paper " << std::setprecision(3) << paper << " s";
      md << " |" << std::setprecision(2);
    }
    md << "\n";
  }
  return md.str();
}

std::string sweep_table(const View& v) {
  const auto noisy = v.noisy();
  const double omega = v.noise("constant").a;
  TextStream md;
  md << "| s | seed's ω (constant) | injected Δ·ω |";
  for (int f = 0; f < 2; ++f)
    for (std::size_t n = 0; n < noisy.size(); ++n)
      md << ' ' << (n == 0 ? std::string(key_of(kPumaLevels[f])) + ": " : "") << noisy[n]->key
         << " |";
  md << "\n|---|---|---|";
  for (std::size_t j = 0; j < 2 * noisy.size(); ++j) md << "---|";
  md << "\n";
  for (std::size_t i = 0; i < v.o.scales.size(); ++i) {
    md << "| " << v.o.scales[i] << " | " << omega * v.o.scales[i] << " | "
       << v.o.dt * omega * v.o.scales[i] << " |";
    for (int f = 0; f < 2; ++f)
      for (std::size_t n = 0; n < noisy.size(); ++n) {
        const double e = v.r.sweep[f][n][i];
        md << ' ' << (e < v.o.bound ? "**" + sci(e) + "**" : sci(e)) << " |";
      }
    md << "\n";
  }
  md << "| ω* where the error reaches " << sci(v.o.bound, 1) << " m | | |";
  for (int f = 0; f < 2; ++f)
    for (std::size_t n = 0; n < noisy.size(); ++n)
      md << " ω* = " << v.omega_text(v.r.omega_star[f][n]) << " |";
  md << "\n";
  return md.str();
}

// The index of the sweep's scale s = Δ (Δ·ω_s = Δ²·ω: the seed's ω scaled by Δ²); −1 when none.
int delta_squared_row(const Puma560Options& o) {
  for (std::size_t i = 0; i < o.scales.size(); ++i)
    if (std::abs(o.scales[i] - o.dt) <= 1e-12 * o.dt) return static_cast<int>(i);
  return -1;
}

// Why the numbers are what they are; every number and verdict is computed here.
std::string explanation(const View& v) {
  const Puma560Results& r = v.r;
  const Puma560Options& o = v.o;
  const double dt = o.dt, T = o.duration, gain = o.gain;
  const double omega = v.noise("constant").a;
  const double rows = r.rows, root = std::sqrt(rows);
  const double kick = dt * omega * root;  // ‖Δ·ω‖ for ω in each row
  const TrackingRun& pos_constant = r.run(Level::Position, "MNI", "constant");
  const TrackingRun& vel_constant = r.run(Level::Velocity, "MNI", "constant");
  const TrackingRun& vel_linear = r.run(Level::Velocity, "MNI", "linear");
  const PumaNoise& linear = v.noise("linear");
  const double final_linear = linear.a * (T - dt) + linear.b;  // ω at the last sample
  const double e1 = pos_constant.trace.size() > 1 ? pos_constant.trace[1].residual : std::nan("");
  const double bound_pos = o.bound / (dt * root);              // ω that the first kick allows
  const double bound_vel = o.bound * gain / (dt * dt * root);  // ω that the offset allows
  const std::string bound = power_text(o.bound);

  int meeting = 0;  // forms whose MNI meets the bound under the full constant noise
  std::vector<std::string> forms_meeting;
  for (Level level : kPumaLevels)
    if (v.whole(level, "MNI", "constant") < o.bound) {
      ++meeting;
      forms_meeting.push_back(to_string(level));
    }
  const std::string meets_text = meeting == 0   ? "neither form meets"
                                 : meeting == 2 ? "both forms meet"
                                                : "only the " + forms_meeting.front() + " meets";
  std::vector<std::string> failing_levels;  // where every noisy NRI and ZNN run misses the bound
  std::vector<RunStatus> znn_stops;
  for (Level level : kPumaLevels) {
    bool fail = true;
    for (const char* rule : {"NRI", "ZNN"})
      for (const char* noise : kNoisy) {
        const double e = v.whole(level, rule, noise);
        fail = fail && !(e < o.bound);
        const RunStatus s = r.run(level, rule, noise).summary.status;
        if (level == Level::Velocity && std::string(rule) == "ZNN" && s != RunStatus::Completed)
          znn_stops.push_back(s);
      }
    if (fail) failing_levels.push_back(key_of(level));
  }
  const double vel_zero[] = {v.whole(Level::Velocity, "MNI", "zero"),
                             v.whole(Level::Velocity, "ZNN", "zero"),
                             v.whole(Level::Velocity, "NRI", "zero")};
  const bool alike =
      agrees(vel_zero[1], vel_zero[0], kAlike) && agrees(vel_zero[2], vel_zero[0], kAlike);

  // The rules' zero-noise times at position level, fastest to slowest.
  std::string fastest, slowest;
  double fast = 1e300, slow = 0.0;
  for (const char* rule : {"MNI", "ZNN", "NRI"}) {
    const double s = total_update_seconds(r.run(Level::Position, rule, "zero").summary);
    if (s < fast) fast = s, fastest = rule;
    if (s > slow) slow = s, slowest = rule;
  }
  const double znn_velocity = total_update_seconds(r.run(Level::Velocity, "ZNN", "zero").summary);
  const double mni_velocity = total_update_seconds(r.run(Level::Velocity, "MNI", "zero").summary);
  const int row = delta_squared_row(o);

  TextStream x;
  x << std::setprecision(3);
  x << "## Why: what the noise does in each form\n\n"
    << "1. **Its size.** Δ·ω = " << dt * omega << " m per step in each row, " << sci(kick)
    << " m in norm, against an arm whose links add up to " << number_text(r.reach, 3)
    << " m and a path of " << number_text(r.path.extent.head<2>().maxCoeff(), 2)
    << " m. Every rule's first update from rest is the kick itself: at position level e_1 ≈ −Δω·√"
    << r.rows << " (" << sci(kick) << " m predicted; "
    << (e1 < kick ? "the arm cannot go that far, and " : "") << "MNI's e_1 is " << sci(e1)
    << " m).\n"
    << "2. **Position level.** An integral rule cancels a constant disturbance once its "
       "accumulator has grown to −Δω/ϑ, which takes ~1/ϑ = "
    << 1 / gain << " steps of linearized error dynamics, e_{k+1} = −(1 − ϑ)^k Δω. A kick of "
    << sci(kick) << " m throws the arm to configurations where J(θ) no longer predicts the step, "
    << "the " << dt * omega << " m per step keeps coming, and the error stays at the size of the "
    << "arm (MNI: " << error_text(pos_constant, o.settled, T) << " after " << o.settled
    << " s). It is met only where the first kick is within the bound: ω < " << bound << "/(Δ√"
    << r.rows << ") = " << sci(bound_pos, 3)
    << ", the sweep's ω* = " << v.omega_text(r.omega_star[0][0]) << ".\n"
    << "3. **Velocity level.** MNI rejects the constant velocity disturbance as well, but the "
       "joints integrate the velocity error of its transient, Σ_k Δ·(velocity error) = "
       "Δ·Δω/ϑ per row, into a position offset that nothing removes: Δ²·ω·√"
    << r.rows << "/ϑ = " << sci(dt * dt * omega * root / gain) << " m predicted, "
    << sci(vel_constant.trace.back().residual) << " m measured at the end. A slowly varying ω "
    << "leaves Δ²·ω(t)·√" << r.rows << "/ϑ: for the linear noise at t = " << T - dt << " s, "
    << sci(dt * dt * final_linear * root / gain) << " m predicted, "
    << sci(vel_linear.trace.back().residual) << " m measured. The bound then allows ω < " << bound
    << "·ϑ/(Δ²√" << r.rows << ") = " << sci(bound_vel, 3)
    << " (sweep: ω* = " << v.omega_text(r.omega_star[1][0]) << ", "
    << (r.omega_star[1][0] < bound_vel ? "less" : "more") << " because the "
    << sci(v.whole(Level::Velocity, "MNI", "zero")) << " m of the zero-noise drift combines with "
    << "it).\n"
    << "4. **So " << meets_text << " " << bound << " m at ω = " << omega
    << "** under the project's Δ·ω convention, and the raw convention (ω unscaled) is 1/Δ = "
    << 1 / dt << " times worse.";
  if (row >= 0) {
    const auto noisy = v.noisy();
    x << " Injecting Δ²·ω instead (the sweep's s = " << o.scales[row]
      << " row) the velocity level gives ";
    for (std::size_t n = 0; n < noisy.size(); ++n)
      x << (n ? ", " : "") << sci(r.sweep[1][n][row]) << (n + 1 == noisy.size() ? " m" : "") << " ("
        << noisy[n]->key << ")";
    x << ", the position level ";
    for (std::size_t n = 0; n < noisy.size(); ++n) x << (n ? ", " : "") << sci(r.sweep[0][n][row]);
    x << " m.";
  }
  x << " We did not tune a convention to meet the bound.\n"
    << "5. **NRI and ZNN fail "
    << (failing_levels.size() == 2 ? "in both forms**, as the seed says."
        : failing_levels.empty()   ? "in neither form** everywhere, against the seed."
                                   : "at " + failing_levels.front() + " level only**.");
  if (!znn_stops.empty())
    x << " ZNN at velocity level even stops (" << to_string(znn_stops.front())
      << "): its term Δ·J̇θ̇ with J̇ = Σ_j ∂J/∂θ_j θ̇_j is quadratic in θ̇, and the noise's offset "
         "in θ̇ feeds it until it overflows.";
  x << "\n"
    << "6. **Zero noise.** Position level: MNI " << sci(v.whole(Level::Position, "MNI", "zero"))
    << " m and ZNN " << sci(v.whole(Level::Position, "ZNN", "zero"))
    << " m; NRI solves for the previous sample's target and lags by Δ·max|ṙ_d| = "
    << sci(dt * r.path.peak_speed) << " m (" << sci(v.whole(Level::Position, "NRI", "zero"))
    << " measured). Velocity level: ";
  if (alike)
    x << "about " << sci(vel_zero[0]) << " m for all three";
  else
    x << "MNI " << sci(vel_zero[0]) << ", ZNN " << sci(vel_zero[1]) << ", NRI " << sci(vel_zero[2])
      << " m";
  x << ": θ_{k+1} = θ_k + Δθ̇_{k+1} drops the O(Δ²) curvature of p(θ) at every step, and without "
       "position feedback the drops add up.\n"
    << "7. **Timing.** Our runs take " << std::fixed << std::setprecision(2) << 1e3 * fast
    << " ms (" << fastest << ") to " << 1e3 * slow << " ms (" << slowest
    << ") at position level, zero noise, "
    << "some " << std::setprecision(0)
    << r.paper_seconds("MNI", "zero") /
           total_update_seconds(r.run(Level::Position, "MNI", "zero").summary)
    << "× less than the seed's MindSpore figures (MNI). The work per update does not depend on "
       "the noise"
    << (znn_velocity > 1.2 * mni_velocity
            ? "; ZNN at velocity level costs more (two extra Jacobians for J̇)"
            : "")
    << ".\n";
  return x.str();
}

// One figure per noise: rows the methods; columns the x–y paths, the joint
// velocities at velocity level, the errors of both forms.
report::Figure noise_figure(const View& v, std::size_t n) {
  const Puma560Results& r = v.r;
  const TrajectoryColumns col{r.joints};
  auto s = [](int i) { return std::to_string(i); };
  report::Figure f = report::make_figure("puma560-" + v.o.noises[n].key + ".png",
                                         v.o.noises[n].figure + ": " + v.o.noises[n].label,
                                         v.o.noises[n].figure, 3, 400, 350);
  TextStream bound_value;
  bound_value << v.o.bound;
  for (std::size_t m = 0; m < v.o.methods.size(); ++m) {
    const std::string& label = v.o.methods[m].label;
    const std::string pos = label + "-position", vel = label + "-velocity";
    f.data[pos] = r.runs[0][m][n].trajectory;
    f.data[vel] = r.runs[1][m][n].trajectory;
    report::Plot path;
    path.title = label + ": path (m)";
    path.xlabel = "x (m)";
    path.ylabel = "y (m)";
    path.equal_axes = true;
    path.series = {
        {pos, "position level", s(col.actual(0)), s(col.actual(1)), "", "lines lc rgb '#d62728'"},
        {vel, "velocity level", s(col.actual(0)), s(col.actual(1)), "", "lines lc rgb '#2ca02c'"},
        {pos, "desired", s(col.desired(0)), s(col.desired(1)), "", "lines lw 2 lc rgb '#1f77b4'"}};
    report::Plot rates;
    rates.title = label + ", velocity level: joint velocities (rad/s)";
    for (int j = 0; j < r.joints; ++j)
      rates.series.push_back({vel, "θ̇_" + s(j + 1), "2", s(col.velocity(j)), "", "lines lw 1.5"});
    report::Plot error;
    error.title = label + ": position error (m)";
    error.log_y = true;
    error.series = {
        {pos, "position level", "2", "3", "", "lines lw 2"},
        {vel, "velocity level", "2", "3", "", "lines lw 2"},
        {"", sci(v.o.bound, 1) + " m", "", bound_value.str(), "", "lines lc rgb 'gray50'"}};
    f.plots.push_back(path);
    f.plots.push_back(rates);
    f.plots.push_back(error);
  }
  return f;
}

report::Figure sweep_figure(const View& v) {
  const auto noisy = v.noisy();
  const double omega = v.noise("constant").a;
  report::Figure f = report::make_figure("puma560-sweep.png", "seed 000's noises scaled by s",
                                         "MNI's error against the noise", 1, 720, 460);
  report::DataTable data;
  data.columns = {"omega", "injected"};
  for (Level level : kPumaLevels)
    for (const PumaNoise* n : noisy)
      data.columns.push_back(std::string(key_of(level)) + "_" + n->key);
  for (std::size_t i = 0; i < v.o.scales.size(); ++i) {
    std::vector<double> row{omega * v.o.scales[i], v.o.dt * omega * v.o.scales[i]};
    for (int l = 0; l < 2; ++l)
      for (std::size_t n = 0; n < noisy.size(); ++n) row.push_back(v.r.sweep[l][n][i]);
    data.add_row(row);
  }
  f.data["sweep"] = data;
  report::Plot p;
  p.title = "MNI: max position error over " + span_text(0, v.o.duration) + " against the noise";
  p.xlabel = "ω (the seed's constant part; Δ·ω is injected)";
  p.ylabel = "m";
  p.log_x = p.log_y = true;
  p.key = "top left";
  for (int l = 0; l < 2; ++l)
    for (std::size_t n = 0; n < noisy.size(); ++n)
      p.series.push_back({"sweep", std::string(to_string(kPumaLevels[l])) + ", " + noisy[n]->key,
                          "1", std::to_string(3 + noisy.size() * l + n), "",
                          std::string("linespoints lw 2 pt ") + (l ? "6" : "7")});
  TextStream bound;
  bound << v.o.bound;
  p.series.push_back({"", sci(v.o.bound, 1) + " m", "", bound.str(), "", "lines lc rgb 'gray50'"});
  f.plots.push_back(p);
  return f;
}

}  // namespace

report::Report render_puma560(const Puma560Results& r, const std::vector<Claim>& claims) {
  const View v{r};
  const Puma560Options& o = r.options;
  const double T = o.duration;
  const TrackingRun& first = r.run(Level::Position, "MNI", "zero");
  const double omega = v.noise("constant").a;
  std::vector<report::Figure> figs;
  for (std::size_t n = 0; n < o.noises.size(); ++n) figs.push_back(noise_figure(v, n));
  figs.push_back(sweep_figure(v));

  TextStream md;
  md << report_head("puma560",
                    "Seed 000 Section V-A (Figs. 7–10, Table II), reproduced: PUMA 560 on the "
                    "tricuspid",
                    claims)
     << "Problem `puma560-tricuspid` (docs/robots.md): PUMA 560 without tool, the wrist centre "
        "tracks a tricuspid of c = "
     << r.path_scale << " m (" << number_text(r.path.extent.x(), 2) << " × "
     << number_text(r.path.extent.y(), 2) << " m) in T = " << T
     << " s, starting and ending at rest; Δ = " << o.dt << " s, " << span_text(0, T) << " ("
     << first.summary.samples << " samples, " << first.summary.steps
     << " updates), ϑ = η = " << o.gain << ", backend `" << o.backend << "`, random-noise seed "
     << o.seed << ". Noise is injected as Δ·ω into each of the " << r.rows
     << " rows of the update's bracket (docs/noise.md): the seed's ω = " << omega << " is "
     << o.dt * omega << " m per step, " << o.dt * omega << "·√" << r.rows << " = "
     << number_text(o.dt * omega * std::sqrt(static_cast<double>(r.rows)), 3)
     << " m in norm. Regenerate with `tvsolve reproduce puma560 --out docs/results`."
     << urdf_note(o.urdf) << "\n\n"
     << "Two formulations run every case (docs/robots.md, \"The reproductions: which formulation, "
        "and why\"):\n\n"
     << "- **position level**: f(θ, t) = p(θ) − r_d(t), J = ∂p/∂θ, f_t = −ṙ_d; the rules of "
        "seed 000 (3), (8), (9) applied to it;\n"
     << "- **velocity level**, the seed's own (29)–(30): at each sample the rule solves "
        "J(θ_k) θ̇ = ṙ_d(t_k) for θ̇ (MNI: θ̇_{k+1} = θ̇_k − J_k⁺(J_kθ̇_k − ṙ_k + ϑ Σ_i (J_iθ̇_i − "
        "ṙ_i))), and θ_{k+1} = θ_k + Δ θ̇_{k+1}; the arm starts at rest.\n\n"
     << "## The paper's claims\n\n"
     << claims_table(claims_of(claims, "")) << "\n"
     << "## Position error (m): max over " << span_text(0, T) << " in bold / max over "
     << span_text(o.settled, T) << "\n\n"
     << error_table(v) << "\n";
  std::vector<std::pair<std::string, const TrackingRun*>> labelled;
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      for (std::size_t n = 0; n < o.noises.size(); ++n)
        labelled.emplace_back(
            o.methods[m].label + " " + key_of(kPumaLevels[f]) + " " + o.noises[n].key,
            &r.runs[f][m][n]);
  const auto noisy = v.noisy();
  std::string scaled;
  for (std::size_t n = 0; n < noisy.size(); ++n) scaled += (n ? ", " : "") + scaled_text(*noisy[n]);
  md << limits_text(labelled) << "\n\n"
     << "## Table II: total computing time per run\n\n"
     << "Σ of the update times (ACTPU × updates) and the wall time of the whole run (with its "
        "observers), on "
     << report::machine_text() << ".\n\n"
     << timing_table(v) << "\n"
     << "## At which noise does MNI keep the error below " << power_text(o.bound) << " m?\n\n"
     << "The seed's noises scaled by s (ω = " << scaled << "); MNI's maximum position error over "
     << span_text(0, T)
     << " (m), bold where below the bound. Under the raw convention (ω added "
        "unscaled) every ω* below would be Δ = "
     << o.dt << " times as large in the injected term, i.e. " << 1 / o.dt
     << " times smaller in ω.\n\n"
     << sweep_table(v) << "\n"
     << explanation(v) << "\n"
     << puma560::baseline_section(r, claims) << "## Figures\n\nEach noise: rows ";
  std::vector<std::string> labels;
  for (const Method& m : o.methods) labels.push_back(m.label);
  for (std::size_t i = 0; i < labels.size(); ++i) md << (i ? ", " : "") << labels[i];
  md << "; columns: the x–y path (desired; actual at position level; actual at velocity level), "
        "the joint velocities at velocity level, the position error of both forms.\n\n"
     << figure_links(figs);

  TextStream csv, console;
  csv << "form,method,noise,max_error,max_error_settled,peak_joint_rate,limit_margin,"
         "update_seconds,wall_seconds,paper_seconds,status,iterations_per_update\n";
  csv.precision(10);
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      for (std::size_t n = 0; n < o.noises.size(); ++n) {
        const TrackingRun& run = r.runs[f][m][n];
        csv << key_of(kPumaLevels[f]) << ',' << o.methods[m].stepper << ',' << o.noises[n].key
            << ',' << v.whole(run) << ',' << v.settled(run) << ',' << run.peak_rate << ','
            << run.limit_margin << ',' << total_update_seconds(run.summary) << ','
            << run.summary.wall_seconds << ','
            << r.paper_seconds(o.methods[m].label, o.noises[n].key) << ','
            << to_string(run.summary.status) << ',' << iterations_per_update(run.summary) << '\n';
        console << std::setw(8) << key_of(kPumaLevels[f]) << ' ' << o.methods[m].label << ' '
                << std::setw(8) << o.noises[n].key << "  max error " << error_text(run, 0, T)
                << "  after " << o.settled << " s " << sci(v.settled(run)) << "  total "
                << std::fixed << std::setprecision(2) << 1e3 * total_update_seconds(run.summary)
                << std::defaultfloat << " ms\n";
      }
  for (int f = 0; f < 2; ++f)
    for (std::size_t n = 0; n < noisy.size(); ++n)
      console << key_of(kPumaLevels[f]) << " MNI, " << noisy[n]->key << ": error < " << o.bound
              << " m up to omega = " << v.omega_text(r.omega_star[f][n]) << "\n";
  return make_report("puma560", md.str(), csv.str(), console.str(), claims, figs);
}

}  // namespace tvsolve::experiments
