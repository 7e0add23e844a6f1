// The dense backends by name, each with the settings it reads
// (PseudoInverseOptions::settings(keys): declared once, in the core).
#include "tvsolve/backends/dense.hpp"

namespace tvsolve {
namespace {

using Make = std::unique_ptr<PseudoInverse> (*)(const PseudoInverseOptions&);

// A backend's schema and factory from the keys it reads; the factory reads
// only those, the other fields keep their defaults.
void add(BackendRegistry& registry, const std::string& name, const std::string& description,
         const std::vector<std::string>& keys, Make make) {
  const auto settings = PseudoInverseOptions::settings(keys);
  registry.add(name, description, settings.schema(),
               [settings, make](const Settings& s) { return make(settings.read(s)); });
}

}  // namespace

void register_dense_backends(BackendRegistry& registry) {
  add(registry, "cod", "complete orthogonal decomposition: exact, rank-revealing (the default)",
      {"rank_tolerance"}, &make_cod_pseudo_inverse);
  add(registry, "svd", "thin Jacobi SVD, truncated at the rank: exact, the most robust, the slowest",
      {"rank_tolerance"}, &make_svd_pseudo_inverse);
  add(registry, "cholesky",
      "Cholesky of J J^T or J^T J: exact, the fastest; hands ill-conditioned J to cod",
      {"rank_tolerance", "max_condition"}, &make_normal_cholesky_pseudo_inverse);
  add(registry, "dls", "damped least squares J^T (J J^T + damping^2 I)^-1 r: bounded, not exact",
      {"rank_tolerance", "damping"}, &make_damped_pseudo_inverse);
}

}  // namespace tvsolve
