// `cg` by name, with its declared settings (CgOptions::settings()).
#include "tvsolve/backends/sparse.hpp"

namespace tvsolve {

void register_sparse_backends(BackendRegistry& registry, NormalFactorMaker lagged_factor) {
  registry.add(
      "cg",
      "conjugate gradients on J J^T y = r, dx = J^T y: sparse, matrix-free, warm-started, "
      "iterative (exact to its tolerance)" +
          std::string(lagged_factor ? "" : "; preconditioner lagged not compiled in (needs CHOLMOD)"),
      CgOptions::settings().schema(),
      [lagged_factor](const Settings& s) -> std::unique_ptr<PseudoInverse> {
        return make_cg_pseudo_inverse(CgOptions::settings().read(s), lagged_factor);
      });
}

}  // namespace tvsolve
