// The robot problems by name. Each reads its path settings from the Config
// (docs/robots.md): T, scale, phi_max, timing; the arms also q0, the
// platform also orientation.
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/problems/stewart.hpp"
#include "tvsolve/problems/tracking.hpp"

namespace tvsolve {
namespace {

constexpr double pi = 3.14159265358979323846;

// One task's defaults; the Config may override each.
struct PathDefaults {
  double duration;
  double scale;
  double phi_max;
};

Timing timing_from(const Config& config, const PathDefaults& defaults) {
  Timing timing;
  timing.profile = parse_timing_profile(config.get_string("timing", "smooth"));
  timing.duration = config.get_double("T", defaults.duration);
  timing.phi_max = config.get_double("phi_max", defaults.phi_max);
  return timing;
}

Placement placement_from(const Config& config, const PathDefaults& defaults,
                         const Eigen::Vector3d& origin) {
  Placement placement;
  placement.origin = origin;
  placement.scale = config.get_double("scale", defaults.scale);
  return placement;
}

using ChainFactory = SerialChain (*)();
using CurveFactory = std::shared_ptr<const Curve> (*)();

// An arm tracking a curve that starts at its initial end-effector position.
Registry<Problem>::Factory arm_task(const std::string& name, ChainFactory make_chain,
                                    CurveFactory make_curve, PathDefaults defaults) {
  return [=](const Config& config) -> std::unique_ptr<Problem> {
    auto chain = std::make_shared<const SerialChain>(make_chain());
    Eigen::VectorXd q0 = chain->home();
    if (config.has("q0")) {
      const std::vector<double> values = config.get_doubles("q0");
      q0 = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    }
    auto path = std::make_shared<const CurvePath>(
        make_curve(), timing_from(config, defaults),
        placement_from(config, defaults, end_effector_position(*chain, q0)));
    return std::make_unique<PositionTrackingProblem>(name, chain, path, q0);
  };
}

}  // namespace

void register_robot_problems(Registry<Problem>& registry) {
  registry.add("puma560-tricuspid",
               "PUMA 560 tracks a tricuspid, seed 000 Sec. V; T, scale, phi_max, timing, q0",
               arm_task("puma560-tricuspid", puma560, tricuspid_curve, {5.0, 0.04, 2 * pi}));
  registry.add("panda-clover",
               "Franka Panda tracks a four-leaf clover, seed 000 Sec. V; T, scale, phi_max, "
               "timing, q0",
               arm_task("panda-clover", panda, four_leaf_clover_curve, {5.0, 0.1, 2 * pi}));
  registry.add("serial-butterfly",
               "5-joint redundant arm tracks the butterfly, seed 001 (27); T, scale, phi_max, "
               "timing, q0",
               arm_task("serial-butterfly", redundant5, butterfly_curve, {10.0, 0.03, 12 * pi}));
  registry.add(
      "stewart-cylinder",
      "Gough-Stewart platform tracks the cylindrical path, seed 001 (28); T, scale, phi_max, "
      "timing, orientation",
      [](const Config& config) -> std::unique_ptr<Problem> {
        // phi_max = 6 over T = 10 s: the linear timing is then seed 001's v = 0.6 t.
        const PathDefaults defaults{10.0, 0.25, 6.0};
        auto platform = std::make_shared<const StewartPlatform>(symmetric_stewart());
        auto path = std::make_shared<const CurvePath>(
            cylindrical_curve(), timing_from(config, defaults),
            placement_from(config, defaults, platform->home().position));
        StewartTrackingOptions options;
        options.orientation = parse_platform_orientation(config.get_string("orientation", "held"));
        return std::make_unique<StewartTrackingProblem>("stewart-cylinder", platform, path,
                                                        options);
      });
}

}  // namespace tvsolve
