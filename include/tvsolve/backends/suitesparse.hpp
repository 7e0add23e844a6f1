// The SuiteSparse backends (backends/suitesparse/), built with
// TVSOLVE_WITH_SUITESPARSE when SuiteSparse is found. SPQR and CHOLMOD's
// supernodal module are GPL: a program linked with this layer is subject to
// the GPL (README).
//
// `spqr`:    dx = J⁺ r by a sparse QR of Jᵀ (m ≤ n; of J when m > n), the
//            fill-reducing ordering and symbolic analysis done once per pattern.
// `cholmod`: a supernodal Cholesky factor of J Jᵀ + λ² I (m ≤ n) or
//            Jᵀ J + λ² I (m > n) made from J, analysis once per pattern.
#pragma once

#include "tvsolve/backends/sparse.hpp"
#include "tvsolve/plugins.hpp"

namespace tvsolve {

struct CholmodOptions {
  // λ: the factor is of J Jᵀ + λ² I, and dx the damped least-squares step
  // (exact() is then false). 0: the exact J⁺ r for full-rank J.
  double damping = 0.0;
  // Above this estimate of cond(J) (the larger of the factor's diagonal and a
  // test solve, each of which can only underestimate) an undamped
  // factorization is refused as Singular: the normal equations lose about
  // cond(J)² · eps of the answer (1e-4 at the default).
  double max_condition = 1e6;
  static const OptionsSchema<CholmodOptions>& settings();  // the one declaration
  bool IsValid(std::string* why) const { return settings().valid(*this, why); }
};

std::unique_ptr<SparseBackend> make_spqr_pseudo_inverse();
std::unique_ptr<SparseBackend> make_cholmod_pseudo_inverse(const CholmodOptions& options = {});
// The CHOLMOD factor of J Jᵀ (Jᵀ J) that cg's `lagged` preconditioner keeps.
std::unique_ptr<NormalFactor> make_cholmod_normal_factor();

// Registers spqr and cholmod.
void register_suitesparse_backends(BackendRegistry& registry);

}  // namespace tvsolve
