// One conformance suite run over every backend in the registry (SUNDIALS'
// lesson): a backend registered in builtin_backends() is tested here without
// a line of its own. Exact backends must return J⁺ r; the others
// (exact() == false: damped least squares) their closed form
// Jᵀ (J Jᵀ + λ² I)⁻¹ r. References come from Eigen's JacobiSVD.
#include "tvsolve/builtin.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using tvsolve::Config;
using tvsolve::FactorStatus;
using tvsolve::PseudoInverse;

// Every backend gets it; only the damped ones read it. Large enough that the
// damped answer differs visibly from J⁺ r, and that the damped system's
// condition (σ_max² + λ²) / λ² stays near 1e3, so its closed form is checked
// to kTight.
constexpr double kDamping = 0.1;
constexpr double kTight = 1e-10;

struct Shape {
  int rows;
  int cols;
};

std::vector<std::string> backend_names() { return tvsolve::builtin_plugins().backends.names(); }

std::unique_ptr<PseudoInverse> make_backend(const std::string& name, Config config = {}) {
  // Every backend whose schema has a damping gets the same one.
  if (tvsolve::builtin_plugins().backends.schema(name).find("damping")) config.set("damping", kDamping);
  return tvsolve::builtin_plugins().backends.create(name, config);
}

MatrixXd gaussian(int rows, int cols, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  MatrixXd out(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) out(i, j) = normal(rng);
  return out;
}

VectorXd random_vector(int size, std::mt19937_64& rng) { return gaussian(size, 1, rng); }

// The first `cols` columns of Q from the QR of a Gaussian matrix.
MatrixXd random_orthonormal(int rows, int cols, std::mt19937_64& rng) {
  Eigen::HouseholderQR<MatrixXd> qr(gaussian(rows, cols, rng));
  return qr.householderQ() * MatrixXd::Identity(rows, cols);
}

// U diag(s) Vᵀ with random orthonormal U (m × k) and V (n × k), k = s.size().
MatrixXd with_singular_values(int rows, int cols, const VectorXd& s, std::mt19937_64& rng) {
  const int k = static_cast<int>(s.size());
  return random_orthonormal(rows, k, rng) * s.asDiagonal() *
         random_orthonormal(cols, k, rng).transpose();
}

// Full rank, singular values in [1, 4]: cond ≤ 4 keeps even the normal
// equations within ~1e-15, so kTight tests the algorithm, not the luck of a seed.
MatrixXd well_conditioned(int rows, int cols, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> spread(1.0, 4.0);
  VectorXd s(std::min(rows, cols));
  for (Eigen::Index i = 0; i < s.size(); ++i) s(i) = spread(rng);
  return with_singular_values(rows, cols, s, rng);
}

// A product of thin Gaussian factors: rank exactly `rank`.
MatrixXd rank_deficient(int rows, int cols, int rank, std::mt19937_64& rng) {
  return gaussian(rows, rank, rng) * gaussian(rank, cols, rng);
}

// What a backend must return, from a JacobiSVD of J.
struct Reference {
  VectorXd dx;
  MatrixXd null_space;  // orthonormal basis of null(J), at JacobiSVD's default threshold
};

// `rank` is where J⁺ truncates: below min(m, n) for rank-deficient J and for
// tests that set rank_tolerance.
Reference reference(const MatrixXd& J, const VectorXd& r, int rank, bool exact) {
  Eigen::JacobiSVD<MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const MatrixXd& U = svd.matrixU();
  const MatrixXd& V = svd.matrixV();
  const VectorXd& s = svd.singularValues();
  Reference out;
  if (exact) {
    // The explicit pseudo-inverse, as MATLAB's pinv forms it.
    const MatrixXd pinv = V.leftCols(rank) * s.head(rank).cwiseInverse().asDiagonal() *
                          U.leftCols(rank).transpose();
    out.dx = pinv * r;
  } else {
    // Jᵀ (J Jᵀ + λ² I)⁻¹ r = V diag(σ / (σ² + λ²)) Uᵀ r, stable for any shape.
    const Eigen::Index k = s.size();
    const VectorXd filter = s.array() / (s.array().square() + kDamping * kDamping);
    out.dx = V.leftCols(k) * filter.asDiagonal() * (U.leftCols(k).transpose() * r);
  }
  out.null_space = V.rightCols(J.cols() - svd.rank());
  return out;
}

double relative_error(const VectorXd& value, const VectorXd& expected) {
  return (value - expected).norm() / std::max(expected.norm(), std::numeric_limits<double>::min());
}

// Factorizes J, solves for a random r, and checks the status and dx: equal
// to the reference, orthogonal to null(J) (minimum norm for J⁺; in the row
// space of J for damped backends), and for exact backends a least-squares
// solution, Jᵀ (J dx − r) = 0. `rank` is where the reference J⁺ truncates.
void check_solve(PseudoInverse& backend, const MatrixXd& J, int rank, std::mt19937_64& rng,
                     double tolerance = kTight) {
  INFO(backend.name() << " on " << J.rows() << " x " << J.cols() << " of rank " << rank);
  const VectorXd r = random_vector(static_cast<int>(J.rows()), rng);
  const Reference expected = reference(J, r, rank, backend.exact());

  REQUIRE(backend.factorize(J) == FactorStatus::Ok);
  REQUIRE(backend.status() == FactorStatus::Ok);
  VectorXd dx = VectorXd::Constant(J.cols(), 7.0);  // solve must overwrite it
  backend.solve(r, dx);

  CHECK(relative_error(dx, expected.dx) < tolerance);
  CHECK((expected.null_space.transpose() * dx).norm() <= tolerance * dx.norm());
  if (backend.exact()) {
    const double scale = J.norm() * (J.norm() * dx.norm() + r.norm());
    CHECK((J.transpose() * (J * dx - r)).norm() <= tolerance * scale);
  }
}

}  // namespace

TEST_CASE("backends: each registered name makes a backend of that name") {
  const auto names = backend_names();
  REQUIRE_FALSE(names.empty());
  for (const std::string& name : names) {
    INFO(name);
    CHECK_FALSE(tvsolve::builtin_plugins().backends.description(name).empty());
    const auto backend = make_backend(name);
    CHECK(backend->name() == name);
    CHECK(backend->status() == FactorStatus::NotFactorized);
    CHECK(backend->rank() == 0);
  }
}

TEST_CASE("backends: full row rank underdetermined J, J dx = r with minimum norm") {
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    std::mt19937_64 rng(101);
    const auto backend = make_backend(name);
    for (const Shape shape : {Shape{10, 11}, Shape{3, 6}, Shape{3, 7}}) {
      const MatrixXd J = well_conditioned(shape.rows, shape.cols, rng);
      check_solve(*backend, J, shape.rows, rng);
      CHECK(backend->rank() == shape.rows);
      CHECK(backend->message().empty());
      if (backend->exact()) {
        // Full row rank: the least-squares solution solves J dx = r.
        const VectorXd r = random_vector(shape.rows, rng);
        VectorXd dx(shape.cols);
        backend->solve(r, dx);
        CHECK((J * dx - r).norm() <= kTight * r.norm());
      }
    }
  }
}

TEST_CASE("backends: square J") {
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    std::mt19937_64 rng(202);
    const auto backend = make_backend(name);
    for (const Shape shape : {Shape{6, 6}, Shape{1, 1}}) {
      check_solve(*backend, well_conditioned(shape.rows, shape.cols, rng), shape.rows, rng);
      CHECK(backend->rank() == shape.rows);
    }
  }
}

TEST_CASE("backends: overdetermined full column rank J gives the least-squares solution") {
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    std::mt19937_64 rng(303);
    const auto backend = make_backend(name);
    for (const Shape shape : {Shape{12, 5}, Shape{7, 3}}) {
      check_solve(*backend, well_conditioned(shape.rows, shape.cols, rng), shape.cols, rng);
      CHECK(backend->rank() == shape.cols);
    }
  }
}

TEST_CASE("backends: rank-deficient J gives the minimum-norm least-squares solution") {
  struct Case {
    Shape shape;
    int rank;
  };
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    std::mt19937_64 rng(404);
    const auto backend = make_backend(name);
    for (const Case c : {Case{{8, 10}, 5}, Case{{10, 8}, 5}, Case{{6, 6}, 3}, Case{{12, 5}, 2},
                         Case{{3, 7}, 1}}) {
      const MatrixXd J = rank_deficient(c.shape.rows, c.shape.cols, c.rank, rng);
      check_solve(*backend, J, c.rank, rng);
      CHECK(backend->rank() == c.rank);
    }
  }
}

TEST_CASE("backends: rank() is right on many random rank-deficient J") {
  // Rare J fool cheap checks (a Cholesky diagonal ratio passed about 1 in
  // 3000 of these), so many are tried; each takes microseconds.
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make_backend(name);
    std::mt19937_64 rng(4242);
    std::uniform_int_distribution<int> size(2, 15);
    int wrong = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      const int rows = size(rng), cols = size(rng);
      const int rank = std::uniform_int_distribution<int>(1, std::min(rows, cols) - 1)(rng);
      backend->factorize(rank_deficient(rows, cols, rank, rng));
      if (backend->rank() != rank) ++wrong;
    }
    CHECK(wrong == 0);
  }
}

TEST_CASE("backends: rank_tolerance decides which singular values count") {
  // σ = 1e-5 is above the default threshold and below 1e-3 · σ_max.
  std::mt19937_64 rng(505);
  const MatrixXd J = with_singular_values(4, 6, (VectorXd(3) << 2.0, 0.5, 1e-5).finished(), rng);
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto by_default = make_backend(name);
    REQUIRE(by_default->factorize(J) == FactorStatus::Ok);
    CHECK(by_default->rank() == 3);

    const auto truncating = make_backend(name, Config().set("rank_tolerance", 1e-3));
    // Truncating a QR instead of the SVD drops a slightly different rank-2
    // part, O(1e-5 / 0.5²) away; keeping σ = 1e-5 would be 1e5 away.
    check_solve(*truncating, J, 2, rng, 1e-3);
    CHECK(truncating->rank() == 2);
  }
}

TEST_CASE("backends: ill-conditioned J (singular values down to 1e-9)") {
  std::mt19937_64 rng(606);
  VectorXd spread(6);
  spread << 1.0, 1e-2, 1e-4, 1e-6, 1e-8, 1e-9;
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make_backend(name);
    for (const Shape shape : {Shape{6, 8}, Shape{8, 6}}) {
      const MatrixXd J = with_singular_values(shape.rows, shape.cols, spread, rng);
      // A backward-stable solve loses about cond · eps = 1e-7 of J⁺ r; the
      // normal equations alone would lose all of it (cond² · eps ≈ 100).
      // The damped system has cond ≈ 1 / λ² and keeps kTight.
      check_solve(*backend, J, 6, rng, backend->exact() ? 1e-5 : kTight);
      INFO(backend->message());
      // The damped rank comes from J Jᵀ, which cannot see σ = 1e-9 (docs/backends.md).
      if (backend->exact()) CHECK(backend->rank() == 6);
      if (name == "cholesky") CHECK(backend->message().find("used cod") != std::string::npos);
    }
  }
}

TEST_CASE("backends: cholesky keeps its fast path only while J is well conditioned") {
  std::mt19937_64 rng(707);
  const auto backend = make_backend("cholesky");
  check_solve(*backend, well_conditioned(10, 11, rng), 10, rng);
  CHECK(backend->message().empty());

  // cond 1e7: J Jᵀ (cond 1e14) still factors, and its diagonal gives the
  // estimate that exceeds max_condition = 1e4.
  const VectorXd spread = (VectorXd(3) << 1.0, 1e-3, 1e-7).finished();
  check_solve(*backend, with_singular_values(3, 6, spread, rng), 3, rng, 1e-6);
  INFO(backend->message());
  CHECK(backend->message().find("ill-conditioned (estimated cond") != std::string::npos);
  CHECK(backend->message().find("> 10000), used cod") != std::string::npos);

  // Rank-deficient: the factorization fails or reveals a huge condition.
  check_solve(*backend, rank_deficient(8, 10, 5, rng), 5, rng);
  CHECK(backend->message().find("used cod") != std::string::npos);

  // Back to the fast path, and the message says nothing again.
  check_solve(*backend, well_conditioned(12, 5, rng), 5, rng);
  CHECK(backend->message().empty());
}

TEST_CASE("backends: a non-finite J is refused with NonFinite") {
  std::mt19937_64 rng(808);
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make_backend(name);
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()}) {
      MatrixXd J = well_conditioned(3, 6, rng);
      J(1, 2) = bad;
      CHECK(backend->factorize(J) == FactorStatus::NonFinite);
      CHECK(backend->status() == FactorStatus::NonFinite);
      CHECK(backend->rank() == 0);
      CHECK(backend->message().find(name) != std::string::npos);
      CHECK(backend->message().find("non-finite") != std::string::npos);
      // There is no answer: solve says so with NaN instead of a plausible step.
      VectorXd dx = VectorXd::Zero(6);
      backend->solve(random_vector(3, rng), dx);
      CHECK(dx.array().isNaN().all());
    }
  }
}

TEST_CASE("backends: a zero J has rank 0, status Singular and dx = 0") {
  std::mt19937_64 rng(909);
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make_backend(name);
    for (const Shape shape : {Shape{3, 6}, Shape{12, 5}, Shape{1, 1}}) {
      INFO(shape.rows << " x " << shape.cols);
      CHECK(backend->factorize(MatrixXd::Zero(shape.rows, shape.cols)) == FactorStatus::Singular);
      CHECK(backend->rank() == 0);
      VectorXd dx = VectorXd::Constant(shape.cols, 7.0);
      backend->solve(random_vector(shape.rows, rng), dx);
      CHECK(dx.isZero(0.0));
    }
  }
}

TEST_CASE("backends: a sparse J is solved or refused as Unsupported with a message") {
  std::mt19937_64 rng(1010);
  const MatrixXd J = well_conditioned(10, 11, rng);
  const Eigen::SparseMatrix<double> sparse_J = J.sparseView();
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make_backend(name);
    backend->analyze(sparse_J);
    const FactorStatus status = backend->factorize(sparse_J);
    if (status == FactorStatus::Unsupported) {
      CHECK(backend->status() == FactorStatus::Unsupported);
      CHECK(backend->message().find(name) != std::string::npos);
      CHECK(backend->rank() == 0);
    } else {
      REQUIRE(status == FactorStatus::Ok);
      const VectorXd r = random_vector(10, rng);
      VectorXd dx(11);
      backend->solve(r, dx);
      CHECK(relative_error(dx, reference(J, r, 10, backend->exact()).dx) < kTight);
    }
  }
}

TEST_CASE("backends: one object re-factorizes J of changing sizes and serves several solves") {
  struct Case {
    Shape shape;
    int rank;
  };
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    std::mt19937_64 rng(1111);
    const auto backend = make_backend(name);
    for (const Case c : {Case{{10, 11}, 10}, Case{{12, 5}, 5}, Case{{3, 6}, 3}, Case{{1, 1}, 1},
                         Case{{6, 6}, 3}, Case{{7, 3}, 3}, Case{{10, 11}, 10}}) {
      const MatrixXd J = c.rank == std::min(c.shape.rows, c.shape.cols)
                             ? well_conditioned(c.shape.rows, c.shape.cols, rng)
                             : rank_deficient(c.shape.rows, c.shape.cols, c.rank, rng);
      check_solve(*backend, J, c.rank, rng);
      // One factorization, a second right-hand side (the setup/solve split).
      const VectorXd r = random_vector(c.shape.rows, rng);
      VectorXd dx(c.shape.cols);
      backend->solve(r, dx);
      CHECK(relative_error(dx, reference(J, r, c.rank, backend->exact()).dx) < kTight);
    }
  }
}

TEST_CASE("backends: solve refuses vectors of the wrong size") {
  std::mt19937_64 rng(1212);
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make_backend(name);
    REQUIRE(backend->factorize(well_conditioned(3, 6, rng)) == FactorStatus::Ok);
    VectorXd dx(6), short_dx(5);
    CHECK_THROWS_AS(backend->solve(VectorXd::Zero(4), dx), std::invalid_argument);
    CHECK_THROWS_AS(backend->solve(VectorXd::Zero(3), short_dx), std::invalid_argument);
  }
}

TEST_CASE("backends: invalid options are refused when the backend is made") {
  for (const std::string& name : backend_names()) {
    INFO(name);
    CHECK_THROWS_AS(make_backend(name, Config().set("rank_tolerance", 2.0)), std::invalid_argument);
  }
}

TEST_CASE("PseudoInverseOptions::IsValid names the bad field and its value") {
  std::string why;
  CHECK(tvsolve::PseudoInverseOptions{}.IsValid(&why));

  tvsolve::PseudoInverseOptions options;
  options.rank_tolerance = 0.0;
  CHECK(options.IsValid(nullptr));

  const auto refused = [&why](const tvsolve::PseudoInverseOptions& o, const std::string& text) {
    why.clear();
    const bool valid = o.IsValid(&why);
    INFO(why);
    return !valid && why.find(text) != std::string::npos;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  options = {};
  options.rank_tolerance = 1.0;
  CHECK(refused(options, "rank_tolerance"));
  options.rank_tolerance = nan;
  CHECK(refused(options, "rank_tolerance"));
  options = {};
  options.damping = -0.5;
  CHECK(refused(options, "damping"));
  CHECK(why.find("-0.5") != std::string::npos);
  options.damping = std::numeric_limits<double>::infinity();
  CHECK(refused(options, "damping"));
  options = {};
  options.max_condition = 1.0;
  CHECK(refused(options, "max_condition"));
  options.max_condition = nan;
  CHECK(refused(options, "max_condition"));
  CHECK_FALSE(options.IsValid(nullptr));
}

TEST_CASE("to_string(FactorStatus) names each status differently") {
  const std::vector<std::string> names = {
      tvsolve::to_string(FactorStatus::Ok), tvsolve::to_string(FactorStatus::NotFactorized),
      tvsolve::to_string(FactorStatus::Singular), tvsolve::to_string(FactorStatus::NonFinite),
      tvsolve::to_string(FactorStatus::Unsupported)};
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j) CHECK(names[i] != names[j]);
}
