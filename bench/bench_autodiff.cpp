// What the Ceres layer costs. (1) Automatic differentiation, per evaluation:
// the built-in problems' hand-written Jacobians beside the same equations
// written once as templated functors (tests/autodiff_functors.hpp) and
// differentiated with Ceres' Jets, with sizes fixed at compile time and known
// only at run time (docs/autodiff.md). (2) The `ceres` stepper, per update,
// beside the rules on the same samples (docs/ceres.md). Report the ratio of a
// row to its baseline (hand-written; NRI) from the same run.
//
//   bench_autodiff --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "../tests/autodiff_functors.hpp"

#include "tvsolve/autodiff.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/problems/tracking.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

namespace {

using tvsolve::EvalRequest;
using tvsolve::Problem;
using namespace tvsolve_test;

// What the rules ask: f only (the last sample), f and J (NRI, MNI, NSN), f, J and f_t (ZNN, ZDT).
enum class Ask { F, FJ, FJT };

EvalRequest request(Ask ask) {
  EvalRequest r;
  r.jacobian = ask != Ask::F;
  r.time_derivative = ask == Ask::FJT;
  return r;
}

// One evaluation per iteration at a fixed point; t advances so that nothing is reused.
void bench_evaluate(benchmark::State& state, const Problem& problem, const Eigen::VectorXd& x,
                    Ask ask) {
  tvsolve::Evaluation eval;
  tvsolve::prepare_evaluation(problem, eval);
  const EvalRequest r = request(ask);
  double t = 0.3;
  for (auto _ : state) {
    problem.evaluate(x, t, r, eval);
    benchmark::DoNotOptimize(eval.f.data());
    benchmark::DoNotOptimize(eval.J_f_x.data());
    benchmark::ClobberMemory();
    t += 1e-6;
  }
}

// A problem's rows: hand-written, autodiff with fixed sizes, autodiff at run
// time (stride 4, Ceres' default for dynamic sizes, and 8), for each request.
struct Case {
  std::string name;
  std::shared_ptr<const Problem> hand, fixed, fixed_one_pass, dynamic4, dynamic8;
  Eigen::VectorXd x;
};

template <int M, int N, class Functor>
Case make_case(const std::string& name, std::shared_ptr<const Problem> hand, const Functor& f,
               Eigen::VectorXd x) {
  return {name, std::move(hand), tvsolve::autodiff_problem<M, N>(name, f),
          std::make_shared<tvsolve::AutoDiffProblem<Functor, M, N, N + 1>>(name, M, N, f),
          std::make_shared<tvsolve::AutoDiffProblem<Functor, -1, -1, 4>>(name, M, N, f),
          std::make_shared<tvsolve::AutoDiffProblem<Functor, -1, -1, 8>>(name, M, N, f),
          std::move(x)};
}

std::vector<Case> cases() {
  std::vector<Case> out;
  out.push_back(make_case<10, 11>("paper-10x11",
                                  std::make_shared<tvsolve::PaperLinearSystem>(10, 11),
                                  PaperLinear{10, 11}, Eigen::VectorXd::LinSpaced(11, -1, 1)));
  std::shared_ptr<const Problem> puma = tvsolve::builtin_plugins().problem("puma560-tricuspid");
  const auto& arm = dynamic_cast<const tvsolve::PositionTrackingProblem&>(*puma);
  const Tracking<Tricuspid> tracking{
      arm.chain(), dynamic_cast<const tvsolve::CurvePath&>(arm.path()), Tricuspid{}};
  out.push_back(make_case<3, 6>("puma560-tricuspid", puma, tracking, arm.default_initial_state()));
  const Eigen::Matrix<double, 6, 1> b = platform().leg_lengths(platform().home());
  Eigen::VectorXd pose(6);
  pose << platform().home().position, 0.1, -0.05, 0.2;
  out.push_back(
      make_case<6, 6>("stewart-legs", std::make_shared<AimedLegs>(b), LegLengths{b}, pose));
  return out;
}

const char* ask_name(Ask ask) {
  return ask == Ask::F ? "f" : ask == Ask::FJ ? "f+J" : "f+J+f_t";
}

// One update per iteration, the samples walking through t ∈ [0, 5) (the arm's
// path moves over all of it) from the problem's default state, under ω = 0.
void bench_step(benchmark::State& state, const Problem& problem, const std::string& rule) {
  const auto stepper = tvsolve::builtin_plugins().stepper(rule);
  stepper->reset(problem, problem.default_initial_state());
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(problem.rows());
  long k = 0, iterations = 0;
  for (auto _ : state) {
    const tvsolve::StepReport report =
        stepper->step(0.01 * static_cast<double>(k), 0.01, none);
    iterations += report.solve.iterations;
    if (++k == 500) {
      k = 0;
      state.PauseTiming();
      stepper->reset(problem, problem.default_initial_state());
      state.ResumeTiming();
    }
  }
  state.counters["iterations"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}

const bool registered = [] {
  static const std::vector<Case> all = cases();  // alive for the whole run
  for (const Case& c : all)
    for (Ask ask : {Ask::F, Ask::FJ, Ask::FJT})
      for (auto [form, problem] : {std::pair{"hand", c.hand.get()},
                                   {"autodiff-fixed", c.fixed.get()},
                                   {"autodiff-fixed-one-pass", c.fixed_one_pass.get()},
                                   {"autodiff-dynamic4", c.dynamic4.get()},
                                   {"autodiff-dynamic8", c.dynamic8.get()}})
        benchmark::RegisterBenchmark(
            (c.name + "/" + ask_name(ask) + "/" + form).c_str(),
            [problem = problem, x = c.x, ask](benchmark::State& s) {
              bench_evaluate(s, *problem, x, ask);
            });
  for (const Case& c : all) {
    if (c.name == "stewart-legs") continue;  // not a tracking problem
    for (const char* rule : {"nri", "mni", "znn", "ceres"})
      benchmark::RegisterBenchmark(("step/" + c.name + "/" + rule).c_str(),
                                   [problem = c.hand.get(), rule](benchmark::State& s) {
                                     bench_step(s, *problem, rule);
                                   });
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
