// URDF models through urdfdom (the optional layer tvsolve::urdf, built when
// liburdfdom-dev is found): the chain of movable joints from a base link to a
// tip link as a JointChain (joint_chain.hpp), and the urdf-tracking problem.
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/problems/joint_chain.hpp"

#include <cstdint>
#include <string>

namespace tvsolve {

// The largest URDF read (the biggest published robot descriptions are well under 1 MB).
constexpr std::uint64_t kMaxUrdfBytes = 1ull << 24;

// The chain from link `base` to link `tip` of the URDF text `xml` (`source`
// names it in messages). base "": the root; tip "": the single leaf (refused
// when there are several). Revolute, continuous, prismatic and fixed joints;
// fixed joints are folded into the next movable one (trailing ones into the
// tool). Throws std::invalid_argument, one line naming the fault: XML or URDF
// the parser refuses (its reason), a missing link, a base not above the tip,
// floating, planar or mimic joints on the chain, no movable joint, non-finite
// numbers. The chain's home is zero.
JointChain urdf_chain(const std::string& xml, const std::string& source,
                      const std::string& base = "", const std::string& tip = "");
// The same from a file, read through read_file (at most kMaxUrdfBytes).
JointChain read_urdf_chain(const std::string& file, const std::string& base = "",
                           const std::string& tip = "");

// urdf-tracking (docs/robots.md, "URDF models").
void register_urdf_problems(ProblemRegistry& registry);

}  // namespace tvsolve
