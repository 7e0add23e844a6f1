#include "tvsolve/sparse_pattern.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace tvsolve {

SparsityPattern::SparsityPattern(const Eigen::SparseMatrix<double>& J)
    : rows_(J.rows()), cols_(J.cols()) {
  if (!J.isCompressed())
    throw std::invalid_argument("a sparse Jacobian must be compressed (call makeCompressed())");
  outer_.assign(J.outerIndexPtr(), J.outerIndexPtr() + J.cols() + 1);
  inner_.assign(J.innerIndexPtr(), J.innerIndexPtr() + J.nonZeros());
}

bool SparsityPattern::matches(const Eigen::SparseMatrix<double>& J) const {
  if (J.rows() != rows_ || J.cols() != cols_ || !J.isCompressed() || J.nonZeros() != nonzeros())
    return false;
  const auto same = [](const int* a, const std::vector<int>& b) {
    return b.empty() || std::memcmp(a, b.data(), b.size() * sizeof(int)) == 0;
  };
  return same(J.outerIndexPtr(), outer_) && same(J.innerIndexPtr(), inner_);
}

std::string SparsityPattern::describe() const {
  return std::to_string(rows_) + " x " + std::to_string(cols_) + " with " +
         std::to_string(nonzeros()) + " entries";
}

AnalysisCache::AnalysisCache(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

AnalysisCache::Entry AnalysisCache::find_or_make(const std::string& key,
                                                 const Eigen::SparseMatrix<double>& J,
                                                 const Maker& make) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = entries_.begin(); it != entries_.end(); ++it)
    if (it->key == key && it->entry.pattern->matches(J)) {
      entries_.splice(entries_.begin(), entries_, it);
      ++reused_;
      return entries_.front().entry;
    }
  Entry made;
  made.pattern = std::make_shared<const SparsityPattern>(J);
  made.analysis = make(*made.pattern);
  ++made_;
  entries_.push_front(Stored{key, made});
  while (entries_.size() > capacity_) entries_.pop_back();
  return made;
}

long AnalysisCache::analyses_made() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return made_;
}

long AnalysisCache::reuses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reused_;
}

}  // namespace tvsolve
