// What the SuiteSparse backends share: a cholmod_common that starts and
// finishes with its owner, and matrices in CHOLMOD's form that point at our
// memory. SPQR and CHOLMOD are used through their 64-bit ("_l_") interface:
// J's int indices are converted once per pattern, so the factors may grow
// past 2^31 entries; the values are read where they are.
#pragma once

#include "reproducible.hpp"
#include "tvsolve/pseudo_inverse.hpp"
#include "tvsolve/sparse_products.hpp"

#include <cholmod.h>

#include <Eigen/Dense>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tvsolve::suitesparse {

using Long = SuiteSparse_long;

// One cholmod_common, 64-bit, supernodal, silent (statuses are read, not printed),
// in a process whose SuiteSparse results depend on neither the heap nor threads
// (reproducible.hpp).
class Common {
 public:
  Common() {
    make_suitesparse_reproducible();
    cholmod_l_start(&c_);
    c_.supernodal = CHOLMOD_SUPERNODAL;
    c_.print = 0;
    c_.SPQR_grain = 1;  // one task: SPQR's TBB parallelism, where it is built with TBB, stays off
  }
  ~Common() { cholmod_l_finish(&c_); }
  Common(const Common&) = delete;
  Common& operator=(const Common&) = delete;
  cholmod_common* get() { return &c_; }
  cholmod_common* operator->() { return &c_; }

 private:
  cholmod_common c_;
};

// "out of memory", "not positive definite", … for a cholmod_common status.
inline std::string status_text(int status) {
  switch (status) {
    case CHOLMOD_OK: return "ok";
    case CHOLMOD_NOT_INSTALLED: return "method not installed";
    case CHOLMOD_OUT_OF_MEMORY: return "out of memory";
    case CHOLMOD_TOO_LARGE: return "problem too large";
    case CHOLMOD_INVALID: return "invalid input";
    case CHOLMOD_GPU_PROBLEM: return "GPU problem";
    case CHOLMOD_NOT_POSDEF: return "not positive definite";
    case CHOLMOD_DSMALL: return "tiny diagonal entry";
    default: return "status " + std::to_string(status);
  }
}

// A SuiteSparse call that failed, `what` naming it: running out of memory is its own error
// (OutOfMemory, a std::bad_alloc: the run's status says so), anything else a runtime_error.
[[noreturn]] inline void throw_failure(int status, const std::string& what) {
  const std::string text = what + " failed (" + status_text(status) + ")";
  if (status == CHOLMOD_OUT_OF_MEMORY) throw OutOfMemory(text);
  throw std::runtime_error(text);
}
// The status of a factorization that failed so.
inline FactorStatus failure_status(int status) {
  return status == CHOLMOD_OUT_OF_MEMORY ? FactorStatus::OutOfMemory : FactorStatus::Unsupported;
}

// A compressed column-major matrix with 64-bit indices, its structure owned
// here and its values wherever the caller keeps them.
struct LongCsc {
  Long rows = 0, cols = 0;
  std::vector<Long> starts, indices;

  LongCsc() = default;
  LongCsc(Long r, Long c, const int* outer, const int* inner, std::size_t nnz)
      : rows(r), cols(c), starts(outer, outer + c + 1), indices(inner, inner + nnz) {}

  // A CHOLMOD view of it with `values` (nnz entries); CHOLMOD does not write through it.
  cholmod_sparse view(const double* values) const {
    cholmod_sparse A{};
    A.nrow = static_cast<std::size_t>(rows);
    A.ncol = static_cast<std::size_t>(cols);
    A.nzmax = indices.size();
    A.p = const_cast<Long*>(starts.data());
    A.i = const_cast<Long*>(indices.data());
    A.nz = nullptr;
    A.x = const_cast<double*>(values);
    A.z = nullptr;
    A.stype = 0;  // unsymmetric: CHOLMOD factors A Aᵀ
    A.itype = CHOLMOD_LONG;
    A.xtype = values ? CHOLMOD_REAL : CHOLMOD_PATTERN;
    A.dtype = CHOLMOD_DOUBLE;
    A.sorted = 1;
    A.packed = 1;
    return A;
  }
};

// A CHOLMOD view of a vector (one dense column).
inline cholmod_dense dense_view(const double* data, Eigen::Index size) {
  cholmod_dense B{};
  B.nrow = B.nzmax = B.d = static_cast<std::size_t>(size);
  B.ncol = 1;
  B.x = const_cast<double*>(data);
  B.z = nullptr;
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  return B;
}

}  // namespace tvsolve::suitesparse
