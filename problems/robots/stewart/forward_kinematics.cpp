// Forward kinematics of the Gough–Stewart platform: it has no closed form, so it
// is the equation IK(pose) = b, solved by the library's own NRI stepper from a
// nearby pose (the previous sample's), where Newton converges in a few steps.
#include "leg_length_solver.hpp"

namespace tvsolve {

ForwardKinematicsReport forward_kinematics(const StewartPlatform& platform,
                                           const Eigen::Ref<const Eigen::VectorXd>& b,
                                           PlatformPose& pose,
                                           const ForwardKinematicsOptions& options) {
  detail::LegLengthSolver solver(platform, detail::LegLengthUnknowns::Pose);
  return solver.solve(b, pose, options);
}

}  // namespace tvsolve
