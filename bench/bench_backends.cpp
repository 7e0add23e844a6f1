// factorize(J) + solve(r, dx) for every registered backend, beside the
// baseline they replace: the explicit pseudo-inverse from an SVD, then a
// product (what MATLAB's pinv(J) * r does). Report speed as the ratio of a
// backend's time to pinv_baseline's at the same size, from the same run.
//
//   bench_backends --benchmark_filter=10x11
#include "tvsolve/builtin.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <string>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Shape {
  int rows;
  int cols;
};

// 10 × 11 is the paper's system; 3 × 6, 6 × 6 and 7 × 3 are arm-sized.
constexpr Shape kShapes[] = {{10, 11}, {3, 6}, {6, 6}, {7, 3}, {50, 60}, {200, 220}};

std::string label(Shape shape) {
  return std::to_string(shape.rows) + "x" + std::to_string(shape.cols);
}

// Gaussian entries, fixed seed: well conditioned, so every backend takes its
// normal path (cholesky labels the run when it falls back).
MatrixXd random_matrix(int rows, int cols, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  MatrixXd out(rows, cols);
  for (Eigen::Index i = 0; i < out.size(); ++i) out(i) = normal(rng);
  return out;
}

void bench_backend(benchmark::State& state, const std::string& name, Shape shape) {
  const auto backend = tvsolve::builtin_plugins().backends.create(name, {});
  const MatrixXd J = random_matrix(shape.rows, shape.cols, 1);
  const VectorXd r = random_matrix(shape.rows, 1, 2);
  VectorXd dx(shape.cols);
  for (auto _ : state) {
    backend->factorize(J);
    backend->solve(r, dx);
    benchmark::DoNotOptimize(dx.data());
    benchmark::ClobberMemory();
  }
  if (!backend->message().empty()) state.SetLabel(backend->message());
}

// Given the same reuse of its buffers as the backends get.
void bench_pinv_baseline(benchmark::State& state, Shape shape) {
  const MatrixXd J = random_matrix(shape.rows, shape.cols, 1);
  const VectorXd r = random_matrix(shape.rows, 1, 2);
  Eigen::JacobiSVD<MatrixXd> svd(shape.rows, shape.cols, Eigen::ComputeThinU | Eigen::ComputeThinV);
  MatrixXd pinv(shape.cols, shape.rows);
  VectorXd dx(shape.cols);
  for (auto _ : state) {
    svd.compute(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::Index rank = svd.rank();
    pinv.noalias() = svd.matrixV().leftCols(rank) *
                     svd.singularValues().head(rank).cwiseInverse().asDiagonal() *
                     svd.matrixU().leftCols(rank).transpose();
    dx.noalias() = pinv * r;
    benchmark::DoNotOptimize(dx.data());
    benchmark::ClobberMemory();
  }
}

// Registered from the registry, so a new backend is benchmarked unasked.
void register_benchmarks() {
  for (const Shape shape : kShapes) {
    benchmark::RegisterBenchmark(("pinv_baseline/" + label(shape)).c_str(), bench_pinv_baseline,
                                 shape);
    for (const std::string& name : tvsolve::builtin_plugins().backends.names())
      benchmark::RegisterBenchmark((name + "/" + label(shape)).c_str(), bench_backend, name,
                                   shape);
  }
}

}  // namespace

// BENCHMARK_MAIN() with the registration from the registry in front of it.
int main(int argc, char** argv) {
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
