// One-step identities of each rule, their options, and saving/restoring their state.
#include "tvsolve/backends/dense.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/paper_linear.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <stdexcept>

using namespace tvsolve;

namespace {

const PaperLinearSystem kProblem(10, 11);

struct Snapshot {
  Eigen::MatrixXd P;
  Eigen::VectorXd q, e, f_t;
};

Snapshot snapshot(const Eigen::VectorXd& x, double t) {
  Evaluation eval;
  prepare_evaluation(kProblem, eval);
  EvalRequest all;
  all.jacobian = all.time_derivative = true;
  kProblem.evaluate(x, t, all, eval);
  Snapshot s{eval.J_f_x, Eigen::VectorXd(10), eval.f, eval.f_t};
  kProblem.q(t, s.q);
  return s;
}

std::unique_ptr<Stepper> make(const std::string& name, Config config = {}) {
  return builtin_plugins().stepper(name, config);
}

Eigen::VectorXd some_state() { return Eigen::VectorXd::LinSpaced(11, -1.0, 1.0); }

// f(x) = x − c, with c a parameter of the run in its workspace (as the velocity level's θ_k).
struct Offset final : ProblemWorkspace {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(2);
};

class OffsetProblem final : public Problem {
 public:
  std::string name() const override { return "offset"; }
  int rows() const override { return 2; }
  int cols() const override { return 2; }
  std::unique_ptr<ProblemWorkspace> make_workspace() const override {
    return std::make_unique<Offset>();
  }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double, const EvalRequest& request,
                Evaluation& out) const override {
    const auto* ws = workspace_as<Offset>(out.workspace.get());
    if (ws == nullptr) throw std::logic_error("offset: evaluation was not prepared for it");
    out.f = x - ws->c;
    if (request.jacobian) out.J_f_x.setIdentity();
    if (request.time_derivative) out.f_t.setZero();
  }
};

}  // namespace

TEST_CASE("a stepper is bound to its problem at reset and evaluates with the run's workspace",
          "[stepper]") {
  const OffsetProblem problem;
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(2);
  auto nri = make("nri");
  CHECK_FALSE(nri->bound());
  CHECK_THROWS_AS(nri->step(0.0, 0.01, none), std::logic_error);
  CHECK_THROWS_AS(nri->residual_norm(0.0), std::logic_error);

  const std::shared_ptr<ProblemWorkspace> workspace = problem.make_workspace();
  Offset& offset = static_cast<Offset&>(*workspace);
  nri->reset(problem, Eigen::VectorXd::Zero(2), workspace);
  CHECK(&nri->problem() == &problem);
  // The caller sets the parameter between steps; NRI on f = x − c lands on c.
  offset.c << 3.0, -1.0;
  CHECK(nri->residual_norm(0.0) == Approx(offset.c.norm()));
  REQUIRE(nri->step(0.0, 0.01, none).updated);
  CHECK((nri->x() - offset.c).norm() < 1e-12);
  offset.c << -2.0, 5.0;
  REQUIRE(nri->step(0.01, 0.01, none).updated);
  CHECK((nri->x() - offset.c).norm() < 1e-12);

  // A reset that throws leaves the stepper bound to nothing.
  CHECK_THROWS_AS(nri->reset(problem, Eigen::VectorXd::Zero(3), workspace), std::invalid_argument);
  CHECK_FALSE(nri->bound());
  CHECK_THROWS_AS(nri->step(0.0, 0.01, none), std::logic_error);

  // Without the caller's workspace it makes its own (c = 0 there): the caller's is not seen.
  nri->reset(problem, Eigen::VectorXd::Constant(2, 1.0));
  REQUIRE(nri->step(0.0, 0.01, none).updated);
  CHECK(nri->x().norm() < 1e-12);
}

TEST_CASE("NRI solves the current equation exactly: P_k x_{k+1} = q_k - d", "[stepper]") {
  auto nri = make("nri");
  nri->reset(kProblem, some_state());
  const double t = 0.3;
  const Eigen::VectorXd d = Eigen::VectorXd::Constant(10, 0.5);
  nri->step(t, 0.01, Eigen::VectorXd::Zero(10));
  const Snapshot s = snapshot(some_state(), t);
  CHECK((s.P * nri->x() - s.q).norm() < 1e-12);
  nri->step(t, 0.01, d);
  CHECK((s.P * nri->x() - (s.q - d)).norm() < 1e-12);
}

TEST_CASE("ZNN moves by P_k dx = -(dt f_t + eta e_k)", "[stepper]") {
  auto znn = make("znn", Config().set("eta", 0.4));
  const Eigen::VectorXd x0 = some_state();
  znn->reset(kProblem, x0);
  const double t = 1.1, dt = 0.01;
  znn->step(t, dt, Eigen::VectorXd::Zero(10));
  const Snapshot s = snapshot(x0, t);
  CHECK((s.P * (znn->x() - x0) + dt * s.f_t + 0.4 * s.e).norm() < 1e-12);
}

TEST_CASE("ZDT takes base 3/2 x_k - x_{k-1} + 1/2 x_{k-2}", "[stepper]") {
  auto zdt = make("zdt", Config().set("eta", 0.3));
  zdt->reset(kProblem, some_state());
  const double dt = 0.01;
  for (int k = 0; k < 2; ++k) zdt->step(k * dt, dt, Eigen::VectorXd::Zero(10));
  const StepperState before = zdt->save();
  REQUIRE(before.parts.size() == 2);
  const Eigen::VectorXd& x_km1 = before.parts.at("x_km1");
  const Eigen::VectorXd& x_km2 = before.parts.at("x_km2");
  const double t = 2 * dt;
  zdt->step(t, dt, Eigen::VectorXd::Zero(10));
  const Eigen::VectorXd base = 1.5 * before.x - x_km1 + 0.5 * x_km2;
  const Snapshot s = snapshot(before.x, t);
  CHECK((s.P * (zdt->x() - base) + dt * s.f_t + 0.3 * s.e).norm() < 1e-12);
  // The history moved on by one sample.
  CHECK(zdt->save().parts.at("x_km1") == before.x);
  CHECK(zdt->save().parts.at("x_km2") == x_km1);
}

TEST_CASE("MNI's accumulator is the sum of the residuals it saw", "[stepper]") {
  auto mni = make("mni", Config().set("theta", 0.25));
  mni->reset(kProblem, Eigen::VectorXd::Zero(11));
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(10);
  const double dt = 0.01;
  for (int k = 0; k < 25; ++k) {
    const double t = k * dt;
    const Snapshot s = snapshot(mni->x(), t);
    sum += s.e;
    const Eigen::VectorXd x_k = mni->x();
    mni->step(t, dt, Eigen::VectorXd::Zero(10));
    // and the update uses it: P_k (x_{k+1} - x_k) = -(e_k + theta * sum)
    CHECK((s.P * (mni->x() - x_k) + s.e + 0.25 * sum).norm() < 1e-11);
  }
  CHECK((mni->save().parts.at("accumulator") - sum).norm() < 1e-12);
}

TEST_CASE("NSN with a1 = 1, a2 = theta is MNI, bit for bit", "[stepper]") {
  auto mni = make("mni", Config().set("theta", 0.3));
  auto nsn = make("nsn", Config().set("a1", 1.0).set("a2", 0.3));
  mni->reset(kProblem, Eigen::VectorXd::Zero(11));
  nsn->reset(kProblem, Eigen::VectorXd::Zero(11));
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd d = Eigen::VectorXd::Constant(10, 0.01 * k);
    mni->step(0.01 * k, 0.01, d);
    nsn->step(0.01 * k, 0.01, d);
  }
  CHECK((mni->x().array() == nsn->x().array()).all());
}

TEST_CASE("a restored state continues the run exactly", "[stepper]") {
  for (const std::string name : {"nri", "znn", "zdt", "mni", "nsn"}) {
    INFO(name);
    auto a = make(name);
    a->reset(kProblem, Eigen::VectorXd::Zero(11));
    const Eigen::VectorXd d = Eigen::VectorXd::Constant(10, 2.0);
    for (int k = 0; k < 40; ++k) a->step(0.01 * k, 0.01, d);
    const StepperState saved = a->save();
    for (int k = 40; k < 80; ++k) a->step(0.01 * k, 0.01, d);

    auto b = make(name);
    b->reset(kProblem, Eigen::VectorXd::Zero(11));
    b->restore(saved);
    for (int k = 40; k < 80; ++k) b->step(0.01 * k, 0.01, d);
    CHECK((a->x().array() == b->x().array()).all());
    CHECK(a->steps() == b->steps());
  }
}

TEST_CASE("a state from another rule or size is refused", "[stepper][bad-input]") {
  auto mni = make("mni");
  auto nri = make("nri");
  mni->reset(kProblem, Eigen::VectorXd::Zero(11));
  nri->reset(kProblem, Eigen::VectorXd::Zero(11));
  CHECK_THROWS_WITH(nri->restore(mni->save()), Catch::Contains("cannot restore a 'mni' state"));
  StepperState small = mni->save();
  small.x = Eigen::VectorXd::Zero(3);
  CHECK_THROWS_WITH(mni->restore(small), Catch::Contains("3 unknowns"));
}

TEST_CASE("invalid gains are refused with a one-line reason", "[stepper][bad-input]") {
  CHECK_THROWS_WITH(make("mni", Config().set("theta", 1.5)), Catch::Contains("theta = 1.5 is outside (0, 1)"));
  CHECK_THROWS_WITH(make("mni", Config().set("theta", 0.0)), Catch::Contains("outside (0, 1)"));
  CHECK_THROWS_WITH(make("znn", Config().set("eta", -1.0)), Catch::Contains("eta = -1"));
  CHECK_THROWS_WITH(make("zdt", Config().set("eta", 1.2)), Catch::Contains("eta = 1.2"));
  CHECK_THROWS_WITH(make("nsn", Config().set("a1", 1.9).set("a2", 0.5)),
                    Catch::Contains("2*a1 + a2 < 4"));
  CHECK_THROWS_WITH(builtin_plugins().stepper("nri", Config(), "qr?"), Catch::Contains("unknown backend 'qr?'"));
  CHECK_THROWS_WITH(make("mni", Config().set("theta", "nan")), Catch::Contains("not a finite number"));
  CHECK_NOTHROW(make("nsn", Config().set("a1", 0.5).set("a2", 2.5)));
}

TEST_CASE("x0 of the wrong size is refused", "[stepper][bad-input]") {
  auto nri = make("nri");
  CHECK_THROWS_WITH(nri->reset(kProblem, Eigen::VectorXd::Zero(4)),
                    Catch::Contains("x0 has 4 entries, problem 'paper-linear' has 11 unknowns"));
}
