// The sparse families by name, sized with --set.
#include "tvsolve/problems/bratu_classic.hpp"
#include "tvsolve/problems/sparse.hpp"

namespace tvsolve {

void register_sparse_problems(ProblemRegistry& registry, DistributedMakers distributed) {
  using S = const Settings&;
  using M = const BackendMaker&;
  const GridLinearOptions grid;
  const BratuOptions bratu;
  registry.add(
      "grid-linear",
      "sparse P(t) x = q(t) on a 2-D/3-D grid with exact x*(t); kind=well: sigma_min(P) >= 1, "
      "kind=laplacian: P P^T a grid Laplacian",
      Schema()
          .integer("n", grid.n, "unknowns, rounded to the grid", Range::at_least(4))
          .integer("dim", grid.dim, "2 or 3: the grid's dimension", Range::closed(2, 3))
          .choice("kind", "well", {"well", "laplacian"},
                  "well: sigma_min(P) >= 1 for all t and n; laplacian: cond(P P^T) grows like n")
          .integer("m", grid.m, "equations (0: ratio * n, capped at one per node for laplacian)",
                   Range::at_least(0))
          .real("ratio", grid.ratio, "m / n when m = 0", Range{0.0, 1.0, true, false})
          .integer("seed", static_cast<long>(grid.seed), "seed of the coefficients and of x*",
                   Range::at_least(0)),
      [distributed](S s, M) -> std::unique_ptr<Problem> {
        GridLinearOptions o;
        o.n = s.integer("n");
        o.dim = static_cast<int>(s.integer("dim"));
        o.kind = s.text("kind") == "laplacian" ? GridKind::Laplacian : GridKind::Well;
        o.m = s.integer("m");
        o.ratio = s.real("ratio");
        o.seed = static_cast<std::uint64_t>(s.integer("seed"));
        if (distributed.grid_linear)
          if (auto spread = distributed.grid_linear(o)) return spread;
        return std::make_unique<GridLinearSystem>(o);
      });
  registry.add(
      "bratu",
      "sparse -Laplace(u) + lambda(t) e^u = g(t) on the unit square (5-point), exact u*(t); "
      "square, nonlinear; manufactured, not the classical problem (that is bratu-classic)",
      Schema()
          .integer("n", bratu.n, "unknowns: interior points of an s x s grid, s = round(sqrt(n))",
                   Range::at_least(4))
          .real("lambda", bratu.lambda, "lambda(t) = lambda * (1 + sin(t)/2)", Range::at_least(0.0)),
      [distributed](S s, M) -> std::unique_ptr<Problem> {
        BratuOptions o;
        o.n = s.integer("n");
        o.lambda = s.real("lambda");
        if (distributed.bratu)
          if (auto spread = distributed.bratu(o)) return spread;
        return std::make_unique<BratuProblem>(o);
      });
  register_bratu_classic(registry);
}

}  // namespace tvsolve
