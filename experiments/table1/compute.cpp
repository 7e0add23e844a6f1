// Table I's runs: every (Δ, method, noise) cell, the ZNN diagnostic with η = 1,
// and the singular values of P(t) that explain where the residuals spike.
#include "tvsolve/experiments/table1.hpp"

#include "tvsolve/linear_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tvsolve::experiments {
namespace {

// Seed 000 Table I: MSSRE and ACTPU [Δ = 0.01, 0.001][MNI, ZNN, NRI][zero, constant, linear,
// random].
const double kPaperMssre[2][3][4] = {{{1.054e-3, 1.046e-3, 2.536e-1, 5.716e-2},
                                      {1.676e-4, 6.324e0, 6.944e1, 6.352e0},
                                      {2.487e-2, 6.337e0, 6.957e1, 6.356e0}},
                                     {{1.159e-5, 1.472e-5, 2.536e-2, 5.212e-3},
                                      {1.648e-6, 6.324e-1, 6.955e0, 6.361e-1},
                                      {2.490e-3, 6.346e-1, 6.957e0, 6.381e-1}}};
const double kPaperActpu[2][3][4] = {{{4.690e-5, 4.439e-5, 4.318e-5, 4.895e-5},
                                      {3.321e-5, 3.371e-5, 3.315e-5, 3.330e-5},
                                      {1.433e-5, 1.441e-5, 1.439e-5, 1.435e-5}},
                                     {{4.276e-5, 4.362e-5, 4.529e-5, 4.126e-5},
                                      {3.626e-5, 3.401e-5, 3.876e-5, 3.387e-5},
                                      {1.537e-5, 1.456e-5, 1.448e-5, 1.443e-5}}};
const char* const kPaperLabels[] = {"MNI", "ZNN", "NRI"};
const char* const kPaperNoises[] = {"zero", "constant", "linear", "random"};
const double kPaperSteps[] = {0.01, 0.001};

double paper_value(const double (&table)[2][3][4], const std::string& label, double dt,
                   const std::string& noise) {
  for (int d = 0; d < 2; ++d)
    for (int s = 0; s < 3; ++s)
      for (int w = 0; w < 4; ++w)
        if (kPaperSteps[d] == dt && label == kPaperLabels[s] && noise == kPaperNoises[w])
          return table[d][s][w];
  return std::numeric_limits<double>::quiet_NaN();
}

std::size_t noise_index(const Table1Options& options, const std::string& key) {
  for (std::size_t i = 0; i < options.noises.size(); ++i)
    if (options.noises[i].key == key) return i;
  throw std::invalid_argument("table1: no noise with key '" + key +
                              "', which its assessment needs (zero, constant, linear, random)");
}

void check(const Table1Options& options) {
  if (options.dts.size() != 2)
    throw std::invalid_argument("table1: two sampling periods are needed, the coarse and the fine");
  for (const char* label : kPaperLabels) method_index(options.methods, label, "table1");
  for (const char* key : kPaperNoises) noise_index(options, key);
}

}  // namespace

double table1_paper_mssre(const std::string& label, double dt, const std::string& noise) {
  return paper_value(kPaperMssre, label, dt, noise);
}
double table1_paper_actpu(const std::string& label, double dt, const std::string& noise) {
  return paper_value(kPaperActpu, label, dt, noise);
}

const Table1Cell& Table1Results::cell(std::size_t dt, const std::string& label,
                                      const std::string& noise) const {
  return cells.at(dt)
      .at(method_index(options.methods, label, "table1"))
      .at(noise_index(options, noise));
}

const Table1Cell& Table1Results::znn_unit(std::size_t dt, const std::string& noise) const {
  return znn_unit_gain.at(dt).at(noise_index(options, noise));
}

double Table1Results::median_actpu(const std::string& label) const {
  std::vector<double> a;
  for (const auto& by_dt : cells)
    for (const Table1Cell& c : by_dt.at(method_index(options.methods, label, "table1")))
      a.push_back(c.summary.actpu);
  std::sort(a.begin(), a.end());
  const std::size_t n = a.size();
  return n % 2 ? a[n / 2] : 0.5 * (a[n / 2 - 1] + a[n / 2]);
}

RunStatus Table1Results::first_failure() const {
  for (const auto& by_dt : cells)
    for (const auto& by_method : by_dt)
      for (const Table1Cell& c : by_method)
        if (c.summary.status != RunStatus::Completed) return c.summary.status;
  return RunStatus::Completed;
}

Table1Cell run_table1_cell(const Plugins& plugins, const Problem& problem,
                           const Table1Options& options, const Method& method, double gain,
                           double dt, const Table1Noise& noise) {
  const auto stepper =
      make_stepper(plugins, method, Config().set("theta", gain).set("eta", gain), options);
  const auto disturbance = plugins.disturbance(noise.spec, options.seed);
  SimulateOptions simulate_options;
  simulate_options.t0 = 0.0;
  simulate_options.tf = options.tf;
  simulate_options.dt = dt;
  simulate_options.injection = options.injection;
  simulate_options.window_set = true;
  simulate_options.window = options.steady_state;
  SolvedResidualMeter solved(problem);
  Result result = simulate(problem, *stepper, *disturbance, Eigen::VectorXd::Zero(problem.cols()),
                           simulate_options, {&solved});
  return Table1Cell{result.summary, std::move(result.trace), solved.take()};
}

Table1Results compute_table1(const Plugins& plugins, const Table1Options& options,
                             const Progress& progress) {
  check(options);
  const auto problem =
      plugins.problem("paper-linear", Config().set("m", options.m).set("n", options.n));
  Table1Results r;
  r.options = options;
  r.problem = problem->name();
  r.rows = problem->rows();
  r.cols = problem->cols();
  const Method& znn = options.methods[method_index(options.methods, "ZNN", "table1")];
  const std::size_t D = options.dts.size(), S = options.methods.size(), W = options.noises.size();
  r.cells.assign(D, std::vector<std::vector<Table1Cell>>(S, std::vector<Table1Cell>(W)));
  if (options.znn_unit_gain) r.znn_unit_gain.assign(D, std::vector<Table1Cell>(W));
  RunCounter ran(progress, static_cast<long>(D * W * (S + (options.znn_unit_gain ? 1 : 0))));
  // Each cell makes its own stepper and disturbance; the problem is shared read-only.
  for (std::size_t d = 0; d < D; ++d)
    for (std::size_t w = 0; w < W; ++w) {
      for (std::size_t s = 0; s < S; ++s) {
        r.cells[d][s][w] = run_table1_cell(plugins, *problem, options, options.methods[s],
                                           options.gain, options.dts[d], options.noises[w]);
        ran();
      }
      if (options.znn_unit_gain) {
        r.znn_unit_gain[d][w] = run_table1_cell(plugins, *problem, options, znn, 1.0,
                                                options.dts[d], options.noises[w]);
        ran();
      }
    }

  const auto* linear = dynamic_cast<const LinearProblem*>(problem.get());
  if (linear == nullptr) throw std::invalid_argument("table1: paper-linear is no LinearProblem");
  Eigen::MatrixXd P(r.rows, r.cols);
  for (long k = 0; k < std::lround(options.tf / 0.01); ++k) {
    const double t = 0.01 * static_cast<double>(k);
    linear->P(t, P);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(P);
    r.sigma_t.push_back(t);
    r.sigma_min.push_back(svd.singularValues().minCoeff());
    r.sigma_max.push_back(svd.singularValues().maxCoeff());
  }
  return r;
}

}  // namespace tvsolve::experiments
