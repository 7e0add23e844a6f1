// The linear problems by name: the seed 000 system, and the well-conditioned
// problems the property tests and `tvsolve study` run on.
#include "tvsolve/problems/matrix_equations.hpp"
#include "tvsolve/problems/matrix_sqrt.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/problems/qp.hpp"
#include "tvsolve/problems/random_smooth.hpp"
#include "tvsolve/problems/registration.hpp"
#include "tvsolve/problems/rotation2x2.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

// Dense m x n problems hold a few m x n matrices per run: refuse sizes whose
// storage alone would not be sane on one machine, with the estimate.
void check_dense_size(const std::string& problem, long m, long n) {
  constexpr double kMaxEntries = 2.5e7;  // 200 MB per m x n matrix of doubles
  const double entries = static_cast<double>(m) * static_cast<double>(n);
  if (entries > kMaxEntries)
    throw std::invalid_argument(problem + ": m*n = " + std::to_string(m) + "*" + std::to_string(n) +
                                " would need " + std::to_string(static_cast<long>(entries * 8 / 1e6)) +
                                " MB per dense m x n matrix; the limit is 2.5e7 entries (200 MB)");
}

}  // namespace

void register_linear_problems(ProblemRegistry& registry) {
  using S = const Settings&;
  using M = const BackendMaker&;
  const Range size = Range::closed(1, 1e6);
  registry.add("paper-linear", "the m x n time-varying system of seed 000 Section IV",
               Schema()
                   .integer("m", 10, "rows (equations)", size)
                   .integer("n", 11, "columns (unknowns)", size),
               [](S s, M) {
                 check_dense_size("paper-linear", s.integer("m"), s.integer("n"));
                 return std::make_unique<PaperLinearSystem>(static_cast<int>(s.integer("m")),
                                                            static_cast<int>(s.integer("n")));
               });
  registry.add("random-smooth",
               "seeded smooth m x n system P0 + P1 sin + P2 cos, sigma_min >= 1/2",
               Schema()
                   .integer("m", 3, "rows (equations)", size)
                   .integer("n", 5, "columns (unknowns), n >= m", size)
                   .integer("seed", 1, "seed of the coefficients", Range::at_least(0)),
               [](S s, M) {
                 check_dense_size("random-smooth", s.integer("m"), s.integer("n"));
                 return std::make_unique<RandomSmoothSystem>(
                     static_cast<int>(s.integer("m")), static_cast<int>(s.integer("n")),
                     static_cast<std::uint64_t>(s.integer("seed")));
               });
  registry.add("rotation2x2", "A(t) = [sin t, cos t; -cos t, sin t], b(t) = [sin 2t; cos 2t]",
               Schema(), [](S, M) { return std::make_unique<Rotation2x2>(); });
  register_qp(registry);
  register_matrix_sqrt(registry);
  register_matrix_equation_problems(registry);
}

}  // namespace tvsolve
