// The two well-conditioned problems of the property tests: their derivatives,
// their exact solutions, and the conditioning random-smooth promises.
#include "fd_check.hpp"
#include "test_properties_common.hpp"

#include "tvsolve/problems/random_smooth.hpp"
#include "tvsolve/problems/rotation2x2.hpp"

#include <cmath>

namespace {

using tvsolve_test::normal_state;

double residual_of_exact_solution(const tvsolve::Problem& problem, double t) {
  tvsolve::Evaluation eval;
  tvsolve::prepare_evaluation(problem, eval);
  problem.evaluate(problem.exact_solution(t), t, {}, eval);
  return eval.f.norm();
}

}  // namespace

TVSOLVE_FD_CHECK("rotation2x2", [] { return tvsolve::builtin_plugins().problem("rotation2x2"); },
                 normal_state)
TVSOLVE_FD_CHECK("random-smooth 3x5",
                 [] {
                   return tvsolve::builtin_plugins().problem(
                       "random-smooth", tvsolve::Config().set("m", 3).set("n", 5).set("seed", 7));
                 },
                 normal_state)
TVSOLVE_FD_CHECK("random-smooth 4x4",
                 [] { return std::make_unique<tvsolve::RandomSmoothSystem>(4, 4, 11); }, normal_state)

TEST_CASE("rotation2x2 is the classic benchmark with x*(t) = [-cos 3t; sin 3t]", "[problem]") {
  tvsolve::Rotation2x2 p;
  Eigen::MatrixXd A(2, 2);
  for (double t : {0.0, 0.4, 2.0, 7.3}) {
    p.P(t, A);
    CHECK(A(0, 0) == Approx(std::sin(t)));
    CHECK(A(0, 1) == Approx(std::cos(t)));
    CHECK(A(1, 0) == Approx(-std::cos(t)));
    CHECK((A.transpose() * A - Eigen::Matrix2d::Identity()).norm() < 1e-15);
    CHECK(residual_of_exact_solution(p, t) < 1e-14);
    CHECK(p.exact_solution(t)[0] == Approx(-std::cos(3 * t)));
  }
}

TEST_CASE("random-smooth has sigma_min(P(t)) >= 1/2 and sigma_max <= 5/2 at every t",
          "[problem]") {
  for (int seed = 1; seed <= 40; ++seed) {
    const auto problem = tvsolve_properties::random_system(seed);
    const auto& p = dynamic_cast<const tvsolve::RandomSmoothSystem&>(*problem);
    INFO("seed " << seed << ", " << p.rows() << "x" << p.cols());
    CHECK(p.singular_value_floor() >= 0.5);
    Eigen::MatrixXd P(p.rows(), p.cols());
    for (double t = 0.0; t < 20.0; t += 0.37) {
      p.P(t, P);
      const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(P).singularValues();
      CHECK(s.minCoeff() >= p.singular_value_floor() - 1e-12);
      CHECK(s.maxCoeff() <= 2.5 + 1e-12);
      CHECK(residual_of_exact_solution(p, t) < 1e-12);
    }
  }
}

TEST_CASE("random-smooth is a pure function of its seed", "[problem]") {
  const tvsolve::RandomSmoothSystem a(3, 5, 42), b(3, 5, 42), c(3, 5, 43);
  Eigen::MatrixXd Pa(3, 5), Pb(3, 5), Pc(3, 5);
  a.P(1.25, Pa);
  b.P(1.25, Pb);
  c.P(1.25, Pc);
  CHECK(Pa == Pb);
  CHECK((Pa - Pc).norm() > 0.1);
}

TEST_CASE("random-smooth refuses sizes without full row rank", "[problem][bad-input]") {
  CHECK_THROWS_WITH(tvsolve::RandomSmoothSystem(4, 3, 1), Catch::Contains("1 <= m <= n"));
  CHECK_THROWS_WITH(tvsolve::builtin_plugins().problem("random-smooth", tvsolve::Config().set("m", 0)),
                    Catch::Contains("m = 0"));
  CHECK_THROWS_WITH(
      tvsolve::builtin_plugins().problem("random-smooth", tvsolve::Config().set("seed", -1)),
      Catch::Contains("seed = -1 is outside [0, inf)"));
}
