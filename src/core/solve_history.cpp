#include "tvsolve/solve_history.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace tvsolve {

Eigen::VectorXd fit_to_history(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c) {
  const Eigen::Index k = c.size();
  if (k == 0) return Eigen::VectorXd();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  const Eigen::VectorXd& lambda = eig.eigenvalues();  // ascending
  const double floor = 32 * std::numeric_limits<double>::epsilon() * lambda[k - 1];
  Eigen::VectorXd w = eig.eigenvectors().transpose() * c;
  for (Eigen::Index i = 0; i < k; ++i) w[i] = lambda[i] > floor ? w[i] / lambda[i] : 0.0;
  return eig.eigenvectors() * w;
}

std::string history_part(const std::string& prefix, const char* what, int i) {
  return prefix + what + std::to_string(i);
}

int saved_history_pairs(const std::map<std::string, Eigen::VectorXd>& parts,
                        const std::string& prefix, int capacity, Eigen::Index size,
                        const std::string& who) {
  int k = 0;
  while (parts.count(history_part(prefix, "r", k)) && parts.count(history_part(prefix, "y", k))) ++k;
  if (k == 0) return 0;
  const auto gram = parts.find(prefix + "gram");
  if (k > capacity || gram == parts.end() || gram->second.size() != k * k)
    throw std::invalid_argument(who + ": the saved history of solves (" + std::to_string(k) +
                                " solves) does not fit history = " + std::to_string(capacity));
  for (int i = 0; i < k; ++i)
    for (const char* what : {"r", "y"})
      if (const Eigen::Index n = parts.at(history_part(prefix, what, i)).size(); n != size)
        throw std::invalid_argument(who + ": a saved solve has " + std::to_string(n) +
                                    " entries, the system " + std::to_string(size));
  return k;
}

void drop_oldest_pair(Eigen::MatrixXd& gram, int count) {
  for (int j = 1; j < count; ++j)  // forward: each entry is read before it is written
    for (int i = 1; i < count; ++i) gram(i - 1, j - 1) = gram(i, j);
}

void set_newest_pair(Eigen::MatrixXd& gram, int count, const double* dots) {
  for (int i = 0; i < count; ++i) gram(i, count - 1) = gram(count - 1, i) = dots[i];
}

void SolveHistory::forget() {
  r_.clear();
  y_.clear();
}

bool SolveHistory::form(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> y) const {
  const int k = size();
  if (k == 0) return false;
  dots_.resize(k);
  for (int i = 0; i < k; ++i) dots_[i] = r.dot(r_[static_cast<std::size_t>(i)]);
  const Eigen::VectorXd alpha = fit_to_history(gram_.topLeftCorner(k, k), dots_);
  y.setZero();
  for (int i = 0; i < k; ++i) y += alpha[i] * y_[static_cast<std::size_t>(i)];
  return true;
}

void SolveHistory::add(const Eigen::Ref<const Eigen::VectorXd>& r,
                       const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (capacity_ <= 0) return;
  if (gram_.rows() != capacity_) gram_.setZero(capacity_, capacity_);
  if (size() == capacity_) {  // the oldest pair's storage takes the newest
    std::rotate(r_.begin(), r_.begin() + 1, r_.end());
    std::rotate(y_.begin(), y_.begin() + 1, y_.end());
    drop_oldest_pair(gram_, capacity_);
    r_.back() = r;
    y_.back() = y;
  } else {
    r_.emplace_back(r);
    y_.emplace_back(y);
  }
  const int k = size();
  dots_.resize(k);
  for (int i = 0; i < k; ++i) dots_[i] = r_.back().dot(r_[static_cast<std::size_t>(i)]);
  set_newest_pair(gram_, k, dots_.data());
}

void SolveHistory::save(std::map<std::string, Eigen::VectorXd>& parts,
                        const std::string& prefix) const {
  const int k = size();
  for (int i = 0; i < k; ++i) {
    parts[history_part(prefix, "r", i)] = r_[static_cast<std::size_t>(i)];
    parts[history_part(prefix, "y", i)] = y_[static_cast<std::size_t>(i)];
  }
  if (k > 0) {
    const Eigen::MatrixXd g = gram_.topLeftCorner(k, k);
    parts[prefix + "gram"] = Eigen::Map<const Eigen::VectorXd>(g.data(), g.size());
  }
}

void SolveHistory::restore(const std::map<std::string, Eigen::VectorXd>& parts,
                           const std::string& prefix, Eigen::Index size) {
  const int k = saved_history_pairs(parts, prefix, capacity_, size, "cg");
  forget();
  if (k == 0) return;
  for (int i = 0; i < k; ++i) {
    r_.push_back(parts.at(history_part(prefix, "r", i)));
    y_.push_back(parts.at(history_part(prefix, "y", i)));
  }
  gram_.setZero(capacity_, capacity_);
  gram_.topLeftCorner(k, k) = Eigen::Map<const Eigen::MatrixXd>(parts.at(prefix + "gram").data(), k, k);
}

}  // namespace tvsolve
