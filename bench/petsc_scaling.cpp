// Strong scaling of the petsc backend across MPI ranks (scripts/bench-distributed.sh,
// docs/results/distributed-scaling.md): grid-linear spread over the ranks, MNI
// with the petsc backend, per sample: its time (rank 0's clock; every sample ends
// in collective calls, so the ranks keep step), the KSP iterations, and each
// rank's peak memory. The first sample pays the set-up (J's structure, the
// symbolic J Jᵀ, the preconditioner); it is reported apart.
//
// Not a Google Benchmark: a run across ranks is one collective experiment,
// started by mpirun, whose samples are the repetitions.
//
//   mpirun -n 2 petsc_scaling N laplacian|well gamg|hypre|direct SAMPLES [noise=SPEC]
//   petsc_scaling N laplacian cg-lagged SAMPLES whole   (the one-process problem and backend)
//
// With `breakdown`, a second line on rank 0 splits the first sample and the later
// ones into the backend's factorization and solve, timed from outside it
// (bench/timed_backend.hpp; bench_sparse --two-ranks reads it, issue 22):
//   breakdown,analyze=S,first_sample=S,first_factorize=S,first_solve=S,later_sample=S,...
//
// The noise is bench_sparse's, constant:1, unless noise=SPEC says otherwise (a noise
// drawn afresh at each sample, uniform:0,2, changes the right-hand side more from one
// sample to the next, so the warm start saves fewer CG iterations).
#include "tvsolve/backends/petsc.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/sparse.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/steppers/rules.hpp"

#include "timed_backend.hpp"

#include <mpi.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace tvsolve;

namespace {

using Clock = std::chrono::steady_clock;

// VmHWM of /proc/self/status, in MB: this process's peak resident memory.
double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(1 << 20, '\n');
  }
  return -1;
}

// User and system CPU seconds of this process so far.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

class SampleClock final : public Observer {
 public:
  void on_start(const Problem&, const SimulateOptions&) override { last_ = Clock::now(); }
  void on_sample(const Sample& s, const Eigen::VectorXd&) override {
    const auto now = Clock::now();
    seconds.push_back(std::chrono::duration<double>(now - last_).count());
    cpu.push_back(cpu_seconds());
    iterations.push_back(s.iterations);
    if (timed) {
      factorize.push_back(timed->factorize_seconds);
      solve.push_back(timed->solve_seconds);
    }
    last_ = now;
  }
  std::vector<double> seconds, cpu;  // cpu: this rank's CPU seconds at each sample's end
  std::vector<int> iterations;
  // With a timed backend: its seconds in factorize and solve so far, at each sample's end.
  const tvsolve_bench::TimedBackend* timed = nullptr;
  std::vector<double> factorize, solve;

 private:
  Clock::time_point last_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: petsc_scaling N laplacian|well gamg|hypre|direct|cg-lagged SAMPLES "
                 "[whole] [noise=SPEC]\n";
    return 2;
  }
  GridLinearOptions o;
  o.n = std::stol(argv[1]);
  o.kind = std::string(argv[2]) == "well" ? GridKind::Well : GridKind::Laplacian;
  const std::string solver = argv[3];
  const int samples = std::stoi(argv[4]);
  bool whole = false;  // the one-process problem
  bool breakdown = false;
  std::string noise_spec = "constant:1";
  for (int a = 5; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "whole") whole = true;
    else if (arg == "breakdown") breakdown = true;
    else if (arg.rfind("noise=", 0) == 0) noise_spec = arg.substr(6);
    else {
      std::cerr << "petsc_scaling: unknown argument '" << arg << "'\n";
      return 2;
    }
  }
  const ProcessGroup processes = mpi_processes();  // starts PETSc under mpirun
  Config settings;
  std::string backend = "petsc";
  if (solver == "direct") {
    settings.set("solver", "direct");
  } else if (solver == "cg-lagged") {  // the sparse issue's best on this input (docs/sparse.md)
    backend = "cg";
    settings.set("preconditioner", "lagged").set("tolerance", 1e-10);
  } else {
    settings.set("preconditioner", solver).set("tolerance", 1e-10);
  }

  const auto built = Clock::now();
  std::unique_ptr<Problem> problem = whole ? std::unique_ptr<Problem>(new GridLinearSystem(o))
                                           : make_distributed_grid_linear(o);
  const double build_seconds = std::chrono::duration<double>(Clock::now() - built).count();
  const double rss_built = peak_rss_mb();
  std::unique_ptr<Stepper> stepper;
  const tvsolve_bench::TimedBackend* timed = nullptr;
  if (breakdown) {  // MNI with its default gains, as builtin_plugins().stepper("mni") makes it
    auto wrapped = std::make_unique<tvsolve_bench::TimedBackend>(
        builtin_plugins().backends.create(backend, settings));
    timed = wrapped.get();
    stepper = std::make_unique<Mni>(std::move(wrapped));
  } else {
    stepper = builtin_plugins().stepper("mni", {}, backend, settings);
  }
  const auto noise = builtin_plugins().disturbance(noise_spec, 1);
  SimulateOptions options;
  options.dt = 0.01;
  options.tf = options.dt * (samples + 1);  // the last sample is measured, not updated
  options.keep_trace = false;
  SampleClock clock;
  clock.timed = timed;
  const Result r = simulate(*problem, *stepper, *noise, problem->default_initial_state(), options,
                            {&clock});
  // Per rank: peak memory after the problem was built and at the end, CPU seconds of the
  // steady samples (what the sample would take on a core of its own; a loaded machine's
  // wall clock is longer).
  const std::size_t n_cpu = clock.cpu.size();
  const double mine[3] = {rss_built, peak_rss_mb(),
                          n_cpu > 2 ? (clock.cpu[n_cpu - 2] - clock.cpu[0]) / double(n_cpu - 2)
                                    : 0.0};
  std::vector<double> all(3 * static_cast<std::size_t>(processes.size));
  if (processes.size > 1) MPI_Gather(mine, 3, MPI_DOUBLE, all.data(), 3, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  else std::copy(mine, mine + 3, all.begin());
  if (processes.rank != 0) return 0;
  // Sample 0: set-up and first solve; samples 1 … samples − 1: the steady cost.
  const std::size_t updates = std::min<std::size_t>(clock.seconds.size() - 1,
                                                    static_cast<std::size_t>(samples));
  double steady = 0, iterations = 0;
  for (std::size_t k = 1; k < updates; ++k) {
    steady += clock.seconds[k];
    iterations += clock.iterations[k];
  }
  const double per_sample = steady / static_cast<double>(updates - 1);
  std::string built_mb, peaks, cpu;
  char text[32];
  for (std::size_t q = 0; q < static_cast<std::size_t>(processes.size); ++q) {
    const std::string sep = q == 0 ? "" : ";";
    built_mb += sep + std::to_string(static_cast<long>(all[3 * q]));
    peaks += sep + std::to_string(static_cast<long>(all[3 * q + 1]));
    std::snprintf(text, sizeof text, "%.3f", all[3 * q + 2]);
    cpu += sep + text;
  }
  const Distribution* d = problem->distribution();
  const long unknowns = d ? static_cast<long>(d->layout().global_cols) : problem->cols();
  const std::string name = backend == "petsc" ? "petsc-" + solver : backend;
  std::printf("%d,%ld,%s,%s,%s,%s,%.3f,%.3f,%.4f,%s,%.1f,%d,%s,%s\n", processes.size, unknowns,
              argv[2], noise_spec.c_str(), name.c_str(), to_string(r.summary.status), build_seconds, clock.seconds[0],
              per_sample, cpu.c_str(), iterations / static_cast<double>(updates - 1),
              clock.iterations[0], built_mb.c_str(), peaks.c_str());
  if (timed && clock.factorize.size() >= 2 && updates >= 2) {
    // From the running totals at each sample's end. The analysis is the reset's, before
    // the first sample's clock starts (on_start): reported apart, not inside first_sample.
    const double later_factorize =
        (clock.factorize[updates - 1] - clock.factorize[0]) / static_cast<double>(updates - 1);
    const double later_solve =
        (clock.solve[updates - 1] - clock.solve[0]) / static_cast<double>(updates - 1);
    std::printf("breakdown,analyze=%.4f,first_sample=%.4f,first_factorize=%.4f,first_solve=%.4f,"
                "later_sample=%.4f,later_factorize=%.4f,later_solve=%.4f\n",
                timed->analyze_seconds, clock.seconds[0], clock.factorize[0], clock.solve[0],
                per_sample, later_factorize, later_solve);
  }
  return r.summary.status == RunStatus::Completed ? 0 : 1;
}
