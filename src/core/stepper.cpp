#include "tvsolve/stepper.hpp"

#include <stdexcept>
#include <utility>

namespace tvsolve {

void Stepper::reset(const Problem& problem, const Eigen::VectorXd& x0,
                    std::shared_ptr<ProblemWorkspace> workspace) {
  problem_ = nullptr;  // a reset that throws leaves no binding to a problem half set up
  bind(problem, x0, std::move(workspace));
  problem_ = &problem;
}

void Stepper::reset(const Problem& problem, const Eigen::VectorXd& x0) {
  reset(problem, x0, problem.make_workspace());
}

const Problem& Stepper::problem() const {
  if (problem_ == nullptr)
    throw std::logic_error("stepper " + name() + " is bound to no problem: reset() it first");
  return *problem_;
}

}  // namespace tvsolve
