// `cg` by name, with its declared settings.
#include "tvsolve/backends/sparse.hpp"

#include <stdexcept>

namespace tvsolve {

void register_sparse_backends(BackendRegistry& registry, NormalFactorMaker lagged_factor) {
  const CgOptions defaults;
  const std::string lagged_help =
      lagged_factor ? "lagged: a CHOLMOD factor of an earlier sample's normal matrix"
                    : "lagged: not compiled in (needs CHOLMOD)";
  registry.add(
      "cg",
      "conjugate gradients on J J^T y = r, dx = J^T y: sparse, matrix-free, warm-started, "
      "iterative (exact to its tolerance)",
      Schema()
          .real("tolerance", defaults.tolerance,
                "stop when ||b - G y|| <= tolerance * ||b|| (G = J J^T, b = r)",
                Range::open(0.0, 1.0))
          .integer("max_iterations", defaults.max_iterations,
                   "iterations per solve before it counts as not converged", Range::at_least(1))
          .choice("preconditioner", to_string(defaults.preconditioner),
                  {"none", "jacobi", "lagged"},
                  "none; jacobi: the diagonal of J J^T; " + lagged_help)
          .integer("refresh_iterations", defaults.refresh_iterations,
                   "lagged: refactor at the next sample once a solve takes more iterations",
                   Range::at_least(1))
          .choice("warm_start", "yes", {"yes", "no"},
                  "start from the previous samples' solutions (m <= n; see history)")
          .integer("history", defaults.history,
                   "warm_start: start from the combination of the last `history` solutions whose "
                   "right-hand sides best fit the new one (least squares); 0: the previous y",
                   Range::closed(0, CgOptions::kMaxHistory)),
      [lagged_factor](const Settings& s) -> std::unique_ptr<PseudoInverse> {
        CgOptions o;
        o.tolerance = s.real("tolerance");
        o.max_iterations = static_cast<int>(s.integer("max_iterations"));
        const std::string& p = s.text("preconditioner");
        o.preconditioner = p == "none"     ? CgPreconditioner::None
                           : p == "lagged" ? CgPreconditioner::Lagged
                                           : CgPreconditioner::Jacobi;
        o.refresh_iterations = static_cast<int>(s.integer("refresh_iterations"));
        o.warm_start = s.text("warm_start") == "yes";
        o.history = static_cast<int>(s.integer("history"));
        return make_cg_pseudo_inverse(o, lagged_factor);
      });
}

}  // namespace tvsolve
