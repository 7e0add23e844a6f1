// bratu-classic (−Δu = λ(t) e^u, u = 0 on the boundary) and the fold status: derivatives
// against finite differences, the lower branch solved at several sizes, the discrete fold
// found by a pseudo-arclength continuation of the same problem, and a tracker that stops
// with status fold (exit 9) within 1 % of it, before it.
#include "fd_check.hpp"

#include "cli_runner.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/fold_watch.hpp"
#include "tvsolve/problems/bratu_classic.hpp"
#include "tvsolve/run_spec.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace tvsolve;

namespace {

std::unique_ptr<Problem> make(Config config) {
  return builtin_plugins().problem("bratu-classic", config);
}

const BratuClassicProblem& as_classic(const Problem& p) {
  return dynamic_cast<const BratuClassicProblem&>(p);
}

Evaluation evaluated(const Problem& problem, const Eigen::VectorXd& x, double t) {
  Evaluation eval;
  prepare_evaluation(problem, eval);
  EvalRequest all;
  all.jacobian = all.time_derivative = true;
  problem.evaluate(x, t, all, eval);
  return eval;
}

// The fold of the discrete problem by pseudo-arclength continuation in (u, λ), on the problem
// itself with λ(t) = t (lambda0 = 0, lambda1 = ramp = 1: then F(u, λ) = f(u, λ), F_u = J and
// F_λ = f_t). Steps of ds until the tangent's λ-component changes sign, then bisection on the
// step from the last point before the turn, to the step where that component is 0.
struct Continuation {
  const Problem& problem;
  int n;
  Eigen::VectorXd u;  // the point (u, λ) and its unit tangent (tu, tl)
  double l = 0;
  Eigen::VectorXd tu;
  double tl = 0;

  // The bordered matrix [J F_λ; tuᵀ tl] at (v, m), dense (a small grid), and F.
  Eigen::MatrixXd bordered(const Eigen::VectorXd& v, double m, Eigen::VectorXd* F) const {
    const Evaluation e = evaluated(problem, v, m);
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n + 1, n + 1);
    B.topLeftCorner(n, n) = Eigen::MatrixXd(e.J_f_x_sparse);
    B.topRightCorner(n, 1) = e.f_t;
    B.bottomLeftCorner(1, n) = tu.transpose();
    B(n, n) = tl;
    if (F) *F = e.f;
    return B;
  }
  // The point at arclength ds from here along the tangent (Newton on the bordered system),
  // with the new tangent oriented as the old one; false when Newton does not converge.
  bool advance(double ds, Eigen::VectorXd& v, double& m, Eigen::VectorXd& nu, double& nl) const {
    v = u + ds * tu;
    m = l + ds * tl;
    for (int it = 0; it < 30; ++it) {
      Eigen::VectorXd F;
      const Eigen::MatrixXd B = bordered(v, m, &F);
      Eigen::VectorXd r(n + 1);
      r.head(n) = F;
      r[n] = tu.dot(v - u) + tl * (m - l) - ds;
      const Eigen::VectorXd d = B.partialPivLu().solve(r);
      v -= d.head(n);
      m -= d[n];
      if (d.lpNorm<Eigen::Infinity>() < 1e-12) {
        Eigen::VectorXd e1 = Eigen::VectorXd::Zero(n + 1);
        e1[n] = 1.0;
        Eigen::VectorXd tangent = bordered(v, m, nullptr).partialPivLu().solve(e1);
        tangent.normalize();
        if (tangent.head(n).dot(tu) + tangent[n] * tl < 0) tangent = -tangent;
        nu = tangent.head(n);
        nl = tangent[n];
        return true;
      }
    }
    return false;
  }
};

double continuation_fold(long grid_n) {
  const auto problem = make(Config().set("n", grid_n).set("lambda0", 0.0).set("lambda1", 1.0).set("ramp", 1.0));
  const auto& classic = as_classic(*problem);
  Continuation c{*problem, problem->cols(), classic.branch_solution(1.0), 1.0, {}, 0.0};
  {  // the tangent at the start: J z = −F_λ, (z, 1) normalized
    const Evaluation e = evaluated(*problem, c.u, c.l);
    const Eigen::VectorXd z = Eigen::MatrixXd(e.J_f_x_sparse).partialPivLu().solve(-e.f_t);
    const double norm = std::sqrt(z.squaredNorm() + 1.0);
    c.tu = z / norm;
    c.tl = 1.0 / norm;
  }
  const double ds = 0.5;
  Eigen::VectorXd v, nu;
  double m = 0, nl = 0;
  for (int step = 0; step < 400; ++step) {
    REQUIRE(c.advance(ds, v, m, nu, nl));
    if (nl < 0) break;  // the turn lies within this step
    c.u = v;
    c.l = m;
    c.tu = nu;
    c.tl = nl;
  }
  REQUIRE(nl < 0);
  double lo = 0.0, hi = ds, fold = c.l;
  for (int i = 0; i < 30; ++i) {  // to ds / 2^30 of arclength
    const double mid = 0.5 * (lo + hi);
    REQUIRE(c.advance(mid, v, m, nu, nl));
    (nl > 0 ? lo : hi) = mid;
    fold = std::max(fold, m);
  }
  return fold;
}

RunSpec tracking(long n, double fold_tol) {
  RunSpec spec;
  spec.problem = "bratu-classic";
  spec.problem_settings = Config().set("n", n).set("fold_tol", fold_tol);
  spec.stepper = "nri";
#ifdef TVSOLVE_HAVE_SUITESPARSE
  spec.backend = "cholmod";
#endif
  spec.options.dt = 0.01;
  spec.options.tf = 10;
  return spec;
}

// e^u asks for states of moderate size.
Eigen::VectorXd half_normal_state(std::mt19937_64& rng, const Problem& problem) {
  return 0.5 * tvsolve_test::normal_state(rng, problem);
}

double lambda_at(const Result& r, const Problem& p) { return as_classic(p).lambda(r.trace.back().t); }

}  // namespace

TVSOLVE_FD_CHECK("bratu-classic", [] { return make(Config().set("n", 49).set("lambda0", 2.0)); },
                 half_normal_state)

TEST_CASE("bratu-classic: the lower branch solves f = 0 at several sizes and moves with f_t",
          "[problem][bratu-classic]") {
  for (const long n : {16L, 225L, 961L}) {
    const auto problem = make(Config().set("n", n));
    const auto& classic = as_classic(*problem);
    INFO(problem->name());
    CHECK(problem->storage() == JacobianStorage::Sparse);
    CHECK_FALSE(problem->has_exact_solution());  // no closed form: the branch is computed
    for (const double t : {0.0, 3.0, 7.0}) {
      const Eigen::VectorXd u = classic.branch_solution(t);
      const Evaluation e = evaluated(*problem, u, t);
      // Relative to the size of L u's terms, 4/h² |u|.
      const double scale = 4 / (classic.spacing() * classic.spacing()) * u.lpNorm<Eigen::Infinity>();
      CHECK(e.f.lpNorm<Eigen::Infinity>() <= 1e-12 * scale);
      CHECK(u.minCoeff() > 0);  // λ > 0: u > 0 inside (the maximum principle)
      // Along the branch d/dt f(u(t), t) = J u̇ + f_t = 0.
      const double h = 1e-3;
      const Eigen::VectorXd u_dot = (classic.branch_solution(t + h) - classic.branch_solution(t - h)) / (2 * h);
      const Eigen::VectorXd total = e.J_f_x_sparse * u_dot + e.f_t;
      CHECK(total.lpNorm<Eigen::Infinity>() <= 1e-4 * e.f_t.lpNorm<Eigen::Infinity>());
    }
    CHECK(classic.default_initial_state() == classic.branch_solution(0.0));
  }
  // Past the fold there is no solution to start from.
  const auto beyond = make(Config().set("n", 49).set("lambda0", 7.5));
  CHECK_THROWS_WITH(as_classic(*beyond).branch_solution(0.0),
                    Catch::Contains("no solution on the lower branch at lambda = 7.5"));
}

TEST_CASE("bratu-classic: sigma_min(L) is J's at lambda = 0, and the estimate of sigma_min(J) is "
          "the SVD's", "[problem][bratu-classic][fold]") {
  const auto problem = make(Config().set("n", 100).set("lambda0", 0.0).set("lambda1", 10.0).set("ramp", 10.0));
  const auto& classic = as_classic(*problem);
  auto backend = builtin_plugins().backend("cod")();
  Eigen::VectorXd v(problem->cols()), w(problem->cols());
  for (const double t : {0.0, 3.0, 6.5}) {
    const Evaluation e = evaluated(*problem, classic.branch_solution(t), t);
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(e.J_f_x_sparse)).singularValues();
    if (t == 0.0) CHECK(s.minCoeff() == Approx(classic.laplacian_sigma_min()).epsilon(1e-12));
    REQUIRE(backend->factorize(Eigen::MatrixXd(e.J_f_x_sparse)) == FactorStatus::Ok);
    INFO("t = " << t << ", sigma_min " << s.minCoeff() << ", next " << s[s.size() - 2]);
    // Never below σ_min; within about (σ1/σ2)^(2(q − 1)) of it after q = 3 steps.
    const double estimate = estimate_smallest_singular_value(*backend, 3, v, w);
    CHECK(estimate >= s.minCoeff() * (1 - 1e-12));
    CHECK(estimate <= s.minCoeff() * (1 + std::pow(s.minCoeff() / s[s.size() - 2], 4)));
  }
}

TEST_CASE("bratu-classic: the tracker stops with status fold within 1 % of the continuation's "
          "fold, before it", "[problem][bratu-classic][fold]") {
  const double fold = continuation_fold(225);
  INFO("the fold of the 15 x 15 grid: lambda* = " << fold);
  CHECK(fold == Approx(6.808).epsilon(0.01));  // the continuous problem's
  const Result r = run(builtin_plugins(), tracking(225, 0.1));
  REQUIRE(r.summary.status == RunStatus::Fold);
  CHECK(process_exit_code(r.summary.status) == 9);
  CHECK(std::string(to_string(r.summary.status)) == "fold");
  const auto problem = make(Config().set("n", 225));
  const double at = lambda_at(r, *problem);
  CHECK(at == Approx(fold).epsilon(0.01));
  CHECK(at < fold);  // seen coming
  CHECK_THAT(r.summary.message,
             Catch::Contains("a fold ahead: the smallest singular value of J") &&
                 Catch::Contains(problem->parameters_at(r.trace.back().t)) &&
                 Catch::Contains("at k = " + std::to_string(r.trace.back().k)));
  CHECK(problem->parameters_at(8.26) == "lambda = 6.782");
  // A smaller tolerance stops later; the tracker's iterate lags a sample behind, so a tolerance
  // this small lets it reach the fold's neighbourhood first.
  const Result nearer = run(builtin_plugins(), tracking(225, 0.03));
  REQUIRE(nearer.summary.status == RunStatus::Fold);
  CHECK(lambda_at(nearer, *problem) > at);
  CHECK(lambda_at(nearer, *problem) == Approx(fold).epsilon(0.01));
}

TEST_CASE("bratu-classic: without the watch the tracker runs past the fold and loses the branch",
          "[problem][bratu-classic][fold]") {
  const Result r = run(builtin_plugins(), tracking(225, 0.0));
  INFO(r.summary.message);
  // Newton's steps past the fold have no solution to go to: the iterate runs away.
  CHECK((r.summary.status == RunStatus::Diverged || r.summary.status == RunStatus::NonFinite));
  const auto problem = make(Config().set("n", 225));
  double before = 0, after = 0;  // the largest residual below λ = 6, the smallest past λ = 7
  for (const Sample& s : r.trace) {
    const double l = as_classic(*problem).lambda(s.t);
    if (l < 6) before = std::max(before, s.residual);
    if (l > 7) after = after == 0 ? s.residual : std::min(after, s.residual);
  }
  INFO("largest residual below lambda 6: " << before << ", smallest past 7: " << after);
  CHECK(after > 10 * before);
}

TEST_CASE("bratu-classic: the fold watch refuses what cannot estimate sigma_min(J)",
          "[problem][bratu-classic][fold]") {
  RunSpec spec = tracking(49, 0.1);
  spec.backend = "dls";
  CHECK_THROWS_WITH(run(builtin_plugins(), spec),
                    Catch::Contains("asks for a fold watch") && Catch::Contains("dls is regularized"));
  spec.backend = "cg";
  CHECK_THROWS_WITH(run(builtin_plugins(), spec), Catch::Contains("cg is iterative"));
  spec.backend = "cod";
  if (builtin_plugins().steppers.contains("ceres")) {
    spec.stepper = "ceres";
    CHECK_THROWS_WITH(run(builtin_plugins(), spec),
                      Catch::Contains("stepper 'ceres' cannot watch problem") &&
                          Catch::Contains("fold tolerance to 0"));
  }
  spec = tracking(49, 0.0);  // no watch: any backend
  spec.backend = "dls";
  spec.options.tf = 0.1;
  CHECK(run(builtin_plugins(), spec).summary.status == RunStatus::Completed);
}

TEST_CASE("bratu-classic: the tool ends with status fold, exit 9, and prints t and lambda there",
          "[cli][bratu-classic][fold]") {
  using tvsolve_test::run_cli;
#ifdef TVSOLVE_HAVE_SUITESPARSE
  const std::string size = "961 --backend cholmod";  // the command, as written
#else
  const std::string size = "225";  // on the default dense backend
#endif
  const auto out = run_cli("run --problem bratu-classic --set n=" + size +
                           " --set lambda0=1 --set lambda1=8 --tf 10 --stepper nri");
  CHECK(out.code == 9);
  CHECK_THAT(out.text, Catch::Contains("tvsolve: fold") && Catch::Contains("(lambda = 6.7") &&
                           Catch::Contains(", t = 8."));
  const auto list = run_cli("list");
  CHECK(list.code == 0);
  CHECK_THAT(list.text, Catch::Contains("bratu-classic") && Catch::Contains("fold_tol") &&
                            Catch::Contains("matrix-sqrt") && Catch::Contains("qp"));
  const auto bad = run_cli("run --problem bratu-classic --set fold_tol=1");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.text, Catch::Contains("fold_tol"));
}
