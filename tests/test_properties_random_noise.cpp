// Property 4: bounded random noise, over 100 seeds (each seed its own
// random-smooth system and its own noise draw). By superposition
// ‖e_k‖ ≤ ‖e_k(noise-free)‖ + ‖e_k(noise response)‖, so every bound below is
// checked as MSSRE ≤ MSSRE(noise-free) + bound on the response (docs/theory.md §5).
//
// - seed 000 Theorem 4 (MNI, 0 < ϑ < 1): 2m·sup|δ|/ϑ with δ = Δω the injected term;
// - the sharp first-order bound derived in docs/theory.md: √m·Δ·L1(a1, a2)·h, with h
//   the noise's half-width and L1 the ℓ1 norm of the impulse response from the
//   injected term to e (L1 = 2 for MNI with 0 < ϑ ≤ 1);
// - seed 001 Theorem 3, 2m·sup|χ|/(1 − ‖G‖₂): ‖G‖₂ = √(1 + ρ²) > 1, so the bound is
//   negative and cannot hold; read with the spectral radius ρ(G) instead of ‖G‖₂ it
//   still fails near the a1 = 0 edge of the stable region.
#include "test_properties_common.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve_properties;

namespace {

const double kDt = 0.01, kTf = 10.0;
const int kSeeds = 100;

// ℓ1 norm of g, the response of e_{k+1} to the injected term's increments, from
// e_{k+1} = (2 − a1 − a2) e_k − (1 − a1) e_{k−1} − (d_k − d_{k−1}).
double l1_gain(double a1, double a2) {
  const double alpha = 2 - a1 - a2, beta = 1 - a1;
  double h_prev = 0.0, h = 1.0, sum = 1.0;  // g_0 = h_0 = 1
  for (int j = 1; j < 200000; ++j) {
    const double h_next = alpha * h - beta * h_prev;
    sum += std::abs(h_next - h);
    h_prev = h;
    h = h_next;
  }
  return sum;
}

// Seed 001's G = [a1/(a1 + a2), 0; 1, 0].
Eigen::Matrix2d paper_G(double a1, double a2) {
  Eigen::Matrix2d G;
  G << a1 / (a1 + a2), 0.0, 1.0, 0.0;
  return G;
}

struct Measured {
  double worst_ratio = 0.0;  // max over seeds of (MSSRE − MSSRE noise-free) / bound
  bool all_hold = true;
};

// Runs `rule` on the 100 seeds under uniform noise (center, half_width) and
// compares with bound(m, sup|ω|).
template <class Bound>
Measured over_seeds(const Rule& rule, double center, double half_width, Bound bound) {
  Measured out;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto problem = random_system(seed);
    tvsolve::StudyCase c = study(rule, kDt, kTf);
    const double quiet = tvsolve::run_steady_state(tvsolve::builtin_plugins(), *problem, c).mssre;
    c.seed = static_cast<std::uint64_t>(seed);
    c.noise = {"uniform:" + std::to_string(center) + "," + std::to_string(half_width)};
    const tvsolve::Summary s = tvsolve::run_steady_state(tvsolve::builtin_plugins(), *problem, c);
    const double b = bound(problem->rows(), std::abs(center) + half_width);
    out.all_hold = out.all_hold && s.status == tvsolve::RunStatus::Completed && s.mssre <= quiet + b;
    out.worst_ratio = std::max(out.worst_ratio, (s.mssre - quiet) / b);
  }
  return out;
}

}  // namespace

TEST_CASE("seed 000 Theorem 4 holds for MNI over 100 seeds", "[property][noise][random]") {
  for (double theta : {0.25, 0.75})
    for (double center : {0.0, 200.0}) {
      const Rule rule = mni(theta);
      const Measured m = over_seeds(rule, center, 2.0, [&](int rows, double sup) {
        return 2.0 * rows * kDt * sup / theta;
      });
      INFO(rule.label << ", noise uniform:" << center << ",2: worst MSSRE / bound = " << m.worst_ratio);
      CHECK(m.all_hold);
      CHECK(m.worst_ratio < 1.0);
    }
}

TEST_CASE("the derived bound sqrt(m)*dt*L1*h holds over 100 seeds", "[property][noise][random]") {
  CHECK(l1_gain(1.0, 0.25) == Approx(2.0));  // MNI: 1 + ϑ Σ (1 − ϑ)^j
  const Rule rules[] = {mni(0.25), nsn(0.7, 0.3), nsn(1.5, 0.8), nsn(0.05, 2.0), nsn(1.0, 1.5)};
  for (const Rule& rule : rules) {
    const double a1 = rule.gains.get_double("a1", 1.0), a2 = rule.divisor;
    const double L1 = l1_gain(a1, a2);
    const Measured m = over_seeds(rule, 200.0, 2.0, [&](int rows, double) {
      return std::sqrt(rows) * kDt * L1 * 2.0;
    });
    INFO(rule.label << ": L1 = " << L1 << ", worst MSSRE / bound = " << m.worst_ratio);
    CHECK(m.all_hold);
  }
}

TEST_CASE("seed 001 Theorem 3 does not hold: its bound is negative, and with rho(G) too small",
          "[property][noise][random]") {
  for (const auto& [a1, a2] : {std::pair<double, double>{0.7, 0.3}, {1.5, 0.8}, {0.05, 2.0}}) {
    const Eigen::Matrix2d G = paper_G(a1, a2);
    const double norm = Eigen::JacobiSVD<Eigen::Matrix2d>(G).singularValues()(0);
    CHECK(norm == Approx(std::sqrt(1.0 + G(0, 0) * G(0, 0))));
    CHECK(1.0 - norm < 0.0);  // the bound's denominator
  }
  // ρ(G) = a1/(a1 + a2) in place of ‖G‖₂, with a zero-mean noise (sup|χ| = h):
  const double a1 = 0.05, a2 = 2.0, rho = a1 / (a1 + a2);
  const Measured m = over_seeds(nsn(a1, a2), 0.0, 2.0, [&](int rows, double sup) {
    return 2.0 * rows * kDt * sup / (1.0 - rho);
  });
  INFO("worst MSSRE / bound with rho(G) = " << m.worst_ratio);
  CHECK_FALSE(m.all_hold);
  CHECK(m.worst_ratio > 1.5);
}
