#include "tvsolve/pseudo_inverse.hpp"

#include <cmath>
#include <sstream>

namespace tvsolve {

namespace {

bool explain(std::string* why, const std::string& field, const std::string& rule, double value) {
  if (why) {
    std::ostringstream text;
    text << "PseudoInverseOptions::" << field << " must be " << rule << ", got " << value;
    *why = text.str();
  }
  return false;
}

}  // namespace

bool PseudoInverseOptions::IsValid(std::string* why) const {
  // Written so that NaN fails every test.
  if (!(rank_tolerance < 1.0))
    return explain(why, "rank_tolerance", "negative (the default) or in [0, 1)", rank_tolerance);
  if (!(damping >= 0.0 && std::isfinite(damping)))
    return explain(why, "damping", "finite and >= 0", damping);
  if (!(max_condition > 1.0)) return explain(why, "max_condition", "> 1", max_condition);
  return true;
}

const char* to_string(FactorStatus status) {
  switch (status) {
    case FactorStatus::Ok: return "ok";
    case FactorStatus::NotFactorized: return "not factorized";
    case FactorStatus::Singular: return "singular";
    case FactorStatus::NonFinite: return "non-finite";
    case FactorStatus::Unsupported: return "unsupported";
    case FactorStatus::NotConverged: return "not converged";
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
