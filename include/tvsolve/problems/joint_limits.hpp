// Joint limits of a JointChain tracking problem: how each update of the rule is
// kept inside the position limits q_min ≤ q ≤ q_max and, per sample, the velocity
// limits |Δq_i| ≤ v_max,i·Δ (docs/robots.md, "Joint limits").
//
// The rule makes x_{k+1} = x_k + Δq; the limiter reads what Δq asks of the task,
// v = J_k Δq (J_k = ∂f/∂q at x_k: the change of f the step makes, to first order),
// and reshapes Δq so that it keeps v and the limits:
//
//  - clamp: a joint whose Δq_i would leave its bounds is fixed at the bound, and v
//    less the fixed joints' part is re-solved over the free joints (minimum norm);
//    again until no free joint leaves its bounds.
//  - damp: first Δq = W^{-1/2} (J W^{-1/2})⁺ v, the weighted least-norm step of
//    Chan & Dubey (IEEE Trans. Robot. Autom. 11(2), 1995), with W = diag(1 + |∂H/∂q_i|)
//    for a joint moving toward its nearer limit (1 otherwise) and
//    H(q) = Σ (q_max − q_min)² / (4 (q_max − q)(q − q_min)); then clamp as above. On a
//    chain without redundancy (dof ≤ rows) no weighting changes the step: damp is clamp.
//
// Either way the limits are kept at every sample. When the free joints cannot make
// up what the fixed ones leave undone (‖J Δq − v‖ > tolerance·‖v‖), the limit
// blocks the path: no update, and the run ends with RunStatus::JointLimit naming
// the joint, its bound and the sample, instead of a clamp whose error grows.
//
// centring > 0 adds the secondary task z = −centring·(q − q_c) (q_c the joints'
// centres) projected into J's null space, (I − S (J S)⁺ J) z: it moves a redundant
// chain toward the middle of its range without changing J Δq.
#pragma once

#include "tvsolve/problems/joint_chain.hpp"
#include "tvsolve/pseudo_inverse.hpp"
#include "tvsolve/schema.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace tvsolve {

enum class LimitPolicy { Off, Clamp, Damp };

struct JointLimitOptions {
  LimitPolicy policy = LimitPolicy::Off;  // off: the rule's update as it is (the papers')
  bool velocity = true;     // also |Δq_i| ≤ v_max,i Δ, where the URDF gives v_max
  double centring = 0.0;    // gain of the null-space centring task per sample, in [0, 1]
  double tolerance = 1e-6;  // share of ‖J Δq‖ the limits may leave undone before they block
  // The settings `limits`, `velocity_limits`, `centring`, `limit_tolerance`, declared once.
  static const OptionsSchema<JointLimitOptions>& settings();
  bool IsValid(std::string* why) const { return settings().valid(*this, why); }
};

// Chan & Dubey's performance criterion H(q) and its gradient; joints with an
// infinite limit add nothing. Throws std::invalid_argument on a q of the wrong
// size; a q on or outside a finite limit gives +inf (H) and ±inf (gradient).
double joint_limit_measure(const JointChain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);
Eigen::VectorXd joint_limit_gradient(const JointChain& chain,
                                     const Eigen::Ref<const Eigen::VectorXd>& q);

// Scratch of one run's limiter (m task rows, n joints), sized once.
struct JointLimitWorkspace {
  JointLimitWorkspace(int m, int n);
  Eigen::VectorXd step, target, lower, upper, bound, scale, rhs, y, z;
  Eigen::MatrixXd scaled;  // J S
  // The minimum-norm solves with J S: the `cod` backend, whose factorize and solve allocate
  // nothing once sized (Eigen's own cod.solve() allocates at every call); sized here.
  std::unique_ptr<PseudoInverse> pinv;
  Eigen::Array<bool, Eigen::Dynamic, 1> fixed;
};

class JointLimiter {
 public:
  // Throws std::invalid_argument on invalid options, or on centring > 0 for a task of
  // `rows` rows that leaves the chain no null space (dof ≤ rows).
  JointLimiter(const JointChain& chain, int rows, const JointLimitOptions& options);

  const JointLimitOptions& options() const { return options_; }
  bool active() const { return options_.policy != LimitPolicy::Off; }
  // The joint centres q_c: the middle of a finite range, the home value otherwise.
  const Eigen::VectorXd& centres() const { return centre_; }

  // Throws std::invalid_argument naming the first joint of q outside its position limits.
  void check_inside(const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& what) const;

  // Problem::limit_step for the chain: J is ∂f/∂q at x_k (rows × dof).
  bool apply(const Eigen::Ref<const Eigen::VectorXd>& x_k, double dt, const Eigen::MatrixXd& J,
             Eigen::Ref<Eigen::VectorXd> x_next, JointLimitWorkspace& ws, std::string& why) const;

 private:
  std::vector<std::string> names_;
  JointLimitOptions options_;
  Eigen::VectorXd lower_, upper_, velocity_, centre_;
};

}  // namespace tvsolve
