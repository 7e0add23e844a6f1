// A problem of your own beside the built-in ones: the square root of a moving
// target, f(x, t) = x^2 - (2 + sin t) = 0, registered in a copy of the built-in
// plugin set and solved by every stepper under constant noise.
// The umbrella header: the whole public API, as a program outside the tree sees it installed.
#include <tvsolve/tvsolve.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

namespace {

class MovingSquareRoot final : public tvsolve::Problem {
 public:
  std::string name() const override { return "moving-sqrt"; }
  int rows() const override { return 1; }
  int cols() const override { return 1; }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                const tvsolve::EvalRequest& request, tvsolve::Evaluation& out) const override {
    out.f[0] = x[0] * x[0] - (2 + std::sin(t));
    if (request.jacobian) out.J_f_x(0, 0) = 2 * x[0];
    if (request.time_derivative) out.f_t[0] = -std::cos(t);
  }
  Eigen::VectorXd default_initial_state() const override { return Eigen::VectorXd::Ones(1); }
};

}  // namespace

int main() {
  tvsolve::Plugins plugins = tvsolve::builtin_plugins();  // a copy: add to it freely
  plugins.problems.add("moving-sqrt", "x^2 = 2 + sin t", tvsolve::Schema(),
                       [](const tvsolve::Settings&, const tvsolve::BackendMaker&) {
                         return std::make_unique<MovingSquareRoot>();
                       });
  std::printf("tvsolve %s\n%-4s %-10s %s\n", tvsolve::kVersion, "rule", "status", "MSSRE");
  int failures = 0;
  for (const char* stepper : {"nri", "znn", "zdt", "mni", "nsn"}) {
    tvsolve::RunSpec spec;
    spec.problem = "moving-sqrt";
    spec.stepper = stepper;
    spec.noise = {"constant:10"};
    const tvsolve::Result r = tvsolve::run(plugins, spec);
    std::printf("%-4s %-10s %.3e\n", stepper, tvsolve::to_string(r.summary.status),
                r.summary.mssre);
    failures += r.summary.status != tvsolve::RunStatus::Completed;
  }
  return failures == 0 ? 0 : 1;
}
