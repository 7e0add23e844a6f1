// The distributed seam of the core (distribution.hpp) on one process: two
// threads play two ranks, each holding its block of a problem and reducing
// through a shared barrier, and their run must be the run of the whole problem
// — the same trace, the same final state, the same stop at the same sample.
#include "tvsolve/distribution.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/steppers/rules.hpp"

#include <catch2/catch.hpp>

#include <array>

#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <thread>

namespace {

using namespace tvsolve;

// The reductions of `ranks` threads: each call waits until every thread made it.
class ThreadGroup {
 public:
  explicit ThreadGroup(int ranks) : ranks_(ranks) {}
  int ranks() const { return ranks_; }
  double sum(double local) {
    std::unique_lock<std::mutex> lock(mutex_);
    const long generation = generation_;
    accumulated_ += local;
    if (++arrived_ == ranks_) {
      result_ = accumulated_;
      accumulated_ = 0.0;
      arrived_ = 0;
      ++generation_;
      done_.notify_all();
    } else {
      done_.wait(lock, [&] { return generation_ != generation; });
    }
    return result_;
  }

 private:
  const int ranks_;
  std::mutex mutex_;
  std::condition_variable done_;
  long generation_ = 0;
  int arrived_ = 0;
  double accumulated_ = 0.0, result_ = 0.0;
};

class ThreadRank final : public Distribution {
 public:
  ThreadRank(ThreadGroup& group, int rank, BlockLayout layout)
      : group_(group), rank_(rank), layout_(std::move(layout)) {}
  int rank() const override { return rank_; }
  int ranks() const override { return group_.ranks(); }
  const BlockLayout& layout() const override { return layout_; }
  double sum(double local) const override { return group_.sum(local); }
  bool all(bool local) const override {
    return group_.sum(local ? 0.0 : 1.0) == 0.0;
  }

 private:
  ThreadGroup& group_;
  int rank_;
  BlockLayout layout_;
};

// f_i = a_i (x_i − sin(t + i)) for the global rows i of a block (all of them
// when whole): J is diagonal, so a rank's block of J is all of J⁺ it needs.
// A NaN or a failure can be planted in one global row at one time.
class Diagonal final : public Problem {
 public:
  Diagonal(int first, int count, const Distribution* d)
      : first_(first), count_(count), distribution_(d) {}
  std::string name() const override { return "diagonal"; }
  int rows() const override { return count_; }
  int cols() const override { return count_; }
  const Distribution* distribution() const override { return distribution_; }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override {
    for (int l = 0; l < count_; ++l) {
      const int i = first_ + l;
      const double a = 1.0 + 0.5 * std::sin(3.0 * i);
      out.f[l] = a * (x[l] - std::sin(t + i));
      if (request.jacobian) out.J_f_x(l, l) = a;
      if (request.time_derivative) out.f_t[l] = -a * std::cos(t + i);
      if (i == bad_row && t >= bad_time) {
        if (fail) out.fail("row " + std::to_string(i) + " cannot be evaluated");
        else out.f[l] = std::numeric_limits<double>::quiet_NaN();
      }
    }
  }
  Eigen::VectorXd default_initial_state() const override {
    return Eigen::VectorXd::LinSpaced(count_, first_, first_ + count_ - 1) * 0.01;
  }
  int bad_row = -1;
  double bad_time = 0.0;
  bool fail = false;

 private:
  int first_, count_;
  const Distribution* distribution_;
};

// dx = J⁺ r for a diagonal J, which a rank's block gives exactly: a distributed backend.
class DiagonalInverse final : public PseudoInverse {
 public:
  std::string name() const override { return "diagonal"; }
  bool distributed() const override { return true; }
  FactorStatus factorize(const Eigen::MatrixXd& J) override {
    d_ = J.diagonal();
    return status_ = FactorStatus::Ok;
  }
  using PseudoInverse::factorize;
  SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                    Eigen::Ref<Eigen::VectorXd> dx) override {
    dx = r.cwiseQuotient(d_);
    return {};
  }

 private:
  Eigen::VectorXd d_;
};

struct Outcome {
  Result result;
  Eigen::VectorXd x;  // the ranks' final blocks, end to end
};

SimulateOptions options() {
  SimulateOptions o;
  o.dt = 0.01;
  o.tf = 2.0;
  o.keep_trace = true;
  return o;
}

template <class Plant>
Outcome whole(int n, const Disturbance& noise, Plant plant) {
  Diagonal problem(0, n, nullptr);
  plant(problem);
  Mni stepper(std::make_unique<DiagonalInverse>());
  Outcome out;
  out.result = simulate(problem, stepper, noise, problem.default_initial_state(), options());
  out.x = out.result.x_final;
  return out;
}

// Rank r of `ranks` holds rows [first, first + count); rank 0's result is returned.
template <class Plant>
Outcome split(int n, int ranks, const Disturbance& noise, Plant plant) {
  ThreadGroup group(ranks);
  std::vector<Result> results(static_cast<std::size_t>(ranks));
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r) {
    threads.emplace_back([&, r] {
      const int first = n * r / ranks, count = n * (r + 1) / ranks - first;
      BlockLayout layout;
      layout.global_rows = layout.global_cols = n;
      layout.first_row = layout.first_col = first;
      ThreadRank rank(group, r, layout);
      Diagonal problem(first, count, &rank);
      plant(problem);
      Mni stepper(std::make_unique<DiagonalInverse>());
      results[static_cast<std::size_t>(r)] =
          simulate(problem, stepper, noise, problem.default_initial_state(), options());
    });
  }
  for (auto& t : threads) t.join();
  Outcome out;
  out.result = results[0];
  out.x.resize(n);
  Eigen::Index at = 0;
  for (const Result& r : results) {
    // Every rank saw the same run.
    CHECK(r.summary.status == results[0].summary.status);
    CHECK(r.summary.samples == results[0].summary.samples);
    CHECK(r.trace.size() == results[0].trace.size());
    out.x.segment(at, r.x_final.size()) = r.x_final;
    at += r.x_final.size();
  }
  CHECK(at == n);
  return out;
}

}  // namespace

TEST_CASE("core: a problem split over ranks runs as the whole problem does",
          "[core][distributed][parallel]") {
  const int n = 37;
  const auto noise = make_uniform_disturbance(0.5, 2.0, 7);  // per row: the blocks read their rows
  const auto none = [](Diagonal&) {};
  const Outcome one = whole(n, *noise, none);
  REQUIRE(one.result.summary.status == RunStatus::Completed);
  for (int ranks : {1, 2, 3}) {
    const Outcome many = split(n, ranks, *noise, none);
    REQUIRE(many.result.summary.status == RunStatus::Completed);
    REQUIRE(many.result.trace.size() == one.result.trace.size());
    for (std::size_t k = 0; k < one.result.trace.size(); ++k)
      REQUIRE(many.result.trace[k].residual ==
              Approx(one.result.trace[k].residual).epsilon(1e-13));
    // The update is elementwise: each block is bit for bit the whole run's.
    REQUIRE(many.x == one.x);
  }
}

TEST_CASE("core: the ranks stop together where one rank's block goes wrong",
          "[core][distributed][parallel]") {
  const int n = 20;
  const auto noise = make_zero_disturbance();
  for (bool fail : {false, true}) {
    const auto plant = [fail](Diagonal& p) {
      p.bad_row = 17;  // on the last rank only
      p.bad_time = 0.5;
      p.fail = fail;
    };
    const Outcome one = whole(n, *noise, plant);
    const Outcome many = split(n, 2, *noise, plant);
    const RunStatus expected = fail ? RunStatus::EvaluationFailed : RunStatus::NonFinite;
    REQUIRE(one.result.summary.status == expected);
    REQUIRE(many.result.summary.status == expected);
    REQUIRE(many.result.summary.samples == one.result.summary.samples);
  }
}

TEST_CASE("core: a one-process backend refuses a problem spread over ranks",
          "[core][distributed]") {
  ThreadGroup group(2);
  BlockLayout layout;
  layout.global_rows = layout.global_cols = 4;
  ThreadRank rank(group, 0, layout);
  Diagonal problem(0, 2, &rank);

  class OneProcess final : public PseudoInverse {
   public:
    std::string name() const override { return "one-process"; }
    SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) override {
      return {};
    }
  };
  Mni stepper(std::make_unique<OneProcess>());
  REQUIRE_THROWS_WITH(stepper.reset(problem, Eigen::VectorXd::Zero(2)),
                      Catch::Contains("spread over 2 processes"));
}

TEST_CASE("core: every rank refuses a one-process stepper before any sample",
          "[core][distributed][parallel]") {
  class OneProcess final : public PseudoInverse {
   public:
    std::string name() const override { return "one-process"; }
    FactorStatus factorize(const Eigen::MatrixXd&) override { return status_ = FactorStatus::Ok; }
    using PseudoInverse::factorize;
    SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                      Eigen::Ref<Eigen::VectorXd> dx) override {
      dx = r;
      return {};
    }
  };
  // A rule that solves on its own, as the ceres stepper does: not declared distributed.
  class OwnSolver final : public Stepper {
   public:
    std::string name() const override { return "own"; }
    std::string backend_name() const override { return "own"; }
    StepReport step(double, double, const Eigen::Ref<const Eigen::VectorXd>&) override {
      return {};
    }
    double residual_norm(double) override { return 0.0; }
    const Eigen::VectorXd& x() const override { return x_; }
    long steps() const override { return 0; }
    StepperState save() const override { return {}; }
    void restore(const StepperState&) override {}

   protected:
    void bind(const Problem&, const Eigen::VectorXd& x0,
              std::shared_ptr<ProblemWorkspace>) override {
      x_ = x0;
    }

   private:
    Eigen::VectorXd x_;
  };
  std::string why;
  CHECK(Mni(std::make_unique<DiagonalInverse>()).serves_distributed(&why));
  CHECK_FALSE(Mni(std::make_unique<OneProcess>()).serves_distributed(&why));
  CHECK(why == "its backend one-process solves in one process");
  CHECK_FALSE(OwnSolver().serves_distributed(&why));

  // Without the refusal the one-process backend would run (its J⁺ is elementwise here):
  // simulate must throw on both ranks, before any collective call.
  const int n = 10, ranks = 2;
  const auto noise = make_zero_disturbance();
  for (int which = 0; which < 2; ++which) {
    ThreadGroup group(ranks);
    std::vector<std::string> errors(ranks);
    // Each rank's local columns, global columns and global rows, checked after the join
    // (Catch2's assertions are not for other threads).
    std::vector<std::array<Eigen::Index, 3>> sizes(ranks);
    std::vector<std::thread> threads;
    for (int r = 0; r < ranks; ++r)
      threads.emplace_back([&, r] {
        BlockLayout layout;
        layout.global_rows = layout.global_cols = n;
        layout.first_row = layout.first_col = r * n / ranks;
        ThreadRank rank(group, r, layout);
        Diagonal problem(r * n / ranks, n / ranks, &rank);
        sizes[static_cast<std::size_t>(r)] = {problem.cols(), global_cols(problem),
                                              global_rows(problem)};
        std::unique_ptr<Stepper> stepper;
        if (which == 0) stepper = std::make_unique<Mni>(std::make_unique<OneProcess>());
        else stepper = std::make_unique<OwnSolver>();
        try {
          simulate(problem, *stepper, *noise, problem.default_initial_state(), options());
        } catch (const std::invalid_argument& e) {
          errors[static_cast<std::size_t>(r)] = e.what();
        }
      });
    for (auto& t : threads) t.join();
    // The local sizes are the rank's, the global ones the whole system's.
    for (const auto& size : sizes)
      CHECK(size == std::array<Eigen::Index, 3>{n / ranks, n, n});
    for (const std::string& error : errors) {
      CHECK_THAT(error, Catch::Contains("spread over 2 processes"));
      CHECK_THAT(error, Catch::Contains(which == 0 ? "stepper 'mni'" : "stepper 'own'"));
      CHECK_THAT(error, Catch::Contains(which == 0 ? "its backend one-process solves in one process"
                                                   : "it solves in one process"));
    }
  }
  // One process: the collectives answer alone.
  const ProcessGroup alone;
  CHECK(alone.broadcast("description") == "description");
  CHECK(alone.minimum(3) == 3);
  CHECK(global_cols(Diagonal(0, 7, nullptr)) == 7);
}
