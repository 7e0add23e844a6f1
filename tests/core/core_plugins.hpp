// What the core's tests run on without any plugin layer: the core's own
// rules and noise models, a backend and a problem written here, the way a
// user of the core alone would write them.
#pragma once

#include "tvsolve/linear_problem.hpp"
#include "tvsolve/plugins.hpp"

#include <cmath>
#include <memory>

namespace tvsolve_core_test {

// dx = J⁺ r by Eigen's complete orthogonal decomposition.
class TestBackend final : public tvsolve::PseudoInverse {
 public:
  std::string name() const override { return "test-cod"; }
  bool accepts(tvsolve::JacobianStorage storage, Eigen::Index, Eigen::Index,
               std::string* why) const override {
    if (storage == tvsolve::JacobianStorage::Dense) return true;
    if (why) *why = "dense only";
    return false;
  }
  tvsolve::FactorStatus factorize(const Eigen::MatrixXd& J) override {
    cod_.compute(J);
    status_ = J.allFinite() ? tvsolve::FactorStatus::Ok : tvsolve::FactorStatus::NonFinite;
    return status_;
  }
  using tvsolve::PseudoInverse::factorize;
  tvsolve::SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                             Eigen::Ref<Eigen::VectorXd> dx) override {
    dx = cod_.solve(r);
    return {};
  }
  int rank() const override { return static_cast<int>(cod_.rank()); }

 private:
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_;
};

// A well-conditioned 2 x 3 system, P(t) = [2 + sin t, cos t, 0; 0, 1, 2 + cos t], q = [sin t; cos t].
inline std::unique_ptr<tvsolve::Problem> test_problem() {
  auto P = [](double t) {
    Eigen::MatrixXd p(2, 3);
    p << 2 + std::sin(t), std::cos(t), 0, 0, 1, 2 + std::cos(t);
    return p;
  };
  auto P_dot = [](double t) {
    Eigen::MatrixXd p(2, 3);
    p << std::cos(t), -std::sin(t), 0, 0, 0, -std::sin(t);
    return p;
  };
  auto q = [](double t) { return Eigen::Vector2d(std::sin(t), std::cos(t)).eval(); };
  auto q_dot = [](double t) { return Eigen::Vector2d(std::cos(t), -std::sin(t)).eval(); };
  return std::make_unique<tvsolve::FunctionLinearProblem>(
      "test-2x3", 2, 3, P, [q](double t) { return Eigen::VectorXd(q(t)); }, P_dot,
      [q_dot](double t) { return Eigen::VectorXd(q_dot(t)); });
}

// The core's plugins and the test backend.
inline const tvsolve::Plugins& core_plugins() {
  static const tvsolve::Plugins plugins = [] {
    tvsolve::Plugins p;
    tvsolve::register_core_steppers(p.steppers);
    tvsolve::register_core_disturbances(p.disturbances);
    p.backends.add("test-cod", "Eigen's COD, written in the test", tvsolve::Schema(),
                   [](const tvsolve::Settings&) { return std::make_unique<TestBackend>(); });
    p.problems.add("test-2x3", "a well-conditioned 2 x 3 system", tvsolve::Schema(),
                   [](const tvsolve::Settings&, const tvsolve::BackendMaker&) { return test_problem(); });
    return p;
  }();
  return plugins;
}

}  // namespace tvsolve_core_test
