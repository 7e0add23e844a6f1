// The large dense normal equations (cholesky, dls) run their tiles on OMP_NUM_THREADS threads
// (backends/dense/tile_threads.hpp): the same bits on 1 and 2 threads, for a factorization and
// solve, and for a whole MNI run, and the same answer as cod to the rounding of the normal matrix.
#include "tvsolve/backends/dense.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/steppers/rules.hpp"

#include <catch2/catch.hpp>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cstring>
#include <memory>
#include <random>

using namespace tvsolve;

namespace {

// Well conditioned (a dominant diagonal), so that cholesky answers by its own factor, not cod.
Eigen::MatrixXd random_jacobian(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd J(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) J(i, j) = normal(rng);
  J.diagonal().array() += 4.0 * std::sqrt(static_cast<double>(std::max(rows, cols)));
  return J;
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

Eigen::VectorXd solved(PseudoInverse& backend, const Eigen::MatrixXd& J, const Eigen::VectorXd& r) {
  REQUIRE(backend.factorize(J) == FactorStatus::Ok);
  Eigen::VectorXd dx(J.cols());
  backend.solve(r, dx);
  return dx;
}

}  // namespace

TEST_CASE("dense threads: cholesky and dls give the same bits on 1 and 2 threads, and cod's answer",
          "[backend][dense][openmp][parallel]") {
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  struct Size {
    Eigen::Index rows, cols;
  };
  // Sizes past the tiled, threaded path (kParallelSize), not multiples of the tile: wide and tall.
  for (const Size size : {Size{300, 301}, Size{331, 260}}) {
    const Eigen::MatrixXd J = random_jacobian(size.rows, size.cols, 11);
    const Eigen::VectorXd r = random_jacobian(size.rows, 1, 12).col(0);
    const auto cod = make_cod_pseudo_inverse();
    const Eigen::VectorXd reference = solved(*cod, J, r);
    PseudoInverseOptions damped;
    damped.damping = 1e-3;
    for (const bool is_damped : {false, true}) {
      const auto backend = is_damped ? make_damped_pseudo_inverse(damped)
                                     : make_normal_cholesky_pseudo_inverse();
      omp_set_num_threads(1);
      const Eigen::VectorXd one = solved(*backend, J, r);
      omp_set_num_threads(2);
      const Eigen::VectorXd two = solved(*backend, J, r);
      INFO(backend->name() << " at " << size.rows << " x " << size.cols);
      CHECK(backend->message().empty());  // its own factor answered, not a fallback
      CHECK(same_bits(one, two));
      // The normal matrix squares cond(J) (here ≈ 2): its answer is cod's to about 1e-13. The
      // damping moves it by about λ² / σ_min² ≈ 1e-8.
      CHECK((one - reference).norm() <= (is_damped ? 1e-6 : 1e-11) * reference.norm());
    }
  }
  omp_set_num_threads(threads);
#else
  WARN("built without OpenMP: one thread only");
#endif
}

TEST_CASE("dense threads: a large MNI run is the same, bit for bit, on 1 and 2 threads",
          "[backend][dense][openmp][parallel]") {
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  const PaperLinearSystem problem(260, 261);
  const Eigen::VectorXd noise = Eigen::VectorXd::Constant(260, 0.1);
  for (const char* backend : {"cholesky", "dls"}) {
    Eigen::VectorXd x[2];
    for (const int count : {1, 2}) {
      omp_set_num_threads(count);
      const auto stepper = std::make_unique<Mni>(
          std::string(backend) == "dls" ? make_damped_pseudo_inverse() : make_normal_cholesky_pseudo_inverse());
      stepper->reset(problem, problem.default_initial_state());
      for (int k = 0; k < 4; ++k) stepper->step(0.01 * k, 0.01, noise);
      x[count - 1] = stepper->x();
    }
    INFO(backend);
    CHECK(same_bits(x[0], x[1]));
    CHECK(x[0].allFinite());
  }
  omp_set_num_threads(threads);
#else
  WARN("built without OpenMP: one thread only");
#endif
}
