// The leg-length equation behind the platform's forward kinematics: its
// Jacobian (with the SO(3) left Jacobian) against finite differences.
#include "../problems/robots/stewart/leg_length_solver.hpp"
#include "fd_check.hpp"

namespace {

using tvsolve::detail::LegLengthEquation;
using tvsolve::detail::LegLengthUnknowns;

const tvsolve::StewartPlatform& platform() {
  static const tvsolve::StewartPlatform p = tvsolve::symmetric_stewart();
  return p;
}

// The equation with one target, aimed in every workspace it makes: the target
// is a per-run parameter, and the finite-difference check makes its own runs.
class Aimed final : public tvsolve::Problem {
 public:
  explicit Aimed(LegLengthUnknowns unknowns) : equation_(platform(), unknowns) {}
  std::string name() const override { return equation_.name(); }
  int rows() const override { return equation_.rows(); }
  int cols() const override { return equation_.cols(); }
  std::unique_ptr<tvsolve::ProblemWorkspace> make_workspace() const override {
    auto ws = equation_.make_workspace();
    equation_.aim(*ws, platform().leg_lengths(platform().home()),
                  Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix());
    return ws;
  }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                const tvsolve::EvalRequest& request, tvsolve::Evaluation& out) const override {
    equation_.evaluate(x, t, request, out);
  }

 private:
  LegLengthEquation equation_;
};

std::unique_ptr<tvsolve::Problem> equation(LegLengthUnknowns unknowns) {
  return std::make_unique<Aimed>(unknowns);
}

// Near home, with rotation vectors up to 0.3 rad (well away from φ = 0's series branch).
Eigen::VectorXd near_home(std::mt19937_64& rng, const tvsolve::Problem& problem) {
  std::uniform_real_distribution<double> offset(-0.03, 0.03), angle(-0.3, 0.3);
  Eigen::VectorXd x(problem.cols());
  x.head<3>() = platform().home().position + Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
  for (Eigen::Index i = 3; i < x.size(); ++i) x[i] = angle(rng);
  return x;
}

}  // namespace

TVSOLVE_FD_CHECK("stewart leg lengths over the full pose",
                 [] { return equation(LegLengthUnknowns::Pose); }, near_home)
TVSOLVE_FD_CHECK("stewart leg lengths over the position",
                 [] { return equation(LegLengthUnknowns::Position); }, near_home)
