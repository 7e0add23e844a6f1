// Cost of one update of each stepper on the 10×11 paper system, against the
// update as the papers' MATLAB-era code does it: form pinv(P) explicitly by SVD,
// then multiply. Run: build/bench/bench_steppers (ratios in docs/benchmarks.md).
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/paper_linear.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace tvsolve;

// Runs `state.range(0)`-sized paper systems through one stepper, one update per iteration.
void update(benchmark::State& state, const char* stepper_name, const char* backend) {
  const int m = static_cast<int>(state.range(0));
  const PaperLinearSystem problem(m, m + 1);
  auto stepper = builtin_plugins().stepper(stepper_name, Config(), backend);
  stepper->reset(problem, Eigen::VectorXd::Zero(m + 1));
  const Eigen::VectorXd noise = Eigen::VectorXd::Constant(m, 2.0);
  long k = 0;
  for (auto _ : state) {
    stepper->step(1e-3 * static_cast<double>(k % 1000), 1e-3, noise);
    ++k;
  }
  benchmark::DoNotOptimize(stepper->x().data());
}

// The baseline: x ← x − pinv(P) (P x − q) with pinv formed from a full SVD.
void explicit_pinv_nri(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const PaperLinearSystem problem(m, m + 1);
  Eigen::MatrixXd P(m, m + 1);
  Eigen::VectorXd q(m), x = Eigen::VectorXd::Zero(m + 1);
  long k = 0;
  for (auto _ : state) {
    const double t = 1e-3 * static_cast<double>(k % 1000);
    problem.P(t, P);
    problem.q(t, q);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(P, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd.singularValues();
    const double tol = s.maxCoeff() * 1e-12;
    const Eigen::VectorXd inv = s.unaryExpr([tol](double v) { return v > tol ? 1.0 / v : 0.0; });
    const Eigen::MatrixXd pinv = svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
    x -= pinv * (P * x - q);
    ++k;
  }
  benchmark::DoNotOptimize(x.data());
}

}  // namespace

BENCHMARK(explicit_pinv_nri)->Arg(10)->Arg(50);
BENCHMARK_CAPTURE(update, nri_cod, "nri", "cod")->Arg(10)->Arg(50);
BENCHMARK_CAPTURE(update, znn_cod, "znn", "cod")->Arg(10)->Arg(50);
BENCHMARK_CAPTURE(update, zdt_cod, "zdt", "cod")->Arg(10)->Arg(50);
BENCHMARK_CAPTURE(update, mni_cod, "mni", "cod")->Arg(10)->Arg(50);
BENCHMARK_CAPTURE(update, nsn_cod, "nsn", "cod")->Arg(10)->Arg(50);
BENCHMARK_CAPTURE(update, mni_cholesky, "mni", "cholesky")->Arg(10)->Arg(50);
BENCHMARK_CAPTURE(update, mni_svd, "mni", "svd")->Arg(10)->Arg(50);
BENCHMARK_CAPTURE(update, mni_dls, "mni", "dls")->Arg(10)->Arg(50);

BENCHMARK_MAIN();
