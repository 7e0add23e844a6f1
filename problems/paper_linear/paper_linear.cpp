#include "tvsolve/problems/paper_linear.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tvsolve {
namespace {

int checked(int value, const char* what) {
  if (value < 1 || value > 100000)
    throw std::invalid_argument(std::string("paper-linear: ") + what + " = " +
                                std::to_string(value) + " must be in [1, 100000]");
  return value;
}

// Fills out(a, b) = diag(a) · d + (a > b ? lower : upper) / (a − b), 1-based a, b.
// Off the diagonal the entry depends on a − b only (a Toeplitz matrix): the
// first column and row take the m + n − 2 divisions, every other entry is a
// copy of its upper-left neighbour. The same quotients as one division per
// entry, bit for bit, at a fraction of the cost (a division per entry was
// most of an evaluation).
void fill(double diagonal_value, double lower, double upper, Eigen::Ref<Eigen::MatrixXd> out,
          bool add_index_on_diagonal) {
  const Eigen::Index rows = out.rows(), cols = out.cols();
  for (Eigen::Index a = 1; a < rows; ++a) out(a, 0) = lower / static_cast<double>(a);
  for (Eigen::Index b = 1; b < cols; ++b) out(0, b) = upper / static_cast<double>(-b);
  for (Eigen::Index b = 1; b < cols; ++b) out.col(b).tail(rows - 1) = out.col(b - 1).head(rows - 1);
  const Eigen::Index diagonal = std::min(rows, cols);
  for (Eigen::Index a = 0; a < diagonal; ++a)
    out(a, a) = (add_index_on_diagonal ? static_cast<double>(a + 1) : 0.0) + diagonal_value;
}

}  // namespace

PaperLinearSystem::PaperLinearSystem(int m, int n) : LinearProblem(checked(m, "m"), checked(n, "n")) {}

// Each of P, Ṗ, q, q̇ takes sin t and cos t once (one sincos call after GCC
// fuses the pair), not once per use: the same values, bit for bit.
void PaperLinearSystem::P(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  const double s = std::sin(t), c = std::cos(t);
  fill(s, c, s, out, true);
}

void PaperLinearSystem::P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  const double s = std::sin(t), c = std::cos(t);
  fill(c, -s, c, out, false);
}

void PaperLinearSystem::q(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  // a = i + 1 is odd when i is even.
  const double s = std::sin(t), c = std::cos(t);
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = i % 2 == 0 ? c : s;
}

void PaperLinearSystem::q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  const double s = std::sin(t), c = std::cos(t);
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = i % 2 == 0 ? -s : c;
}

}  // namespace tvsolve
