// A run's bits depend on neither the heap nor the BLAS' threads: every backend gives the
// same x and residuals, bit for bit, when the heap was shifted before the run by blocks
// held in between (what earlier runs, other threads or glibc's moving mmap threshold do to
// a real process). SPQR through ATLAS's dnrm2 once did not: two identical spqr runs in one
// process differed in the last bits (docs/reliability.md). The OpenMP thread count is
// tests/test_sparse_runs.cpp's.
#include "cli_runner.hpp"
#include "tvsolve/backends/sparse_backend.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/simulate.hpp"

#include <catch2/catch.hpp>

#ifdef TVSOLVE_HAVE_SUITESPARSE
#include <SuiteSparse_config.h>
#endif

#include <dlfcn.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

using namespace tvsolve;

namespace {

const Plugins& plugins() { return builtin_plugins(); }

// zdt with `backend`, or the ceres stepper when `backend` names its linear solver.
Result run(const Problem& problem, const std::string& backend) {
  const Config settings =
      backend == "cg"      ? Config().set("tolerance", 1e-14).set("max_iterations", 5000)
      : backend == "petsc" ? Config().set("tolerance", 1e-13)
                           : Config();
  const std::string ceres = "ceres ";
  const bool is_ceres = backend.compare(0, ceres.size(), ceres) == 0;
  auto stepper =
      is_ceres ? plugins().stepper("ceres", Config().set("linear_solver", backend.substr(ceres.size())))
               : plugins().stepper("zdt", {}, backend, settings);
  const auto noise = plugins().disturbance("constant:1", 1);
  SimulateOptions o;
  o.tf = 0.05;
  o.dt = 0.01;
  return simulate(problem, *stepper, *noise, problem.default_initial_state(), o);
}

// Blocks held while a run allocates, so that its blocks land elsewhere: small ones, and a
// large one whose size is an odd multiple of 16 bytes for odd shifts (a block that landed at
// 0 modulo 32 then lands at 16). Large blocks come from the heap's top once glibc has raised
// its mmap threshold, which it does when the first run frees its large blocks.
struct HeapShift {
  explicit HeapShift(int shift) {
    for (int k = 0; k <= 3 * shift; ++k) blocks.emplace_back(std::malloc(16 * (2 * shift + 1)));
    blocks.emplace_back(std::malloc(300000 + 16 * static_cast<std::size_t>(shift)));
  }
  struct Free {
    void operator()(void* p) const { std::free(p); }
  };
  std::vector<std::unique_ptr<void, Free>> blocks;
};

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool is_sparse(const std::string& backend) {
  return dynamic_cast<SparseBackend*>(plugins().backends.create(backend, {}).get()) != nullptr;
}

void check_same_bits(const std::string& problem_settings, const Problem& problem,
                     const std::string& backend) {
  INFO(backend << " on grid-linear " << problem_settings);
  const Result reference = run(problem, backend);
  REQUIRE(reference.summary.status == RunStatus::Completed);
  for (int shift = 1; shift <= 4; ++shift) {
    INFO("heap shifted by " << shift);
    const HeapShift held(shift);
    const Result r = run(problem, backend);
    REQUIRE(r.trace.size() == reference.trace.size());
    for (std::size_t k = 0; k < r.trace.size(); ++k)
      CHECK(r.trace[k].residual == reference.trace[k].residual);
    CHECK(r.x_final == reference.x_final);
  }
}

}  // namespace

TEST_CASE("every backend gives the same bits wherever the heap puts its blocks",
          "[reproducible][sparse][dense]") {
  // Every backend on a J small enough to densify; the sparse ones on one with large fronts.
  const auto small = plugins().problem("grid-linear", Config().set("n", 64));
  for (const std::string& backend : plugins().backends.names())
    check_same_bits("n=64", *small, backend);
  const auto large = plugins().problem("grid-linear", Config().set("n", 10000));
  for (const std::string& backend : plugins().backends.names())
    if (is_sparse(backend))
      check_same_bits("n=10000", *large, backend);
  // Ceres' own linear solvers (CHOLMOD's for the sparse one) go through the same memory.
  const auto steppers = plugins().steppers.names();
  if (std::find(steppers.begin(), steppers.end(), "ceres") != steppers.end())
    for (const std::string solver : {"dense-qr", "sparse-normal-cholesky"})
      check_same_bits("n=64", *small, "ceres " + solver);
}

#ifdef TVSOLVE_HAVE_SUITESPARSE
// Issue 23 item 17's run, which once differed at k = 19 in the last three digits under load.
// Before the aligned allocator, glibc's mmap threshold at 4096 bytes (every large block
// mmapped, so placed elsewhere) gave 2.1478694352234262 at k = 19 against
// 2.1478694352234462 by default. (Under ASan the tunable is ignored: the runs then agree
// trivially.)
TEST_CASE("the bratu spqr run gives the same trace wherever glibc puts the large blocks",
          "[reproducible][sparse][cli]") {
  const std::string args = "run --problem bratu --set n=900 --set lambda=3.3 --backend spqr "
                           "--stepper nri --tf .2 --trace-state --trace ";
  std::vector<std::string> traces;
  for (const char* tunables : {"", "glibc.malloc.mmap_threshold=4096",
                               "glibc.malloc.mmap_threshold=33554432:glibc.malloc.top_pad=48"}) {
    INFO("GLIBC_TUNABLES=" << tunables);
    const std::string trace = "reproducible_bits_trace.csv";
    setenv("GLIBC_TUNABLES", tunables, 1);
    const auto out = tvsolve_test::run_cli(args + trace);
    unsetenv("GLIBC_TUNABLES");
    INFO(out.text);
    REQUIRE(out.code == 0);
    traces.push_back(contents(trace));
    std::remove(trace.c_str());
    REQUIRE(traces.back().size() > 100);
    CHECK(traces.back() == traces.front());
  }
}

// The thread counts a user sets from outside, for a whole process: OpenMP's (CHOLMOD's loops)
// and the BLAS' (OpenBLAS reads OPENBLAS_NUM_THREADS; tvsolve holds it at one). Every x_k is
// compared (--trace-state, 17 digits). tvsolve's own loops, from 20000 rows on, are
// test_sparse_runs.cpp's 1-and-2-thread case.
TEST_CASE("a run writes the same states with 1 and 2 OpenMP and BLAS threads",
          "[reproducible][sparse][dense][cli]") {
  for (const std::string run : {"--problem grid-linear --set n=10000 --backend spqr",
                                "--problem grid-linear --set n=10000 --backend cholmod",
                                "--problem bratu --set n=900 --backend cod"}) {
    std::vector<std::string> traces;
    for (const char* threads : {"1", "2"}) {
      INFO(run << " on " << threads << " threads");
      const std::string trace = "reproducible_threads_trace.csv";
      setenv("OMP_NUM_THREADS", threads, 1);
      setenv("OPENBLAS_NUM_THREADS", threads, 1);
      const auto out = tvsolve_test::run_cli("run " + run +
                                             " --stepper zdt --tf .05 --trace-state --trace " + trace);
      unsetenv("OMP_NUM_THREADS");
      unsetenv("OPENBLAS_NUM_THREADS");
      INFO(out.text);
      REQUIRE(out.code == 0);
      traces.push_back(contents(trace));
      std::remove(trace.c_str());
      REQUIRE(traces.back().size() > 6 * 900 * 10);  // six rows of every x_k
      CHECK(traces.back() == traces.front());
    }
  }
}

TEST_CASE("SuiteSparse's blocks are 64-byte aligned once a SuiteSparse backend exists",
          "[reproducible][sparse]") {
  (void)plugins().backends.create("spqr", {});
  std::vector<void*> blocks;
  for (std::size_t size = 1; size < 4096; size += 24) blocks.push_back(SuiteSparse_malloc(size, 1));
  for (std::size_t size = 1; size < 512; size += 40) blocks.push_back(SuiteSparse_calloc(size, 8));
  int ok = 0;
  for (void*& p : blocks) {
    REQUIRE(p);
    if (reinterpret_cast<std::uintptr_t>(p) % 64 == 0) ++ok;
    int grown = 0;
    p = SuiteSparse_realloc(3 * 4096, 1, 1, p, &grown);  // moved, mostly, and still aligned
    REQUIRE(grown == 1);
    if (reinterpret_cast<std::uintptr_t>(p) % 64 == 0) ++ok;
  }
  CHECK(ok == static_cast<int>(2 * blocks.size()));
  for (void* p : blocks) SuiteSparse_free(p);
}

TEST_CASE("a SuiteSparse factorization holds OpenBLAS, where it is the BLAS, at one thread",
          "[reproducible][sparse]") {
  const auto problem = plugins().problem("grid-linear", Config().set("n", 64));
  REQUIRE(run(*problem, "spqr").summary.status == RunStatus::Completed);
  using GetThreads = int (*)();
  if (void* get = dlsym(RTLD_DEFAULT, "openblas_get_num_threads"))
    CHECK(reinterpret_cast<GetThreads>(get)() == 1);
  else
    WARN("this process' BLAS is not OpenBLAS (ATLAS and the reference BLAS are serial)");
}
#endif
