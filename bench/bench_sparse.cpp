// Per-sample cost of the sparse backends on grid-linear (kind=well and
// kind=laplacian) from n = 10^3 to 10^6 unknowns (10^7 for cg on well), in
// one binary and one run, beside the baselines a user would reach for:
//   eigen-sparseqr   Eigen's SparseQR of Jᵀ (analyzePattern once, factorize each sample)
//   eigen-ldlt       Eigen's SimplicialLDLT of J Jᵀ formed each sample (pattern analyzed once)
//   cholmod-afresh   cholmod with its ordering and analysis redone every sample
//   spqr-afresh      spqr likewise (what SuiteSparseQR_min2norm does at every call)
// One benchmark iteration is one MNI sample (evaluation, factorization,
// solve, update) at t_k = k Δ with constant noise; the analysis at reset is
// timed apart (setup_s). Counters: iterations per sample, lagged
// factorizations, peak RSS of the case (VmHWM, reset before each case).
//
//   bench_sparse [--max-n=N] [--report=DIR] [Google Benchmark flags]
//
// --report writes DIR/sparse-scaling.md, .csv and .png: the table, the fitted
// exponent of time against nnz from 10^4 to 10^6, the targets of issue 12
// with what was measured, the machine and the build (scripts/bench-sparse.sh).
#include "tvsolve/backends/sparse.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/problems/sparse.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/report.hpp"
#include "tvsolve/report/machine.hpp"
#include "tvsolve/sparse_products.hpp"
#include "tvsolve/steppers/rules.hpp"

#include "stream_triad.hpp"
#include "timed_backend.hpp"

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseQR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace tvsolve;
using Eigen::SparseMatrix;
using Eigen::VectorXd;

constexpr double kDt = 0.01;

// ---------------------------------------------------------------- baselines

// dx = J⁺ r by Eigen's SparseQR of Jᵀ: Jᵀ P = Q R, dx = Q R⁻ᵀ Pᵀ r.
class EigenSparseQr final : public SparseBackend {
 public:
  std::string name() const override { return "eigen-sparseqr"; }

 private:
  struct None final : PatternAnalysis {};
  std::shared_ptr<const PatternAnalysis> make_analysis(const SparsityPattern&) override {
    return std::make_shared<None>();
  }
  void adopt(const SparsityPattern&, const std::shared_ptr<const PatternAnalysis>&) override {
    transposed_ = jacobian().transpose();
    qr_.analyzePattern(transposed_);
  }
  FactorStatus factorize_values(const SparseMatrix<double>& J) override {
    transposed_ = J.transpose();
    qr_.factorize(transposed_);
    rank_ = static_cast<int>(qr_.rank());
    return qr_.info() == Eigen::Success && rank_ == J.rows() ? FactorStatus::Ok
                                                             : FactorStatus::Singular;
  }
  SolveReport solve_factorized(const Eigen::Ref<const VectorXd>& r,
                               Eigen::Ref<VectorXd> dx) override {
    const Eigen::Index m = r.size();
    const VectorXd z = qr_.colsPermutation().transpose() * r;
    const SparseMatrix<double> R = qr_.matrixR().topLeftCorner(m, m);
    VectorXd w = VectorXd::Zero(dx.size());
    w.head(m) = R.transpose().triangularView<Eigen::Lower>().solve(z);
    const VectorXd q_w = qr_.matrixQ() * w;
    dx = q_w;
    return {};
  }
  SparseMatrix<double> transposed_;
  Eigen::SparseQR<SparseMatrix<double>, Eigen::COLAMDOrdering<int>> qr_;
};

// dx = Jᵀ (J Jᵀ)⁻¹ r by Eigen's SimplicialLDLT of J Jᵀ, formed each sample.
class EigenLdlt final : public SparseBackend {
 public:
  std::string name() const override { return "eigen-ldlt"; }

 private:
  struct None final : PatternAnalysis {};
  std::shared_ptr<const PatternAnalysis> make_analysis(const SparsityPattern&) override {
    return std::make_shared<None>();
  }
  void adopt(const SparsityPattern&, const std::shared_ptr<const PatternAnalysis>&) override {
    normal_ = jacobian() * jacobian().transpose();
    ldlt_.analyzePattern(normal_);
    y_.setZero(jacobian().rows());
  }
  FactorStatus factorize_values(const SparseMatrix<double>& J) override {
    normal_ = J * J.transpose();
    ldlt_.factorize(normal_);
    rank_ = static_cast<int>(J.rows());
    return ldlt_.info() == Eigen::Success ? FactorStatus::Ok : FactorStatus::Singular;
  }
  SolveReport solve_factorized(const Eigen::Ref<const VectorXd>& r,
                               Eigen::Ref<VectorXd> dx) override {
    y_ = ldlt_.solve(r);
    multiply_transpose(jacobian(), y_, dx);
    return {};
  }
  SparseMatrix<double> normal_;
  Eigen::SimplicialLDLT<SparseMatrix<double>> ldlt_;
  VectorXd y_;
};

// A registered backend whose analysis is redone at every sample: a fresh
// one, with a cache of its own, for each factorization.
class Afresh final : public PseudoInverse {
 public:
  explicit Afresh(std::string backend) : backend_(std::move(backend)) {}
  std::string name() const override { return backend_ + "-afresh"; }
  using PseudoInverse::factorize;
  FactorStatus factorize(const SparseMatrix<double>& J) override {
    inner_ = builtin_plugins().backends.create(backend_, {});
    inner_->analyze(J);
    status_ = inner_->factorize(J);
    message_ = inner_->message();
    return status_;
  }
  SolveReport solve(const Eigen::Ref<const VectorXd>& r, Eigen::Ref<VectorXd> dx) override {
    return inner_->solve(r, dx);
  }

 private:
  std::string backend_;
  std::unique_ptr<PseudoInverse> inner_;
};

// ---------------------------------------------------------------- the cases

struct Solver {
  std::string name;        // as reported
  std::string backend;     // registered backend, or a baseline above
  Config settings;
  long max_well, max_laplacian;  // largest n run (the others would take minutes a sample)
};

const std::vector<Solver>& solvers() {
  static const std::vector<Solver> all = {
      {"cg", "cg", Config().set("preconditioner", "jacobi"), 10000000, 100000},
      {"cg-none", "cg", Config().set("preconditioner", "none").set("max_iterations", 100000),
       1000000, 100000},
      {"cg-lagged", "cg", Config().set("preconditioner", "lagged"), 1000000, 1000000},
      {"cholmod", "cholmod", {}, 1000000, 1000000},
      {"spqr", "spqr", {}, 1000000, 1000000},
      // The PETSc layer in one process (issue 13; docs/distributed.md): AMG-preconditioned CG.
      {"petsc-hypre", "petsc", Config().set("preconditioner", "hypre"), 1000000, 1000000},
      {"petsc-gamg", "petsc", Config().set("preconditioner", "gamg"), 1000000, 1000000},
      {"cholmod-afresh", "cholmod-afresh", {}, 1000000, 1000000},
      {"spqr-afresh", "spqr-afresh", {}, 1000000, 1000000},
      {"eigen-ldlt", "eigen-ldlt", {}, 1000000, 1000000},
      {"eigen-sparseqr", "eigen-sparseqr", {}, 10000, 10000},
  };
  return all;
}

std::unique_ptr<PseudoInverse> make_backend(const Solver& s) {
  if (s.backend == "eigen-sparseqr") return std::make_unique<EigenSparseQr>();
  if (s.backend == "eigen-ldlt") return std::make_unique<EigenLdlt>();
  if (s.backend == "cholmod-afresh") return std::make_unique<Afresh>("cholmod");
  if (s.backend == "spqr-afresh") return std::make_unique<Afresh>("spqr");
  return builtin_plugins().backends.create(s.backend, s.settings);
}

// Samples timed per case: enough for the lagged factor's refreshes to
// amortize, few where one sample takes seconds.
int samples_for(const Solver& s, long n) {
  // Backends whose later samples are cheaper than the first (a kept preconditioner,
  // petsc's history of solves): enough samples for the steady cost to show.
  if (s.name == "cg-lagged" || s.name.rfind("petsc", 0) == 0) return n >= 1000000 ? 10 : 20;
  if (s.name == "eigen-sparseqr" && n >= 10000) return 1;  // over 20 s a sample at 10^4
  if (n >= 10000000) return 3;
  if (n >= 1000000) return s.name.rfind("cg", 0) == 0 ? 5 : 2;  // a direct sample takes seconds
  return n >= 100000 ? 10 : 20;
}

// The peak resident set since the last reset, in MB (Linux: VmHWM, reset by
// writing 5 to /proc/self/clear_refs); 0 where unavailable. The heap the
// earlier cases freed is handed back first (malloc_trim), or it would stay
// resident and set a floor under every later case's peak.
void reset_peak_memory() {
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
}
double peak_memory_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

// A sample's seconds, and of them the backend's factorization and solve.
struct Phases {
  double sample = 0, factorize = 0, solve = 0;
  Phases per(double count) const { return {sample / count, factorize / count, solve / count}; }
  void count(benchmark::State& state, const std::string& prefix) const {
    state.counters[prefix + "sample_s"] = sample;
    state.counters[prefix + "factorize_s"] = factorize;
    state.counters[prefix + "solve_s"] = solve;
  }
};

void sample_cost(benchmark::State& state, const Solver& solver, const std::string& kind, long n) {
  reset_peak_memory();
  const auto problem =
      builtin_plugins().problem("grid-linear", Config().set("n", n).set("kind", kind));
  auto timed_backend = std::make_unique<tvsolve_bench::TimedBackend>(make_backend(solver));
  const tvsolve_bench::TimedBackend& timed = *timed_backend;
  const auto* cg = dynamic_cast<const CgBackend*>(&timed.inner());
  Mni stepper(std::move(timed_backend));
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  const auto setup_start = Clock::now();
  stepper.reset(*problem, problem->default_initial_state());
  const double setup = since(setup_start);
  const VectorXd d = VectorXd::Constant(problem->rows(), kDt * 1.0);  // Δ·ω, ω = constant:1
  long k = 0, iterations = 0;
  // The first sample apart from the later ones, each split into the backend's
  // factorization, its solve and the rest (evaluation and update).
  Phases first, later;
  const long products_before = cg ? cg->operator_products() : 0;
  for (auto _ : state) {
    const double factorized = timed.factorize_seconds, solved = timed.solve_seconds;
    const auto start = Clock::now();
    const StepReport report = stepper.step(static_cast<double>(k) * kDt, kDt, d);
    const double seconds = since(start);
    if (!report.updated) {
      state.SkipWithError(report.message.c_str());
      break;
    }
    Phases& into = k == 0 ? first : later;
    into.sample += seconds;
    into.factorize += timed.factorize_seconds - factorized;
    into.solve += timed.solve_seconds - solved;
    iterations += report.solve.iterations;
    ++k;
  }
  if (k > 1) later = later.per(static_cast<double>(k - 1));
  state.counters["n"] = problem->cols();
  state.counters["m"] = problem->rows();
  state.counters["nnz"] = static_cast<double>(
      static_cast<const GridLinearSystem&>(*problem).nonzeros());
  state.counters["iterations"] = k > 0 ? static_cast<double>(iterations) / k : 0.0;
  state.counters["factorizations"] = cg ? static_cast<double>(cg->preconditioner_factorizations()) : 0;
  state.counters["setup_s"] = setup;
  state.counters["analyze_s"] = timed.analyze_seconds;
  state.counters["products"] =
      cg && k > 0 ? static_cast<double>(cg->operator_products() - products_before) / k : 0.0;
  first.count(state, "first_");
  later.count(state, "later_");
  state.counters["peak_mb"] = peak_memory_mb();
  state.counters["final_residual"] = stepper.residual_norm(static_cast<double>(k) * kDt);
}

// ------------------------------------------------------- what a sample must move

struct Measured;
// The bytes one sample must move through memory, by phase (the backend's
// factorization, its solve, the rest of the sample), counted from the case's
// own iteration and product counts. `whole` is true where the model covers
// everything the backend reads and writes (cg without a lagged factor); the
// others are lower bounds: J, Jᵀ and the vectors alone, not the factor, J Jᵀ
// or the AMG hierarchy, which the bench does not see.
struct Traffic {
  double factorize = 0, solve = 0, rest = 0;
  bool whole = false;
  double total() const { return factorize + solve + rest; }
};

// ------------------------------------------------------- the setup, and its reuse

// One backend's set-up, run twice over one pattern with one AnalysisCache:
// cold (the cache empty, as a first run) and warm (as the next run of a batch,
// a tuning or a resumed run on the same problem).
struct SetupRun {
  double reset = 0, analyze = 0;  // reset: the stepper's, analysis included
  Phases first, later;            // later: the mean of the samples after the first
  long analyses = -1;             // analyses the backend made (-1: not a SparseBackend)
};
struct SetupReuse {
  std::string solver;
  double n = 0, nnz = 0, build = 0;  // build: the problem's construction
  SetupRun cold, warm;
  bool identical = false;  // the warm run's x, bit for bit the cold run's
  std::string error;
};

SetupRun setup_run(const Solver& solver, const Problem& problem,
                   const std::shared_ptr<AnalysisCache>& cache, int samples, VectorXd& x) {
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  std::unique_ptr<PseudoInverse> backend = make_backend(solver);
  backend->share_analyses(cache);
  auto timed_backend = std::make_unique<tvsolve_bench::TimedBackend>(std::move(backend));
  const tvsolve_bench::TimedBackend& timed = *timed_backend;
  const auto* sparse = dynamic_cast<const SparseBackend*>(&timed.inner());
  Mni stepper(std::move(timed_backend));
  SetupRun run;
  const auto start = Clock::now();
  stepper.reset(problem, problem.default_initial_state());
  run.reset = since(start);
  run.analyze = timed.analyze_seconds;
  const VectorXd d = VectorXd::Constant(problem.rows(), kDt * 1.0);
  for (int k = 0; k < samples; ++k) {
    const double factorized = timed.factorize_seconds, solved = timed.solve_seconds;
    const auto step_start = Clock::now();
    const StepReport report = stepper.step(static_cast<double>(k) * kDt, kDt, d);
    const double seconds = since(step_start);
    if (!report.updated) throw std::runtime_error(report.message);
    Phases& into = k == 0 ? run.first : run.later;
    into.sample += seconds;
    into.factorize += timed.factorize_seconds - factorized;
    into.solve += timed.solve_seconds - solved;
  }
  if (samples > 1) run.later = run.later.per(samples - 1);
  run.analyses = sparse ? sparse->analyses() : -1;
  x = stepper.x();
  return run;
}

SetupReuse setup_reuse(const Solver& solver, long n, int samples) {
  SetupReuse out;
  out.solver = solver.name;
  try {
    const auto built = std::chrono::steady_clock::now();
    const auto problem =
        builtin_plugins().problem("grid-linear", Config().set("n", n).set("kind", "well"));
    out.build = std::chrono::duration<double>(std::chrono::steady_clock::now() - built).count();
    out.n = problem->cols();
    out.nnz = static_cast<double>(static_cast<const GridLinearSystem&>(*problem).nonzeros());
    const auto cache = std::make_shared<AnalysisCache>();
    VectorXd cold_x, warm_x;
    out.cold = setup_run(solver, *problem, cache, samples, cold_x);
    out.warm = setup_run(solver, *problem, cache, samples, warm_x);
    out.identical = cold_x.size() == warm_x.size() &&
                    std::memcmp(cold_x.data(), warm_x.data(),
                                sizeof(double) * static_cast<std::size_t>(cold_x.size())) == 0;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

// The first sample of a run across 2 ranks (petsc_scaling ... breakdown, run by
// scripts/bench-sparse.sh under mpirun): its line, as petsc_scaling wrote it.
struct TwoRanks {
  bool found = false;
  std::string line;
  double unknowns = 0;
  std::map<std::string, double> value;  // breakdown key=value pairs
};

TwoRanks read_two_ranks(const std::string& path) {
  TwoRanks out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("2,", 0) == 0) {  // petsc_scaling's CSV line: ranks, unknowns, ...
      out.unknowns = std::atof(line.substr(2).c_str());
      continue;
    }
    if (line.rfind("breakdown,", 0) != 0) continue;
    out.found = true;
    out.line = line;
    std::istringstream fields(line.substr(10));
    for (std::string field; std::getline(fields, field, ',');) {
      const auto eq = field.find('=');
      if (eq != std::string::npos)
        out.value[field.substr(0, eq)] = std::atof(field.substr(eq + 1).c_str());
    }
  }
  return out;
}

// ------------------------------------------------------------- the report

struct Measured {
  std::string kind, solver;
  double n = 0, m = 0, nnz = 0, seconds = 0, cpu_seconds = 0, iterations = 0, factorizations = 0,
         setup = 0, peak_mb = 0, analyze = 0, products = 0;
  Phases first, later;  // later: the mean of the samples after the first
  long samples = 0;
  std::string error;
};

// The console output as usual, and every run kept for the report.
class Collector final : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration) continue;
      Measured m;
      const std::string name = run.benchmark_name();
      const auto slash = name.find('/');
      m.kind = name.substr(0, slash);
      m.solver = name.substr(slash + 1, name.find('/', slash + 1) - slash - 1);
      m.error = run.error_occurred ? run.error_message : "";
      m.samples = static_cast<long>(run.iterations);
      const double samples = std::max(1.0, static_cast<double>(run.iterations));
      m.seconds = run.real_accumulated_time / samples;
      m.cpu_seconds = run.cpu_accumulated_time / samples;  // of every thread of the process
      const auto counter = [&run](const char* key) {
        const auto it = run.counters.find(key);
        return it == run.counters.end() ? 0.0 : it->second.value;
      };
      m.n = counter("n");
      m.m = counter("m");
      m.nnz = counter("nnz");
      m.iterations = counter("iterations");
      m.factorizations = counter("factorizations");
      m.setup = counter("setup_s");
      m.peak_mb = counter("peak_mb");
      m.analyze = counter("analyze_s");
      m.products = counter("products");
      for (auto [phases, prefix] : {std::pair<Phases*, std::string>{&m.first, "first_"},
                                    std::pair<Phases*, std::string>{&m.later, "later_"}}) {
        phases->sample = counter((prefix + "sample_s").c_str());
        phases->factorize = counter((prefix + "factorize_s").c_str());
        phases->solve = counter((prefix + "solve_s").c_str());
      }
      measured.push_back(m);
    }
  }
  std::vector<Measured> measured;
};

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// "0.213 s", "41.7 ms", "380 µs".
std::string duration(double seconds) {
  if (seconds >= 1) return fixed(seconds, 2) + " s";
  if (seconds >= 1e-3) return fixed(seconds * 1e3, seconds >= 0.1 ? 0 : 1) + " ms";
  return fixed(seconds * 1e6, 0) + " µs";
}

std::string exponent_text(const LogLogFit& fit) {
  return fit.points >= 2 ? fixed(fit.slope, 2) + " (" + std::to_string(fit.points) + " sizes)" : "n/a";
}

const Measured* find(const std::vector<Measured>& all, const std::string& kind,
                     const std::string& solver, double n) {
  for (const Measured& m : all)
    if (m.kind == kind && m.solver == solver && m.error.empty() && m.n > 0 &&
        std::abs(std::log10(m.n / n)) < 0.05)
      return &m;
  return nullptr;
}

// log time against log nnz over 1e4 ≤ n ≤ 1e6 (the sizes the targets name).
LogLogFit growth(const std::vector<Measured>& all, const std::string& kind, const std::string& solver) {
  std::vector<double> x, y;
  for (const Measured& m : all)
    if (m.kind == kind && m.solver == solver && m.error.empty() && m.n >= 0.9e4 && m.n <= 1.1e6) {
      x.push_back(m.nnz);
      y.push_back(m.seconds);
    }
  return fit_log_log(x, y);
}

// The fastest of our backends (not the baselines) at about n unknowns.
const Measured* best_at(const std::vector<Measured>& all, const std::string& kind, double n) {
  const Measured* best = nullptr;
  for (const std::string solver : {"cg", "cg-none", "cg-lagged", "cholmod", "spqr"})
    if (const Measured* m = find(all, kind, solver, n))
      if (!best || m->seconds < best->seconds) best = m;
  return best;
}

std::string verdict(bool met) { return met ? "**met**" : "**missed**"; }

// "1.23 1.05 0.98": the load averages, to say how busy the machine was.
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one.empty() ? "unknown" : one + " " + five + " " + fifteen;
}

// What the load says about the times, for a machine of this many cores.
std::string busy_note(const std::string& load) {
  const double first = std::atof(load.c_str());
  const double cores = std::thread::hardware_concurrency();
  return first > 0.5 * cores ? ": the machine was shared with other work, so the times are "
                               "wall-clock times of a busy machine, higher than alone"
                             : "";
}

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "unset";
}

// The largest n of a kind's cases up to about 10^6: where the floor is stated.
double floor_size(const std::vector<Measured>& all, const std::string& kind) {
  double n = 0;
  for (const Measured& m : all)
    if (m.kind == kind && m.error.empty() && m.n <= 1.1e6) n = std::max(n, m.n);
  return n;
}

std::string ratio(double measured, double floor) {
  return floor > 0 ? fixed(measured / floor, 2) + "x" : "n/a";
}

std::string megabytes(double bytes) { return fixed(bytes / 1e6, bytes >= 1e8 ? 0 : 1) + " MB"; }

Traffic traffic(const Measured& c);

// Issue 22, item 3: each backend's sample against the time the machine's bandwidth allows.
void write_floor(std::ostream& md, const std::vector<Measured>& all,
                 const tvsolve_bench::Bandwidth& bw, const tvsolve_bench::Bandwidth& past) {
  if (bw.bytes_per_second <= 0) return;
  const double B = bw.bytes_per_second;
  const double P = past.bytes_per_second > 0 ? past.bytes_per_second : B;
  md << "## The bandwidth floor (issue 22)\n\n"
     << "Streaming bandwidth, measured in this run: STREAM's triad a = b + s c over three arrays of "
     << megabytes(bw.array_bytes) << " each (each the size of J's values and row indices, 12 "
     << "bytes an entry, at the largest case below), on " << bw.threads
     << " OpenMP threads with the static schedule of the backends' loops, the best of "
     << bw.repetitions << ": **" << fixed(B / 1e9, 2) << " GB/s** (2 arrays read, 1 written, "
     << "as STREAM counts). Over arrays past the caches, " << megabytes(past.array_bytes)
     << " each (at least twice the L3 cache this machine reports, "
     << megabytes(tvsolve_bench::level3_cache_bytes()) << "), the same triad gives **"
     << fixed(P / 1e9, 2) << " GB/s**: the floor below uses the first figure (what issue 22 "
        "asks); the column *past the cache* uses the second, the floor of a sample whose data "
        "the caches do not hold.\n\n"
     << "The floor of a sample is the bytes it must move over that bandwidth. The bytes are "
        "counted from the case's own counts (CG iterations and products with G = J Jᵀ per "
        "sample, as the backend reported them): each product reads J and Jᵀ (values and "
        "indices) and its vectors; Eigen's CG recurrence makes 18 passes over m entries an "
        "iteration; once a sample J is read and copied, its values are gathered into row order "
        "(cg), the Jacobi diagonal is formed and dx = Jᵀ y; the rest of the sample writes J "
        "and f (the evaluation) and updates x. For `cg` and `cg-none` that is everything the "
        "sample touches; for the others it counts J, Jᵀ and the vectors alone (not the "
        "factor, J Jᵀ or the AMG hierarchy), a lower bound, so their ratios say how much "
        "more than streaming J the method costs. Phases are the mean of the samples after "
        "the first, timed from outside the backend (factorize, solve; the rest is the "
        "evaluation and the update). On a machine shared with other work the wall-clock "
        "ratios grow with the load; the CPU columns do not: alone on the machine, a sample's "
        "wall time would lie between its CPU time per thread (every part on all threads) and "
        "its CPU time (every part on one).\n\n";
  for (const std::string kind : {"well", "laplacian"}) {
    const double n = floor_size(all, kind);
    if (n <= 0) continue;
    md << "kind=" << kind << ", n = " << fixed(n, 0) << ":\n\n"
       << "| solver | per sample | products / iterations | bytes a sample moves | floor | "
          "per sample / floor | CPU / floor: per thread, all | factorize / floor | solve / floor | "
          "rest / floor | per sample / floor past the cache |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Solver& s : solvers()) {
      const Measured* m = find(all, kind, s.name, n);
      if (!m) continue;
      const Traffic t = traffic(*m);
      md << "| " << m->solver << (t.whole ? "" : " (lower bound)") << " | " << duration(m->seconds)
         << " | "
         << (m->products > 0 ? fixed(m->products, 1) + " / " : std::string())
         << (m->iterations > 0 ? fixed(m->iterations, 1) : "") << " | "
         << megabytes(t.total()) << " | " << duration(t.total() / B) << " | "
         << ratio(m->seconds, t.total() / B) << " | "
         << ratio(m->cpu_seconds / bw.threads, t.total() / B) << ", "
         << ratio(m->cpu_seconds, t.total() / B) << " | ";
      if (m->samples > 1)
        md << ratio(m->later.factorize, t.factorize / B) << " | "
           << ratio(m->later.solve, t.solve / B) << " | "
           << ratio(m->later.sample - m->later.factorize - m->later.solve, t.rest / B) << " | ";
      else
        md << " | | | ";
      md << ratio(m->seconds, t.total() / P) << " |\n";
    }
    md << "\n";
  }
  const double n = floor_size(all, "well");
  if (const Measured* cg = find(all, "well", "cg", n)) {
    const double floor = traffic(*cg).total() / B;
    md << "| target | measured | verdict |\n|---|---|---|\n"
       << "| kind=well, n = " << fixed(n, 0) << ": cg within 1.5x of the bandwidth floor | "
       << duration(cg->seconds) << " against " << duration(floor) << ": "
       << ratio(cg->seconds, floor) << " (CPU per thread " << ratio(cg->cpu_seconds / bw.threads, floor)
       << ", all " << ratio(cg->cpu_seconds, floor) << "; past the cache "
       << ratio(cg->seconds, traffic(*cg).total() / P) << ") | "
       << verdict(cg->seconds <= 1.5 * floor) << " |\n\n";
  }
}

// Issue 22, item 4: the first sample against the later ones, and what a second run over the
// same pattern saves.
void write_setup(std::ostream& md, const std::vector<SetupReuse>& setups, const TwoRanks& two) {
  if (setups.empty() && !two.found) return;
  md << "## The first sample, and reuse across runs (issue 22)\n\n"
     << "Each backend run twice on kind=well over one pattern with one `AnalysisCache` (what "
        "`Plugins::backend` gives the runs of a batch, a tuning or a study, and a resumed run "
        "in the same process): cold, the cache empty; warm, the next run. Reset is the "
        "stepper's (the first evaluation of f and J, the work vectors, the backend's "
        "analysis); analysis is the backend's `analyze` alone. For `cg` the analysis is the "
        "row structure of J (a counting sort); for `cholmod`, the fill-reducing ordering "
        "and symbolic factorization of J Jᵀ; for `petsc`, J's pattern converted to PETSc's "
        "rows. `petsc`'s first factorize creates J, Jᵀ (MatTranspose) and J Jᵀ (the "
        "product's symbolic and numeric phases) and the KSP; its first solve builds "
        "BoomerAMG's hierarchy, kept for the later samples. Later: the mean of the samples "
        "after the first.\n\n"
     << "| solver | n | problem built | reset (analysis) | first sample: factorize / solve / rest | "
        "later sample: factorize / solve | (reset + first) / later | warm reset (analysis) | "
        "warm first sample | cold / warm, reset + first | analyses cold, warm | warm x = cold x |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SetupReuse& r : setups) {
    if (!r.error.empty()) {
      md << "| " << r.solver << " | failed: " << r.error << " |||||||||||\n";
      continue;
    }
    const SetupRun& c = r.cold;
    const SetupRun& w = r.warm;
    const double cold_start = c.reset + c.first.sample, warm_start = w.reset + w.first.sample;
    md << "| " << r.solver << " | " << fixed(r.n, 0) << " | " << duration(r.build) << " | "
       << duration(c.reset) << " (" << duration(c.analyze) << ") | " << duration(c.first.factorize)
       << " / " << duration(c.first.solve) << " / "
       << duration(c.first.sample - c.first.factorize - c.first.solve) << " | "
       << duration(c.later.factorize) << " / " << duration(c.later.solve) << " | "
       << ratio(cold_start, c.later.sample) << " | " << duration(w.reset) << " ("
       << duration(w.analyze) << ") | " << duration(w.first.sample) << " | "
       << ratio(cold_start, warm_start) << " | "
       << (c.analyses >= 0 ? std::to_string(c.analyses) + ", " + std::to_string(w.analyses) : "—")
       << " | " << (r.identical ? "yes" : "**no**") << " |\n";
  }
  md << "\n";
  if (two.found) {
    const auto get = [&two](const char* key) {
      const auto it = two.value.find(key);
      return it == two.value.end() ? 0.0 : it->second;
    };
    const double first = get("first_sample"), later = get("later_sample");
    md << "Across 2 ranks (`mpirun -n 2 petsc_scaling " << fixed(two.unknowns, 0)
       << " well hypre 8 breakdown`, run "
          "by the script just before this binary; rank 0's clocks, the backend timed from "
          "outside as above): analysis "
       << duration(get("analyze")) << ", first sample " << duration(first) << " (factorize "
       << duration(get("first_factorize")) << ", solve " << duration(get("first_solve"))
       << "), later samples " << duration(later) << " (factorize "
       << duration(get("later_factorize")) << ", solve " << duration(get("later_solve"))
       << ").\n\n"
       << "| target | measured | verdict |\n|---|---|---|\n"
       << "| petsc/hypre, n = " << fixed(two.unknowns, 0)
       << ", 2 ranks: first sample under 5x a later one | "
       << duration(first) << " against " << duration(later) << ": " << ratio(first, later)
       << " | " << verdict(later > 0 && first < 5 * later) << " |\n\n";
  }
}

Traffic traffic(const Measured& c) {
  const double nnz = c.nnz, rows = c.m, cols = c.n;
  const double J = 12 * nnz + 4 * (cols + 1);   // values, row indices, column starts
  const double Jt = 12 * nnz + 4 * (rows + 1);  // Jᵀ: the same, by rows
  Traffic t;
  // The problem writes J's values and f; the update reads x and dx and writes x.
  t.rest = 8 * nnz + 8 * rows + 3 * 8 * cols;
  if (c.solver == "cg" || c.solver == "cg-none") {
    t.whole = true;
    // One product G v = J (Jᵀ v): J and Jᵀ read, v read, Jᵀ v written and read,
    // G v read and written. Eigen's recurrence, per iteration: its dot products
    // and the updates of x, r, z and p, and the zeroing of G p: 18 passes over m entries.
    const double product = J + Jt + 8 * rows + 2 * 8 * cols + 2 * 8 * rows;
    const double recurrence = 18 * 8 * rows;
    // Then dx = Jᵀ y once.
    t.solve = c.products * product + c.iterations * recurrence + J + 8 * rows + 8 * cols;
    // J read and its copy written (its check fused with the copy, at the least),
    // Jᵀ's values gathered into row order, and (jacobi) the diagonal of J Jᵀ.
    t.factorize = 16 * nnz + (8 + 4 + 8) * nnz;
    if (c.solver == "cg") t.factorize += Jt + 3 * 8 * rows;
  } else if (c.solver.rfind("petsc", 0) == 0) {
    // J and Jᵀ read at least once a KSP iteration (A = J Jᵀ is read, at least as large),
    // and to form Jᵀ and J Jᵀ; dx = Jᵀ y.
    t.factorize = 2 * (J + Jt);
    t.solve = c.iterations * (J + Jt + 5 * 8 * rows) + Jt + 8 * rows + 8 * cols;
  } else {
    t.factorize = J + Jt;  // a factorization reads J (and forms Jᵀ or J Jᵀ from it)
    t.solve = 2 * 8 * rows + 8 * cols;
  }
  return t;
}

void write_report(const std::vector<Measured>& all, const std::string& out,
                  const std::string& load_before, const tvsolve_bench::Bandwidth& bandwidth,
                  const tvsolve_bench::Bandwidth& past_cache, const std::vector<SetupReuse>& setups, const TwoRanks& two_ranks,
                  const std::string& name, const std::string& filter) {
  std::ostringstream csv, md;
  csv << "kind,solver,n,m,nnz,seconds_per_sample,cpu_seconds_per_sample,iterations_per_sample,"
         "lagged_factorizations,setup_seconds,peak_rss_mb,samples,analyze_seconds,"
         "products_per_sample,first_sample_seconds,first_factorize_seconds,first_solve_seconds,"
         "later_sample_seconds,later_factorize_seconds,later_solve_seconds,error\n";
  csv.precision(6);
  for (const Measured& m : all)
    csv << m.kind << ',' << m.solver << ',' << m.n << ',' << m.m << ',' << m.nnz << ','
        << m.seconds << ',' << m.cpu_seconds << ',' << m.iterations << ',' << m.factorizations << ',' << m.setup << ','
        << m.peak_mb << ',' << m.samples << ',' << m.analyze << ',' << m.products << ','
        << m.first.sample << ',' << m.first.factorize << ',' << m.first.solve << ','
        << m.later.sample << ',' << m.later.factorize << ',' << m.later.solve << ",\""
        << m.error << "\"\n";

  std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << "<!-- generated by `bash scripts/bench-sparse.sh` (bench/bench_sparse.cpp --report); "
        "edit bench/bench_sparse.cpp, not this file -->\n"
     << "# Sparse scaling: per-sample cost on grid-linear\n\n"
     << "One MNI sample (evaluate f and J, factorize or iterate, solve, update) on "
        "`grid-linear` (2-D, m = n/2 for kind=well, one equation per node for "
        "kind=laplacian), constant noise, Δ = 0.01, measured by Google Benchmark in one run "
        "of `bench_sparse` on " << date << ".\n\n"
     << "Machine and build: " << report::machine_text() << ". OpenMP: `OMP_NUM_THREADS` "
     << environment("OMP_NUM_THREADS") << ", `OMP_WAIT_POLICY` " << environment("OMP_WAIT_POLICY")
     << ". Load average (1, 5, 15 min) " << load_before << " at the start and " << load_average()
     << " at the end" << busy_note(load_before) << ".\n\n"
     << "The analysis at reset is timed apart (setup); `-afresh` redoes it at every sample. "
        "Per sample is wall-clock time, which the verdicts use; CPU is the process's CPU "
        "time per sample over all its threads, which other work on the machine inflates "
        "less (alone on the machine, wall ≈ CPU / threads for the parallel parts). "
        "Peak RSS is that of the case alone (freed heap trimmed and VmHWM reset before it). "
        "Iterations are CG "
        "iterations per sample; lagged factorizations, those of cg's lagged CHOLMOD factor "
        "over the case's samples.\n\n";
  if (!filter.empty())
    md << "**A part of the sweep**: only the cases matching `--benchmark_filter=" << filter
       << "` were run (the targets below are of those cases alone).\n\n";

  // Targets, from the measurements.
  const Measured* well = best_at(all, "well", 1e6);
  const Measured* lap = best_at(all, "laplacian", 1e6);
  md << "## The targets of issue 12\n\n| target | measured | verdict |\n|---|---|---|\n";
  if (well)
    md << "| kind=well, 10^6 unknowns: one MNI sample under 0.3 s amortized | " << well->solver
       << ": " << duration(well->seconds) << " (CPU " << duration(well->cpu_seconds) << ")"
       << " | " << verdict(well->seconds < 0.3) << " |\n";
  if (lap)
    md << "| kind=laplacian, 10^6 unknowns: under 1.5 s amortized | " << lap->solver << ": "
       << duration(lap->seconds) << " (CPU " << duration(lap->cpu_seconds) << ")"
       << (lap->solver == "cg-lagged" ? " (lagged preconditioner, " +
                                         fixed(lap->factorizations, 0) + " factorizations in " +
                                         std::to_string(lap->samples) + " samples)" : "")
       << " | " << verdict(lap->seconds < 1.5) << " |\n";
  for (const Measured* best : {well, lap})
    if (best) {
      const LogLogFit fit = growth(all, best->kind, best->solver);
      md << "| kind=" << best->kind << ": per-sample cost of the best backend (" << best->solver
         << ") grows no faster than nnz^1.2 from 10^4 to 10^6 | exponent " << exponent_text(fit)
         << " | " << verdict(fit.points >= 2 && fit.slope <= 1.2) << " |\n";
    }
  for (const std::string kind : {"well", "laplacian"})
    for (const std::string backend : {"cholmod", "spqr"}) {
      const Measured* reused = find(all, kind, backend, 1e6);
      const Measured* fresh = find(all, kind, backend + "-afresh", 1e6);
      if (reused && fresh)
        md << "| kind=" << kind << ", 10^6: " << backend << " with its analysis reused at least "
           << "1.5x faster per sample than afresh | " << duration(reused->seconds) << " vs "
           << duration(fresh->seconds) << ": " << fixed(fresh->seconds / reused->seconds, 2)
           << "x | " << verdict(fresh->seconds >= 1.5 * reused->seconds) << " |\n";
    }
  for (const std::string kind : {"well", "laplacian"})
    for (const std::string baseline : {"eigen-sparseqr", "eigen-ldlt"}) {
      // At the largest size the baseline ran at.
      double n = 0;
      for (const Measured& m : all)
        if (m.kind == kind && m.solver == baseline && m.error.empty()) n = std::max(n, m.n);
      const Measured* best = best_at(all, kind, n);
      const Measured* eigen = find(all, kind, baseline, n);
      if (best && eigen)
        md << "| kind=" << kind << ": the best backend faster than " << baseline
           << " (n = " << fixed(n, 0) << ", the largest it ran at) | " << best->solver << " "
           << duration(best->seconds) << " vs " << duration(eigen->seconds) << ": "
           << fixed(eigen->seconds / best->seconds, 1) << "x | "
           << verdict(best->seconds < eigen->seconds) << " |\n";
    }
  double peak = 0;
  for (const Measured& m : all)
    if (m.n >= 0.9e6 && m.n <= 1.1e6 && m.error.empty()) peak = std::max(peak, m.peak_mb);
  if (peak > 0)
    md << "| memory O(nnz): 10^6 unknowns within 4 GB | largest peak RSS of a 10^6 case: "
       << fixed(peak / 1024, 2) << " GB | " << verdict(peak < 4096) << " |\n";
  md << "\n";

  // The table, per kind.
  for (const std::string kind : {"well", "laplacian"}) {
    md << "## kind=" << kind << "\n\n| solver | n | nnz(J) | per sample | CPU | iterations | "
       << "lagged factorizations | setup | peak RSS | samples |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Solver& s : solvers())
      for (const Measured& m : all)
        if (m.kind == kind && m.solver == s.name) {
          md << "| " << m.solver << " | " << fixed(m.n, 0) << " | " << fixed(m.nnz, 0) << " | ";
          if (!m.error.empty()) {
            md << "failed: " << m.error << " | | | | | | |\n";
            continue;
          }
          md << duration(m.seconds) << " | " << duration(m.cpu_seconds) << " | "
             << (m.iterations > 0 ? fixed(m.iterations, 1) : "")
             << " | " << (s.name == "cg-lagged" ? fixed(m.factorizations, 0) : "") << " | "
             << duration(m.setup) << " | " << fixed(m.peak_mb, 0) << " MB | " << m.samples << " |\n";
        }
    md << "\nFitted exponent of per-sample time against nnz, 10^4 ≤ n ≤ 10^6:";
    for (const Solver& s : solvers()) {
      const LogLogFit fit = growth(all, kind, s.name);
      if (fit.points >= 2) md << " " << s.name << " " << fixed(fit.slope, 2) << ";";
    }
    md << "\n\n";
  }
  write_floor(md, all, bandwidth, past_cache);
  write_setup(md, setups, two_ranks);
  md << "![per-sample time against nnz](" << name << ".png)\n";

  // The figure holds its own data: one table per series.
  report::Figure figure = report::make_figure(name + ".png", "Sparse scaling (bench_sparse)",
                                              "per-sample time against nnz", 2, 640, 480);
  for (const std::string kind : {"well", "laplacian"}) {
    report::Plot plot;
    plot.title = "grid-linear kind=" + kind;
    plot.xlabel = "nnz(J)";
    plot.ylabel = "seconds per MNI sample";
    plot.log_x = plot.log_y = true;
    plot.key = "top left";
    for (const Solver& s : solvers()) {
      report::DataTable table{{"nnz", "seconds"}, {}};
      for (const Measured& m : all)
        if (m.kind == kind && m.solver == s.name && m.error.empty())
          table.add_row({m.nnz, m.seconds});
      if (table.rows.empty()) continue;
      const std::string series = kind + "-" + s.name;
      figure.data[series] = table;
      plot.series.push_back({series, s.name, "1", "2", "", "linespoints lw 2 pt 7"});
    }
    figure.plots.push_back(plot);
  }
  report::Report result{name, md.str(), csv.str(), {figure}, ""};
  const bool figures = report::gnuplot_available();
  if (!figures) std::cout << "gnuplot not found: no figure\n";
  report::write_report(result, out, figures);
  std::cout << report::written_text(result, out, figures) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  // Google Benchmark takes its own flags out of argv; a filter is said in the report.
  std::string filter;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]).rfind("--benchmark_filter=", 0) == 0) filter = argv[i] + 19;
  benchmark::Initialize(&argc, argv);
  long max_n = 10000000;
  std::string report_dir, two_ranks_file, name = "sparse-scaling";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--max-n=", 0) == 0) {
      max_n = std::stol(arg.substr(8));
    } else if (arg.rfind("--report=", 0) == 0) {
      report_dir = arg.substr(9);
    } else if (arg.rfind("--two-ranks=", 0) == 0) {
      two_ranks_file = arg.substr(12);
    } else if (arg.rfind("--name=", 0) == 0) {
      name = arg.substr(7);
    } else {
      std::cerr << "bench_sparse: unknown argument '" << arg
                << "' (known: --max-n=N, --report=DIR, --two-ranks=FILE, --name=NAME, and Google Benchmark's)\n";
      return 2;
    }
  }
  const BackendRegistry& backends = builtin_plugins().backends;
  for (const std::string kind : {"well", "laplacian"})
    for (const Solver& s : solvers()) {
      // A backend this build left out (no SuiteSparse) is not run.
      const std::string base = s.backend.substr(0, s.backend.find("-afresh"));
      const bool available = s.backend.rfind("eigen-", 0) == 0 ||
                             (backends.contains(base) &&
                              (s.name != "cg-lagged" || backends.contains("cholmod")));
      if (!available) continue;
      for (const long n : {1000L, 10000L, 100000L, 1000000L, 10000000L}) {
        if (n > max_n || n > (kind == "well" ? s.max_well : s.max_laplacian)) continue;
        benchmark::RegisterBenchmark((kind + "/" + s.name + "/" + std::to_string(n)).c_str(),
                                     sample_cost, s, kind, n)
            ->Iterations(samples_for(s, n))
            ->UseRealTime()
            ->MeasureProcessCPUTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
  Collector collector;
  const std::string load_before = load_average();
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();
  if (report_dir.empty()) return 0;
  // The bandwidth, over arrays the size of the largest case's J (values and indices) up to 10^6.
  double nnz = 0;
  for (const Measured& m : collector.measured)
    if (m.error.empty() && m.n <= 1.1e6) nnz = std::max(nnz, m.nnz);
  const tvsolve_bench::Bandwidth bandwidth =
      tvsolve_bench::stream_triad(static_cast<std::size_t>(std::max(12.0 * nnz, 1e6)));
  // And over arrays no cache holds: twice the L3 the machine reports, 256 MB at least.
  const tvsolve_bench::Bandwidth past_cache = tvsolve_bench::stream_triad(static_cast<std::size_t>(
      std::max(2.0 * static_cast<double>(tvsolve_bench::level3_cache_bytes()), 2.56e8)));
  std::cout << "triad bandwidth " << bandwidth.bytes_per_second / 1e9 << " GB/s on "
            << bandwidth.threads << " threads; past the cache "
            << past_cache.bytes_per_second / 1e9 << " GB/s\n";
  // The set-up and its reuse, at the largest size up to 10^6.
  std::vector<SetupReuse> setups;
  const long setup_n = std::min(max_n, 1000000L);
  for (const Solver& s : solvers())
    if ((s.name == "cg" || s.name == "cholmod" || s.name == "petsc-hypre") &&
        backends.contains(s.backend)) {
      const int samples = s.name == "cholmod" && setup_n >= 1000000 ? 2 : 4;
      setups.push_back(setup_reuse(s, setup_n, samples));
      std::cout << "setup of " << s.name << " at n = " << setup_n << ": "
                << (setups.back().error.empty() ? "done" : setups.back().error) << "\n";
    }
  const TwoRanks two_ranks = two_ranks_file.empty() ? TwoRanks{} : read_two_ranks(two_ranks_file);
  if (!two_ranks_file.empty() && !two_ranks.found)
    std::cout << "no breakdown line in " << two_ranks_file << ": the 2-rank row is left out\n";
  write_report(collector.measured, report_dir, load_before, bandwidth, past_cache, setups,
               two_ranks, name, filter);
  return 0;
}
