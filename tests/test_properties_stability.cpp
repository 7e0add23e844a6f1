// Property 5: the stable gains. The integral rules' error obeys, to first order,
//   e_{k+1} = (2 − a1 − a2) e_k − (1 − a1) e_{k−1},
// stable iff its roots lie inside the unit circle; Jury's test gives the open
// triangle a1 > 0, a2 > 0, 2a1 + a2 < 4 (MNI, a1 = 1: 0 < ϑ < 2). Seed 001 claims
// stability from the eigenvalues of G = [a1/(a1 + a2), 0; 1, 0], inside the unit
// circle for every a1, a2 > 0 — which is wrong past the edge 2a1 + a2 = 4
// (docs/theory.md §6). Validation rejects what lies outside the triangle, so the
// runs outside are made with an unchecked copy of the rule.
#include "test_properties_common.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve_properties;

namespace {

// src/core/steppers/integral.cpp without the gain check: u_k = a1 e_k + a2 Σ_{j≤k} e_j.
class UncheckedIntegralRule final : public tvsolve::Stepper {
 public:
  UncheckedIntegralRule(double a1, double a2)
      : Stepper(tvsolve::builtin_backends().create("cod")), a1_(a1), a2_(a2) {}
  std::string name() const override { return "nsn"; }

 protected:
  void observe_residual(const Eigen::VectorXd& e_k) override { sum_ += e_k; }
  void form_bracket(const tvsolve::Evaluation& eval, double, Eigen::VectorXd& u) override {
    u = a1_ * eval.f + a2_ * sum_;
  }
  void reset_state(int m, int) override { sum_.setZero(m); }

 private:
  double a1_, a2_;
  Eigen::VectorXd sum_;
};

// znn.cpp and zdt.cpp without the gain check: u_k = Δ f_t + η e_k, with the
// Taylor 3-step base 3/2 x_k − x_{k−1} + 1/2 x_{k−2} when `three_step`.
class UncheckedZeroingRule final : public tvsolve::Stepper {
 public:
  UncheckedZeroingRule(double eta, bool three_step)
      : Stepper(tvsolve::builtin_backends().create("cod")), eta_(eta), three_step_(three_step) {}
  std::string name() const override { return three_step_ ? "zdt" : "znn"; }
  bool needs_time_derivative() const override { return true; }

 protected:
  void form_base(Eigen::VectorXd& base) const override {
    base = three_step_ ? Eigen::VectorXd(1.5 * x_ - x_km1_ + 0.5 * x_km2_) : x_;
  }
  void form_bracket(const tvsolve::Evaluation& eval, double dt, Eigen::VectorXd& u) override {
    u = dt * eval.f_t + eta_ * eval.f;
  }
  void remember(const Eigen::VectorXd& x_k) override {
    x_km2_.swap(x_km1_);
    x_km1_ = x_k;
  }
  void reset_state(int, int) override {
    x_km1_ = x_;
    x_km2_ = x_;
  }

 private:
  double eta_;
  bool three_step_;
  Eigen::VectorXd x_km1_, x_km2_;
};

struct Gains {
  double a1, a2;
};

tvsolve::SimulateOptions options() {
  tvsolve::SimulateOptions o;
  o.dt = 0.001;  // the O(Δ) coupling of the error to P(t) stays far below the margins
  o.tf = 2.0;
  o.keep_trace = false;
  return o;
}

tvsolve::Result run(tvsolve::Stepper& stepper, const tvsolve::Problem& problem) {
  return tvsolve::simulate(problem, stepper, *tvsolve::make_zero_disturbance(),
                           problem.default_initial_state(), options());
}

bool validated(const Gains& g) {
  return tvsolve::NsnOptions{g.a1, g.a2}.IsValid(nullptr);
}

}  // namespace

TEST_CASE("the unchecked copies are the built-in rules", "[property][stability]") {
  const auto problem = random_system(5);
  UncheckedIntegralRule nsn(0.7, 0.3);
  auto builtin = tvsolve::builtin_steppers().create("nsn", tvsolve::Config().set("a1", 0.7).set("a2", 0.3));
  CHECK(run(nsn, *problem).x_final == run(*builtin, *problem).x_final);
  for (bool three_step : {false, true}) {
    UncheckedZeroingRule copy(0.4, three_step);
    auto rule = tvsolve::builtin_steppers().create(three_step ? "zdt" : "znn", tvsolve::Config().set("eta", 0.4));
    CHECK(run(copy, *problem).x_final == run(*rule, *problem).x_final);
  }
}

TEST_CASE("NSN converges just inside each edge of the Jury triangle and diverges just outside",
          "[property][stability]") {
  // Mid-points of the three edges, 0.05 inside and outside.
  const struct {
    const char* edge;
    Gains inside, outside;
  } edges[] = {
      {"a1 = 0 (complex roots on the unit circle)", {0.05, 2.0}, {-0.05, 2.0}},
      {"a2 = 0 (a root at z = 1)", {1.0, 0.05}, {1.0, -0.05}},
      {"2 a1 + a2 = 4 (a root at z = -1)", {1.0, 1.95}, {1.0, 2.05}},
      {"2 a1 + a2 = 4 near a1 = 2", {1.9, 0.15}, {1.95, 0.15}},
  };
  const auto problems = property_problems(3);
  for (const auto& e : edges)
    for (const auto& problem : problems) {
      INFO(e.edge << ", " << problem->rows() << "x" << problem->cols());
      CHECK(validated(e.inside));
      CHECK_FALSE(validated(e.outside));
      auto inside = tvsolve::builtin_steppers().create(
          "nsn", tvsolve::Config().set("a1", e.inside.a1).set("a2", e.inside.a2));
      const tvsolve::Result in = run(*inside, *problem);
      CHECK(in.summary.status == tvsolve::RunStatus::Completed);
      CHECK(in.summary.mssre < 1e-3);
      UncheckedIntegralRule outside(e.outside.a1, e.outside.a2);
      const tvsolve::Result out = run(outside, *problem);
      CHECK(out.summary.status == tvsolve::RunStatus::Diverged);
    }
}

TEST_CASE("seed 001's G calls a divergent gain stable", "[property][stability]") {
  const Gains g{1.0, 2.05};  // both positive, 2 a1 + a2 > 4
  const double paper_eigenvalue = g.a1 / (g.a1 + g.a2);  // G's nonzero eigenvalue
  CHECK(paper_eigenvalue < 1.0);
  // The true recursion has the root z = 1 − a2 = −1.05 (a1 = 1).
  UncheckedIntegralRule rule(g.a1, g.a2);
  CHECK(run(rule, *tvsolve::builtin_problems().create("rotation2x2")).summary.status ==
        tvsolve::RunStatus::Diverged);
}

TEST_CASE("MNI: validation keeps the paper's 0 < theta < 1; the rule is stable up to 2",
          "[property][stability]") {
  const auto problem = tvsolve::builtin_problems().create("rotation2x2");
  CHECK_THROWS_WITH(tvsolve::builtin_steppers().create("mni", tvsolve::Config().set("theta", 1.5)),
                    Catch::Contains("outside (0, 1)"));
  // MNI is NSN with a1 = 1, which validation admits for 0 < a2 < 2.
  auto theta_195 = tvsolve::builtin_steppers().create("nsn", tvsolve::Config().set("a1", 1.0).set("a2", 1.95));
  const tvsolve::Result in = run(*theta_195, *problem);
  CHECK(in.summary.status == tvsolve::RunStatus::Completed);
  CHECK(in.summary.mssre < 1e-3);
  UncheckedIntegralRule theta_205(1.0, 2.05);
  CHECK(run(theta_205, *problem).summary.status == tvsolve::RunStatus::Diverged);
}

// ZNN: e_{k+1} = (1 − η) e_k, stable for 0 < η < 2. ZDT: z³ − (3/2 − η) z² + z − 1/2,
// stable for 0 < η < 1 by Jury's test; at η = 1 it is (z − 1/2)(z² + 1), roots ±i.
TEST_CASE("ZNN and ZDT converge just inside their gain ranges and diverge just outside",
          "[property][stability]") {
  const struct {
    const char* stepper;
    double inside, outside;
  } edges[] = {{"znn", 1.95, 2.05}, {"znn", 0.05, -0.05}, {"zdt", 0.9, 1.1}, {"zdt", 0.05, -0.05}};
  const auto problems = property_problems(3);
  for (const auto& e : edges)
    for (const auto& problem : problems) {
      const bool three_step = std::string(e.stepper) == "zdt";
      INFO(e.stepper << " eta " << e.inside << " / " << e.outside << ", " << problem->rows() << "x"
                     << problem->cols());
      auto inside = tvsolve::builtin_steppers().create(e.stepper, tvsolve::Config().set("eta", e.inside));
      const tvsolve::Result in = run(*inside, *problem);
      CHECK(in.summary.status == tvsolve::RunStatus::Completed);
      CHECK(in.summary.mssre < 1e-3);
      CHECK_THROWS_WITH(tvsolve::builtin_steppers().create(e.stepper, tvsolve::Config().set("eta", e.outside)),
                        Catch::Contains("is outside"));
      UncheckedZeroingRule outside(e.outside, three_step);
      const tvsolve::Result out = run(outside, *problem);
      CHECK(out.summary.status == tvsolve::RunStatus::Diverged);
    }
}
