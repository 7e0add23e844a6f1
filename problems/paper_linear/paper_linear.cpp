#include "tvsolve/problems/paper_linear.hpp"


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
void fill(double diagonal_value, double lower, double upper, Eigen::Ref<Eigen::MatrixXd> out,
          bool add_index_on_diagonal) {
  for (Eigen::Index b = 0; b < out.cols(); ++b)
    for (Eigen::Index a = 0; a < out.rows(); ++a) {
      if (a == b)
        out(a, b) = (add_index_on_diagonal ? static_cast<double>(a + 1) : 0.0) + diagonal_value;
      else
        out(a, b) = (a > b ? lower : upper) / static_cast<double>(a - b);
    }
}

}  // namespace

PaperLinearSystem::PaperLinearSystem(int m, int n) : LinearProblem(checked(m, "m"), checked(n, "n")) {}

void PaperLinearSystem::P(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  fill(std::sin(t), std::cos(t), std::sin(t), out, true);
}

void PaperLinearSystem::P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  fill(std::cos(t), -std::sin(t), std::cos(t), out, false);
}

void PaperLinearSystem::q(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  // a = i + 1 is odd when i is even.
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = i % 2 == 0 ? std::cos(t) : std::sin(t);
}

void PaperLinearSystem::q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = i % 2 == 0 ? -std::sin(t) : std::cos(t);
}

}  // namespace tvsolve
