// Disturbance models: values, parsing, and counter-based determinism.
#include "tvsolve/disturbance.hpp"
#include "core_plugins.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>
#include <algorithm>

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

// Literal draws, computed once from this code (which pairs counter rows 2k and 2k + 1 for
// sample k): a change to how draws are made changes a run's noise, which no statistical
// test sees as surely. k >= 1 on purpose: at k = 0 many wrong row pairings agree.
TEST_CASE("gaussian draws are pinned at several seeds, samples and components", "[disturbance]") {
  struct Draw {
    std::uint64_t seed;
    long k;
    int i;
    double value;
  };
  const Draw draws[] = {
      {1, 1, 0, 0x1.102216ee9e5eep+0},         {1, 1, 3, -0x1.aac7f2c0b8492p-1},
      {1, 2, 0, 0x1.721c1c5ddc0b4p-2},         {1, 2, 3, 0x1.d102691251243p-1},
      {1, 1000, 0, -0x1.9ed4fa93e3928p-2},     {1, 1000, 3, 0x1.649366661452ep-1},
      {42, 1, 0, 0x1.a4cc47d1d8aa1p-4},        {42, 1, 3, 0x1.20a52a017b206p-2},
      {42, 2, 0, -0x1.4571ca48b3668p-1},       {42, 2, 3, 0x1.c341ef4c6f08ap-3},
      {42, 1000, 0, -0x1.f4e7778449529p-2},    {42, 1000, 3, 0x1.9dc73f54d9092p-1},
      {~0ull, 1, 0, -0x1.2da318a9758fcp+0},    {~0ull, 1, 3, 0x1.e500e883a066cp-2},
      {~0ull, 2, 0, 0x1.2aa17b3d045c5p+0},     {~0ull, 2, 3, 0x1.4157048b15852p-3},
      {~0ull, 1000, 0, 0x1.a9c4ca6fbfb3bp+0},  {~0ull, 1000, 3, -0x1.5425150152041p-1}};
  for (const Draw& d : draws) {
    INFO("seed " << d.seed << ", k " << d.k << ", i " << d.i);
    CHECK(counter_normal(d.seed, static_cast<std::uint64_t>(d.k), static_cast<std::uint64_t>(d.i)) ==
          d.value);
    // The model draws component i of sample k from the same counter.
    CHECK(at(*make_gaussian_disturbance(0.0, 1.0, d.seed), d.k, 0.0)[d.i] == d.value);
  }
}

// Independence across samples: for every pair of samples k < l <= 9, the draws over 20 000
// components fall into the 4 x 4 quartile cells of two independent standard normals
// (a chi-square test, 9 degrees of freedom). Linear correlation cannot see the likely
// faults: two samples sharing one uniform row share an angle in one and a radius in the
// other, which are uncorrelated but far from independent (chi-square in the hundreds; the
// worst independent pair here is 28, and 50 has a chance of about 1e-7).
TEST_CASE("gaussian draws of different samples are independent", "[disturbance]") {
  const double q = 0.6744897501960817;  // the upper quartile of N(0, 1)
  auto cell = [q](double x) { return x < -q ? 0 : x < 0 ? 1 : x < q ? 2 : 3; };
  const int n = 20000, samples = 10;
  std::vector<Eigen::VectorXd> draws(samples, Eigen::VectorXd(n));
  for (int k = 0; k < samples; ++k)
    for (int i = 0; i < n; ++i)
      draws[k][i] = counter_normal(5, static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(i));
  for (int k = 0; k < samples; ++k) {
    // Each sample alone is N(0, 1) by quartiles (3 degrees of freedom).
    double count[4] = {};
    for (int i = 0; i < n; ++i) ++count[cell(draws[k][i])];
    double chi = 0;
    for (double c : count) chi += (c - n / 4.0) * (c - n / 4.0) / (n / 4.0);
    INFO("sample " << k);
    CHECK(chi < 30);
    for (int l = k + 1; l < samples; ++l) {
      double table[4][4] = {};
      for (int i = 0; i < n; ++i) ++table[cell(draws[k][i])][cell(draws[l][i])];
      double pair = 0;
      for (const auto& row : table)
        for (double c : row) pair += (c - n / 16.0) * (c - n / 16.0) / (n / 16.0);
      INFO("samples " << k << " and " << l);
      CHECK(pair < 50);
    }
  }
  // No value is drawn twice, in one sample or across samples.
  std::vector<double> all;
  for (const Eigen::VectorXd& d : draws) all.insert(all.end(), d.data(), d.data() + n);
  std::sort(all.begin(), all.end());
  CHECK(std::adjacent_find(all.begin(), all.end()) == all.end());
}

TEST_CASE("bad noise specs are refused with a message", "[disturbance][bad-input]") {
  CHECK_THROWS_WITH(core().disturbance("constant", 1), Catch::Contains("takes 1 value(s), got 0"));
  CHECK_THROWS_WITH(core().disturbance("linear:1", 1), Catch::Contains("takes 2 value(s), got 1"));
  // Too many values as well as too few: a spec's values are its parameters in order.
  CHECK_THROWS_WITH(core().disturbance("constant:1,2", 1), Catch::Contains("takes 1 value(s), got 2"));
  CHECK_THROWS_WITH(core().disturbance("zero:0", 1), Catch::Contains("takes 0 value(s), got 1"));
  CHECK_THROWS_WITH(core().disturbance("uniform:0,-1", 1), Catch::Contains("half_width = -1 is outside [0, inf)"));
  CHECK_THROWS_WITH(core().disturbance("constant:abc", 1), Catch::Contains("is not a number"));
  CHECK_THROWS_WITH(core().disturbance("pink:1", 1), Catch::Contains("unknown noise 'pink'"));
}
