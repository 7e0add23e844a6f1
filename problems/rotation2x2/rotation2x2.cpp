#include "tvsolve/problems/rotation2x2.hpp"

#include <cmath>

namespace tvsolve {

void Rotation2x2::P(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  const double s = std::sin(t), c = std::cos(t);
  out << s, c, -c, s;
}

void Rotation2x2::P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  const double s = std::sin(t), c = std::cos(t);
  out << c, -s, s, c;
}

void Rotation2x2::q(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  out << std::sin(2 * t), std::cos(2 * t);
}

void Rotation2x2::q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  out << 2 * std::cos(2 * t), -2 * std::sin(2 * t);
}

Eigen::VectorXd Rotation2x2::exact_solution(double t) const {
  Eigen::VectorXd x(2);
  x << -std::cos(3 * t), std::sin(3 * t);
  return x;
}

}  // namespace tvsolve
