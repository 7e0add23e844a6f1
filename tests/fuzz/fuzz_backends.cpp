// Every registered backend on arbitrary small J (0–8 × 0–8) and r: NaN, ±inf,
// denormals, huge and tiny scales, exact rank deficiency. Properties:
// factorize returns a status and never Ok for a non-finite J; rank() lies in
// [−1, min(m, n)]; after Ok, a converged solve of a finite r gives a finite
// dx whenever ‖r‖/σ_max(J) leaves room for it (dx = J⁺r overflows only when
// ‖r‖/σ_min does); the same holds through the sparse path where a backend
// serves it.
#include "fuzz_support.hpp"

#include "tvsolve/builtin.hpp"

#include <Eigen/SVD>

#include <sstream>

using namespace tvsolve;
using tvsolve_fuzz::violated;

namespace {

// σ_max of a finite J without overflow: scaled by its largest entry first.
double largest_singular_value(const Eigen::MatrixXd& J) {
  if (J.size() == 0) return 0.0;
  const double top = J.cwiseAbs().maxCoeff();
  if (top == 0.0) return 0.0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J / top);
  return svd.singularValues()(0) * top;
}

void check(const std::string& name, PseudoInverse& backend, FactorStatus status,
           const Eigen::MatrixXd& J, const Eigen::VectorXd& r) {
  const int m = static_cast<int>(J.rows()), n = static_cast<int>(J.cols());
  if (status == FactorStatus::Ok && !J.allFinite()) violated(name + ": Ok for a non-finite J");
  if (status != FactorStatus::Ok) return;
  const int rank = backend.rank();
  if (rank < -1 || rank > std::min(m, n))
    violated(name + ": rank " + std::to_string(rank) + " of a " + std::to_string(m) + " x " +
             std::to_string(n) + " J");
  Eigen::VectorXd dx = Eigen::VectorXd::Constant(n, 12345.0);
  const SolveReport report = backend.solve(r, dx);
  if (!report.converged || !r.allFinite() || dx.allFinite()) return;
  const double sigma = largest_singular_value(J);
  const double r_norm = r.size() ? r.cwiseAbs().maxCoeff() * std::sqrt(double(r.size())) : 0.0;
  if (sigma == 0.0 || r_norm / sigma < 1e280) {
    std::ostringstream text;
    text.precision(17);
    text << name << ": status Ok and a converged solve, but dx is not finite\nJ =\n"
         << J << "\nr = " << r.transpose() << "\ndx = " << dx.transpose();
    violated(text.str());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tvsolve_fuzz::Bytes bytes(data, size);
  const int m = bytes.byte() % 9, n = bytes.byte() % 9;
  const std::uint8_t shape = bytes.byte();
  const double scale = bytes.scale();
  Eigen::MatrixXd J(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) J(i, j) = bytes.hard_double() * scale;
  // Exact rank deficiency: a repeated row, a repeated column, a zero row.
  // (Not on an empty J: a block of an empty Eigen matrix offsets a null pointer.)
  if ((shape & 1) && m > 1 && n > 0) J.row(m - 1) = J.row(0);
  if ((shape & 2) && n > 1 && m > 0) J.col(n - 1) = J.col(0) * 2.0;
  if ((shape & 4) && m > 0 && n > 0) J.row(m / 2).setZero();
  Eigen::VectorXd r(m);
  const double r_scale = bytes.scale();
  for (int i = 0; i < m; ++i) r[i] = bytes.hard_double() * r_scale;

  const Plugins& plugins = builtin_plugins();
  for (const std::string& name : plugins.backends.names()) {
    auto backend = plugins.backends.create(name, {});
    std::string why;
    if (backend->accepts(JacobianStorage::Dense, m, n, &why))
      check(name, *backend, backend->factorize(J), J, r);
    auto sparse_backend = plugins.backends.create(name, {});
    if (sparse_backend->accepts(JacobianStorage::Sparse, m, n, &why)) {
      const Eigen::SparseMatrix<double> S = J.sparseView(0.0, 0.0);
      sparse_backend->analyze(S);
      check(name + " (sparse)", *sparse_backend, sparse_backend->factorize(S), J, r);
    }
  }
  return 0;
}
