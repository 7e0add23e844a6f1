// Adapter for linear time-varying systems f(x, t) = P(t) x − q(t).
#pragma once

#include "tvsolve/problem.hpp"

#include <functional>

namespace tvsolve {

// Derive and give P, q and their time derivatives; the adapter forms
// f = P x − q, J_f_x = P and f_t = Ṗ x − q̇.
class LinearProblem : public Problem {
 public:
  LinearProblem(int m, int n) : m_(m), n_(n) {}

  int rows() const override { return m_; }
  int cols() const override { return n_; }

  virtual void P(double t, Eigen::Ref<Eigen::MatrixXd> out) const = 0;
  virtual void q(double t, Eigen::Ref<Eigen::VectorXd> out) const = 0;
  virtual void P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const = 0;
  virtual void q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const = 0;

  std::unique_ptr<ProblemWorkspace> make_workspace() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;

  // P(t)⁺ q(t), the minimum-norm least-squares solution (not for hot loops). With P(t) of
  // full row rank it solves the system; when m < n it is one point of an affine set of
  // solutions, the one nearest the origin, and a stepper may track another point of that set
  // (which one depends on x0): there the residual, not |x - x*|, measures a run.
  Eigen::VectorXd minimum_norm_solution(double t) const;

 private:
  int m_, n_;
};

// A linear problem from four callables (each returns its value at t). The
// returned sizes are checked at every evaluation: a wrong size throws
// std::invalid_argument naming the function and both sizes.
class FunctionLinearProblem final : public LinearProblem {
 public:
  using MatrixFn = std::function<Eigen::MatrixXd(double)>;
  using VectorFn = std::function<Eigen::VectorXd(double)>;

  FunctionLinearProblem(std::string name, int m, int n, MatrixFn P, VectorFn q, MatrixFn P_dot,
                        VectorFn q_dot);

  std::string name() const override { return name_; }
  void P(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q(double t, Eigen::Ref<Eigen::VectorXd> out) const override;
  void P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const override;

 private:
  std::string name_;
  MatrixFn P_, P_dot_;
  VectorFn q_, q_dot_;
};

}  // namespace tvsolve
