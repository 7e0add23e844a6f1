// Dense PseudoInverse backends (backends/dense/).
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/pseudo_inverse.hpp"

namespace tvsolve {

// Complete orthogonal decomposition J = Q [T 0; 0 0] Zᵀ (Eigen's COD): the default.
std::unique_ptr<PseudoInverse> make_cod_pseudo_inverse(const PseudoInverseOptions& options = {});
// Singular value decomposition: the most robust, the slowest.
std::unique_ptr<PseudoInverse> make_svd_pseudo_inverse(const PseudoInverseOptions& options = {});
// Cholesky of J Jᵀ (m ≤ n) or Jᵀ J (m > n): the fast path. It estimates the
// condition number from the factor and hands over to COD when it exceeds
// options.max_condition or the factorization fails; message() says so.
std::unique_ptr<PseudoInverse> make_normal_cholesky_pseudo_inverse(
    const PseudoInverseOptions& options = {});
// Damped least squares dx = Jᵀ (J Jᵀ + λ² I)⁻¹ r with λ = options.damping.
std::unique_ptr<PseudoInverse> make_damped_pseudo_inverse(const PseudoInverseOptions& options = {});

// Registers cod, svd, cholesky and dls.
void register_dense_backends(BackendRegistry& registry);

}  // namespace tvsolve
