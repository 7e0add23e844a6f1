#include "tvsolve/backends/dense.hpp"
#include "tvsolve/builtin.hpp"

namespace tvsolve {

void register_dense_backends(Registry<PseudoInverse>& registry) {
  registry
      .add("cod", "complete orthogonal decomposition: exact, rank-revealing (the default)",
           [](const Config& config) {
             return make_cod_pseudo_inverse(pseudo_inverse_options_from(config));
           })
      .add("svd", "thin Jacobi SVD, truncated at the rank: exact, the most robust, the slowest",
           [](const Config& config) {
             return make_svd_pseudo_inverse(pseudo_inverse_options_from(config));
           })
      .add("cholesky",
           "Cholesky of J J^T or J^T J: exact, the fastest; hands ill-conditioned J to cod",
           [](const Config& config) {
             return make_normal_cholesky_pseudo_inverse(pseudo_inverse_options_from(config));
           })
      .add("dls", "damped least squares J^T (J J^T + damping^2 I)^-1 r: bounded, not exact",
           [](const Config& config) {
             return make_damped_pseudo_inverse(pseudo_inverse_options_from(config));
           });
}

}  // namespace tvsolve
