// The estimate of σ_min(J) that a fold watch (Problem::fold_watch) reads at every sample:
// inverse iteration with the factorization the update already made, so that it costs a few
// solves and no factorization of its own.
//
// From a fixed start v₀ (entries in [1/2, 3/2], counter-based: the same at every sample, so
// the estimate depends on J_k alone and a resumed run sees the same numbers), each step is
// w = J⁻¹ v, v = w / ‖w‖, and the estimate is ‖v‖ / ‖J⁻¹ v‖ of the last step. That ratio is
// never below σ_min(J) = 1/‖J⁻¹‖₂, so a run that stops on it stops only where J is at least that
// close to singular. For a symmetric J (bratu-classic's) it converges to σ_min(J) = |λ|_min(J)
// as (σ₁/σ₂)^(2(q − 1)) in q steps, fastest where it matters: near a fold σ₁ → 0. For a general square
// J it converges to |λ|_min(J) ≥ σ_min(J); both are 0 at a fold.
#pragma once

#include "tvsolve/pseudo_inverse.hpp"

#include <string>

namespace tvsolve {

// Whether `backend` can serve the fold watch of an m x n J: a square J, and a direct exact
// solve (dx = J⁻¹ r): not a regularized one (dls), whose solve is not J⁻¹ near a fold, and
// not an iterative one (cg), whose solves are to a tolerance and carry its warm start from
// one update to the next. `why` gets one line when not.
bool serves_fold_watch(const PseudoInverse& backend, Eigen::Index rows, Eigen::Index cols,
                       std::string* why);

// The estimate after `iterations` ≥ 1 steps with the last factorization of `backend`; v and w
// are scratch of J's size. 0 where a solve is not finite (J numerically singular; the
// factorization itself usually says so first).
double estimate_smallest_singular_value(PseudoInverse& backend, int iterations,
                                        Eigen::VectorXd& v, Eigen::VectorXd& w);

}  // namespace tvsolve
