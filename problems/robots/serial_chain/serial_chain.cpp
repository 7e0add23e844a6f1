#include "tvsolve/problems/serial_chain.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {
namespace {

bool finite(const Eigen::Isometry3d& frame) { return frame.matrix().allFinite(); }

}  // namespace

DHJoint revolute(double a, double alpha, double d, double lower, double upper) {
  DHJoint j;
  j.a = a;
  j.alpha = alpha;
  j.d = d;
  j.lower = lower;
  j.upper = upper;
  return j;
}

SerialChain::SerialChain(std::string name, DHConvention convention, std::vector<DHJoint> joints,
                         const Eigen::Isometry3d& base, const Eigen::Isometry3d& tool,
                         Eigen::VectorXd home)
    : name_(std::move(name)),
      convention_(convention),
      joints_(std::move(joints)),
      base_(base),
      tool_(tool),
      home_(std::move(home)) {
  if (joints_.empty()) throw std::invalid_argument(name_ + ": a chain needs at least one joint");
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const DHJoint& j = joints_[i];
    const std::string row = name_ + ": joint " + std::to_string(i + 1);
    if (!std::isfinite(j.a) || !std::isfinite(j.alpha) || !std::isfinite(j.d) ||
        !std::isfinite(j.theta))
      throw std::invalid_argument(row + " has a non-finite DH parameter");
    if (std::isnan(j.lower) || std::isnan(j.upper) || j.lower > j.upper)
      throw std::invalid_argument(row + " has lower limit above upper limit (or NaN)");
  }
  if (!finite(base_) || !finite(tool_))
    throw std::invalid_argument(name_ + ": base and tool frames must be finite");
  for (const DHJoint& j : joints_) {
    cos_alpha_.push_back(std::cos(j.alpha));
    sin_alpha_.push_back(std::sin(j.alpha));
  }
  if (home_.size() == 0) home_ = Eigen::VectorXd::Zero(dof());
  if (home_.size() != dof())
    throw std::invalid_argument(name_ + ": home has " + std::to_string(home_.size()) +
                                " entries, the chain has " + std::to_string(dof()) + " joints");
}

Eigen::VectorXd SerialChain::lower_limits() const {
  Eigen::VectorXd out(dof());
  for (int i = 0; i < dof(); ++i) out[i] = joints_[i].lower;
  return out;
}

Eigen::VectorXd SerialChain::upper_limits() const {
  Eigen::VectorXd out(dof());
  for (int i = 0; i < dof(); ++i) out[i] = joints_[i].upper;
  return out;
}

std::vector<int> joints_outside_limits(const SerialChain& chain,
                                       const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != chain.dof())
    throw std::invalid_argument(chain.name() + ": q has " + std::to_string(q.size()) +
                                " entries, expected " + std::to_string(chain.dof()));
  std::vector<int> out;
  for (int i = 0; i < chain.dof(); ++i) {
    const DHJoint& j = chain.joints()[i];
    // A NaN is outside any range.
    if (!(q[i] >= j.lower && q[i] <= j.upper)) out.push_back(i);
  }
  return out;
}

}  // namespace tvsolve
