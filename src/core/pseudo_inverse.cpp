#include "tvsolve/pseudo_inverse.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace tvsolve {

OptionsSchema<PseudoInverseOptions> PseudoInverseOptions::settings(
    const std::vector<std::string>& keys) {
  using O = PseudoInverseOptions;
  auto wanted = [&keys](const char* key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  };
  for (const std::string& key : keys)
    if (key != "rank_tolerance" && key != "damping" && key != "max_condition")
      throw std::logic_error("PseudoInverseOptions has no setting '" + key + "'");
  OptionsSchema<O> schema("PseudoInverseOptions");
  if (wanted("rank_tolerance"))
    schema.real("rank_tolerance", &O::rank_tolerance,
                "singular values below this times sigma_max count as zero; "
                "negative: max(m, n) * machine epsilon",
                Range{-std::numeric_limits<double>::infinity(), 1.0, false, true});
  if (wanted("max_condition"))
    schema.real("max_condition", &O::max_condition,
                "above this estimated cond(J) the fast path hands over to cod", Range::above(1.0));
  if (wanted("damping"))
    schema.real("damping", &O::damping, "the damping lambda", Range::at_least(0.0));
  return schema;
}

const OptionsSchema<PseudoInverseOptions>& PseudoInverseOptions::settings() {
  static const OptionsSchema<PseudoInverseOptions> all =
      settings({"rank_tolerance", "damping", "max_condition"});
  return all;
}

const char* to_string(FactorStatus status) {
  switch (status) {
    case FactorStatus::Ok: return "ok";
    case FactorStatus::NotFactorized: return "not factorized";
    case FactorStatus::Singular: return "singular";
    case FactorStatus::NonFinite: return "non-finite";
    case FactorStatus::Unsupported: return "unsupported";
    case FactorStatus::NotConverged: return "not converged";
    case FactorStatus::OutOfMemory: return "out of memory";
  }
  return "unknown";
}

// The default accepts everything; a backend that serves one storage, or sizes
// up to a limit, says so by overriding this.
bool PseudoInverse::accepts(JacobianStorage, Eigen::Index, Eigen::Index, std::string*) const {
  return true;
}

void PseudoInverse::analyze(const Eigen::SparseMatrix<double>& /*pattern*/) {}

AnalysisCache& PseudoInverse::analysis_cache() {
  if (!cache_) cache_ = std::make_shared<AnalysisCache>(2);  // a pattern and the one it toggles with
  return *cache_;
}

FactorStatus PseudoInverse::factorize(const Eigen::MatrixXd& /*J*/) {
  status_ = FactorStatus::Unsupported;
  message_ = name() + " cannot factorize a dense Jacobian";
  return status_;
}

FactorStatus PseudoInverse::factorize(const Eigen::SparseMatrix<double>& /*J*/) {
  status_ = FactorStatus::Unsupported;
  message_ = name() + " cannot factorize a sparse Jacobian";
  return status_;
}

}  // namespace tvsolve
