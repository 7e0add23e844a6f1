// spqr and cholmod by name, with their declared settings.
#include "tvsolve/backends/suitesparse.hpp"

namespace tvsolve {

void register_suitesparse_backends(BackendRegistry& registry) {
  using S = const Settings&;
  const CholmodOptions defaults;
  registry
      .add("spqr",
           "SuiteSparseQR of J^T (of J when m > n), ordering and analysis once per pattern: "
           "sparse, exact for full-rank J",
           Schema(), [](S) -> std::unique_ptr<PseudoInverse> { return make_spqr_pseudo_inverse(); })
      .add("cholmod",
           "CHOLMOD supernodal Cholesky of J J^T + damping^2 I made from J, analysis once per "
           "pattern: sparse, exact for full-rank J at damping 0",
           Schema()
               .real("damping", defaults.damping,
                     "the damping lambda: factor J J^T + lambda^2 I (0: exact J^+ r)",
                     Range::at_least(0.0))
               .real("max_condition", defaults.max_condition,
                     "undamped: refuse J whose estimated cond(J) exceeds this", Range::above(1.0)),
           [](S s) -> std::unique_ptr<PseudoInverse> {
             CholmodOptions o;
             o.damping = s.real("damping");
             o.max_condition = s.real("max_condition");
             return make_cholmod_pseudo_inverse(o);
           });
}

}  // namespace tvsolve
