// What the sparse families share: coefficients drawn from a counter-based
// hash (any entry computed on its own, by any thread, in any order: no
// stored tables, the same bits on any number of threads), and the refusal of
// sizes whose memory would not be sane.
#pragma once
#include "tvsolve/c_locale.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tvsolve::sparse_problems {

inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Three numbers in [−1, 1) from one hash of (seed, stream, index).
struct Draw {
  double a, b, c;
};
inline Draw draw(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t bits =
      splitmix64(splitmix64(seed * 0x632be59bd9b4e019ULL + stream) ^ index);
  constexpr double scale = 1.0 / 1048576.0;  // 2^-20: 21 bits → [0, 2)
  return {static_cast<double>(bits & 0x1FFFFF) * scale - 1.0,
          static_cast<double>((bits >> 21) & 0x1FFFFF) * scale - 1.0,
          static_cast<double>((bits >> 42) & 0x1FFFFF) * scale - 1.0};
}

// The problem's own buffers for a run, in bytes: J (values and indices), its
// row structure, Ṗ or the Jacobian of f_t's terms, the announced pattern, and
// about a dozen vectors of the stepper, the driver and the problem. A backend
// adds its own (docs/sparse.md).
inline double estimated_bytes(double m, double n, double nnz) {
  return nnz * (12 + 8 + 12 + 12) + 4 * (m + 3 * n) + 8 * 12 * std::max(m, n);
}

constexpr double kMaxProblemBytes = 16e9;

// Throws when the estimate exceeds the limit, or when nnz would overflow J's int index.
inline void check_size(const std::string& problem, const std::string& what, double m, double n,
                       double nnz) {
  const auto gb = [](double bytes) {
    TextStream text;
    text << std::fixed << std::setprecision(1) << bytes / 1e9 << " GB";
    return text.str();
  };
  const double bytes = estimated_bytes(m, n, nnz);
  if (bytes > kMaxProblemBytes)
    throw std::invalid_argument(problem + ": " + what + " would need about " + gb(bytes) +
                                " for J, its row structure and the run's vectors, beyond the "
                                "limit of " + gb(kMaxProblemBytes) + " (backends need more)");
  if (nnz > 2147483647.0)
    throw std::invalid_argument(problem + ": " + what + " has " +
                                std::to_string(static_cast<long long>(nnz)) +
                                " Jacobian entries, beyond the 2^31 - 1 that its int index allows");
}

}  // namespace tvsolve::sparse_problems
