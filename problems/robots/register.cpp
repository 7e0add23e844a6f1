// The robot problems by name, with their path settings (docs/robots.md):
// T, scale, phi_max, timing; the arms also q0, the platform also orientation.
#include "tvsolve/constants.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/problems/registration.hpp"
#include "tvsolve/problems/stewart.hpp"
#include "tvsolve/problems/tracking.hpp"

namespace tvsolve {
namespace {

// One task's defaults; the settings may override each.
struct PathDefaults {
  double duration;
  double scale;
  double phi_max;
};

Schema path_schema(const PathDefaults& d) {
  return Schema()
      .real("T", d.duration, "duration of the path (s)", Range::above(0.0))
      .real("scale", d.scale, "size of the curve (m)", Range::above(0.0))
      .real("phi_max", d.phi_max, "curve parameter reached at T (rad)", Range::above(0.0))
      .choice("timing", "smooth", {"smooth", "linear"},
              "smooth: starts and ends at rest; linear: constant rate");
}

Timing timing_from(const Settings& s) {
  Timing timing;
  timing.profile = parse_timing_profile(s.text("timing"));
  timing.duration = s.real("T");
  timing.phi_max = s.real("phi_max");
  return timing;
}

Placement placement_from(const Settings& s, const Eigen::Vector3d& origin) {
  Placement placement;
  placement.origin = origin;
  placement.scale = s.real("scale");
  return placement;
}

using ChainFactory = SerialChain (*)();
using CurveFactory = std::shared_ptr<const Curve> (*)();

// An arm tracking a curve that starts at its initial end-effector position.
ProblemRegistry::Factory arm_task(const std::string& name, ChainFactory make_chain,
                                  CurveFactory make_curve) {
  return [=](const Settings& s, const BackendMaker&) -> std::unique_ptr<Problem> {
    auto chain = std::make_shared<const SerialChain>(make_chain());
    Eigen::VectorXd q0 = chain->home();
    if (s.given("q0")) {
      const std::vector<double> values = s.reals("q0");
      q0 = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    }
    auto path = std::make_shared<const CurvePath>(make_curve(), timing_from(s),
                                                  placement_from(s, end_effector_position(*chain, q0)));
    return std::make_unique<PositionTrackingProblem>(name, chain, path, q0);
  };
}

Schema arm_schema(const PathDefaults& d) {
  return path_schema(d).real_list("q0", "initial joint angles (rad); default: the arm's home");
}

}  // namespace

void register_robot_problems(ProblemRegistry& registry) {
  registry.add("puma560-tricuspid", "PUMA 560 tracks a tricuspid, seed 000 Sec. V",
               arm_schema({5.0, 0.04, 2 * kPi}),
               arm_task("puma560-tricuspid", puma560, tricuspid_curve));
  registry.add("panda-clover", "Franka Panda tracks a four-leaf clover, seed 000 Sec. V",
               arm_schema({5.0, 0.1, 2 * kPi}),
               arm_task("panda-clover", panda, four_leaf_clover_curve));
  registry.add("serial-butterfly", "5-joint redundant arm tracks the butterfly, seed 001 (27)",
               arm_schema({10.0, 0.03, 12 * kPi}),
               arm_task("serial-butterfly", redundant5, butterfly_curve));
  // phi_max = 6 over T = 10 s: the linear timing is then seed 001's v = 0.6 t.
  registry.add(
      "stewart-cylinder", "Gough-Stewart platform tracks the cylindrical path, seed 001 (28)",
      path_schema({10.0, 0.25, 6.0})
          .choice("orientation", "held", {"held", "free"},
                  "held: orientation kept at home (seed 001); free: as the legs give it"),
      [](const Settings& s, const BackendMaker& inner) -> std::unique_ptr<Problem> {
        auto platform = std::make_shared<const StewartPlatform>(symmetric_stewart());
        auto path = std::make_shared<const CurvePath>(
            cylindrical_curve(), timing_from(s), placement_from(s, platform->home().position));
        StewartTrackingOptions options;
        options.orientation = parse_platform_orientation(s.text("orientation"));
        options.inner_backend = inner;  // the run's backend reaches the forward kinematics
        return std::make_unique<StewartTrackingProblem>("stewart-cylinder", platform, path,
                                                        options);
      });
}

}  // namespace tvsolve
