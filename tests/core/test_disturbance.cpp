// Disturbance models: values, parsing, and counter-based determinism.
#include "tvsolve/disturbance.hpp"
#include "core_plugins.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace tvsolve;

namespace {

const Plugins& core() { return tvsolve_core_test::core_plugins(); }
Eigen::VectorXd at(const Disturbance& d, long k, double t, int m = 4) {
  Eigen::VectorXd w(m);
  d.evaluate(k, t, w);
  return w;
}
}  // namespace

TEST_CASE("deterministic models give their formula in every component", "[disturbance]") {
  CHECK(at(*core().disturbance("zero", 1), 3, 0.3).isZero());
  CHECK(at(*core().disturbance("constant:200", 1), 3, 0.3).isApproxToConstant(200));
  CHECK(at(*core().disturbance("linear:200,200", 1), 3, 0.5).isApproxToConstant(300));
  CHECK(at(*core().disturbance("harmonic:2,0.25", 1), 3, 1.0).isApproxToConstant(2.0));
  const auto sum = core().disturbance_sum({"constant:1", "linear:2,3"}, 1);
  CHECK(at(*sum, 0, 2.0).isApproxToConstant(1 + 2 * 2 + 3));
  CHECK(sum->describe() == "constant:1 + linear:2,3");
}

TEST_CASE("uniform noise stays in its interval and fills it", "[disturbance]") {
  const auto d = core().disturbance("uniform:200,2", 7);
  double lo = 1e9, hi = -1e9, mean = 0;
  const int samples = 20000;
  for (long k = 0; k < samples / 4; ++k) {
    const Eigen::VectorXd w = at(*d, k, 0.01 * k);
    lo = std::min(lo, w.minCoeff());
    hi = std::max(hi, w.maxCoeff());
    mean += w.sum();
  }
  mean /= samples;
  CHECK(lo >= 198.0);
  CHECK(hi <= 202.0);
  CHECK(lo < 198.01);
  CHECK(hi > 201.99);
  CHECK(mean == Approx(200.0).margin(0.05));
}

TEST_CASE("gaussian noise has its mean and sigma", "[disturbance]") {
  const auto d = core().disturbance("gaussian:1,3", 11);
  double sum = 0, sq = 0;
  const int n = 40000;
  for (long k = 0; k < n / 4; ++k) {
    const Eigen::VectorXd w = at(*d, k, 0.0);
    sum += w.sum();
    sq += w.squaredNorm();
  }
  const double mean = sum / n, var = sq / n - mean * mean;
  CHECK(mean == Approx(1.0).margin(0.06));
  CHECK(std::sqrt(var) == Approx(3.0).epsilon(0.03));
}

TEST_CASE("random values are a pure function of seed, sample and component", "[disturbance]") {
  const auto a = core().disturbance("uniform:0,1", 42);
  const auto b = core().disturbance("uniform:0,1", 42);
  const auto c = core().disturbance("uniform:0,1", 43);
  // Drawn in a different order, the same sample gives the same value.
  const Eigen::VectorXd late = at(*a, 1000, 10.0);
  at(*b, 5, 0.05);
  CHECK((at(*b, 1000, 10.0).array() == late.array()).all());
  CHECK((at(*c, 1000, 10.0).array() != late.array()).all());
  // Two random terms of one sum are independent streams.
  const auto sum = core().disturbance_sum({"uniform:0,1", "uniform:0,1"}, 42);
  CHECK(!(at(*sum, 3, 0.0).array() == 2 * at(*a, 3, 0.0).array()).all());
}

TEST_CASE("bad noise specs are refused with a message", "[disturbance][bad-input]") {
  CHECK_THROWS_WITH(core().disturbance("constant", 1), Catch::Contains("takes 1 value(s), got 0"));
  CHECK_THROWS_WITH(core().disturbance("linear:1", 1), Catch::Contains("takes 2 value(s), got 1"));
  CHECK_THROWS_WITH(core().disturbance("uniform:0,-1", 1), Catch::Contains("half_width = -1 is outside [0, inf)"));
  CHECK_THROWS_WITH(core().disturbance("constant:abc", 1), Catch::Contains("is not a number"));
  CHECK_THROWS_WITH(core().disturbance("pink:1", 1), Catch::Contains("unknown noise 'pink'"));
}
