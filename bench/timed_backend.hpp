// A backend timed from outside, phase by phase, for the benchmarks' breakdown of
// a sample: the analysis at reset, each factorization and each solve (what is
// left of a sample is the problem's evaluation of f and J and the stepper's
// update). Everything else is the inner backend's: the answers are its own, bit
// for bit.
#pragma once

#include "tvsolve/pseudo_inverse.hpp"

#include <chrono>
#include <memory>
#include <string>
#include <utility>

namespace tvsolve_bench {

class TimedBackend final : public tvsolve::PseudoInverse {
 public:
  explicit TimedBackend(std::unique_ptr<tvsolve::PseudoInverse> inner) : inner_(std::move(inner)) {}

  const tvsolve::PseudoInverse& inner() const { return *inner_; }
  // Seconds spent in each call so far, and the calls.
  double analyze_seconds = 0, factorize_seconds = 0, solve_seconds = 0;
  long factorizations = 0, solves = 0;

  std::string name() const override { return inner_->name(); }
  bool exact() const override { return inner_->exact(); }
  bool rank_revealing() const override { return inner_->rank_revealing(); }
  bool iterative() const override { return inner_->iterative(); }
  bool accepts(tvsolve::JacobianStorage storage, Eigen::Index rows, Eigen::Index cols,
               std::string* why) const override {
    return inner_->accepts(storage, rows, cols, why);
  }
  bool distributed() const override { return inner_->distributed(); }
  void set_distribution(const tvsolve::Distribution* distribution) override {
    inner_->set_distribution(distribution);
  }
  void analyze(const Eigen::SparseMatrix<double>& pattern) override {
    const auto start = Clock::now();
    inner_->analyze(pattern);
    analyze_seconds += since(start);
  }
  tvsolve::FactorStatus factorize(const Eigen::MatrixXd& J) override { return timed_factorize(J); }
  tvsolve::FactorStatus factorize(const Eigen::SparseMatrix<double>& J) override {
    return timed_factorize(J);
  }
  tvsolve::SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                             Eigen::Ref<Eigen::VectorXd> dx) override {
    const auto start = Clock::now();
    const tvsolve::SolveReport report = inner_->solve(r, dx);
    solve_seconds += since(start);
    ++solves;
    message_ = inner_->message();
    return report;
  }
  int rank() const override { return inner_->rank(); }
  void save_state(std::map<std::string, Eigen::VectorXd>& parts) const override {
    inner_->save_state(parts);
  }
  void restore_state(const std::map<std::string, Eigen::VectorXd>& parts) override {
    inner_->restore_state(parts);
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }
  template <class Matrix>
  tvsolve::FactorStatus timed_factorize(const Matrix& J) {
    const auto start = Clock::now();
    status_ = inner_->factorize(J);
    factorize_seconds += since(start);
    ++factorizations;
    message_ = inner_->message();
    return status_;
  }
  std::unique_ptr<tvsolve::PseudoInverse> inner_;
};

}  // namespace tvsolve_bench
