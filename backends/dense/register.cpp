// The dense backends by name, with their declared settings.
#include "tvsolve/backends/dense.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

Schema rank_schema() {
  return Schema().real("rank_tolerance", -1.0,
                       "singular values below this times sigma_max count as zero; "
                       "negative: max(m, n) * machine epsilon",
                       Range{-std::numeric_limits<double>::infinity(), 1.0, false, true});
}

PseudoInverseOptions options_from(const Settings& s) {
  PseudoInverseOptions o;
  o.rank_tolerance = s.real("rank_tolerance");
  if (s.config().has("damping")) o.damping = s.real("damping");
  if (s.config().has("max_condition")) o.max_condition = s.real("max_condition");
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("backend options: " + why);
  return o;
}

}  // namespace

void register_dense_backends(BackendRegistry& registry) {
  using S = const Settings&;
  const PseudoInverseOptions defaults;
  registry
      .add("cod", "complete orthogonal decomposition: exact, rank-revealing (the default)",
           rank_schema(), [](S s) { return make_cod_pseudo_inverse(options_from(s)); })
      .add("svd", "thin Jacobi SVD, truncated at the rank: exact, the most robust, the slowest",
           rank_schema(), [](S s) { return make_svd_pseudo_inverse(options_from(s)); })
      .add("cholesky",
           "Cholesky of J J^T or J^T J: exact, the fastest; hands ill-conditioned J to cod",
           rank_schema().real("max_condition", defaults.max_condition,
                              "above this estimated cond(J) the fast path hands over to cod",
                              Range::above(1.0)),
           [](S s) { return make_normal_cholesky_pseudo_inverse(options_from(s)); })
      .add("dls", "damped least squares J^T (J J^T + damping^2 I)^-1 r: bounded, not exact",
           rank_schema().real("damping", defaults.damping, "the damping lambda",
                              Range::at_least(0.0)),
           [](S s) { return make_damped_pseudo_inverse(options_from(s)); });
}

}  // namespace tvsolve
