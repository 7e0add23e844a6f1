// Write your equation once, get its derivatives: a Problem from one templated
// residual functor f(x, t), whose Jacobian J_f_x and time derivative f_t are
// exact, computed by forward-mode automatic differentiation with Ceres' dual
// numbers (ceres::Jet). Needs the tvsolve::ceres layer (TVSOLVE_HAVE_CERES).
//
// The functor follows Ceres' convention: x has n entries, f has m, and one
// template serves double and Jet alike.
//
//   struct Circle {
//     template <class T>
//     bool operator()(const T* x, const T& t, T* f) const {
//       using std::cos;  // unqualified math: std:: for double, ceres:: (by ADL) for Jets
//       f[0] = x[0] * x[0] + x[1] * x[1] - 1.0;
//       f[1] = x[0] - cos(t);
//       return true;  // false: it cannot evaluate here (the run stops, EvaluationFailed)
//     }
//   };
//   auto problem = tvsolve::autodiff_problem<2, 2>("circle", Circle{});  // sizes fixed
//   auto problem = tvsolve::autodiff_problem("circle", 2, 2, Circle{});  // sizes at run time
//
// t is a dual variable as well, so f_t costs one more dual component, not
// another differentiation. The derivatives take ⌈(n + 1)/Stride⌉ passes of the
// functor with Jets of Stride components (min(Stride, N + 1) for a fixed N),
// as Ceres' DynamicAutoDiffCostFunction does; Stride = 4 by default, measured
// (docs/autodiff.md): wide Jets cost more than the passes they save in
// functors that do small Eigen matrix algebra. Fixed sizes keep every buffer
// on the stack and need no workspace.
// A residual the functor leaves unwritten is NaN, so it stops the run as
// non-finite instead of passing as a stale number. The functor is called
// concurrently when runs share the problem: keep its call operator const and
// free of shared mutable state.
#pragma once

#include "tvsolve/problem.hpp"

#include <ceres/jet.h>

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace tvsolve {

// A size known only at run time (Eigen::Dynamic and ceres::DYNAMIC are −1 too).
inline constexpr int kDynamicSize = -1;

namespace autodiff_detail {

// Calls the functor; one whose call operator returns void always succeeds.
template <class Functor, class T>
bool call(const Functor& functor, const T* x, const T& t, T* f) {
  if constexpr (std::is_void_v<decltype(functor(x, t, f))>) {
    functor(x, t, f);
    return true;
  } else {
    return static_cast<bool>(functor(x, t, f));
  }
}

// Which derivatives a pass fills.
struct Wanted {
  bool values;    // out.f (the first pass)
  bool jacobian;  // the columns of J_f_x it covers
  bool time;      // f_t, when it covers t
};

// One forward pass with Jets of K dual components, seeding the inputs
// [first, first + K) of (x_0, …, x_{n−1}, t) with unit directions.
template <int K, class Functor>
bool jet_pass(const Functor& functor, const double* x, double t, int m, int n, int first,
              Wanted wanted, ceres::Jet<double, K>* xj, ceres::Jet<double, K>* fj,
              Evaluation& out) {
  using Jet = ceres::Jet<double, K>;
  for (int i = 0; i < n; ++i) {
    xj[i] = Jet(x[i]);
    if (i >= first && i < first + K) xj[i].v[i - first] = 1.0;
  }
  Jet tj(t);
  if (n >= first && n < first + K) tj.v[n - first] = 1.0;
  for (int r = 0; r < m; ++r) fj[r] = Jet(std::numeric_limits<double>::quiet_NaN());
  if (!call(functor, static_cast<const Jet*>(xj), static_cast<const Jet&>(tj), fj)) return false;
  if (wanted.values)
    for (int r = 0; r < m; ++r) out.f[r] = fj[r].a;
  const int last = std::min(first + K, wanted.time ? n + 1 : n);
  for (int c = first; c < last; ++c) {
    if (c < n) {
      if (wanted.jacobian)
        for (int r = 0; r < m; ++r) out.J_f_x(r, c) = fj[r].v[c - first];
    } else {
      for (int r = 0; r < m; ++r) out.f_t[r] = fj[r].v[c - first];
    }
  }
  return true;
}

}  // namespace autodiff_detail

// M equations, N unknowns, each fixed or kDynamicSize. Stride: the dual
// components per pass (N + 1 with a fixed N: all of them in one pass).
template <class Functor, int M = kDynamicSize, int N = kDynamicSize, int Stride = 4>
class AutoDiffProblem final : public Problem {
  static_assert(M == kDynamicSize || M >= 1, "M must be positive or kDynamicSize");
  static_assert(N == kDynamicSize || N >= 1, "N must be positive or kDynamicSize");
  static_assert(Stride >= 1, "Stride must be positive");

 public:
  // Dual components per pass: Stride, or all n + 1 inputs when fewer.
  static constexpr int kWidth = N == kDynamicSize ? Stride : std::min(N + 1, Stride);
  using Jet = ceres::Jet<double, kWidth>;

  // Throws std::invalid_argument unless m, n >= 1, they match the fixed sizes,
  // and x0 (the default initial state; empty: zero) has n entries.
  AutoDiffProblem(std::string name, int m, int n, Functor functor, Eigen::VectorXd x0 = {})
      : name_(std::move(name)), m_(m), n_(n), functor_(std::move(functor)), x0_(std::move(x0)) {
    if (m_ < 1 || n_ < 1 || (M != kDynamicSize && m_ != M) || (N != kDynamicSize && n_ != N))
      throw std::invalid_argument(name_ + ": an autodiff problem of " + std::to_string(m_) + " x " +
                                  std::to_string(n_) + " does not fit its sizes " + size_text(M) +
                                  " x " + size_text(N));
    if (x0_.size() == 0) x0_ = Eigen::VectorXd::Zero(n_);
    if (x0_.size() != n_)
      throw std::invalid_argument(name_ + ": x0 has " + std::to_string(x0_.size()) +
                                  " entries, the problem has " + std::to_string(n_) + " unknowns");
  }

  std::string name() const override { return name_; }
  int rows() const override { return m_; }
  int cols() const override { return n_; }
  Eigen::VectorXd default_initial_state() const override { return x0_; }

  // The exact solution x*(t), when the user knows it (for tests and reports).
  void set_exact_solution(std::function<Eigen::VectorXd(double)> exact) {
    exact_ = std::move(exact);
  }
  bool has_exact_solution() const override { return static_cast<bool>(exact_); }
  Eigen::VectorXd exact_solution(double t) const override {
    return exact_ ? exact_(t) : Problem::exact_solution(t);
  }

  // Fixed sizes keep their Jets on the stack; run-time sizes in the workspace.
  std::unique_ptr<ProblemWorkspace> make_workspace() const override {
    if constexpr (kFixed) return nullptr;
    else return std::make_unique<JetBuffers>(m_, n_);
  }

  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override {
    bool ok;
    if (!request.jacobian && !request.time_derivative) {
      out.f.setConstant(std::numeric_limits<double>::quiet_NaN());
      ok = autodiff_detail::call(functor_, x.data(), t, out.f.data());
    } else if constexpr (kFixed) {
      std::array<Jet, N> xj;
      std::array<Jet, M> fj;
      ok = derivatives(x.data(), t, request, xj.data(), fj.data(), out);
    } else {
      auto* buffers = dynamic_cast<JetBuffers*>(out.workspace.get());
      if (buffers == nullptr)
        throw std::logic_error(name_ + ": evaluation was not prepared for it");
      ok = derivatives(x.data(), t, request, buffers->x.data(), buffers->f.data(), out);
    }
    if (!ok) out.fail("the residual functor returned false");
  }

  const Functor& functor() const { return functor_; }

 private:
  static constexpr bool kFixed = M != kDynamicSize && N != kDynamicSize;

  struct JetBuffers final : ProblemWorkspace {
    JetBuffers(int m, int n) : x(static_cast<std::size_t>(n)), f(static_cast<std::size_t>(m)) {}
    std::vector<Jet> x, f;
  };

  static std::string size_text(int size) {
    return size == kDynamicSize ? "dynamic" : std::to_string(size);
  }

  // Passes over the inputs asked for: x's columns for J, t for f_t.
  bool derivatives(const double* x, double t, const EvalRequest& request, Jet* xj, Jet* fj,
                   Evaluation& out) const {
    const int first = request.jacobian ? 0 : n_;  // only f_t: the pass that seeds t
    const int end = request.time_derivative ? n_ + 1 : n_;
    for (int start = first; start < end; start += kWidth) {
      const autodiff_detail::Wanted wanted{start == first, request.jacobian,
                                           request.time_derivative};
      if (!autodiff_detail::jet_pass<kWidth>(functor_, x, t, m_, n_, start, wanted, xj, fj, out))
        return false;
    }
    return true;
  }

  std::string name_;
  int m_, n_;
  Functor functor_;
  Eigen::VectorXd x0_;
  std::function<Eigen::VectorXd(double)> exact_;
};

// A problem of fixed sizes M x N from `functor`.
template <int M, int N, class Functor>
std::unique_ptr<AutoDiffProblem<Functor, M, N>> autodiff_problem(std::string name, Functor functor,
                                                                 Eigen::VectorXd x0 = {}) {
  return std::make_unique<AutoDiffProblem<Functor, M, N>>(std::move(name), M, N,
                                                          std::move(functor), std::move(x0));
}

// A problem of m x n, sizes known at run time.
template <class Functor>
std::unique_ptr<AutoDiffProblem<Functor>> autodiff_problem(std::string name, int m, int n,
                                                           Functor functor,
                                                           Eigen::VectorXd x0 = {}) {
  return std::make_unique<AutoDiffProblem<Functor>>(std::move(name), m, n, std::move(functor),
                                                    std::move(x0));
}

}  // namespace tvsolve
