// A test plugin with one entry of each kind: a problem with a setting, a stepper and a backend
// that are the built-in mni and cod under other names (so that their runs can be compared bit
// for bit with the built-in ones), and a noise model.
#include "tvsolve/plugin.hpp"

#include <cmath>
#include <memory>

namespace {

// x² = offset + sin t.
class MovingSquareRoot final : public tvsolve::Problem {
 public:
  explicit MovingSquareRoot(double offset) : offset_(offset) {}
  std::string name() const override { return "plugin-sqrt"; }
  int rows() const override { return 1; }
  int cols() const override { return 1; }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                const tvsolve::EvalRequest& request, tvsolve::Evaluation& out) const override {
    out.f[0] = x[0] * x[0] - (offset_ + std::sin(t));
    if (request.jacobian) out.J_f_x(0, 0) = 2 * x[0];
    if (request.time_derivative) out.f_t[0] = -std::cos(t);
  }
  Eigen::VectorXd default_initial_state() const override { return Eigen::VectorXd::Ones(1); }

 private:
  double offset_;
};

// ω(t) = slope · t in every component.
class Ramp final : public tvsolve::Disturbance {
 public:
  explicit Ramp(double slope) : slope_(slope) {}
  void accumulate(long, double t, Eigen::Ref<Eigen::VectorXd> omega) const override {
    omega.array() += slope_ * t;
  }
  std::string describe() const override { return "plugin-ramp:" + std::to_string(slope_); }

 private:
  double slope_;
};

}  // namespace

TVSOLVE_PLUGIN(plugins) {
  plugins.problems.add(
      "plugin-sqrt", "x^2 = offset + sin t, from a test plugin",
      tvsolve::Schema().real("offset", 2.0, "the mean of x^2", tvsolve::Range::above(1)),
      [](const tvsolve::Settings& s, const tvsolve::BackendMaker&) {
        return std::make_unique<MovingSquareRoot>(s.real("offset"));
      });
  const tvsolve::Plugins built_in = plugins;  // the entries as they are before this plugin's
  plugins.steppers.add("plugin-mni", "mni, from a test plugin", built_in.steppers.schema("mni"),
                       [built_in](const tvsolve::Settings& s, const tvsolve::BackendMaker& b) {
                         return built_in.steppers.create("mni", s.config(), b);
                       });
  plugins.backends.add("plugin-cod", "cod, from a test plugin", built_in.backends.schema("cod"),
                       [built_in](const tvsolve::Settings& s) {
                         return built_in.backends.create("cod", s.config());
                       });
  plugins.disturbances.add("plugin-ramp", "slope * t, from a test plugin",
                           tvsolve::Schema().real("slope", 1.0, "per second"),
                           [](const tvsolve::Settings& s, std::uint64_t) {
                             return std::make_unique<Ramp>(s.real("slope"));
                           });
}
