// The sparsity pattern of a Jacobian, and the analyses of it that sparse
// backends make once and share.
//
// Index type: sparse Jacobians are Eigen::SparseMatrix<double> with Eigen's
// default storage index, int. That allows up to 2^31 − 1 ≈ 2.1e9 stored
// entries and as many rows or columns (J alone would then take 25 GB). The
// SuiteSparse backends convert the indices to 64 bits once per pattern, so
// their factors may exceed 2^31 entries. Going beyond 2^31 entries in J itself
// takes SparseMatrix<double, ColMajor, std::int64_t> for
// Evaluation::J_f_x_sparse and in the problems that fill it (docs/sparse.md).
#pragma once

#include <Eigen/SparseCore>

#include <cstddef>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace tvsolve {

// A copy of the structure of a compressed column-major sparse matrix — its
// sizes, column starts and row indices — to recognize the pattern again.
class SparsityPattern {
 public:
  // Throws std::invalid_argument when J is not compressed (makeCompressed()).
  explicit SparsityPattern(const Eigen::SparseMatrix<double>& J);

  // Same sizes, column starts and row indices: O(nnz), a comparison of memory.
  bool matches(const Eigen::SparseMatrix<double>& J) const;

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  Eigen::Index nonzeros() const { return static_cast<Eigen::Index>(inner_.size()); }
  const std::vector<int>& column_starts() const { return outer_; }  // cols + 1
  const std::vector<int>& row_indices() const { return inner_; }    // nnz
  // "500000 x 1000000 with 2499000 entries".
  std::string describe() const;

 private:
  Eigen::Index rows_, cols_;
  std::vector<int> outer_, inner_;
};

// What a sparse backend computes from a pattern alone (a fill-reducing
// ordering, a symbolic factorization): kept, and shared read-only.
class PatternAnalysis {
 public:
  virtual ~PatternAnalysis() = default;
};

// Pattern analyses by (key, pattern), shared by every backend that holds the
// cache: the runs of a study, the threads of a batch. Plugins::backend gives
// one cache to all the backends its maker makes; a backend without one keeps
// its own, so that a second reset with the same pattern is not analyzed again.
// The key names the backend and whatever of its settings the analysis depends
// on. Thread-safe; at most `capacity` analyses are kept, the least recently
// used going first (a backend that holds one keeps it alive).
class AnalysisCache {
 public:
  explicit AnalysisCache(std::size_t capacity = 4);

  struct Entry {
    std::shared_ptr<const SparsityPattern> pattern;  // the pattern, stored once
    std::shared_ptr<const PatternAnalysis> analysis;
  };
  using Maker = std::function<std::shared_ptr<const PatternAnalysis>(const SparsityPattern&)>;

  // The entry of `key` whose pattern is J's, or one made now with `make`.
  // Made under the lock, so that threads asking at once for the same analysis
  // make it once. `make` may throw; nothing is stored then.
  Entry find_or_make(const std::string& key, const Eigen::SparseMatrix<double>& J,
                     const Maker& make);

  long analyses_made() const;  // calls of `make` so far
  long reuses() const;         // requests answered from the cache

 private:
  struct Stored {
    std::string key;
    Entry entry;
  };
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::list<Stored> entries_;  // most recently used first
  long made_ = 0, reused_ = 0;
};

}  // namespace tvsolve
