// `tvsolve reproduce table1`: seed 000 Table I and Figs. 3–6 — MNI, ZNN and NRI
// on the 10×11 paper system at Δ = 0.01 and 0.001 under four noise conditions.
#include "commands.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/machine.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/problems/paper_linear.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace tvsolve::cli {
namespace {

struct NoiseCase {
  const char* key;     // file-name friendly
  const char* label;   // as the paper writes it
  const char* spec;    // our spec
  const char* figure;  // the paper's figure
};
const NoiseCase kNoises[] = {
    {"zero", "zero ω = 0", "zero", "Fig. 3"},
    {"constant", "constant ω = 200", "constant:200", "Fig. 4"},
    {"linear", "linear ω = 200(t + 1)", "linear:200,200", "Fig. 5"},
    {"random", "random ω ∈ 2·[−1, 1] + 200", "uniform:200,2", "Fig. 6"},
};
const double kSteps[] = {0.01, 0.001};
const char* const kSteppers[] = {"mni", "znn", "nri"};

// Seed 000 Table I: MSSRE and ACTPU [dt][stepper][noise].
const double kPaperMssre[2][3][4] = {
    {{1.054e-3, 1.046e-3, 2.536e-1, 5.716e-2},
     {1.676e-4, 6.324e0, 6.944e1, 6.352e0},
     {2.487e-2, 6.337e0, 6.957e1, 6.356e0}},
    {{1.159e-5, 1.472e-5, 2.536e-2, 5.212e-3},
     {1.648e-6, 6.324e-1, 6.955e0, 6.361e-1},
     {2.490e-3, 6.346e-1, 6.957e0, 6.381e-1}}};
const double kPaperActpu[2][3][4] = {
    {{4.690e-5, 4.439e-5, 4.318e-5, 4.895e-5},
     {3.321e-5, 3.371e-5, 3.315e-5, 3.330e-5},
     {1.433e-5, 1.441e-5, 1.439e-5, 1.435e-5}},
    {{4.276e-5, 4.362e-5, 4.529e-5, 4.126e-5},
     {3.626e-5, 3.401e-5, 3.876e-5, 3.387e-5},
     {1.537e-5, 1.456e-5, 1.448e-5, 1.443e-5}}};

struct Table1Args {
  std::string out = "out/table1";
  double gain = 0.25;  // ϑ = η
  std::uint64_t seed = 1;
  std::string backend = "cod";
  bool plots = true;
};

// The paper states t in [0, 10) and a "steady state"; it gives no window. We
// report the whole steady state and the part before P(t) nears singularity.
const Window kSteadyState{1.0, 10.0};
const Window kWellConditioned{1.0, 4.0};

struct Cell {
  Summary summary;
  std::vector<Sample> trace;
  std::string csv;
};

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string dt_key(double dt) { return dt == 0.01 ? "0.01" : "0.001"; }

Cell run_cell(const Table1Args& a, const Problem& problem, const char* stepper_name, double gain,
              double dt, const NoiseCase& noise, const std::string& data_dir,
              const std::string& tag) {
  const Plugins& plugins = builtin_plugins();
  Config gains;
  for (const char* key : {"theta", "eta"})
    if (plugins.steppers.schema(stepper_name).find(key)) gains.set(key, gain);
  auto stepper = plugins.stepper(stepper_name, gains, a.backend);
  auto disturbance = plugins.disturbance(noise.spec, a.seed);
  SimulateOptions options;
  options.t0 = 0.0;
  options.tf = 10.0;
  options.dt = dt;
  options.window_set = true;
  options.window = kSteadyState;
  Cell cell;
  cell.csv = data_dir + "/" + dt_key(dt) + "_" + noise.key + "_" + stepper_name + tag + ".csv";
  CsvTraceWriter writer(cell.csv);
  Result result = simulate(problem, *stepper, *disturbance, Eigen::VectorXd::Zero(problem.cols()),
                           options, {&writer});
  cell.summary = result.summary;
  cell.trace = std::move(result.trace);
  return cell;
}

// σ_min and σ_max of P(t) over the run, as k,t,sigma_min,sigma_max.
std::string write_singular_values(const PaperLinearSystem& problem, const std::string& data_dir) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "k,t,sigma_min,sigma_max\n";
  Eigen::MatrixXd P(problem.rows(), problem.cols());
  for (int k = 0; k < 1000; ++k) {
    const double t = 0.01 * k;
    problem.P(t, P);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(P);
    csv << k << ',' << t << ',' << svd.singularValues().minCoeff() << ','
        << svd.singularValues().maxCoeff() << '\n';
  }
  const std::string path = data_dir + "/sigma.csv";
  write_file_atomically(path, csv.str());
  return path;
}

std::string table(const Cell (&cells)[2][3][4], const Window& window, bool with_actpu) {
  std::ostringstream md;
  md << "| Δ (s) | algorithm |";
  for (const auto& n : kNoises) md << ' ' << n.label << " |";
  md << "\n|---|---|---|---|---|---|\n";
  for (int d = 0; d < 2; ++d)
    for (int s = 0; s < 3; ++s) {
      md << "| " << kSteps[d] << " | " << upper(kSteppers[s]) << " |";
      for (int w = 0; w < 4; ++w) {
        const Cell& c = cells[d][s][w];
        md << " **" << sci(mssre(c.trace, window)) << "**";
        if (with_actpu) md << " (" << sci(c.summary.actpu, 2) << ")";
        md << " <br> paper " << sci(kPaperMssre[d][s][w]);
        if (with_actpu) md << " (" << sci(kPaperActpu[d][s][w], 2) << ")";
        md << " |";
      }
      md << "\n";
    }
  return md.str();
}

std::string window_text(const Window& w) {
  std::ostringstream s;
  s << "t ∈ [" << w.t_begin << ", " << w.t_end << ")";
  return s.str();
}


double value(const Cell& c, const Window& w) { return mssre(c.trace, w); }

// Where and why our numbers differ from the paper's; every number is computed in this run.
std::string explanation(const Cell (&c)[2][3][4], const Cell (&znn1)[2][4], double gain) {
  const Window& A = kSteadyState;
  const Window& B = kWellConditioned;
  const double sqrt_m = std::sqrt(10.0);
  enum { MNI, ZNN, NRI };
  enum { ZERO, CONSTANT, LINEAR, RANDOM };
  double actpu_ratio_min = 1e300, actpu_ratio_max = 0;
  for (int d = 0; d < 2; ++d)
    for (int s = 0; s < 3; ++s)
      for (int w = 0; w < 4; ++w) {
        const double r = kPaperActpu[d][s][w] / c[d][s][w].summary.actpu;
        actpu_ratio_min = std::min(actpu_ratio_min, r);
        actpu_ratio_max = std::max(actpu_ratio_max, r);
      }
  std::ostringstream x;
  x << std::setprecision(3);
  x << "## Where our numbers differ from the paper's, and why\n\n"
    << "1. **The window.** The paper gives t ∈ [0, 10) and a \"steady state\" but no window. "
    << "P(t) nears singularity twice: at t ≈ 4.71, where 1 + sin t = 0 zeroes P₁₁, σ_min(P) falls "
    << "to about 0.01, and again near t ≈ 5.6 (figure below). The solution x*(t) moves fast there and "
    << "every method's residual spikes, so over " << window_text(A) << " the maximum is set by those "
    << "instants (MNI, zero noise, Δ = 0.01: " << sci(value(c[0][MNI][ZERO], A)) << "; over "
    << window_text(B) << ": " << sci(value(c[0][MNI][ZERO], B)) << "). The paper's zero-noise "
    << "values are of the size of our residual on the well-conditioned part " << window_text(B)
    << " (MNI " << sci(value(c[0][MNI][ZERO], B)) << " vs " << sci(kPaperMssre[0][0][0])
    << ", NRI " << sci(value(c[0][NRI][ZERO], B)) << " vs " << sci(kPaperMssre[0][2][0])
    << "), so we report both windows; without the paper's traces we cannot tell which window it used.\n"
    << "2. **Orders are confirmed.** Going from Δ = 0.01 to 0.001 divides our zero-noise MSSRE on "
    << window_text(B) << " by " << value(c[0][MNI][ZERO], B) / value(c[1][MNI][ZERO], B)
    << " for MNI (O(Δ²); paper " << kPaperMssre[0][0][0] / kPaperMssre[1][0][0] << ") and by "
    << value(c[0][NRI][ZERO], B) / value(c[1][NRI][ZERO], B) << " for NRI (O(Δ); paper "
    << kPaperMssre[0][2][0] / kPaperMssre[1][2][0] << "). Constant noise leaves MNI unchanged to "
    << "rounding (" << sci(value(c[1][MNI][CONSTANT], B)) << " with ω = 200 against "
    << sci(value(c[1][MNI][ZERO], B)) << " without, Δ = 0.001).\n"
    << "3. **ZNN is " << 1 / gain << "× the paper's under noise.** With Δ·ω in the bracket, ZNN's "
    << "error obeys e_{k+1} = (1 − η) e_k − Δ ω_k + O(Δ²), whose constant-noise offset is "
    << "Δ·200·√m/η = " << sci(0.01 * 200 * sqrt_m / gain) << " at Δ = 0.01; we measure "
    << sci(value(c[0][ZNN][CONSTANT], B)) << ". The paper's " << sci(kPaperMssre[0][1][1])
    << " is Δ·200·√m = " << sci(0.01 * 200 * sqrt_m) << ", the offset for η = 1, and our diagnostic "
    << "run with η = 1 gives " << sci(value(znn1[0][CONSTANT], B)) << " (zero noise: "
    << sci(value(znn1[0][ZERO], B)) << ", paper " << sci(kPaperMssre[0][1][0]) << "; with η = "
    << gain << ": " << sci(value(c[0][ZNN][ZERO], B)) << "). The paper's ZNN column is "
    << "consistent with η = 1 (or with noise scaled by η), not with the η = " << gain
    << " its text states; we keep η = " << gain << " in the main table, as the text says.\n"
    << "4. **MNI under linear noise is O(Δ²), not O(Δ).** Differencing MNI's error recursion "
    << "removes the constant part v and leaves Δ(ω_k − ω_{k−1}) = λΔ², so the offset is "
    << "λΔ²√m/ϑ: " << sci(200 * 0.01 * 0.01 * sqrt_m / gain) << " at Δ = 0.01 (ours "
    << sci(value(c[0][MNI][LINEAR], B)) << ", paper " << sci(kPaperMssre[0][0][2]) << ": agreed) and "
    << sci(200 * 0.001 * 0.001 * sqrt_m / gain) << " at Δ = 0.001 (ours "
    << sci(value(c[1][MNI][LINEAR], B)) << ", paper " << sci(kPaperMssre[1][0][2])
    << ", ten times more). The paper's Theorem 3 value λ/(βΔ) = λΔ/ϑ would be "
    << sci(200 * 0.01 * sqrt_m / gain) << " at Δ = 0.01, which its own table contradicts; "
    << "docs/noise.md derives the offset for the implemented rule.\n"
    << "5. **NRI and ZNN under linear noise grow with t**, so their maximum is taken at the end of "
    << "the window: Δ·200·(t + 1)·√m at t = 10 is " << sci(0.01 * 2200 * sqrt_m) << " (paper NRI "
    << sci(kPaperMssre[0][2][2]) << "); ours over " << window_text(A) << " is "
    << sci(value(c[0][NRI][LINEAR], A)) << ", the near-singular episode adding to the noise.\n"
    << "6. **Random noise** is drawn independently per component and sample (counter-based, seeded), "
    << "so single maxima differ from the paper's draw; the sizes agree (MNI, Δ = 0.01: ours "
    << sci(value(c[0][MNI][RANDOM], B)) << ", paper " << sci(kPaperMssre[0][0][3]) << ").\n"
    << "7. **ACTPU.** Our updates take " << sci(c[0][NRI][ZERO].summary.actpu, 2) << " s (NRI) to "
    << sci(c[0][MNI][ZERO].summary.actpu, 2) << " s (MNI) per update with the `cod` backend, "
    << actpu_ratio_min << "× to " << actpu_ratio_max << "× faster than the paper's MATLAB-era figures, "
    << "on " << machine_text() << ". Timing the ACTPU of single runs is noisy on a shared machine; "
    << "bench/ measures the per-update cost with Google Benchmark against a baseline.\n";
  return x.str();
}

void run_table1(const Table1Args& a, int& exit_code) {
  if (a.plots && !gnuplot_available())
    throw std::runtime_error("gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plots");
  const std::string data_dir = a.out + "/table1-data";
  make_directories(data_dir);
  const PaperLinearSystem problem(10, 11);

  Cell cells[2][3][4];
  Cell znn_unit_gain[2][4];  // diagnostic: ZNN with η = 1
  for (int d = 0; d < 2; ++d)
    for (int w = 0; w < 4; ++w) {
      for (int s = 0; s < 3; ++s)
        cells[d][s][w] = run_cell(a, problem, kSteppers[s], a.gain, kSteps[d], kNoises[w], data_dir, "");
      znn_unit_gain[d][w] = run_cell(a, problem, "znn", 1.0, kSteps[d], kNoises[w], data_dir, "-eta1");
    }
  for (const auto& by_dt : cells)
    for (const auto& by_stepper : by_dt)
      for (const Cell& c : by_stepper)
        if (c.summary.status != RunStatus::Completed) exit_code = exit_code_for(c.summary.status);

  std::ostringstream csv, console;
  csv << "dt,stepper,noise,mssre_steady,mssre_well_conditioned,paper_mssre,actpu_s,paper_actpu_s,"
         "status\n";
  csv.precision(10);
  for (int d = 0; d < 2; ++d)
    for (int s = 0; s < 3; ++s)
      for (int w = 0; w < 4; ++w) {
        const Cell& c = cells[d][s][w];
        csv << kSteps[d] << ',' << kSteppers[s] << ',' << kNoises[w].key << ','
            << mssre(c.trace, kSteadyState) << ',' << mssre(c.trace, kWellConditioned) << ','
            << kPaperMssre[d][s][w] << ',' << c.summary.actpu << ',' << kPaperActpu[d][s][w] << ','
            << to_string(c.summary.status) << '\n';
      }

  console << "Seed 000 Table I, theta = eta = " << a.gain << ": MSSRE over "
          << window_text(kSteadyState) << " | over " << window_text(kWellConditioned)
          << " | paper\n";
  for (int d = 0; d < 2; ++d)
    for (int s = 0; s < 3; ++s) {
      console << "dt=" << std::setw(5) << kSteps[d] << " " << std::setw(3) << upper(kSteppers[s]);
      for (int w = 0; w < 4; ++w) {
        const Cell& c = cells[d][s][w];
        console << " | " << sci(mssre(c.trace, kSteadyState)) << " " << sci(mssre(c.trace, kWellConditioned))
                << " " << sci(kPaperMssre[d][s][w]);
      }
      console << "\n";
    }
  std::cout << console.str();

  // Closed-form steady-state offsets of the noise under Δ·ω injection (docs/noise.md).
  const double sqrt_m = std::sqrt(10.0);
  std::ostringstream md;
  md << generated_banner("table1") << "# Seed 000 Table I and Figs. 3–6, reproduced\n\n"
     << "Problem: the 10×11 system of seed 000 Section IV (`paper-linear`), x₀ = 0, t ∈ [0, 10), "
     << "ϑ = η = " << a.gain << ", backend `" << a.backend << "`, noise injected as Δ·ω inside the "
     << "update's bracket (docs/noise.md), random noise seed " << a.seed << ". "
     << "Regenerate with `tvsolve reproduce table1 --out docs/results`.\n\n"
     << "## MSSRE over the whole steady state, " << window_text(kSteadyState) << ", with ACTPU (s)\n\n"
     << table(cells, kSteadyState, true) << "\n"
     << "## MSSRE before P(t) nears singularity, " << window_text(kWellConditioned) << "\n\n"
     << table(cells, kWellConditioned, false) << "\n"
     << "## Diagnostic: ZNN with η = 1, " << window_text(kWellConditioned) << "\n\n"
     << "| Δ (s) |";
  for (const auto& n : kNoises) md << ' ' << n.label << " |";
  md << "\n|---|---|---|---|---|\n";
  for (int d = 0; d < 2; ++d) {
    md << "| " << kSteps[d] << " |";
    for (int w = 0; w < 4; ++w)
      md << " **" << sci(mssre(znn_unit_gain[d][w].trace, kWellConditioned)) << "** <br> paper (η = 0.25) "
         << sci(kPaperMssre[d][1][w]) << " |";
    md << "\n";
  }
  md << "\n## Closed-form noise offsets for the implemented rules (Δ·ω injection, m = 10)\n\n"
     << "| Δ (s) | NRI, ω = 200: Δ·200·√m | ZNN, ω = 200: Δ·200·√m/η | MNI, ω = 200(t+1): "
        "200·Δ²·√m/ϑ |\n|---|---|---|---|\n";
  for (double dt : kSteps)
    md << "| " << dt << " | " << sci(dt * 200 * sqrt_m) << " | " << sci(dt * 200 * sqrt_m / a.gain)
       << " | " << sci(200 * dt * dt * sqrt_m / a.gain) << " |\n";
  md << "\n" << explanation(cells, znn_unit_gain, a.gain) << "\n## Figures\n\n"
     << "Smallest and largest singular value of P(t) — read the residual curves against it:\n\n"
     << "![singular values](table1-sigma.png)\n\n";
  for (const auto& n : kNoises)
    md << "![" << n.figure << "](table1-" << n.key << ".png)\n\n";

  std::function<void()> figures;
  if (a.plots) figures = [&] {
    for (int w = 0; w < 4; ++w) {
      std::vector<Panel> panels;
      for (int d = 0; d < 2; ++d) {
        Panel p;
        p.title = std::string("Δ = ") + dt_key(kSteps[d]) + " s";
        for (int s = 0; s < 3; ++s) p.curves.push_back({cells[d][s][w].csv, upper(kSteppers[s])});
        panels.push_back(p);
      }
      plot_residual_panels(a.out + "/table1-" + kNoises[w].key + ".png",
                           std::string(kNoises[w].figure) + ": " + kNoises[w].label, panels);
    }
    const std::string sigma = write_singular_values(problem, data_dir);
    Panel p;
    p.title = "P(t) of seed 000 Section IV, m = 10, n = 11";
    p.curves.push_back({sigma, "σ_{min}(P(t))", 3});
    p.curves.push_back({sigma, "σ_{max}(P(t))", 4});
    plot_residual_panels(a.out + "/table1-sigma.png", "singular values of P(t)", {p}, "σ");
  };
  write_report(a.out, "table1", csv.str(), md.str(), figures);
}

}  // namespace

void add_table1_command(CLI::App& reproduce, int& exit_code) {
  auto args = std::make_shared<Table1Args>();
  CLI::App* cmd = reproduce.add_subcommand("table1", "seed 000 Table I and Figs. 3-6");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--gain", args->gain, "theta = eta")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the random noise")->capture_default_str();
  cmd->add_option("--backend", args->backend, "pseudo-inverse backend")->capture_default_str();
  cmd->add_flag("!--no-plots", args->plots, "skip the gnuplot figures");
  cmd->callback([args, &exit_code] { run_table1(*args, exit_code); });
}

}  // namespace tvsolve::cli
