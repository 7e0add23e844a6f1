// End-effector position tracking by a serial arm: the joint angles θ that put
// the end effector on the desired path, as the equation
//
//     f(θ, t) = p(θ) − r_d(t) = 0,   J_f_x = ∂p/∂θ (3 x n),   f_t = −ṙ_d(t).
#pragma once

#include "tvsolve/problem.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/problems/serial_chain.hpp"

#include <memory>
#include <string>

namespace tvsolve {

class PositionTrackingProblem final : public Problem {
 public:
  // `q0` is the initial configuration (the chain's home when empty). Throws
  // std::invalid_argument on a null chain or path or a q0 of the wrong size.
  PositionTrackingProblem(std::string name, std::shared_ptr<const SerialChain> chain,
                          std::shared_ptr<const Path> path, Eigen::VectorXd q0 = Eigen::VectorXd());

  std::string name() const override { return name_; }
  int rows() const override { return 3; }
  int cols() const override { return chain_->dof(); }

  // A ChainWorkspace, so that evaluations share the model and not its scratch.
  std::unique_ptr<ProblemWorkspace> make_workspace() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;
  Eigen::VectorXd default_initial_state() const override { return q0_; }

  const SerialChain& chain() const { return *chain_; }
  const Path& path() const { return *path_; }
  const Path* tracked_path() const override { return path_.get(); }

 private:
  std::string name_;
  std::shared_ptr<const SerialChain> chain_;
  std::shared_ptr<const Path> path_;
  Eigen::VectorXd q0_;
};

// For reports: which joints of θ are outside the chain's limits is
// joints_outside_limits(problem.chain(), θ) (serial_chain.hpp).

}  // namespace tvsolve
