// Orocos KDL's Chain built by hand from a urdfdom model (kdl_parser is not used), the
// oracle of test_urdf_models.cpp and the peer of bench/ik_limits.cpp. Header-only: KDL
// and urdfdom are test and bench dependencies, never the library's.
#pragma once

#include <kdl/chain.hpp>
#include <urdf_parser/urdf_parser.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace tvsolve_test {

inline KDL::Frame kdl_frame(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  return KDL::Frame(KDL::Rotation::Quaternion(r.x, r.y, r.z, r.w),
                    KDL::Vector(pose.position.x, pose.position.y, pose.position.z));
}

// KDL's segment is a joint at its start, then the tip frame; a URDF joint is
// its origin, then the motion. So each URDF joint becomes a segment whose
// joint sits at the origin frame (KDL::Joint's origin and axis in the
// segment's start frame) and whose tip is the origin.
inline KDL::Chain kdl_chain(const std::string& file, const std::string& base,
                            const std::string& tip) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
  if (!model) throw std::invalid_argument(file + ": urdfdom cannot parse it");
  std::vector<urdf::JointConstSharedPtr> joints;
  for (urdf::LinkConstSharedPtr link = model->getLink(tip); link->name != base;
       link = model->getLink(link->parent_joint->parent_link_name))
    joints.insert(joints.begin(), link->parent_joint);
  KDL::Chain chain;
  for (const auto& j : joints) {
    const KDL::Frame origin = kdl_frame(j->parent_to_joint_origin_transform);
    const KDL::Vector axis = origin.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z);
    KDL::Joint joint(j->name, KDL::Joint::None);
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
      joint = KDL::Joint(j->name, origin.p, axis, KDL::Joint::RotAxis);
    else if (j->type == urdf::Joint::PRISMATIC)
      joint = KDL::Joint(j->name, origin.p, axis, KDL::Joint::TransAxis);
    chain.addSegment(KDL::Segment(j->child_link_name, joint, origin));
  }
  return chain;
}

}  // namespace tvsolve_test
