// From urdfdom's model to a JointChain. urdfdom reports its parse errors
// through console_bridge, to stderr: they are caught here instead, and the
// first one becomes the exception's one line.
#include "tvsolve/input_file.hpp"
#include "tvsolve/problems/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace tvsolve {
namespace {

// Holds console_bridge's first error while urdfdom parses; console_bridge's
// handler is global, so one parse at a time.
class ErrorCapture final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

std::mutex& parse_mutex() {
  static std::mutex m;
  return m;
}

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  std::lock_guard<std::mutex> lock(parse_mutex());
  ErrorCapture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    const std::string why = !capture.first.empty() ? capture.first
                            : !thrown.empty()      ? thrown
                                                   : "the parser refused it";
    throw std::invalid_argument(source + ": not a valid URDF: " + one_line(why));
  }
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose, const std::string& who) {
  const urdf::Vector3& p = pose.position;
  const urdf::Rotation& r = pose.rotation;
  const Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !q.coeffs().allFinite())
    throw std::invalid_argument(who + " has a non-finite origin");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  return T;
}

std::string single_leaf(const urdf::ModelInterface& model, const std::string& source) {
  std::vector<std::string> leaves;
  for (const auto& [name, link] : model.links_)
    if (link && link->child_links.empty()) leaves.push_back(name);
  if (leaves.size() == 1) return leaves.front();
  std::string list;
  for (std::size_t i = 0; i < leaves.size() && i < 5; ++i) list += (i ? ", " : "") + leaves[i];
  if (leaves.size() > 5) list += ", ...";
  throw std::invalid_argument(source + ": the model has " + std::to_string(leaves.size()) +
                              " leaf links (" + list + "): set tip to one of them");
}

}  // namespace

JointChain urdf_chain(const std::string& xml, const std::string& source, const std::string& base,
                      const std::string& tip) {
  const urdf::ModelInterfaceSharedPtr model = parse(xml, source);
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw std::invalid_argument(source + ": the model has no root link");
  const std::string base_name = base.empty() ? root->name : base;
  const std::string tip_name = tip.empty() ? single_leaf(*model, source) : tip;
  if (!model->getLink(base_name))
    throw std::invalid_argument(source + ": no link named '" + base_name + "' (base)");
  urdf::LinkConstSharedPtr link = model->getLink(tip_name);
  if (!link) throw std::invalid_argument(source + ": no link named '" + tip_name + "' (tip)");

  // The joints from the tip up to the base, then in order from the base.
  std::vector<urdf::JointConstSharedPtr> path;
  while (link->name != base_name) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint || path.size() > model->joints_.size())
      throw std::invalid_argument(source + ": link '" + base_name + "' is not above link '" +
                                  tip_name + "'");
    path.push_back(joint);
    link = model->getLink(joint->parent_link_name);
    if (!link) throw std::invalid_argument(source + ": no link named '" + joint->parent_link_name + "'");
  }
  std::vector<ChainJoint> joints;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed joints since the last movable
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& j = **it;
    const std::string who = source + ": joint '" + j.name + "'";
    const Eigen::Isometry3d origin = to_isometry(j.parent_to_joint_origin_transform, who);
    if (j.mimic)
      throw std::invalid_argument(who + " mimics '" + j.mimic->joint_name +
                                  "': mimic joints are not supported");
    if (j.type == urdf::Joint::FIXED) {
      pending = pending * origin;
      continue;
    }
    if (j.type == urdf::Joint::FLOATING || j.type == urdf::Joint::PLANAR ||
        j.type == urdf::Joint::UNKNOWN)
      throw std::invalid_argument(who + " is " +
                                  (j.type == urdf::Joint::FLOATING ? "floating"
                                   : j.type == urdf::Joint::PLANAR ? "planar"
                                                                   : "of unknown type") +
                                  ": only revolute, continuous, prismatic and fixed joints are "
                                  "supported");
    ChainJoint c;
    c.name = j.name;
    c.type = j.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    c.origin = pending * origin;
    c.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
    if (!c.axis.allFinite()) throw std::invalid_argument(who + " has a non-finite axis");
    if (j.type != urdf::Joint::CONTINUOUS && j.limits) {
      c.lower = j.limits->lower;
      c.upper = j.limits->upper;
      if (!std::isfinite(c.lower) || !std::isfinite(c.upper))
        throw std::invalid_argument(who + " has non-finite limits");
    }
    if (j.limits && j.limits->velocity > 0.0) c.velocity = j.limits->velocity;
    joints.push_back(c);
    pending = Eigen::Isometry3d::Identity();
  }
  if (joints.empty())
    throw std::invalid_argument(source + ": the chain from '" + base_name + "' to '" + tip_name +
                                "' has no movable joint");
  return JointChain(model->getName().empty() ? source : model->getName(), std::move(joints),
                    pending);
}

JointChain read_urdf_chain(const std::string& file, const std::string& base,
                           const std::string& tip) {
  return urdf_chain(read_file(file, kMaxUrdfBytes, "URDF file"), file, base, tip);
}

}  // namespace tvsolve
