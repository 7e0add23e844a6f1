// What the fuzz targets (tests/fuzz, scripts/fuzz.sh) found, kept as
// regression tests of the normal suite. Each case names its target and what
// went wrong before the fix.
#include "tvsolve/builtin.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/linear_problem.hpp"
#include "tvsolve/simulate.hpp"

#include <catch2/catch.hpp>

#include <Eigen/SVD>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

using namespace tvsolve;

// J⁺ r by an SVD of J scaled to its largest entry: the oracle at any scale.
Eigen::VectorXd reference_solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& r) {
  const double top = J.cwiseAbs().maxCoeff();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J / top, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(static_cast<double>(std::max(J.rows(), J.cols())) *
                   std::numeric_limits<double>::epsilon());
  return svd.solve(r) / top;
}

}  // namespace

TEST_CASE("fuzz_backends: J with entries near the ends of the double range is solved",
          "[backends][fuzz-finding]") {
  // Found: cod and cholesky returned status Ok and dx = NaN (Householder norms and
  // J Jᵀ overflowed at 1e188).
  Eigen::MatrixXd huge(2, 3);
  huge << 1e8, 5e7, 4.774962404026577e+188, 6.2617345597540708e-289, 0, 0;
  Eigen::MatrixXd tiny(3, 2);
  tiny << 3e-200, 1e-201, -2e-200, 5e-200, 1e-199, 0;
  Eigen::MatrixXd wide_huge(2, 3);
  wide_huge << 1e200, 2e200, -1e200, 3e199, 0, 1e200;
  const Plugins& plugins = builtin_plugins();
  for (const Eigen::MatrixXd& J : {huge, tiny, wide_huge}) {
    const bool rank_deficient = J(1, 0) == huge(1, 0);  // numerically, at the doubles' precision
    for (const Eigen::VectorXd& r :
         {Eigen::VectorXd(Eigen::VectorXd::Zero(J.rows())),
          Eigen::VectorXd(Eigen::VectorXd::LinSpaced(J.rows(), 1.0, 2.0))}) {
      const Eigen::VectorXd expected = reference_solve(J, r);
      for (const std::string& name : plugins.backends.names()) {
        auto backend = plugins.backends.create(name, {});
        std::string why;
        if (!backend->accepts(JacobianStorage::Dense, J.rows(), J.cols(), &why)) continue;
        INFO(name << "\nJ =\n" << J << "\nr = " << r.transpose());
        const FactorStatus status = backend->factorize(J);
        Eigen::VectorXd dx(J.cols());
        if (!backend->rank_revealing() && rank_deficient) {
          // The sparse backends assume full rank; `huge` is numerically rank-deficient (a row
          // 1e-477 of the other), which they refuse — Singular, or a solve that does not
          // converge — never a wrong step called right (docs/sparse.md).
          REQUIRE((status == FactorStatus::Ok || status == FactorStatus::Singular));
          if (status != FactorStatus::Ok || !backend->solve(r, dx).converged) continue;
        } else {
          // dls may call a J singular whose damping λ is negligible beside it (dx = 0).
          REQUIRE((status == FactorStatus::Ok ||
                   (!backend->exact() && status == FactorStatus::Singular)));
          REQUIRE(backend->solve(r, dx).converged);
        }
        REQUIRE(dx.allFinite());
        if (backend->exact()) {
          const double size = std::max(expected.norm(), std::numeric_limits<double>::min());
          CHECK((dx - expected).norm() <= 1e-10 * size);
        }
      }
    }
  }
}

TEST_CASE("fuzz_backends: a J of denormals is solved, not scaled to infinity",
          "[backends][fuzz-finding]") {
  // Found: the scaling of the first fix by 2^1074 was inf; svd then asserted on a NaN rank.
  const double d = std::numeric_limits<double>::denorm_min();
  const Eigen::MatrixXd J = (Eigen::MatrixXd(2, 2) << d, 0, 0, 3 * d).finished();
  for (const std::string& name : builtin_plugins().backends.names()) {
    auto backend = builtin_plugins().backends.create(name, {});
    if (!backend->accepts(JacobianStorage::Dense, 2, 2, nullptr)) continue;  // petsc: sparse J only
    INFO(name);
    const FactorStatus status = backend->factorize(J);
    CHECK((status == FactorStatus::Ok || status == FactorStatus::Singular));
    Eigen::VectorXd dx(2);
    backend->solve(Eigen::Vector2d(0x1p-1000, 0x1p-1000), dx);
    if (status == FactorStatus::Ok && backend->exact()) {
      CHECK(dx[0] == std::ldexp(1.0, 74));  // 2^-1000 / 2^-1074
      CHECK(dx[1] == Approx(std::ldexp(1.0, 74) / 3));
    }
  }
}

TEST_CASE("fuzz_backends: scaling is exact and leaves ordinary J bit-identical",
          "[backends][fuzz-finding]") {
  // J and 2^600 J must give dx and 2^-600 dx exactly; an ordinary J is not scaled.
  Eigen::MatrixXd J(3, 4);
  J << 1, 2, 0, -1, 0.5, 0, 3, 1, 2, -1, 1, 0.25;
  const Eigen::VectorXd r = Eigen::Vector3d(1, -2, 0.5);
  for (const std::string& name : builtin_plugins().backends.names()) {
    if (name == "dls") continue;  // its λ is absolute: a different problem at another scale
    auto a = builtin_plugins().backends.create(name, {});
    auto b = builtin_plugins().backends.create(name, {});
    std::string why;
    if (!a->accepts(JacobianStorage::Dense, 3, 4, &why)) continue;
    INFO(name);
    Eigen::VectorXd dx(4), dx_big(4);
    REQUIRE(a->factorize(J) == FactorStatus::Ok);
    REQUIRE(b->factorize(J * 0x1p600) == FactorStatus::Ok);
    a->solve(r, dx);
    b->solve(r, dx_big);
    CHECK((dx_big * 0x1p600).cwiseEqual(dx).all());
  }
}

// dls's λ is absolute, so the scaling that brings a huge or tiny J near 1 must scale λ with it:
// J with λ and 2^600 J with 2^600 λ are the same problem, dx and 2^-600 dx (all the scalings
// are powers of two, so exactly). Left unscaled, λ would be 2^600 times too large for the
// scaled J (a mutant that survived the suite: docs/reliability.md, "Mutation testing").
TEST_CASE("dls scales its damping with the J it scales", "[backends][fuzz-finding]") {
  Eigen::MatrixXd J(3, 4);
  J << 1, 2, 0, -1, 0.5, 0, 3, 1, 2, -1, 1, 0.25;
  const Eigen::VectorXd r = Eigen::Vector3d(1, -2, 0.5);
  for (const double lambda : {1e-3, 0.5}) {
    INFO("lambda " << lambda);
    auto a = builtin_plugins().backends.create("dls", Config().set("damping", lambda));
    auto b = builtin_plugins().backends.create("dls", Config().set("damping", lambda * 0x1p600));
    auto c = builtin_plugins().backends.create("dls", Config().set("damping", lambda * 0x1p-600));
    Eigen::VectorXd dx(4), dx_big(4), dx_small(4);
    REQUIRE(a->factorize(J) == FactorStatus::Ok);
    REQUIRE(b->factorize(J * 0x1p600) == FactorStatus::Ok);
    REQUIRE(c->factorize(J * 0x1p-600) == FactorStatus::Ok);
    a->solve(r, dx);
    b->solve(r, dx_big);
    c->solve(r, dx_small);
    CHECK((dx_big * 0x1p600).cwiseEqual(dx).all());
    CHECK((dx_small * 0x1p-600).cwiseEqual(dx).all());
  }
}

TEST_CASE("fuzz_backends: a solve that overflows does not report an Ok dx",
          "[backends][fuzz-finding]") {
  // Found: dls factorized this J (Ok), then solved to dx = NaN with converged = true.
  Eigen::MatrixXd J(2, 2);
  J << 1.7565805777392663e+156, 0, 4.9406564584124654e-324, 0;
  const Eigen::Vector2d r(5.909448555488718e+215, 1.7976931348623156e+300);
  for (const std::string& name : builtin_plugins().backends.names()) {
    auto backend = builtin_plugins().backends.create(name, {});
    INFO(name);
    if (backend->factorize(J) != FactorStatus::Ok) continue;
    Eigen::VectorXd dx(2);
    const SolveReport report = backend->solve(r, dx);
    CHECK((!report.converged || dx.allFinite()));
  }
}

TEST_CASE("fuzz_backends: a step whose correction overflows stops the run as non-finite",
          "[stepper][fuzz-finding]") {
  // J = 1e-300 I and e = (1e9, −1e9): J⁺e = 1e309·(1, −1) is past the doubles.
  const FunctionLinearProblem problem(
      "tiny", 2, 2, [](double) -> Eigen::MatrixXd { return 1e-300 * Eigen::MatrixXd::Identity(2, 2); },
      [](double) -> Eigen::VectorXd { return Eigen::Vector2d(1e9, -1e9); },
      [](double) -> Eigen::MatrixXd { return Eigen::MatrixXd::Zero(2, 2); },
      [](double) -> Eigen::VectorXd { return Eigen::Vector2d::Zero(); });
  auto stepper = builtin_plugins().stepper("nri");
  SimulateOptions o;
  o.tf = 1.0;
  const Result r = simulate(problem, *stepper, *make_zero_disturbance(), Eigen::Vector2d::Zero(), o);
  CHECK(r.summary.status == RunStatus::NonFinite);
  CHECK_THAT(r.summary.message, Catch::Contains("the correction J^+ u is not finite"));
  CHECK(r.x_final.allFinite());
  CHECK(r.summary.samples == 1);
}

TEST_CASE("fuzz_backends: a sparse J of denormals is a status, not a crash",
          "[backends][petsc][fuzz-finding]") {
  // Found with the PETSc layer in (tests/fuzz/fuzz_backends/petsc-denormal-diagonal): J =
  // diag(4.9e-324, 4.9e-324) makes J Jᵀ exactly zero, and petsc's preconditioner was built on
  // that zero matrix: a SEGV inside PETSc. dx = J⁺ r = 2^1074 (1, 1) is past the doubles, so
  // the one right answer is a status: not Ok, or a solve that says it did not converge.
  const double d = std::numeric_limits<double>::denorm_min();
  const Eigen::SparseMatrix<double> J =
      (Eigen::MatrixXd(2, 2) << d, 0, 0, d).finished().sparseView(0.0, 0.0);
  int served = 0;
  for (const std::string& name : builtin_plugins().backends.names()) {
    auto backend = builtin_plugins().backends.create(name, {});
    if (!backend->accepts(JacobianStorage::Sparse, 2, 2, nullptr)) continue;
    INFO(name);
    ++served;
    backend->analyze(J);
    const FactorStatus status = backend->factorize(J);
    Eigen::VectorXd dx(2);
    const SolveReport report = backend->solve(Eigen::Vector2d(1, 1), dx);
    CHECK((status != FactorStatus::Ok || !report.converged || dx.allFinite()));
    if (status != FactorStatus::Ok) CHECK_FALSE(backend->message().empty());
  }
  CHECK(served >= 2);  // cg at least, and petsc or the SuiteSparse ones where built
}

// The committed seeds of fuzz_checkpoint are checkpoints of the version this tvsolve reads (the
// first byte says whether the harness signs the rest), so the fuzzer starts from real records.
TEST_CASE("fuzz seeds: every checkpoint seed parses", "[fuzz][checkpoint]") {
  int seeds = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TVSOLVE_SOURCE_DIR) + "/tests/fuzz/fuzz_checkpoint")) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(data.size() > 1);
    std::string text = data.substr(1);
    if (data[0] & 1) text += tvsolve::checkpoint_end_line(text);
    INFO(entry.path().string());
    CHECK_NOTHROW(tvsolve::parse_checkpoint(text, entry.path().string()));
    ++seeds;
  }
  CHECK(seeds >= 4);
}
