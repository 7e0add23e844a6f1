#include "tvsolve/problems/joint_chain.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {

JointChain::JointChain(std::string name, std::vector<ChainJoint> joints,
                       const Eigen::Isometry3d& tool, Eigen::VectorXd home)
    : name_(std::move(name)), joints_(std::move(joints)), tool_(tool), home_(std::move(home)) {
  if (joints_.empty()) throw std::invalid_argument(name_ + ": the chain has no movable joint");
  for (ChainJoint& j : joints_) {
    const std::string who = name_ + ": joint '" + j.name + "'";
    if (!j.origin.matrix().allFinite()) throw std::invalid_argument(who + " has a non-finite origin");
    if (!j.axis.allFinite()) throw std::invalid_argument(who + " has a non-finite axis");
    const double length = j.axis.norm();
    if (!(length > 1e-12)) throw std::invalid_argument(who + " has a zero axis");
    j.axis /= length;
    if (std::isnan(j.lower) || std::isnan(j.upper) || j.lower > j.upper)
      throw std::invalid_argument(who + " has lower limit above upper limit (or NaN)");
  }
  if (!tool_.matrix().allFinite())
    throw std::invalid_argument(name_ + ": the tip's fixed frame is not finite");
  if (home_.size() == 0) home_ = Eigen::VectorXd::Zero(dof());
  if (home_.size() != dof() || !home_.allFinite())
    throw std::invalid_argument(name_ + ": home has " + std::to_string(home_.size()) +
                                " finite entries expected " + std::to_string(dof()));
}

Eigen::VectorXd JointChain::lower_limits() const {
  Eigen::VectorXd out(dof());
  for (int i = 0; i < dof(); ++i) out[i] = joints_[static_cast<std::size_t>(i)].lower;
  return out;
}

Eigen::VectorXd JointChain::upper_limits() const {
  Eigen::VectorXd out(dof());
  for (int i = 0; i < dof(); ++i) out[i] = joints_[static_cast<std::size_t>(i)].upper;
  return out;
}

}  // namespace tvsolve
