// One conformance suite run over every backend in the registry (SUNDIALS'
// lesson): a backend registered in builtin_backends() is tested here without
// a line of its own. Exact backends must return J⁺ r; the others
// (exact() == false: damped least squares) their closed form
// Jᵀ (J Jᵀ + λ² I)⁻¹ r. References come from Eigen's JacobiSVD.
//
// What a backend promises decides what is asked of it: a rank-revealing one
// (the dense backends) answers rank-deficient J with J⁺ r; one that is not
// (spqr, cholmod, cg) must refuse such a J — a non-Ok status with a message,
// or a solve that does not converge — or still answer it exactly, never
// return a wrong step as right. Iterative backends (cg) are run at a tight
// tolerance and report no rank. Every backend is also given sparse J, and
// agrees with cod on them.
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

const tvsolve::BackendRegistry& registry() { return tvsolve::builtin_plugins().backends; }

// Every registered backend; one whose damping is 0 by default (cholmod) a
// second time, as "NAME:undamped", so that both its exact answer and its
// damped closed form are checked.
std::vector<std::string> backend_names() {
  std::vector<std::string> out;
  for (const std::string& name : registry().names()) {
    // The suite gives dense J of every shape. `petsc` refuses a dense J (accepts) and
    // serves sparse J with m <= n: test_petsc_backend.cpp and tests/mpi hold it to cholmod.
    if (!registry().create(name, {})->accepts(tvsolve::JacobianStorage::Dense, 3, 5, nullptr))
      continue;
    out.push_back(name);
    const tvsolve::Setting* damping = registry().schema(name).find("damping");
    if (damping && tvsolve::parse_double(damping->default_text, "damping") == 0.0)
      out.push_back(name + ":undamped");
  }
  return out;
}

std::string base_name(const std::string& label) { return label.substr(0, label.find(':')); }

// The backends that take each setting: rank_tolerance is a dense backend's.
bool has_setting(const std::string& label, const std::string& key) {
  return registry().schema(base_name(label)).find(key) != nullptr;
}

std::unique_ptr<PseudoInverse> make_backend(const std::string& label, Config config = {}) {
  // Every backend whose schema has a damping gets the same one (the
  // undamped variants 0), and every iterative one a tolerance tight enough
  // for kTight.
  const bool undamped = label.find(":undamped") != std::string::npos;
  if (has_setting(label, "damping") && !config.has("damping"))
    config.set("damping", undamped ? 0.0 : kDamping);
  if (has_setting(label, "tolerance") && !config.has("tolerance")) config.set("tolerance", 1e-14);
  if (has_setting(label, "max_iterations") && !config.has("max_iterations"))
    config.set("max_iterations", 2000);
  return registry().create(base_name(label), config);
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
// A backend that is not rank-revealing may refuse a J it cannot answer
// (rank-deficient, ill-conditioned): then factorize says so, or the
// iteration does not converge, and check_solve returns false; it must never
// return Ok with a wrong answer.
bool check_solve(PseudoInverse& backend, const MatrixXd& J, int rank, std::mt19937_64& rng,
                 double tolerance = kTight) {
  INFO(backend.name() << " on " << J.rows() << " x " << J.cols() << " of rank " << rank);
  const VectorXd r = random_vector(static_cast<int>(J.rows()), rng);
  const Reference expected = reference(J, r, rank, backend.exact());

  const FactorStatus status = backend.factorize(J);
  if (status != FactorStatus::Ok && !backend.rank_revealing()) {
    INFO(backend.message());
    CHECK(status == FactorStatus::Singular);
    CHECK(backend.status() == status);
    CHECK_FALSE(backend.message().empty());
    return false;
  }
  REQUIRE(status == FactorStatus::Ok);
  REQUIRE(backend.status() == FactorStatus::Ok);
  VectorXd dx = VectorXd::Constant(J.cols(), 7.0);  // solve must overwrite it
  const tvsolve::SolveReport report = backend.solve(r, dx);
  if (!report.converged) {
    INFO(backend.message());
    CHECK(backend.iterative());
    CHECK_FALSE(backend.message().empty());
    return false;
  }

  CHECK(relative_error(dx, expected.dx) < tolerance);
  CHECK((expected.null_space.transpose() * dx).norm() <= tolerance * dx.norm());
  if (backend.exact()) {
    const double scale = J.norm() * (J.norm() * dx.norm() + r.norm());
    CHECK((J.transpose() * (J * dx - r)).norm() <= tolerance * scale);
  }
  return true;
}

// The rank a backend reports for a J it answered: -1 for iterative ones.
void check_rank(const PseudoInverse& backend, int rank) {
  if (backend.iterative())
    CHECK(backend.rank() == -1);
  else
    CHECK(backend.rank() == rank);
}

// An empty message, or the note of a sparse backend that a J of a new
// pattern was analyzed (every dense J given to it here has a new pattern).
bool says_nothing_but_analysis(const PseudoInverse& backend) {
  return backend.message().empty() ||
         backend.message().find("the pattern of J changed") != std::string::npos;
}

}  // namespace

TEST_CASE("backends: each registered name makes a backend of that name") {
  const auto names = backend_names();
  REQUIRE_FALSE(names.empty());
  for (const std::string& name : names) {
    INFO(name);
    CHECK_FALSE(registry().description(base_name(name)).empty());
    const auto backend = make_backend(name);
    CHECK(backend->name() == base_name(name));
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
      REQUIRE(check_solve(*backend, J, shape.rows, rng));
      check_rank(*backend, shape.rows);
      CHECK(says_nothing_but_analysis(*backend));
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
      REQUIRE(check_solve(*backend, well_conditioned(shape.rows, shape.cols, rng), shape.rows, rng));
      check_rank(*backend, shape.rows);
    }
  }
}

TEST_CASE("backends: overdetermined full column rank J gives the least-squares solution") {
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    std::mt19937_64 rng(303);
    const auto backend = make_backend(name);
    for (const Shape shape : {Shape{12, 5}, Shape{7, 3}}) {
      REQUIRE(check_solve(*backend, well_conditioned(shape.rows, shape.cols, rng), shape.cols, rng));
      check_rank(*backend, shape.cols);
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
      // A backend that is not rank-revealing refuses, or answers exactly.
      const bool answered = check_solve(*backend, J, c.rank, rng);
      if (backend->rank_revealing()) {
        CHECK(answered);
        CHECK(backend->rank() == c.rank);
      }
    }
  }
}

TEST_CASE("backends: rank() is right on many random rank-deficient J") {
  // Rare J fool cheap checks (a Cholesky diagonal ratio passed about 1 in
  // 3000 of these), so many are tried; each takes microseconds.
  // A direct backend that is not rank-revealing must refuse every one of them.
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make_backend(name);
    // An iterative backend's refusals are checked above, by solve; a damped
    // one that is not rank-revealing answers its closed form, checked above too.
    if (backend->iterative() || (!backend->rank_revealing() && !backend->exact())) continue;
    std::mt19937_64 rng(4242);
    std::uniform_int_distribution<int> size(2, 15);
    int wrong = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      const int rows = size(rng), cols = size(rng);
      const int rank = std::uniform_int_distribution<int>(1, std::min(rows, cols) - 1)(rng);
      const FactorStatus status = backend->factorize(rank_deficient(rows, cols, rank, rng));
      if (backend->rank_revealing() ? backend->rank() != rank : status == FactorStatus::Ok) ++wrong;
    }
    CHECK(wrong == 0);
  }
}

TEST_CASE("backends: rank_tolerance decides which singular values count") {
  // σ = 1e-5 is above the default threshold and below 1e-3 · σ_max.
  std::mt19937_64 rng(505);
  const MatrixXd J = with_singular_values(4, 6, (VectorXd(3) << 2.0, 0.5, 1e-5).finished(), rng);
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    if (!has_setting(name, "rank_tolerance")) continue;  // the dense backends' setting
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
      // normal equations alone would lose all of it (cond² · eps ≈ 100),
      // so those that are not rank-revealing must refuse such a J. The
      // damped system has cond ≈ 1 / λ² and keeps kTight.
      const bool answered = check_solve(*backend, J, 6, rng, backend->exact() ? 1e-5 : kTight);
      INFO(backend->message());
      CHECK((answered || !backend->rank_revealing()));
      // The damped rank comes from J Jᵀ, which cannot see σ = 1e-9 (docs/backends.md).
      if (answered && backend->exact()) check_rank(*backend, 6);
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
      CHECK(backend->message().find(base_name(name)) != std::string::npos);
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

namespace {

// Sparse, full rank and well conditioned: a diagonal of 3 to 4 plus a few
// entries of at most 0.3 elsewhere (density `fill`), compressed.
Eigen::SparseMatrix<double> sparse_well_conditioned(int rows, int cols, double fill,
                                                    std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), small(-0.3, 0.3);
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) {
      if (i == j)
        entries.emplace_back(i, j, 3.0 + unit(rng));
      else if (unit(rng) < fill)
        entries.emplace_back(i, j, small(rng) / (fill * std::max(rows, cols)));
    }
  Eigen::SparseMatrix<double> J(rows, cols);
  J.setFromTriplets(entries.begin(), entries.end());
  J.makeCompressed();
  return J;
}

}  // namespace

TEST_CASE("backends: a sparse J is solved, and agrees with cod") {
  const auto cod = make_backend("cod");
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    std::mt19937_64 rng(1010);
    const auto backend = make_backend(name);
    for (const Shape shape : {Shape{10, 11}, Shape{3, 7}, Shape{12, 5}, Shape{40, 40},
                              Shape{30, 90}, Shape{90, 30}}) {
      const Eigen::SparseMatrix<double> J = sparse_well_conditioned(shape.rows, shape.cols, 0.2, rng);
      INFO(name << " on sparse " << shape.rows << " x " << shape.cols);
      backend->analyze(J);
      REQUIRE(backend->factorize(J) == FactorStatus::Ok);
      REQUIRE(cod->factorize(J) == FactorStatus::Ok);
      for (int rhs = 0; rhs < 2; ++rhs) {
        const VectorXd r = random_vector(shape.rows, rng);
        VectorXd dx(shape.cols), by_cod(shape.cols);
        CHECK(backend->solve(r, dx).converged);
        cod->solve(r, by_cod);
        const MatrixXd dense(J);
        CHECK(relative_error(dx, reference(dense, r, std::min(shape.rows, shape.cols),
                                           backend->exact()).dx) < kTight);
        if (backend->exact()) CHECK(relative_error(dx, by_cod) < kTight);
      }
    }
  }
}

TEST_CASE("backends: a sparse J with stored zeros, or not compressed, is the same J") {
  std::mt19937_64 rng(1313);
  Eigen::SparseMatrix<double> J = sparse_well_conditioned(8, 12, 0.3, rng);
  Eigen::SparseMatrix<double> with_zeros = J;
  with_zeros.coeffRef(7, 0) = 0.0;  // a stored zero, and the matrix left uncompressed
  REQUIRE_FALSE(with_zeros.isCompressed());
  const VectorXd r = random_vector(8, rng);
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make_backend(name);
    VectorXd a(12), b(12);
    REQUIRE(backend->factorize(J) == FactorStatus::Ok);
    backend->solve(r, a);
    REQUIRE(backend->factorize(with_zeros) == FactorStatus::Ok);
    backend->solve(r, b);
    CHECK(relative_error(b, a) < kTight);
  }
}

TEST_CASE("backends: a sparse J with a non-finite entry is refused with NonFinite") {
  std::mt19937_64 rng(1414);
  Eigen::SparseMatrix<double> J = sparse_well_conditioned(6, 9, 0.3, rng);
  J.coeffRef(4, 4) = std::numeric_limits<double>::infinity();
  J.makeCompressed();
  for (const std::string& name : backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make_backend(name);
    CHECK(backend->factorize(J) == FactorStatus::NonFinite);
    CHECK(backend->message().find("non-finite") != std::string::npos);
    VectorXd dx = VectorXd::Zero(9);
    CHECK_FALSE(backend->solve(random_vector(6, rng), dx).converged);
    CHECK(dx.array().isNaN().all());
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
      if (!check_solve(*backend, J, c.rank, rng)) continue;  // refused: nothing to solve again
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
    for (const auto& [key, bad] : {std::pair<const char*, double>{"rank_tolerance", 2.0},
                                   {"damping", -1.0}, {"max_condition", 0.5},
                                   {"max_iterations", 0.0}, {"refresh_iterations", 0.0}})
      if (has_setting(name, key))
        CHECK_THROWS_AS(make_backend(name, Config().set(key, bad)), std::invalid_argument);
    CHECK_THROWS_AS(make_backend(name, Config().set("no_such_setting", 1.0)), std::invalid_argument);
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
      tvsolve::to_string(FactorStatus::Unsupported), tvsolve::to_string(FactorStatus::NotConverged)};
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j) CHECK(names[i] != names[j]);
}
