// Large dense updates against the plain-Eigen floor, on 1 and 2 threads, in one run
// (docs/benchmarks.md, docs/results/dense-scaling.md; scripts/bench-dense-large.sh runs it for
// the portable and the native build):
//
//   floor/m                      plain Eigen, preallocated, one thread: the lower triangle of
//                                J Jᵀ by selfadjointView<Lower>().rankUpdate, LLT in place,
//                                y = (J Jᵀ)⁻¹ r, dx = Jᵀ y;
//   cholesky/m/threads:T         the same through tvsolve's `cholesky` backend
//                                (factorize + solve: its condition check included) on T threads;
//   mni_cholesky/m/threads:T     one whole MNI update through the library (Stepper::step).
//
// J is the m × (m + 1) paper system's P(t). Real time (the threads' work, not their CPU sum),
// median of the repetitions.
//
//   bench_dense_large [--quick] [--report DIR --label NAME] [Google Benchmark flags]
//
// --report writes DIR/dense-large-NAME.md (a section: the table, the targets, machine, flags and
// load) and DIR/dense-large-NAME.csv; --quick shrinks the sizes for CI.
#include "tvsolve/backends/dense.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/steppers/rules.hpp"
#include "tvsolve/report/machine.hpp"
#include "tvsolve/version.hpp"

#include <benchmark/benchmark.h>
#include "bench_report_common.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace tvsolve;

constexpr double kTime = 0.3;  // P(t) and q(t) at this t
constexpr int kTargetSize = 1000;
constexpr double kFloorTarget = 1.2;    // tvsolve / floor at m = 1000, one thread
constexpr double kSpeedupTarget = 1.7;  // 1 thread / 2 threads at m = 1000

// The threads of this process's OpenMP loops for one benchmark, restored after it.
class Threads {
 public:
  explicit Threads(int count) {
#ifdef _OPENMP
    saved_ = omp_get_max_threads();
    omp_set_num_threads(count);
#else
    (void)count;
#endif
  }
  ~Threads() {
#ifdef _OPENMP
    omp_set_num_threads(saved_);
#endif
  }
  Threads(const Threads&) = delete;
  Threads& operator=(const Threads&) = delete;

 private:
  int saved_ = 1;
};

struct System {
  explicit System(int m) : problem(m, m + 1), J(m, m + 1), r(m), dx(m + 1) {
    problem.P(kTime, J);
    problem.q(kTime, r);
  }
  PaperLinearSystem problem;
  Eigen::MatrixXd J;
  Eigen::VectorXd r, dx;
};

void floor_update(benchmark::State& state, int m) {
  System s(m);
  Eigen::MatrixXd G(m, m);
  Eigen::VectorXd y(m);
  for (auto _ : state) {
    G.triangularView<Eigen::Lower>().setZero();
    G.selfadjointView<Eigen::Lower>().rankUpdate(s.J);
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(G);
    y = s.r;
    llt.solveInPlace(y);
    s.dx.noalias() = s.J.transpose() * y;
    benchmark::DoNotOptimize(s.dx.data());
  }
}

void tvsolve_backend(benchmark::State& state, int m, int threads) {
  const Threads scope(threads);
  System s(m);
  const auto backend = make_normal_cholesky_pseudo_inverse();
  for (auto _ : state) {
    backend->factorize(s.J);
    backend->solve(s.r, s.dx);
    benchmark::DoNotOptimize(s.dx.data());
  }
  // The floor has no fallback: a row where cholesky handed J to cod would compare two things.
  if (!backend->message().empty()) state.SkipWithError(backend->message().c_str());
}

void tvsolve_mni(benchmark::State& state, int m, int threads) {
  const Threads scope(threads);
  const PaperLinearSystem problem(m, m + 1);
  const auto stepper = std::make_unique<Mni>(make_normal_cholesky_pseudo_inverse());
  stepper->reset(problem, Eigen::VectorXd::Zero(m + 1));
  const Eigen::VectorXd d = Eigen::VectorXd::Constant(m, 1e-3);
  long k = 0;
  for (auto _ : state) stepper->step(1e-3 * static_cast<double>(k++ % 1000), 1e-3, d);
  benchmark::DoNotOptimize(stepper->x().data());
}

struct Options {
  bool quick = false;
  std::string report, label;
};

std::vector<int> sizes(bool quick) {
  if (quick) return {10, 50, 200};
  return {10, 20, 50, 100, 160, 200, 500, 1000, 2000};
}

std::string name(const std::string& row, int m, int threads = 0) {
  return row + "/" + std::to_string(m) + (threads > 0 ? "/threads:" + std::to_string(threads) : "");
}

void register_benchmarks(const Options& o) {
  for (const int m : sizes(o.quick)) {
    const auto unit = m >= 200 ? benchmark::kMillisecond : benchmark::kMicrosecond;
    benchmark::RegisterBenchmark(name("floor", m).c_str(), floor_update, m)
        ->UseRealTime()
        ->Unit(unit);
    for (const int threads : {1, 2}) {
      benchmark::RegisterBenchmark(name("cholesky", m, threads).c_str(), tvsolve_backend, m, threads)
          ->UseRealTime()
          ->Unit(unit);
      benchmark::RegisterBenchmark(name("mni_cholesky", m, threads).c_str(), tvsolve_mni, m,
                                   threads)
          ->UseRealTime()
          ->Unit(unit);
    }
  }
}

using tvsolve::bench::fixed;
using tvsolve::bench::load_average;
using tvsolve::bench::others_running;
using tvsolve::bench::time_text;

void write_report(const Options& o, const std::map<std::string, double>& ns,
                  const std::string& load_before, int others_before) {
  const auto get = [&ns](const std::string& key) {
    const auto it = ns.find(key);
    return it == ns.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  };
  const BuildInfo build = build_info();
  const int others_after = others_running();
  std::ostringstream md, csv;
  md << "## The " << o.label << " build\n\n"
     << "`bench/bench_dense_large" << (o.quick ? " --quick" : "") << "`, one run: "
     << report::machine_text() << " (" << build.instruction_set << " code); Eigen "
     << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION
     << "; real time, the median of the repetitions. Load average " << load_before
     << " before the run, " << load_average() << " after; other processes runnable at its start "
     << "and end: " << others_before << " and " << others_after << ".\n\n";
  md << "| m | plain Eigen floor, 1 thread | tvsolve `cholesky`, 1 thread | ratio to the floor | "
        "`cholesky`, 2 threads | 2-thread speed-up | MNI update, 1 thread | MNI update, "
        "2 threads | speed-up |\n|---|---|---|---|---|---|---|---|---|\n";
  csv << "build,m,floor_ns,cholesky_1_ns,cholesky_2_ns,mni_1_ns,mni_2_ns\n";
  for (const int m : sizes(o.quick)) {
    const double floor = get(name("floor", m));
    const double one = get(name("cholesky", m, 1)), two = get(name("cholesky", m, 2));
    const double mni_one = get(name("mni_cholesky", m, 1)), mni_two = get(name("mni_cholesky", m, 2));
    md << "| " << m << " | " << time_text(floor) << " | " << time_text(one) << " | "
       << fixed(one / floor, 2) << " | " << time_text(two) << " | " << fixed(one / two, 2) << "× | "
       << time_text(mni_one) << " | " << time_text(mni_two) << " | " << fixed(mni_one / mni_two, 2)
       << "× |\n";
    csv << o.label << "," << m << "," << floor << "," << one << "," << two << "," << mni_one << ","
        << mni_two << "\n";
  }
  const double ratio = get(name("cholesky", kTargetSize, 1)) / get(name("floor", kTargetSize));
  const double speedup = get(name("cholesky", kTargetSize, 1)) / get(name("cholesky", kTargetSize, 2));
  const auto verdict = [](double value, double target, bool at_most) {
    if (!std::isfinite(value)) return std::string("not measured");
    if (at_most ? value <= target : value >= target) return std::string("met");
    return "missed by " + fixed(100.0 * std::abs(value / target - 1.0), 0) + " %";
  };
  md << "\nAt m = " << kTargetSize << ": tvsolve / floor on one thread " << fixed(ratio, 2)
     << " (target ≤ " << kFloorTarget << ": " << verdict(ratio, kFloorTarget, true)
     << "); 2-thread speed-up " << fixed(speedup, 2) << "× (target ≥ " << kSpeedupTarget << "×: "
     << verdict(speedup, kSpeedupTarget, false) << ").";
  if (others_before + 1 > 2 || others_after + 1 > 2)
    md << " **The machine was busy** (other runnable processes): the 2-thread figures did not "
          "have two cores to themselves.";
  md << "\n";
  const std::string base = o.report + "/dense-large-" + o.label;
  for (const auto& [path, text] : {std::pair<std::string, std::string>{base + ".md", md.str()},
                                   {base + ".csv", csv.str()}}) {
    std::ofstream out(path);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      options.quick = true;
    } else if (std::strcmp(argv[i], "--report") == 0 && i + 1 < argc) {
      options.report = argv[++i];
    } else if (std::strcmp(argv[i], "--label") == 0 && i + 1 < argc) {
      options.label = argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (!options.report.empty() && options.label.empty()) options.label = build_info().instruction_set;
  int count = static_cast<int>(rest.size());
  register_benchmarks(options);
  benchmark::Initialize(&count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(count, rest.data())) return 1;
  const std::string load_before = load_average();
  const int others_before = others_running();
  tvsolve::bench::MedianCollector collector;  // real time: the 2-thread runs
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();
  if (!options.report.empty()) {
    try {
      write_report(options, collector.ns, load_before, others_before);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_dense_large: cannot write the report: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
