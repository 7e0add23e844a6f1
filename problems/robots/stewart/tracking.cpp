// Position tracking by the Gough–Stewart platform over its leg lengths.
#include "leg_length_solver.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/problems/stewart.hpp"

#include <sstream>
#include <stdexcept>

namespace tvsolve {
namespace {

// The warm start and the forward-kinematics solver belong to the run, not the model.
struct StewartWorkspace final : ProblemWorkspace {
  StewartWorkspace(const StewartPlatform& platform, detail::LegLengthUnknowns unknowns,
                   std::unique_ptr<PseudoInverse> backend)
      : solver(platform, unknowns, std::move(backend)) {}
  PlatformPose last_pose;
  detail::LegLengthSolver solver;
  Eigen::CompleteOrthogonalDecomposition<Matrix6d> decomposition;
};

}  // namespace

PlatformOrientation parse_platform_orientation(const std::string& text) {
  if (text == "held") return PlatformOrientation::HeldAtHome;
  if (text == "free") return PlatformOrientation::Free;
  throw std::invalid_argument("orientation: '" + text + "' is not one of held, free");
}

StewartTrackingProblem::StewartTrackingProblem(std::string name,
                                               std::shared_ptr<const StewartPlatform> platform,
                                               std::shared_ptr<const Path> path,
                                               const StewartTrackingOptions& options)
    : name_(std::move(name)),
      platform_(std::move(platform)),
      path_(std::move(path)),
      options_(options) {
  if (!platform_ || !path_) throw std::invalid_argument(name_ + ": platform and path must be given");
}

std::unique_ptr<ProblemWorkspace> StewartTrackingProblem::make_workspace() const {
  auto ws = std::make_unique<StewartWorkspace>(
      *platform_, options_.orientation == PlatformOrientation::HeldAtHome
                      ? detail::LegLengthUnknowns::Position
                      : detail::LegLengthUnknowns::Pose,
      options_.inner_backend ? options_.inner_backend() : nullptr);
  ws->last_pose = platform_->home();
  return ws;
}

void StewartTrackingProblem::save_workspace(const ProblemWorkspace& workspace,
                                            std::map<std::string, Eigen::VectorXd>& parts) const {
  const auto& ws = dynamic_cast<const StewartWorkspace&>(workspace);
  parts["last_position"] = ws.last_pose.position;
  parts["last_rotation"] = Eigen::Map<const Eigen::VectorXd>(ws.last_pose.rotation.data(), 9);
}

void StewartTrackingProblem::restore_workspace(
    ProblemWorkspace& workspace, const std::map<std::string, Eigen::VectorXd>& parts) const {
  auto& ws = dynamic_cast<StewartWorkspace&>(workspace);
  const auto position = parts.find("last_position"), rotation = parts.find("last_rotation");
  if (parts.size() != 2 || position == parts.end() || position->second.size() != 3 ||
      rotation == parts.end() || rotation->second.size() != 9)
    throw std::invalid_argument(name_ + ": a saved state needs last_position (3) and "
                                "last_rotation (9), nothing else");
  ws.last_pose.position = position->second;
  ws.last_pose.rotation = Eigen::Map<const Eigen::Matrix3d>(rotation->second.data());
}

Eigen::VectorXd StewartTrackingProblem::default_initial_state() const {
  return platform_->leg_lengths(platform_->home());
}

void StewartTrackingProblem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                                      const EvalRequest& request, Evaluation& out) const {
  auto* ws = workspace_as<StewartWorkspace>(out.workspace.get());
  if (ws == nullptr) throw std::logic_error(name_ + ": evaluation was not prepared for it");
  if (request.time_derivative) out.f_t = -path_->velocity(t);
  const bool held = options_.orientation == PlatformOrientation::HeldAtHome;
  PlatformPose pose = ws->last_pose;
  const ForwardKinematicsReport report = ws->solver.solve(x, pose, options_.solver);
  if (!report.converged) {
    TextStream why;
    why.precision(17);
    why << "forward kinematics did not converge at t = " << t << " (" << report.iterations
        << " Newton steps, leg residual " << report.residual << " m)";
    out.fail(why.str());
    return;
  }
  ws->last_pose = pose;
  out.f = pose.position - path_->position(t);
  if (!request.jacobian) return;
  if (held) {
    out.J_f_x = held_orientation_jacobian(*platform_, x, pose.rotation, pose.position);
  } else {
    // The position rows of the forward Jacobian M⁻¹; row j solves Mᵀ y = e_j.
    ws->decomposition.compute(platform_->inverse_jacobian(pose).transpose());
    for (int j = 0; j < 3; ++j)
      out.J_f_x.row(j) = ws->decomposition.solve(Vector6d::Unit(j)).transpose();
  }
}

}  // namespace tvsolve
