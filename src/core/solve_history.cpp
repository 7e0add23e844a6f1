#include "tvsolve/solve_history.hpp"

#include <Eigen/Eigenvalues>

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

void SolveHistory::forget() {
  r_.clear();
  y_.clear();
  gram_.resize(0, 0);
}

bool SolveHistory::form(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> y) const {
  const int k = size();
  if (k == 0) return false;
  Eigen::VectorXd c(k);
  for (int i = 0; i < k; ++i) c[i] = r.dot(r_[static_cast<std::size_t>(i)]);
  const Eigen::VectorXd alpha = fit_to_history(gram_, c);
  y.setZero();
  for (int i = 0; i < k; ++i) y += alpha[i] * y_[static_cast<std::size_t>(i)];
  return true;
}

void SolveHistory::add(const Eigen::Ref<const Eigen::VectorXd>& r,
                       const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (capacity_ <= 0) return;
  int k = size();
  if (k == capacity_) {  // the oldest pair's storage takes the newest
    Eigen::VectorXd r0 = std::move(r_.front()), y0 = std::move(y_.front());
    r_.erase(r_.begin());
    y_.erase(y_.begin());
    const Eigen::MatrixXd kept = gram_.bottomRightCorner(k - 1, k - 1);
    gram_ = kept;
    r_.push_back(std::move(r0));
    y_.push_back(std::move(y0));
    r_.back() = r;
    y_.back() = y;
  } else {
    r_.emplace_back(r);
    y_.emplace_back(y);
  }
  k = size();
  gram_.conservativeResize(k, k);
  for (int i = 0; i < k; ++i)
    gram_(i, k - 1) = gram_(k - 1, i) = r_.back().dot(r_[static_cast<std::size_t>(i)]);
}

void SolveHistory::save(std::map<std::string, Eigen::VectorXd>& parts,
                        const std::string& prefix) const {
  for (int i = 0; i < size(); ++i) {
    parts[prefix + "r" + std::to_string(i)] = r_[static_cast<std::size_t>(i)];
    parts[prefix + "y" + std::to_string(i)] = y_[static_cast<std::size_t>(i)];
  }
  if (size() > 0) parts[prefix + "gram"] = Eigen::Map<const Eigen::VectorXd>(gram_.data(), gram_.size());
}

void SolveHistory::restore(const std::map<std::string, Eigen::VectorXd>& parts,
                           const std::string& prefix, Eigen::Index size) {
  forget();
  int k = 0;
  while (parts.count(prefix + "r" + std::to_string(k)) && parts.count(prefix + "y" + std::to_string(k)))
    ++k;
  if (k == 0) return;
  const auto gram = parts.find(prefix + "gram");
  if (k > capacity_ || gram == parts.end() || gram->second.size() != k * k)
    throw std::invalid_argument("the saved history of solves (" + std::to_string(k) +
                                " solves) does not fit history = " + std::to_string(capacity_));
  for (int i = 0; i < k; ++i) {
    const Eigen::VectorXd& r = parts.at(prefix + "r" + std::to_string(i));
    const Eigen::VectorXd& y = parts.at(prefix + "y" + std::to_string(i));
    if (r.size() != size || y.size() != size)
      throw std::invalid_argument("a saved solve has " + std::to_string(r.size()) +
                                  " entries, the system " + std::to_string(size));
    r_.push_back(r);
    y_.push_back(y);
  }
  gram_ = Eigen::Map<const Eigen::MatrixXd>(gram->second.data(), k, k);
}

}  // namespace tvsolve
