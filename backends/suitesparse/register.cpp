// spqr and cholmod by name, with their declared settings.
#include "tvsolve/backends/suitesparse.hpp"

#include "reproducible.hpp"

namespace tvsolve {

void register_suitesparse_backends(BackendRegistry& registry) {
  // From here on, Ceres' own CHOLMOD calls get aligned blocks as well (reproducible.hpp).
  suitesparse::align_suitesparse_memory();
  using S = const Settings&;
  registry
      .add("spqr",
           "SuiteSparseQR of J^T (of J when m > n), ordering and analysis once per pattern: "
           "sparse, exact for full-rank J",
           Schema(), [](S) -> std::unique_ptr<PseudoInverse> { return make_spqr_pseudo_inverse(); })
      .add("cholmod",
           "CHOLMOD supernodal Cholesky of J J^T + damping^2 I made from J, analysis once per "
           "pattern: sparse, exact for full-rank J at damping 0",
           CholmodOptions::settings().schema(),
           [](S s) -> std::unique_ptr<PseudoInverse> {
             return make_cholmod_pseudo_inverse(CholmodOptions::settings().read(s));
           });
}

}  // namespace tvsolve
