// The joint-limit policies of joint_limits.hpp. The re-solves are small dense
// minimum-norm solves (m ≤ 6 task rows) in the run's workspace: a fixed joint is a
// zeroed column of J S, so every solve has the one size the workspace was made for.
#include "tvsolve/problems/joint_limits.hpp"

#include "tvsolve/backends/dense.hpp"

#include "tvsolve/c_locale.hpp"
#include "tvsolve/config.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <stdexcept>

namespace tvsolve {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_size(const JointChain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                const char* what) {
  if (q.size() != chain.dof())
    throw std::invalid_argument(std::string(what) + ": q has " + std::to_string(q.size()) +
                                " entries, " + chain.name() + " has " +
                                std::to_string(chain.dof()) + " joints");
}

bool finite_range(double lo, double hi) { return std::isfinite(lo) && std::isfinite(hi) && hi > lo; }

}  // namespace

const OptionsSchema<JointLimitOptions>& JointLimitOptions::settings() {
  static const OptionsSchema<JointLimitOptions> schema =
      OptionsSchema<JointLimitOptions>("joint limits")
          .choice("limits", &JointLimitOptions::policy,
                  {{"off", LimitPolicy::Off}, {"clamp", LimitPolicy::Clamp},
                   {"damp", LimitPolicy::Damp}},
                  "joint limits: off (the rule's update as it is), clamp (fix a joint at its "
                  "limit, re-solve the step over the others) or damp (Chan-Dubey weighted "
                  "least-norm step, then clamp); a limit that blocks the path ends the run "
                  "(status joint-limit, exit 10)")
          .boolean("velocity_limits", &JointLimitOptions::velocity,
                   "with limits on, also |dq| <= v_max dt per sample (the URDF's velocity)")
          .real("centring", &JointLimitOptions::centring,
                "gain of the secondary task in J's null space that moves the joints toward "
                "their centres, per sample (0: none; needs limits on and a redundant chain)",
                Range::closed(0.0, 1.0))
          .real("limit_tolerance", &JointLimitOptions::tolerance,
                "share of the step's task change the limits may leave undone before they "
                "block the path",
                Range::open(0.0, 1.0))
          .rule("centring needs limits = clamp or damp", [](const Settings& s) {
            return s.real("centring") > 0 && s.text("limits") == "off"
                       ? std::string("centring = ") + format_number(s.real("centring")) +
                             " needs limits = clamp or damp"
                       : std::string();
          });
  return schema;
}

double joint_limit_measure(const JointChain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  check_size(chain, q, "joint_limit_measure");
  double H = 0.0;
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& j = chain.joints()[static_cast<std::size_t>(i)];
    if (!finite_range(j.lower, j.upper)) continue;
    const double a = j.upper - q[i], b = q[i] - j.lower;
    if (!(a > 0 && b > 0)) return kInf;
    const double range = j.upper - j.lower;
    H += range * range / (4 * a * b);
  }
  return H;
}

Eigen::VectorXd joint_limit_gradient(const JointChain& chain,
                                     const Eigen::Ref<const Eigen::VectorXd>& q) {
  check_size(chain, q, "joint_limit_gradient");
  Eigen::VectorXd g = Eigen::VectorXd::Zero(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& j = chain.joints()[static_cast<std::size_t>(i)];
    if (!finite_range(j.lower, j.upper)) continue;
    const double a = j.upper - q[i], b = q[i] - j.lower;
    const double range = j.upper - j.lower;
    // ∂/∂q [r² / (4ab)] with a' = −1, b' = 1: r² (a − b) / (4 a² b²) = r² (2q − max − min) / (4a²b²).
    if (!(a > 0 && b > 0)) g[i] = a <= 0 ? kInf : -kInf;
    else g[i] = range * range * (b - a) / (4 * a * a * b * b);
  }
  return g;
}

JointLimitWorkspace::JointLimitWorkspace(int m, int n)
    : step(n), target(m), lower(n), upper(n), bound(n), scale(n), rhs(m), y(n), z(n), scaled(m, n),
      pinv(make_cod_pseudo_inverse()), fixed(n) {
  // One solve at this shape sizes the backend's buffers, so that the first clamp in the middle
  // of a run allocates nothing.
  pinv->factorize(Eigen::MatrixXd::Identity(m, n));
  pinv->solve(Eigen::VectorXd::Zero(m), y);
}

JointLimiter::JointLimiter(const JointChain& chain, int rows, const JointLimitOptions& options)
    : options_(options),
      lower_(chain.lower_limits()),
      upper_(chain.upper_limits()),
      velocity_(chain.dof()),
      centre_(chain.home()) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument(why);
  if (options_.centring > 0 && chain.dof() <= rows)
    throw std::invalid_argument("centring = " + format_number(options_.centring) + " needs a " +
                                "redundant chain: " + chain.name() + " has " +
                                std::to_string(chain.dof()) + " joints for " +
                                std::to_string(rows) + " task rows, no null space");
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& j = chain.joints()[static_cast<std::size_t>(i)];
    names_.push_back(j.name);
    velocity_[i] = options_.velocity ? j.velocity : kInf;
    if (finite_range(j.lower, j.upper)) centre_[i] = 0.5 * (j.lower + j.upper);
  }
}

void JointLimiter::check_inside(const Eigen::Ref<const Eigen::VectorXd>& q,
                                const std::string& what) const {
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!(q[i] >= lower_[i] && q[i] <= upper_[i]))
      throw std::invalid_argument(what + ": joint '" + names_[static_cast<std::size_t>(i)] +
                                  "' is at " + format_number(q[i]) + ", outside its limits [" +
                                  format_number(lower_[i]) + ", " + format_number(upper_[i]) +
                                  "]");
}

bool JointLimiter::apply(const Eigen::Ref<const Eigen::VectorXd>& x_k, double dt,
                         const Eigen::MatrixXd& J, Eigen::Ref<Eigen::VectorXd> x_next,
                         JointLimitWorkspace& ws, std::string& why) const {
  const Eigen::Index n = x_k.size();
  ws.step = x_next - x_k;
  if (!ws.step.allFinite()) return true;  // the driver stops it as non-finite
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(x_k[i] >= lower_[i] && x_k[i] <= upper_[i])) {
      TextStream text;
      text << std::setprecision(6) << "joint '" << names_[static_cast<std::size_t>(i)]
           << "' is at " << x_k[i] << ", outside its position limits [" << lower_[i] << ", "
           << upper_[i] << "]";
      why = text.str();
      return false;
    }
    ws.lower[i] = std::max(lower_[i], x_k[i] - velocity_[i] * dt);
    ws.upper[i] = std::min(upper_[i], x_k[i] + velocity_[i] * dt);
  }
  ws.target.noalias() = J * ws.step;  // v: what the rule's step does to f, to first order
  ws.fixed.setConstant(false);
  ws.scale.setOnes();
  bool reshaped = false;
  // Without redundancy (dof ≤ rows) a weighting cannot change the step: damp is clamp.
  if (options_.policy == LimitPolicy::Damp && n > J.rows()) {
    // Chan & Dubey's weights; a joint moves toward its nearer limit when Δq_i ∂H/∂q_i > 0.
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!finite_range(lower_[i], upper_[i])) continue;
      const double a = upper_[i] - x_k[i], b = x_k[i] - lower_[i];
      const double range = upper_[i] - lower_[i];
      if (!(a > 0 && b > 0)) {  // on the limit: frozen if it pushes on, free to leave it
        if ((a <= 0 && ws.step[i] > 0) || (b <= 0 && ws.step[i] < 0)) ws.scale[i] = 0.0;
        continue;
      }
      const double gradient = range * range * (b - a) / (4 * a * a * b * b);
      if (ws.step[i] * gradient > 0) ws.scale[i] = 1.0 / std::sqrt(1.0 + std::abs(gradient));
    }
    reshaped = true;
  }
  if (reshaped || options_.centring > 0) {
    ws.scaled = J * ws.scale.asDiagonal();
    ws.pinv->factorize(ws.scaled);  // finite (the step was): cod factorizes any rank
    ws.pinv->solve(ws.target, ws.y);
    ws.step = ws.scale.cwiseProduct(ws.y);
    if (options_.centring > 0) {  // + (I − S (J S)⁺ J) z
      ws.z = -options_.centring * (x_k - centre_);
      ws.rhs.noalias() = J * ws.z;
      ws.pinv->solve(ws.rhs, ws.y);
      ws.step += ws.z - ws.scale.cwiseProduct(ws.y);
    }
    reshaped = true;
  }

  // Clamp: fix the joints that leave their bounds, re-solve the rest.
  Eigen::Index blocker = -1;
  double blocker_bound = 0.0;  // the bound it was fixed at
  for (Eigen::Index pass = 0; pass < n; ++pass) {
    Eigen::Index worst = -1;
    double worst_by = 0.0;
    bool any = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (ws.fixed[i]) continue;
      const double q = x_k[i] + ws.step[i];
      const double by = std::max(ws.lower[i] - q, q - ws.upper[i]);
      if (by <= 0) continue;
      any = true;
      ws.fixed[i] = true;
      ws.bound[i] = q < ws.lower[i] ? ws.lower[i] : ws.upper[i];
      ws.step[i] = ws.bound[i] - x_k[i];
      if (by > worst_by) worst = i, worst_by = by;
    }
    if (!any) break;
    if (blocker < 0) blocker = worst, blocker_bound = ws.bound[worst];
    reshaped = true;
    if (ws.fixed.all()) break;
    // v less the fixed joints' part, over the free joints (a fixed joint: a zero column).
    ws.rhs = ws.target;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (ws.fixed[i]) {
        ws.rhs.noalias() -= J.col(i) * ws.step[i];
        ws.scale[i] = 0.0;
      }
    }
    ws.scaled = J * ws.scale.asDiagonal();
    ws.pinv->factorize(ws.scaled);
    ws.pinv->solve(ws.rhs, ws.y);
    for (Eigen::Index i = 0; i < n; ++i)
      if (!ws.fixed[i]) ws.step[i] = ws.scale[i] * ws.y[i];
  }
  if (!reshaped) return true;  // nothing to change: the rule's x_{k+1}, bit for bit
  // Whatever rounding left: the bounds hold exactly.
  for (Eigen::Index i = 0; i < n; ++i)  // a fixed joint sits on its bound exactly
    x_next[i] = ws.fixed[i] ? ws.bound[i]
                            : std::min(ws.upper[i], std::max(ws.lower[i], x_k[i] + ws.step[i]));
  if (blocker < 0) return true;
  ws.step = x_next - x_k;
  ws.rhs.noalias() = J * ws.step;
  ws.rhs -= ws.target;
  const double undone = ws.rhs.norm(), asked = ws.target.norm();
  if (undone <= options_.tolerance * asked + 1e-15) return true;
  const auto b = static_cast<std::size_t>(blocker);
  const bool upper = blocker_bound == ws.upper[blocker];
  const double position_bound = upper ? upper_[blocker] : lower_[blocker];
  const bool by_velocity = blocker_bound != position_bound;
  TextStream text;
  text << std::setprecision(6) << "joint '" << names_[b] << "' at its "
       << (upper ? "upper " : "lower ") << (by_velocity ? "velocity" : "position") << " limit ";
  if (by_velocity)
    text << velocity_[blocker] << " (|dq| <= " << velocity_[blocker] * dt << " per sample)";
  else
    text << position_bound;
  text << " blocks the path: the other joints leave " << undone / asked
       << " of the step's change of f undone (limit_tolerance " << options_.tolerance << ")";
  why = text.str();
  x_next = x_k;
  return false;
}

}  // namespace tvsolve
