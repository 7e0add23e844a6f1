// The dense hot path against its floors and its peers, in one binary and one
// run (docs/benchmarks.md, docs/results/performance.md):
//
//   update_10x11/*  one MNI update of the paper's 10 × 11 system: tvsolve
//                   (cholesky, cod) beside plain Eigen written by hand,
//                   preallocated — LLT of P Pᵀ and COD, dynamic and fixed sizes;
//   puma_sample/*   one MNI sample of the PUMA 560 on its tricuspid: tvsolve
//                   beside KDL (FK + Jacobian + 3 × 3 LLT, ChainIkSolverVel_pinv,
//                   ChainIkSolverVel_wdls) and a fixed-size hand-written floor;
//   puma_run/*      the 500-sample run through simulate(), and the same steps
//                   in a bare loop (their difference is the driver's overhead);
//   scaling/*       one MNI update of the m × (m + 1) system, m = 10 … 1000;
//   batch/*         1000 Monte-Carlo runs of the 10 × 11 system on 1 and 2 threads.
//
//   bench_dense [--quick] [--report DIR] [Google Benchmark flags]
//
// --report DIR writes DIR/performance.md, .csv and .png from the medians of
// this run (ratios against the floors measured beside them); --quick shrinks
// the sizes and the batch for CI.
#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/batch.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/problems/tracking.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/machine.hpp"
#include "tvsolve/report/report.hpp"

#include <benchmark/benchmark.h>
#include "bench_report_common.hpp"
#include "dense_cases.hpp"

#ifdef TVSOLVE_BENCH_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace tvsolve;
using Eigen::Dynamic;

// The cases, their constants and times: dense_cases.hpp (bench/instruction_counts.cpp counts
// the same cases).
using bench::kNoise;
using bench::kPumaSamples;
using bench::kPumaDt;
using bench::kTheta;
using bench::paper_time;
using bench::puma_time;
using bench::PumaTask;

// ---------------------------------------------------------------------------
// The m × (m + 1) system: tvsolve, and the floors written in plain Eigen.

void tvsolve_update(benchmark::State& state, const std::string& backend, int m) {
  bench::PaperUpdates updates(backend, m);
  for (auto _ : state) updates.step();
  benchmark::DoNotOptimize(updates.x().data());
}

// MNI by hand: f = P x − q, Σ += f, u = f + ϑ Σ + d, x ← x − Pᵀ (P Pᵀ)⁻¹ u
// (LLT) or x ← x − P⁺ u (COD, Eigen's solve). P and q come from the same
// functions as tvsolve's. No guard, no residual report: a floor.
template <int M, int N>
struct PlainMni {
  using Matrix = Eigen::Matrix<double, M, N>;
  using Gram = Eigen::Matrix<double, M, M>;
  using VectorM = Eigen::Matrix<double, M, 1>;
  using VectorN = Eigen::Matrix<double, N, 1>;

  PlainMni(int m, int n)
      : P(m, n), G(m, m), llt(m), cod(m, n), q(m), f(m), sum(VectorM::Zero(m)), u(m), y(m),
        d(VectorM::Constant(m, kNoise)), x(VectorN::Zero(n)), dx(n) {}

  void evaluate(const PaperLinearSystem& problem, double t) {
    problem.P(t, P);
    problem.q(t, q);
    f.noalias() = P * x;
    f -= q;
    sum += f;
    u = f + kTheta * sum + d;
  }
  void llt_step(const PaperLinearSystem& problem, double t) {
    evaluate(problem, t);
    G.noalias() = P * P.transpose();
    llt.compute(G);
    y = llt.solve(u);
    x.noalias() -= P.transpose() * y;
  }
  void cod_step(const PaperLinearSystem& problem, double t) {
    evaluate(problem, t);
    cod.compute(P);
    dx = cod.solve(u);
    x -= dx;
  }

  Matrix P;
  Gram G;
  Eigen::LLT<Gram> llt;
  Eigen::CompleteOrthogonalDecomposition<Matrix> cod;
  VectorM q, f, sum, u, y, d;
  VectorN x, dx;
};

template <int M, int N>
void floor_update(benchmark::State& state, bool use_llt) {
  const PaperLinearSystem problem(10, 11);
  PlainMni<M, N> mni(10, 11);
  long k = 0;
  for (auto _ : state) {
    if (use_llt)
      mni.llt_step(problem, paper_time(k++));
    else
      mni.cod_step(problem, paper_time(k++));
  }
  benchmark::DoNotOptimize(mni.x.data());
}

// ---------------------------------------------------------------------------
// The PUMA 560 tracking its tricuspid at position level (seed 000 Sec. V).

void tvsolve_puma_sample(benchmark::State& state, const std::string& backend) {
  bench::PumaSamples samples(backend);
  for (auto _ : state) samples.step();
  benchmark::DoNotOptimize(samples.x().data());
}

// The MNI bracket of the position task, shared by the floors and the peers.
struct MniBracket {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator()(const Eigen::Vector3d& p, const Path& path, double t) {
    const Eigen::Vector3d f = p - path.position(t);
    sum += f;
    return f + kTheta * sum + Eigen::Vector3d::Constant(kNoise);
  }
};

// Fixed sizes throughout, the DH constants (cos α, sin α) computed once,
// the Jacobian from the joint axes, the 3 × 3 LLT of J Jᵀ: what a hand-tuned
// controller for this one arm would do.
struct FixedPuma {
  explicit FixedPuma(const PumaTask& task) : q(task.q0) {
    const auto& joints = task.problem.chain().joints();
    for (int i = 0; i < 6; ++i) {
      a[i] = joints[i].a;
      d[i] = joints[i].d;
      offset[i] = joints[i].theta;
      cos_alpha[i] = std::cos(joints[i].alpha);
      sin_alpha[i] = std::sin(joints[i].alpha);
    }
  }
  void step(const Path& path, double t) {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 3, 6> axes, origins;
    for (int i = 0; i < 6; ++i) {
      axes.col(i) = R.col(2);
      origins.col(i) = p;
      const double theta = offset[i] + q[i];
      const double ct = std::cos(theta), st = std::sin(theta);
      const double ca = cos_alpha[i], sa = sin_alpha[i];
      Eigen::Matrix3d link;
      link << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca;
      p += R * Eigen::Vector3d(a[i] * ct, a[i] * st, d[i]);
      R = R * link;
    }
    Eigen::Matrix<double, 3, 6> J;
    for (int i = 0; i < 6; ++i) J.col(i) = axes.col(i).cross(p - origins.col(i));
    const Eigen::Vector3d u = bracket(p, path, t);
    const Eigen::Matrix3d G = J * J.transpose();
    q -= J.transpose() * G.llt().solve(u);
  }
  std::array<double, 6> a{}, d{}, offset{}, cos_alpha{}, sin_alpha{};
  Eigen::Matrix<double, 6, 1> q;
  MniBracket bracket;
};

void floor_puma_sample(benchmark::State& state) {
  const PumaTask task;
  const SerialChain& chain = task.problem.chain();
  if (chain.convention() != DHConvention::Standard || !chain.base().isApprox(Eigen::Isometry3d::Identity()) ||
      !chain.tool().isApprox(Eigen::Isometry3d::Identity())) {
    state.SkipWithError("the floor assumes standard DH, no base, no tool");
    return;
  }
  FixedPuma puma(task);
  long k = 0;
  for (auto _ : state) puma.step(task.problem.path(), puma_time(k++));
  benchmark::DoNotOptimize(puma.q.data());
}

#ifdef TVSOLVE_BENCH_HAVE_KDL
enum class KdlSolve { Llt, Pinv, Wdls };

// KDL's chain of the same DH table; its FK, its Jacobian, and one of three
// ways to the joint step.
struct KdlPuma {
  explicit KdlPuma(const PumaTask& task)
      : chain(make_chain(task.problem.chain())), fk(chain), jacobian_solver(chain), pinv(chain),
        wdls(chain), q(6), qdot(6), jacobian(6) {
    q.data = task.q0;
    Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(6, 6);
    weights.diagonal().head(3).setOnes();  // the position rows only: tvsolve's task
    wdls.setWeightTS(weights);
    // Undamped in effect (σ ≫ λ), but not 0: the zero-weight rows give σ = 0, and σ / (σ² + λ²)
    // would be 0 / 0.
    wdls.setLambda(1e-9);
  }
  static KDL::Chain make_chain(const SerialChain& source) {
    KDL::Chain out;
    for (const DHJoint& j : source.joints())
      out.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame::DH(j.a, j.alpha, j.d, j.theta)));
    return out;
  }
  // The joint step −Δq of one sample.
  const Eigen::VectorXd& step(const Path& path, double t, KdlSolve solve) {
    fk.JntToCart(q, frame);
    const Eigen::Vector3d u = bracket(Eigen::Vector3d(frame.p.x(), frame.p.y(), frame.p.z()), path, t);
    if (solve == KdlSolve::Llt) {
      jacobian_solver.JntToJac(q, jacobian);
      const Eigen::Matrix<double, 3, 6> J = jacobian.data.topRows<3>();
      const Eigen::Matrix3d G = J * J.transpose();
      qdot.data = J.transpose() * G.llt().solve(u);
    } else {
      const KDL::Twist twist(KDL::Vector(u.x(), u.y(), u.z()), KDL::Vector::Zero());
      (solve == KdlSolve::Pinv ? static_cast<KDL::ChainIkSolverVel&>(pinv) : wdls)
          .CartToJnt(q, twist, qdot);
    }
    q.data -= qdot.data;
    return qdot.data;
  }
  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jacobian_solver;
  KDL::ChainIkSolverVel_pinv pinv;
  KDL::ChainIkSolverVel_wdls wdls;
  KDL::JntArray q, qdot;
  KDL::Jacobian jacobian;
  KDL::Frame frame;
  MniBracket bracket;
};

void kdl_puma_sample(benchmark::State& state, KdlSolve solve) {
  const PumaTask task;
  KdlPuma kdl(task);
  if (solve != KdlSolve::Pinv) {
    // The same task as tvsolve's: its first step must agree with tvsolve's.
    const auto stepper = builtin_plugins().stepper("mni", Config(), "cod");
    stepper->reset(task.problem, task.q0);
    stepper->step(0.3, kPumaDt, Eigen::VectorXd::Constant(3, kNoise));
    KdlPuma first(task);
    const Eigen::VectorXd step = first.step(task.problem.path(), 0.3, solve);
    const double error = (task.q0 - step - stepper->x()).norm() / step.norm();
    if (!(error < 1e-8)) {
      state.SkipWithError(("KDL's step differs from tvsolve's by " + std::to_string(error)).c_str());
      return;
    }
  }
  long k = 0;
  for (auto _ : state) kdl.step(task.problem.path(), puma_time(k++), solve);
  benchmark::DoNotOptimize(kdl.q.data.data());
}
#endif

// The whole 500-sample run, and the same stepper calls in a bare loop.
void puma_run(benchmark::State& state, const std::string& backend) {
  bench::PumaSimulateRuns runs(backend);
  for (auto _ : state) benchmark::DoNotOptimize(runs.run());
}

void puma_step_loop(benchmark::State& state, const std::string& backend) {
  bench::PumaStepLoops loops(backend);
  for (auto _ : state) benchmark::DoNotOptimize(loops.run());
}

// ---------------------------------------------------------------------------
// Batch runs: Monte-Carlo seeds of uniform noise on the 10 × 11 system.

void batch(benchmark::State& state, int threads, long runs, double tf) {
  BatchSpec spec;
  spec.base.problem = "paper-linear";
  spec.base.stepper = "mni";
  spec.base.backend = "cholesky";
  spec.base.noise = {"uniform:0,2"};
  spec.base.options.tf = tf;
  spec.runs = runs;
  spec.threads = threads;
  for (auto _ : state) {
    const BatchResult result = run_batch(builtin_plugins(), spec);
    if (result.threads != threads) state.SkipWithError("OpenMP did not give the threads asked for");
    benchmark::DoNotOptimize(result.runs.data());
  }
}

// ---------------------------------------------------------------------------
// Registration, and the report from this run's medians.

struct Options {
  bool quick = false;
  std::string report;  // directory; empty: no report
};

std::vector<int> scaling_sizes(bool quick) {
  if (quick) return {10, 20, 50, 100};
  return {10, 20, 50, 100, 200, 500, 1000};
}

long batch_runs(bool quick) { return quick ? 100 : 1000; }
double batch_tf(bool quick) { return quick ? 1.0 : 10.0; }

void register_benchmarks(const Options& o) {
  using benchmark::RegisterBenchmark;
  RegisterBenchmark("update_10x11/tvsolve_mni_cholesky", tvsolve_update, "cholesky", 10);
  RegisterBenchmark("update_10x11/tvsolve_mni_cod", tvsolve_update, "cod", 10);
  RegisterBenchmark("update_10x11/floor_llt_dynamic", floor_update<Dynamic, Dynamic>, true);
  RegisterBenchmark("update_10x11/floor_llt_fixed", floor_update<10, 11>, true);
  RegisterBenchmark("update_10x11/floor_cod_dynamic", floor_update<Dynamic, Dynamic>, false);
  RegisterBenchmark("update_10x11/floor_cod_fixed", floor_update<10, 11>, false);

  RegisterBenchmark("puma_sample/tvsolve_mni_cholesky", tvsolve_puma_sample, "cholesky");
  RegisterBenchmark("puma_sample/tvsolve_mni_cod", tvsolve_puma_sample, "cod");
  RegisterBenchmark("puma_sample/floor_fixed", floor_puma_sample);
#ifdef TVSOLVE_BENCH_HAVE_KDL
  RegisterBenchmark("puma_sample/kdl_fk_jacobian_llt", kdl_puma_sample, KdlSolve::Llt);
  RegisterBenchmark("puma_sample/kdl_ik_pinv", kdl_puma_sample, KdlSolve::Pinv);
  RegisterBenchmark("puma_sample/kdl_ik_wdls", kdl_puma_sample, KdlSolve::Wdls);
#endif

  RegisterBenchmark("puma_run/simulate_cholesky", puma_run, "cholesky")->Unit(benchmark::kMicrosecond);
  RegisterBenchmark("puma_run/simulate_cod", puma_run, "cod")->Unit(benchmark::kMicrosecond);
  RegisterBenchmark("puma_run/step_loop_cholesky", puma_step_loop, "cholesky")
      ->Unit(benchmark::kMicrosecond);

  for (const int m : scaling_sizes(o.quick))
    for (const char* backend : {"cholesky", "cod"})
      RegisterBenchmark(("scaling/" + std::string(backend) + "/" + std::to_string(m)).c_str(),
                        tvsolve_update, backend, m)
          ->Unit(benchmark::kMicrosecond);

  for (const int threads : {1, 2})
    RegisterBenchmark(("batch/threads_" + std::to_string(threads)).c_str(), batch, threads,
                      batch_runs(o.quick), batch_tf(o.quick))
        ->UseRealTime()
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
}

using tvsolve::bench::fixed;
using tvsolve::bench::load_average;
using tvsolve::bench::others_running;
using tvsolve::bench::time_text;

// "met" or "missed by 23 %", for a value that must stay at or below a target.
std::string verdict(double value, double target) {
  if (!std::isfinite(value)) return "not measured";
  if (value <= target) return "met";
  return "missed by " + fixed(100.0 * (value / target - 1.0), 0) + " %";
}

void write_performance_report(const Options& o, const std::map<std::string, double>& ns,
                              const std::string& load_before, int others_before) {
  const auto get = [&ns](const std::string& name) {
    const auto it = ns.find(name);
    return it == ns.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  };
  std::ostringstream md;
  md << "<!-- generated by `bash scripts/bench-dense.sh` (bench/bench_dense.cpp --report); "
        "edit those, not this file -->\n";
  md << "# The dense hot path: measured against its floors and peers\n\n";
  md << "One run of `bench/bench_dense" << (o.quick ? " --quick" : "")
     << "` (Google Benchmark; CPU time per call, the median of the repetitions; real time "
        "for the batches). Every ratio divides two figures of this same run. Machine: "
     << report::machine_text() << "; Eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION
     << "." << EIGEN_MINOR_VERSION << "; load average " << load_before << " before the run, "
     << load_average() << " after (the machine is shared: small figures move by ±10–20 % from "
        "run to run). How each row is made: docs/benchmarks.md.\n\n";
  const int others_after = others_running();
  const int others = std::max(others_before, others_after);
  const unsigned cores = std::thread::hardware_concurrency();
  md << "Other processes runnable at the start and at the end of the run: " << others_before
     << " and " << others_after << ".\n\n";
  if (cores > 0 && others + 1 > static_cast<int>(cores))
    md << "**The machine was busy:** " << others << " other runnable processes on " << cores
       << " cores leave no core to the benchmark alone, so the 2-thread batch did not have two "
          "cores and the small differences (the `simulate` overhead) are within the noise. Those "
          "two rows say what this run saw, not what the code can do; rerun on an idle "
          "machine.\n\n";

  const double mni_chol = get("update_10x11/tvsolve_mni_cholesky");
  const double mni_cod = get("update_10x11/tvsolve_mni_cod");
  const double llt_dyn = get("update_10x11/floor_llt_dynamic");
  const double llt_fix = get("update_10x11/floor_llt_fixed");
  const double cod_dyn = get("update_10x11/floor_cod_dynamic");
  const double cod_fix = get("update_10x11/floor_cod_fixed");
  const double puma_chol = get("puma_sample/tvsolve_mni_cholesky");
  const double puma_cod = get("puma_sample/tvsolve_mni_cod");
  const double puma_floor = get("puma_sample/floor_fixed");
  const double kdl_llt = get("puma_sample/kdl_fk_jacobian_llt");
  const double kdl_pinv = get("puma_sample/kdl_ik_pinv");
  const double kdl_wdls = get("puma_sample/kdl_ik_wdls");
  const double run_chol = get("puma_run/simulate_cholesky");
  const double run_cod = get("puma_run/simulate_cod");
  const double loop_chol = get("puma_run/step_loop_cholesky");
  const double batch1 = get("batch/threads_1"), batch2 = get("batch/threads_2");
  const double overhead = (run_chol - loop_chol) / static_cast<double>(kPumaSamples);

  md << "## The targets of issue 8\n\n";
  md << "| case | tvsolve | reference in the same run | ratio | target | |\n|---|---|---|---|---|---|\n";
  md << "| 10×11 MNI update, `cholesky` | " << time_text(mni_chol)
     << " | plain Eigen, preallocated, LLT of P Pᵀ (dynamic sizes): " << time_text(llt_dyn) << " | "
     << fixed(mni_chol / llt_dyn, 2) << " | ≤ 1.3 | " << verdict(mni_chol / llt_dyn, 1.3) << " |\n";
  md << "| 10×11 MNI update, `cod` | " << time_text(mni_cod) << " | plain Eigen COD (dynamic): "
     << time_text(cod_dyn) << " | " << fixed(mni_cod / cod_dyn, 2) << " | — | |\n";
  md << "| PUMA 560 MNI sample, `cholesky` | " << time_text(puma_chol)
     << " | KDL FK + Jacobian solver + 3×3 LLT: " << time_text(kdl_llt) << " | "
     << fixed(puma_chol / kdl_llt, 2) << " | ≤ 0.5 | " << verdict(puma_chol / kdl_llt, 0.5) << " |\n";
  md << "| PUMA 560 MNI sample, `cholesky` | " << time_text(puma_chol)
     << " | fixed-size hand-written floor: " << time_text(puma_floor) << " | "
     << fixed(puma_chol / puma_floor, 2) << " | ≤ 1.5 | " << verdict(puma_chol / puma_floor, 1.5)
     << " |\n";
  md << "| 500-sample PUMA run (`simulate`, `cholesky`) | " << time_text(run_chol)
     << " | seed 000 Table II: 3.168 s (its machine) | " << fixed(3.168e9 / run_chol, 0)
     << "× faster | < 0.35 ms | " << verdict(run_chol, 0.35e6) << " |\n";
  // The difference of two runs of ≈ 0.3 ms: below zero it is noise, and says so.
  const bool resolved = overhead > 0.0;
  md << "| `simulate` overhead per sample | "
     << (resolved ? time_text(overhead) : fixed(overhead, 0) + " ns (simulate ran faster)")
     << " | the same 500 steps in a bare loop: " << time_text(loop_chol) << " | — | < 50 ns | "
     << (resolved ? verdict(overhead, 50.0) : std::string("met, within the noise of this run"))
     << " |\n";
  md << "| heap allocations per step and per sample | 0 | — | — | 0 | met "
        "(tests/test_allocations.cpp, every dense problem × backend × rule) |\n";
  md << "| batch, " << batch_runs(o.quick) << " runs of the 10×11 system, 2 threads | "
     << time_text(batch2) << " | 1 thread: " << time_text(batch1) << " | "
     << fixed(batch1 / batch2, 2) << "× speed-up | ≥ 1.8× | "
     << (batch1 / batch2 >= 1.8 ? std::string("met") : verdict(1.8, batch1 / batch2)) << " |\n\n";
  if (batch1 / batch2 > 2.1)  // beyond the rounding of a ratio near 2
    md << "A speed-up above 2× on two cores is not the code's: the one-thread batch was slowed "
          "by the machine (on this shared virtual machine the same one-thread batch varies by "
          "±20 % from run to run), so read the ratio as \"about 2×\".\n\n";

  md << "## Floors and peers\n\n| case | time | ratio to tvsolve `cholesky` |\n|---|---|---|\n";
  const auto row = [&md](const std::string& label, double value, double base) {
    md << "| " << label << " | " << time_text(value) << " | " << fixed(value / base, 2) << " |\n";
  };
  row("10×11: tvsolve MNI, `cholesky`", mni_chol, mni_chol);
  row("10×11: tvsolve MNI, `cod`", mni_cod, mni_chol);
  row("10×11: plain Eigen LLT, dynamic sizes", llt_dyn, mni_chol);
  row("10×11: plain Eigen LLT, fixed sizes", llt_fix, mni_chol);
  row("10×11: plain Eigen COD (`cod.solve`), dynamic sizes", cod_dyn, mni_chol);
  row("10×11: plain Eigen COD (`cod.solve`), fixed sizes", cod_fix, mni_chol);
  row("PUMA: tvsolve MNI, `cholesky`", puma_chol, puma_chol);
  row("PUMA: tvsolve MNI, `cod`", puma_cod, puma_chol);
  row("PUMA: fixed-size hand-written floor", puma_floor, puma_chol);
  row("PUMA: KDL FK + JntToJac + 3×3 LLT", kdl_llt, puma_chol);
  row("PUMA: KDL FK + ChainIkSolverVel_pinv (6-D twist, SVD)", kdl_pinv, puma_chol);
  row("PUMA: KDL FK + ChainIkSolverVel_wdls (position rows, λ = 1e-9)", kdl_wdls, puma_chol);
  row("PUMA 500-sample run, `cholesky`", run_chol, run_chol);
  row("PUMA 500-sample run, `cod`", run_cod, run_chol);
  md << "\n";

  // Cost against size, and the fitted exponents.
  std::ostringstream csv;
  csv << "m,cholesky_ns,cod_ns\n";
  std::vector<double> sizes, chol, cod, big_sizes, big_chol, big_cod;
  md << "## One MNI update of the m × (m + 1) system\n\n| m | `cholesky` | `cod` | cod / cholesky |\n"
        "|---|---|---|---|\n";
  for (const int m : scaling_sizes(o.quick)) {
    const double c = get("scaling/cholesky/" + std::to_string(m));
    const double q = get("scaling/cod/" + std::to_string(m));
    csv << m << "," << c << "," << q << "\n";
    md << "| " << m << " | " << time_text(c) << " | " << time_text(q) << " | " << fixed(q / c, 2)
       << " |\n";
    sizes.push_back(m);
    chol.push_back(c);
    cod.push_back(q);
    if (m >= 100) {
      big_sizes.push_back(m);
      big_chol.push_back(c);
      big_cod.push_back(q);
    }
  }
  const LogLogFit fc = fit_log_log(sizes, chol), fq = fit_log_log(sizes, cod);
  const LogLogFit bc = fit_log_log(big_sizes, big_chol), bq = fit_log_log(big_sizes, big_cod);
  md << "\nFitted exponent p of cost ∝ m^p (least squares on log–log): `cholesky` "
     << fixed(fc.slope, 2) << " over all m, " << fixed(bc.slope, 2) << " over m ≥ 100; `cod` "
     << fixed(fq.slope, 2) << " over all m, " << fixed(bq.slope, 2)
     << " over m ≥ 100 (an update is O(m³) flops: the small sizes are dominated by fixed costs).\n\n"
     << "![cost of one update against m](performance.png)\n\n"
     << "Large updates (m up to 2000) on 1 and 2 threads against the plain-Eigen floor, for the "
        "portable and the native build: [dense-scaling.md](dense-scaling.md) "
        "(`bash scripts/bench-dense-large.sh`).\n";

  report::Report out;
  out.name = "performance";
  out.csv = csv.str();
  report::Figure figure = report::make_figure("performance.png", "",
                                              "cost of one update against m", 1, 640, 440);
  report::DataTable& table = figure.data["scaling"];
  table.columns = {"m", "cholesky_ns", "cod_ns"};
  for (std::size_t i = 0; i < sizes.size(); ++i) table.add_row({sizes[i], chol[i], cod[i]});
  report::Plot plot;
  plot.title = "one MNI update of the m x (m+1) system";
  plot.xlabel = "m";
  plot.ylabel = "CPU time (ns)";
  plot.log_x = plot.log_y = true;
  plot.key = "top left";
  plot.series.push_back({"scaling", "cholesky", "1", "2", "", "linespoints lw 2"});
  plot.series.push_back({"scaling", "cod", "1", "3", "", "linespoints lw 2"});
  figure.plots.push_back(plot);
  const bool draw = report::gnuplot_available();
  if (draw) out.figures.push_back(figure);
  if (!draw) md << "\n(gnuplot was not found: no figure.)\n";
  out.markdown = md.str();
  report::write_report(out, o.report, draw);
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
    } else {
      rest.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(rest.size());
  register_benchmarks(options);
  benchmark::Initialize(&count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(count, rest.data())) return 1;
  const std::string load_before = load_average();
  const int others_before = others_running();
  // CPU time, but real time for the batches (they run on several threads).
  tvsolve::bench::MedianCollector collector(
      [](const std::string& name) { return name.rfind("batch/", 0) == 0; });
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();
  if (!options.report.empty()) {
    try {
      write_performance_report(options, collector.ns, load_before, others_before);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_dense: cannot write the report: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
