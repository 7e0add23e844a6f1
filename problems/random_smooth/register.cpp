// The well-conditioned problems the property tests and `tvsolve study` run on:
// this folder's random-smooth family and problems/rotation2x2.
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/random_smooth.hpp"
#include "tvsolve/problems/rotation2x2.hpp"

#include <stdexcept>

namespace tvsolve {

void register_property_problems(Registry<Problem>& registry) {
  registry.add("random-smooth",
               "seeded smooth m x n system P0 + P1 sin + P2 cos, sigma_min >= 1/2; m, n, seed",
               [](const Config& c) {
                 const int seed = c.get_int("seed", 1);
                 if (seed < 0) throw std::invalid_argument("random-smooth: seed must be >= 0");
                 return std::make_unique<RandomSmoothSystem>(c.get_int("m", 3), c.get_int("n", 5),
                                                             static_cast<std::uint64_t>(seed));
               });
  registry.add("rotation2x2", "A(t) = [sin t, cos t; -cos t, sin t], b(t) = [sin 2t; cos 2t]",
               [](const Config&) { return std::make_unique<Rotation2x2>(); });
}

}  // namespace tvsolve
