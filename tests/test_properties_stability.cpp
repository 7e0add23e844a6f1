// Property 5: the stable gains. The integral rules' error obeys, to first order,
//   e_{k+1} = (2 − a1 − a2) e_k − (1 − a1) e_{k−1},
// stable iff its roots lie inside the unit circle; Jury's test gives the open
// triangle a1 > 0, a2 > 0, 2a1 + a2 < 4 (MNI, a1 = 1: 0 < ϑ < 2). Seed 001 claims
// stability from the eigenvalues of G = [a1/(a1 + a2), 0; 1, 0], inside the unit
// circle for every a1, a2 > 0 — which is wrong past the edge 2a1 + a2 = 4
// (docs/theory.md §6). Validation rejects what lies outside the triangle, so the
// runs outside are made with the rule constructed with GainCheck::Unchecked.
#include "test_properties_common.hpp"
#include "tvsolve/steppers/rules.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve_properties;

namespace {

std::unique_ptr<tvsolve::PseudoInverse> cod() { return tvsolve::builtin_plugins().backends.create("cod", {}); }

// The built-in rules, constructed without the gain check, for runs outside the region.
tvsolve::Nsn unchecked_integral(double a1, double a2) {
  return tvsolve::Nsn(cod(), tvsolve::NsnOptions{a1, a2}, tvsolve::GainCheck::Unchecked);
}
std::unique_ptr<tvsolve::Stepper> unchecked_zeroing(double eta, bool three_step) {
  if (three_step) return std::make_unique<tvsolve::Zdt>(cod(), tvsolve::ZdtOptions{eta}, tvsolve::GainCheck::Unchecked);
  return std::make_unique<tvsolve::Znn>(cod(), tvsolve::ZnnOptions{eta}, tvsolve::GainCheck::Unchecked);
}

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

TEST_CASE("an unchecked rule computes what the checked one does", "[property][stability]") {
  const auto problem = random_system(5);
  tvsolve::Nsn nsn = unchecked_integral(0.7, 0.3);
  auto builtin = tvsolve::builtin_plugins().stepper("nsn", tvsolve::Config().set("a1", 0.7).set("a2", 0.3));
  CHECK(run(nsn, *problem).x_final == run(*builtin, *problem).x_final);
  for (bool three_step : {false, true}) {
    auto copy = unchecked_zeroing(0.4, three_step);
    auto rule = tvsolve::builtin_plugins().stepper(three_step ? "zdt" : "znn", tvsolve::Config().set("eta", 0.4));
    CHECK(run(*copy, *problem).x_final == run(*rule, *problem).x_final);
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
      auto inside = tvsolve::builtin_plugins().stepper(
          "nsn", tvsolve::Config().set("a1", e.inside.a1).set("a2", e.inside.a2));
      const tvsolve::Result in = run(*inside, *problem);
      CHECK(in.summary.status == tvsolve::RunStatus::Completed);
      CHECK(in.summary.mssre < 1e-3);
      tvsolve::Nsn outside = unchecked_integral(e.outside.a1, e.outside.a2);
      const tvsolve::Result out = run(outside, *problem);
      CHECK(out.summary.status == tvsolve::RunStatus::Diverged);
    }
}

TEST_CASE("seed 001's G calls a divergent gain stable", "[property][stability]") {
  const Gains g{1.0, 2.05};  // both positive, 2 a1 + a2 > 4
  const double paper_eigenvalue = g.a1 / (g.a1 + g.a2);  // G's nonzero eigenvalue
  CHECK(paper_eigenvalue < 1.0);
  // The true recursion has the root z = 1 − a2 = −1.05 (a1 = 1).
  tvsolve::Nsn rule = unchecked_integral(g.a1, g.a2);
  CHECK(run(rule, *tvsolve::builtin_plugins().problem("rotation2x2")).summary.status ==
        tvsolve::RunStatus::Diverged);
}

TEST_CASE("MNI: validation keeps the paper's 0 < theta < 1; the rule is stable up to 2",
          "[property][stability]") {
  const auto problem = tvsolve::builtin_plugins().problem("rotation2x2");
  CHECK_THROWS_WITH(tvsolve::builtin_plugins().stepper("mni", tvsolve::Config().set("theta", 1.5)),
                    Catch::Contains("outside (0, 1)"));
  // MNI is NSN with a1 = 1, which validation admits for 0 < a2 < 2.
  auto theta_195 = tvsolve::builtin_plugins().stepper("nsn", tvsolve::Config().set("a1", 1.0).set("a2", 1.95));
  const tvsolve::Result in = run(*theta_195, *problem);
  CHECK(in.summary.status == tvsolve::RunStatus::Completed);
  CHECK(in.summary.mssre < 1e-3);
  tvsolve::Nsn theta_205 = unchecked_integral(1.0, 2.05);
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
      auto inside = tvsolve::builtin_plugins().stepper(e.stepper, tvsolve::Config().set("eta", e.inside));
      const tvsolve::Result in = run(*inside, *problem);
      CHECK(in.summary.status == tvsolve::RunStatus::Completed);
      CHECK(in.summary.mssre < 1e-3);
      CHECK_THROWS_WITH(tvsolve::builtin_plugins().stepper(e.stepper, tvsolve::Config().set("eta", e.outside)),
                        Catch::Contains("is outside"));
      auto outside = unchecked_zeroing(e.outside, three_step);
      const tvsolve::Result out = run(*outside, *problem);
      CHECK(out.summary.status == tvsolve::RunStatus::Diverged);
    }
}
